// The layered search of one instance, for every acyclic reading: see
// search.hpp for the method and docs/checker.md, "The layered search".
//
// Every state has a layer key that every transition raises: the time under
// the synchronous readings, the progress measure (model/events.hpp) under the
// readings without a clock. Layers are expanded in increasing key, so a state
// is expanded once every state that reaches it has been: its count of
// histories is exact and its joined monitors final, and it can only recur
// within its own layer. Only the layers not yet expanded are kept (a window:
// the next key is at most kWindow - 1 above the current one), plus 16 bytes
// per expanded state for the parent links (the parent's layer and index and
// the state's hash) that read a counterexample back.
//
// A layer is stored in kPartitions partitions chosen by the state's hash,
// each an arena of fixed-length records (the state: world, identity monitors,
// join monitors) with an open-addressing table of record indices, the number
// of histories reaching each state (128 bits, or arbitrary precision past
// that), and the least key (parent's layer, parent's index in it, successor
// ordinal) that reached it. Threads expand slices of the current layer and
// insert into the partitions of the later layers under a lock per partition;
// sorting each partition by key afterwards makes every layer's order, and so
// every index, parent link and first violation, independent of the threads.
// Split between processes, partition p belongs to rank p mod N: successors are
// merged locally first, then sent to their owners once per layer.
//
// A transition that does not raise the key (erase-finished:inf, a seeded
// fault) is detected where it happens: the space may have cycles, and the
// instance is searched again by the stored search (untimed_search.cpp).
//
// Checkpointed (SearchOptions::checkpoint, layer_checkpoint.hpp), the search
// is stopped by the deadline and signals only at a layer boundary, where it
// writes everything the rest of the search reads (the window of layers, the
// parent links, the findings and the counters); resume() reads it back, so
// the resumed search goes on from that layer as if it had never stopped.
#include "mrdfs/checker/search.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine.hpp"
#include "mrdfs/checker/exchange.hpp"
#include "mrdfs/checker/pool.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

std::string_view verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::holds: return "holds";
    case Verdict::fails: return "fails";
    case Verdict::not_applicable: return "not applicable";
    case Verdict::unknown: return "unknown";
  }
  MRDFS_UNREACHABLE("unknown verdict");
}

std::string_view scope_name(Scope scope) { return scope == Scope::trees ? "trees" : "graphs"; }

namespace {
constexpr std::array<std::string_view, 3> kReductionNames{"robot-symmetry", "automorphisms", "partial-order"};
}  // namespace

std::span<const std::string_view> reduction_names() { return kReductionNames; }

std::string Reductions::names() const {
  std::string out;
  const bool on[3] = {robot_symmetry, automorphisms, partial_order};
  for (std::size_t i = 0; i < 3; ++i)
    if (on[i]) out += (out.empty() ? "" : ",") + std::string(kReductionNames[i]);
  return out.empty() ? "none" : out;
}

std::optional<Reductions> parse_reductions(std::string_view text) {
  Reductions r{false, false, false};
  if (text == "none") return r;
  while (!text.empty()) {
    std::size_t comma = text.find(',');
    std::string_view name = text.substr(0, comma);
    if (name == kReductionNames[0])
      r.robot_symmetry = true;
    else if (name == kReductionNames[1])
      r.automorphisms = true;
    else if (name == kReductionNames[2])
      r.partial_order = true;
    else
      return std::nullopt;
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return r;
}

std::uint32_t layer_key(const Model& model, const std::uint8_t* world) {
  const WorldLayout& L = model.layout();
  if (!model.rules().timed()) return progress(model, world);
  return L.time(world) + (L.phase(world) == Phase::running ? 1 : 0);
}

namespace {

using BigInt = boost::multiprecision::cpp_int;

constexpr std::size_t kPartitions = 64;
constexpr std::size_t kChunkStates = 1024;
constexpr std::uint32_t kEmpty = kEmptySlot;
// Layers smaller than this are expanded by one thread.
constexpr std::size_t kParallelLayer = 2048;
constexpr std::size_t kStatesPerChunk = 512;
// The layers a transition may reach beyond the current one (the progress
// measure rises by at most 5 per event, and by a few per robot and step).
constexpr std::uint32_t kWindow = 64;

// The number of histories into a state: 128 bits while it fits.
struct CountView {
  Uint128 small = 0;
  const BigInt* big = nullptr;
};

BigInt big_of(Uint128 n) {
  BigInt high = static_cast<std::uint64_t>(n >> 64);
  return (high << 64) + static_cast<std::uint64_t>(n);
}

// Where a state was first reached from, in the search's deterministic order:
// the parent's layer key, then (the parent's index in it << 32 | ordinal).
struct From {
  std::uint32_t layer = 0;
  std::uint64_t key = 0;
  friend auto operator<=>(const From&, const From&) = default;
};

// One partition of a layer.
struct Part {
  std::size_t record = 0;
  std::vector<std::unique_ptr<std::uint8_t[]>> chunks;
  std::uint32_t size = 0;
  std::vector<std::uint32_t> table;
  std::size_t mask = 0;
  std::vector<Uint128> paths;
  std::unordered_map<std::uint32_t, BigInt> big;
  std::vector<From> from;
  std::vector<std::uint64_t> hash;
  std::mutex lock;

  std::uint8_t* at(std::uint32_t i) { return chunks[i / kChunkStates].get() + (i % kChunkStates) * record; }
  CountView count(std::uint32_t i) const {
    auto it = big.find(i);
    return it == big.end() ? CountView{paths[i], nullptr} : CountView{0, &it->second};
  }
  void reset() {
    if (std::size_t{size} * 8 < table.size()) {
      // Few states: clear their slots only.
      for (std::uint32_t i = 0; i < size; ++i) {
        std::size_t slot = hash[i] & mask;
        while (table[slot] != i) slot = (slot + 1) & mask;
        table[slot] = kEmpty;
      }
    } else {
      std::fill(table.begin(), table.end(), kEmpty);
    }
    size = 0;
    paths.clear();
    big.clear();
    from.clear();
    hash.clear();
  }
  void add(std::uint32_t i, const CountView& c) {
    if (!c.big) {
      auto it = big.find(i);
      if (it == big.end()) {
        Uint128 r;
        if (!__builtin_add_overflow(paths[i], c.small, &r)) {
          paths[i] = r;
          return;
        }
        it = big.emplace(i, big_of(paths[i])).first;
      }
      it->second += big_of(c.small);
      return;
    }
    auto it = big.find(i);
    if (it == big.end()) it = big.emplace(i, big_of(paths[i])).first;
    it->second += *c.big;
  }
  void grow() { rebuild_table(table, mask, table.empty() ? 16 : table.size() * 2, hash.data(), size); }
};

// A layer: the states of one key, this rank's partitions (the others are
// empty), and once complete its states in the layer's global order and where
// each partition starts.
struct Layer {
  std::uint32_t key = 0;
  std::array<Part, kPartitions> parts;
  std::vector<std::uint64_t> order;  // local position -> (partition << 32 | local index), in global order
  std::array<std::uint32_t, kPartitions + 1> offset{};  // the global index of partition p's first state; [kPartitions]: all
  std::array<std::uint32_t, kPartitions + 1> first{};   // the local position of partition p's first state
  std::uint8_t* state(std::uint32_t at) { return parts[order[at] >> 32].at(static_cast<std::uint32_t>(order[at])); }
  CountView count(std::uint32_t at) const {
    return parts[order[at] >> 32].count(static_cast<std::uint32_t>(order[at]));
  }
  std::uint32_t global(std::uint32_t at) const {
    const std::size_t p = order[at] >> 32;
    return offset[p] + (at - first[p]);
  }
  std::uint32_t local_size() const { return static_cast<std::uint32_t>(order.size()); }
  std::size_t size() const { return offset[kPartitions]; }
  std::size_t stored() const {
    std::size_t n = 0;
    for (const Part& p : parts) n += p.size;
    return n;
  }
  void reset() {
    for (Part& p : parts) p.reset();
    order.clear();
    offset.fill(0);
    first.fill(0);
  }
};

// What is kept of an expanded layer: per state this rank owns (by local
// position) its parent's layer and global index, and its hash.
struct Links {
  std::vector<std::uint32_t> parent_layer, parent;
  std::vector<std::uint64_t> hash;
  std::array<std::uint32_t, kPartitions + 1> offset{}, first{};
};

// The sizes of a layer's partitions, summed over the ranks.
using Sizes = std::array<std::uint32_t, kPartitions>;

class LayeredSearch final : public Engine {
 public:
  LayeredSearch(const Model& model, std::span<const Property* const> properties, const SearchOptions& options)
      : Engine(model, properties, options),
        exchange_(options.exchange && options.exchange->ranks() > 1 ? options.exchange : nullptr),
        rank_(exchange_ ? exchange_->rank() : 0),
        ranks_(exchange_ ? exchange_->ranks() : 1) {
    MRDFS_INVARIANT(ranks_ <= kPartitions, "a layer split between more ranks than it has partitions");
    // The searches this one starts (exact mode, the stored search) are not
    // checkpointed. A checkpointed search stops for the deadline and signals
    // only at a layer boundary: they are set aside from the limits checked
    // inside a layer until the search ends.
    if (options_.checkpoint && options_.checkpoint->store && !exchange_) {
      checkpoint_ = std::move(options_.checkpoint);
      boundary_stop_ = options_.limits.stop;
      boundary_deadline_ = options_.limits.deadline;
      options_.limits.stop = nullptr;
      options_.limits.deadline.reset();
    }
    options_.checkpoint.reset();
  }
  SearchResult run();

 private:
  // What one worker (and then one rank) found while expanding a layer.
  struct Local {
    BigInt executions = 0;
    std::uint64_t final_states = 0;
    bool any_final = false;
    std::uint32_t min_time = 0, max_time = 0;
    std::uint32_t min_state = 0, max_state = 0;
    std::vector<Seen> seen;
    bool stopped = false;
    bool unlayered = false;  // a transition did not raise the layer key
    bool reduced = false;    // some state was expanded by its persistent set only
    std::string stopped_by;  // why it stopped (from another rank)
    std::string model_limit;  // the first ModelLimit met, if any
  };
  static void merge(Local& into, const Local& from);
  Bytes encode(const Local& local, const std::vector<std::pair<std::uint32_t, Sizes>>& pending) const;
  void decode(const Bytes& bytes, Local& local, std::vector<std::pair<std::uint32_t, Sizes>>& pending) const;

  // The phases of run().
  // Starts the threads of the search's own pool, if it has none given.
  void start_pool();
  // Puts genesis (canonical) into its layer, on the rank that owns it, and completes that layer.
  void seed_genesis();
  // Expands every state of the current layer on every thread, into the later layers.
  Local expand_layer();
  // Sends the states other ranks own to them, and agrees on what every rank found.
  Local exchange_layer(Local found);
  // Folds a layer's findings into the search's: executions, times, violations.
  void fold(const Local& found);
  // Makes the least pending layer the current one (agreed by every rank); false if none is left.
  bool advance();

  std::size_t owner(std::size_t partition) const { return partition % ranks_; }
  // Returns the layer of key `key`, a window slot, creating it on first use.
  Layer& layer(std::uint32_t key);
  // The pending layers (keys above the current one), in increasing key.
  std::vector<Layer*> pending();
  void insert(const std::uint8_t* state, const CountView& count, From from, Local& local);
  void insert_here(Part& part, std::uint64_t h, const std::uint8_t* state, const CountView& count, From from);
  void expand_range(std::uint32_t begin, std::uint32_t end, std::size_t worker, Local& local);
  void receive();
  // Agrees with the other ranks on whether to stop (`mine`: this rank would),
  // and on why.
  bool agree_stop(bool mine);
  // Sorts the complete layer `l` by key, fixes its global order and keeps its parent links.
  void finish_layer(Layer& l, const Sizes& sizes);
  // The hashes of the states on the chain of parents to `state` of layer
  // `key`, from genesis (collective).
  std::vector<std::uint64_t> chain(std::uint32_t key, std::uint32_t state);
  ConcretePath read_chain(std::uint32_t key, std::uint32_t state, std::optional<std::uint32_t> ordinal);
  std::optional<Counterexample> read_seen(std::size_t p, const Seen& s);
  std::optional<Counterexample> witness(Property::Witness w);
  SearchResult finish(bool complete);

  // Checkpoints (layer_checkpoint.hpp), at the top of run()'s loop: the
  // current layer complete and not yet expanded.
  // Returns true iff the deadline or a signal stops a checkpointed search
  // at this layer boundary (stopped_by_ says which).
  bool stop_at_boundary();
  // Puts the limits set aside back (for finish() and the stored search).
  void restore_limits();
  // Returns the identity of this search that its snapshot must carry.
  std::string identity() const;
  // Writes the snapshot of the search at this boundary.
  void save();
  // Reads this search's snapshot back, if the store has one; false if none.
  bool resume();

  Exchange* exchange_;  // null: this process alone
  std::size_t rank_, ranks_;
  std::unique_ptr<WorkerPool> own_pool_;
  std::size_t workers_ = 1;
  std::array<Layer*, kWindow> window_{};  // by key % kWindow
  std::mutex window_lock_;
  std::vector<std::unique_ptr<Layer>> layers_, free_;
  Layer* current_ = nullptr;
  std::unordered_map<std::uint32_t, Links> links_;
  std::vector<std::vector<std::uint32_t>> sorted_;
  std::uint64_t stored_ = 0, expanded_ = 0;
  // What the search found so far.
  SearchResult result_;
  std::vector<Seen> seen_;
  BigInt executions_ = 0;
  bool any_final_ = false, reduced_ = false;
  std::uint32_t min_layer_ = 0, max_layer_ = 0, min_state_ = 0, max_state_ = 0;
  // After a layer: the sizes of the pending layers' partitions over every rank, by key.
  std::map<std::uint32_t, Sizes> pending_sizes_;
  // Checkpoints: where, the limits checked at layer boundaries only, and when the last snapshot was written.
  std::optional<SearchCheckpoint> checkpoint_;
  const std::atomic<bool>* boundary_stop_ = nullptr;
  std::optional<std::chrono::steady_clock::time_point> boundary_deadline_;
  std::chrono::steady_clock::time_point last_save_ = std::chrono::steady_clock::now();
  std::chrono::duration<double> last_save_took_{0};
};

void LayeredSearch::merge(Local& into, const Local& from) {
  into.executions += from.executions;
  into.final_states += from.final_states;
  if (from.any_final) {
    if (!into.any_final || std::pair(from.min_time, from.min_state) < std::pair(into.min_time, into.min_state))
      into.min_time = from.min_time, into.min_state = from.min_state;
    if (!into.any_final || from.max_time > into.max_time ||
        (from.max_time == into.max_time && from.max_state < into.max_state))
      into.max_time = from.max_time, into.max_state = from.max_state;
    into.any_final = true;
  }
  for (std::size_t p = 0; p < into.seen.size(); ++p) into.seen[p].merge(from.seen[p]);
  into.stopped = into.stopped || from.stopped;
  into.unlayered = into.unlayered || from.unlayered;
  into.reduced = into.reduced || from.reduced;
  if (into.model_limit.empty()) into.model_limit = from.model_limit;
}

Bytes LayeredSearch::encode(const Local& l, const std::vector<std::pair<std::uint32_t, Sizes>>& pending) const {
  nlohmann::json seen = nlohmann::json::array();
  for (const Seen& s : l.seen) seen.push_back({s.found, s.at_step, s.layer, s.key, s.state, s.ordinal});
  nlohmann::json sizes = nlohmann::json::array();
  for (const auto& [key, s] : pending) sizes.push_back({key, s});
  const nlohmann::json j = {{"executions", l.executions.str()},
                            {"final_states", l.final_states},
                            {"any_final", l.any_final},
                            {"time", {l.min_time, l.min_state, l.max_time, l.max_state}},
                            {"seen", std::move(seen)},
                            {"stopped", l.stopped},
                            {"unlayered", l.unlayered},
                            {"reduced", l.reduced},
                            {"stopped_by", stopped_by_},
                            {"model_limit", l.model_limit},
                            {"pending", std::move(sizes)}};
  return nlohmann::json::to_cbor(j);
}

void LayeredSearch::decode(const Bytes& bytes, Local& l, std::vector<std::pair<std::uint32_t, Sizes>>& pending) const {
  const nlohmann::json j = nlohmann::json::from_cbor(bytes);
  l.executions = BigInt(j.at("executions").get<std::string>());
  l.final_states = j.at("final_states");
  l.any_final = j.at("any_final");
  const auto& t = j.at("time");
  l.min_time = t[0], l.min_state = t[1], l.max_time = t[2], l.max_state = t[3];
  l.seen.resize(j.at("seen").size());
  for (std::size_t p = 0; p < l.seen.size(); ++p) {
    const auto& s = j["seen"][p];
    l.seen[p] = Seen{s[0], s[1], s[2], s[3], s[4], s[5]};
  }
  l.stopped = j.at("stopped");
  l.unlayered = j.at("unlayered");
  l.reduced = j.at("reduced");
  l.stopped_by = j.at("stopped_by");
  l.model_limit = j.at("model_limit");
  pending.clear();
  for (const auto& p : j.at("pending")) pending.emplace_back(p[0].get<std::uint32_t>(), p[1].get<Sizes>());
}

Layer& LayeredSearch::layer(std::uint32_t key) {
  std::lock_guard<std::mutex> guard(window_lock_);
  Layer*& slot = window_[key % kWindow];
  if (slot) {
    MRDFS_INVARIANT(slot->key == key, "two pending layers in one window slot");
    return *slot;
  }
  if (free_.empty()) {
    free_.push_back(std::make_unique<Layer>());
    for (Part& p : free_.back()->parts) p.record = layout_.bytes;
  }
  layers_.push_back(std::move(free_.back()));
  free_.pop_back();
  slot = layers_.back().get();
  slot->key = key;
  return *slot;
}

std::vector<Layer*> LayeredSearch::pending() {
  std::vector<Layer*> out;
  for (Layer* l : window_)
    if (l && l != current_) out.push_back(l);
  std::sort(out.begin(), out.end(), [](const Layer* a, const Layer* b) { return a->key < b->key; });
  return out;
}

void LayeredSearch::insert_here(Part& part, std::uint64_t h, const std::uint8_t* state, const CountView& count,
                                From from) {
  const std::size_t identity = layout_.identity_bytes;
  std::unique_lock<std::mutex> guard(part.lock, std::defer_lock);
  if (options_.pool) guard.lock();
  if (2 * (std::size_t{part.size} + 1) > part.table.size()) part.grow();
  std::size_t slot = h & part.mask;
  while (part.table[slot] != kEmpty) {
    const std::uint32_t i = part.table[slot];
    if (part.hash[i] == h) {
      std::uint8_t* s = part.at(i);
      if (std::memcmp(s, state, identity) == 0) {
        part.add(i, count);
        part.from[i] = std::min(part.from[i], from);
        if (layout_.has_join()) join_monitors(layout_, state, s);
        return;
      }
    }
    slot = (slot + 1) & part.mask;
  }
  MRDFS_INVARIANT(part.size < kEmpty, "more than 2^32-1 states in one partition of a layer");
  if (part.size / kChunkStates >= part.chunks.size())
    part.chunks.push_back(std::make_unique_for_overwrite<std::uint8_t[]>(kChunkStates * part.record));
  part.paths.push_back(count.big ? 0 : count.small);
  part.from.push_back(from);
  part.hash.push_back(h);
  const std::uint32_t i = part.size++;
  std::memcpy(part.at(i), state, layout_.bytes);
  if (count.big) part.big.emplace(i, *count.big);
  part.table[slot] = i;
}

// Every successor is merged into this rank's partitions first, those it does
// not own too, so that a state reached many times crosses to its owner once.
void LayeredSearch::insert(const std::uint8_t* state, const CountView& count, From from, Local& local) {
  const std::uint32_t key = layer_key(model_, state);
  if (key <= current_->key || key - current_->key >= kWindow) {
    local.unlayered = true;
    return;
  }
  const std::uint64_t h = hash_bytes(state, layout_.identity_bytes);
  insert_here(layer(key).parts[h >> 58], h, state, count, from);
}

// The partitions other ranks own, of every pending layer, are sent to them,
// each state as its layer key, its bytes, its first reach (From) and its count
// (a tag byte, then 16 bytes, or the length and bytes of a big count), and
// merged there into the owner's.
void LayeredSearch::receive() {
  std::vector<Bytes> outgoing(ranks_);
  for (Layer* l : pending())
    for (std::size_t p = 0; p < kPartitions; ++p) {
      if (owner(p) == rank_) continue;
      Part& part = l->parts[p];
      Bytes& out = outgoing[owner(p)];
      auto put = [&out](const void* data, std::size_t n) {
        const auto* b = static_cast<const std::uint8_t*>(data);
        out.insert(out.end(), b, b + n);
      };
      for (std::uint32_t i = 0; i < part.size; ++i) {
        put(&l->key, sizeof l->key);
        put(part.at(i), layout_.bytes);
        put(&part.from[i].layer, sizeof(std::uint32_t));
        put(&part.from[i].key, sizeof(std::uint64_t));
        const CountView count = part.count(i);
        if (!count.big) {
          out.push_back(0);
          put(&count.small, sizeof count.small);
        } else {
          Bytes digits;
          boost::multiprecision::export_bits(*count.big, std::back_inserter(digits), 8);
          const std::uint32_t n = static_cast<std::uint32_t>(digits.size());
          out.push_back(1);
          put(&n, sizeof n);
          put(digits.data(), n);
        }
      }
      part.reset();
    }
  std::vector<Bytes> incoming = exchange_->all_to_all(std::move(outgoing));
  constexpr std::size_t kHead = sizeof(std::uint32_t);
  const std::size_t record = kHead + layout_.bytes + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  // Where each record starts, then the records inserted in parallel.
  std::vector<const std::uint8_t*> records;
  for (std::size_t r = 0; r < ranks_; ++r) {
    if (r == rank_) continue;
    const std::uint8_t* at = incoming[r].data();
    const std::uint8_t* end = at + incoming[r].size();
    while (at < end) {
      records.push_back(at);
      at += record;
      if (*at++ == 0) {
        at += sizeof(Uint128);
      } else {
        std::uint32_t n;
        std::memcpy(&n, at, sizeof n);
        at += sizeof n + n;
      }
    }
    MRDFS_INVARIANT(at == end, "a layer exchange cut a record");
  }
  // The layers first (creating them takes the window lock), then the states.
  for (const std::uint8_t* at : records) {
    std::uint32_t key;
    std::memcpy(&key, at, sizeof key);
    layer(key);
  }
  auto insert_range = [&](std::size_t begin, std::size_t end) {
    BigInt big;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint8_t* at = records[i];
      std::uint32_t key;
      std::memcpy(&key, at, sizeof key);
      const std::uint8_t* state = at + kHead;
      From from;
      std::memcpy(&from.layer, state + layout_.bytes, sizeof from.layer);
      std::memcpy(&from.key, state + layout_.bytes + sizeof from.layer, sizeof from.key);
      const std::uint8_t* c = at + record;
      CountView count;
      if (*c == 0) {
        std::memcpy(&count.small, c + 1, sizeof count.small);
      } else {
        std::uint32_t n;
        std::memcpy(&n, c + 1, sizeof n);
        boost::multiprecision::import_bits(big, c + 1 + sizeof n, c + 1 + sizeof n + n, 8);
        count.big = &big;
      }
      const std::uint64_t h = hash_bytes(state, layout_.identity_bytes);
      insert_here(window_[key % kWindow]->parts[h >> 58], h, state, count, from);
    }
  };
  if (options_.pool && records.size() >= kParallelLayer) {
    const std::size_t chunks = (records.size() + kStatesPerChunk - 1) / kStatesPerChunk;
    options_.pool->parallel_for(chunks, options_.worker, [&](std::size_t chunk, std::size_t) {
      insert_range(chunk * kStatesPerChunk, std::min(records.size(), (chunk + 1) * kStatesPerChunk));
    });
  } else {
    insert_range(0, records.size());
  }
}

bool LayeredSearch::agree_stop(bool mine) {
  if (!exchange_) return mine;
  const std::string why = mine ? stopped_by_ : std::string();
  const std::vector<Bytes> all =
      exchange_->all_gather(std::span(reinterpret_cast<const std::uint8_t*>(why.data()), why.size()));
  for (const Bytes& b : all)
    if (!b.empty()) {
      if (stopped_by_.empty()) stopped_by_.assign(b.begin(), b.end());
      return true;
    }
  return false;
}

void LayeredSearch::expand_range(std::uint32_t begin, std::uint32_t end, std::size_t worker, Local& local) {
  Context& c = context(worker);
  Layer& current = *current_;
  const std::uint32_t key = current.key;
  for (std::uint32_t at = begin; at < end && !local.unlayered; ++at) {
    if ((at & 255) == 0 && limit_hit(stored_, key)) {
      local.stopped = true;
      return;
    }
    const std::uint32_t g = current.global(at);
    const std::uint8_t* s = current.state(at);
    const CountView count = current.count(at);
    if (model_.is_final(s)) {
      local.executions += count.big ? *count.big : big_of(count.small);
      ++local.final_states;
      const std::uint32_t t = model_.exploration_time(s);
      if (!local.any_final || t < local.min_time || (t == local.min_time && g < local.min_state))
        local.min_time = t, local.min_state = g;
      if (!local.any_final || t > local.max_time || (t == local.max_time && g < local.max_state))
        local.max_time = t, local.max_state = g;
      local.any_final = true;
      for (std::size_t p = 0; p < properties_.size(); ++p)
        if (layout_.slots[p].applies && !properties_[p]->at_end(model_, s, layout_.monitor(s, p, exact())))
          local.seen[p].offer(false, g, key, g, 0);
      continue;
    }
    bool reduced = false;
    expand(c, s, por_, &reduced, [&](std::uint32_t ordinal, const std::uint8_t* succ, std::span<const std::uint8_t> failed) {
      const std::uint64_t k = (std::uint64_t{g} << 32) | ordinal;
      insert(succ, count, From{key, k}, local);
      for (std::uint8_t p : failed) local.seen[p].offer(true, k, key, g, ordinal);
    });
    local.reduced = local.reduced || reduced;
  }
}

void LayeredSearch::finish_layer(Layer& next, const Sizes& sizes) {
  // Each partition in the order of its keys, the partitions one after another.
  std::vector<std::vector<std::uint32_t>>& sorted = sorted_;
  sorted.resize(kPartitions);
  auto sort_part = [&](std::size_t p) {
    Part& part = next.parts[p];
    std::vector<std::uint32_t>& idx = sorted[p];
    idx.resize(part.size);
    std::iota(idx.begin(), idx.end(), 0u);
    std::sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return part.from[a] < part.from[b]; });
  };
  const std::size_t local = next.stored();
  if (options_.pool && local >= kParallelLayer)
    options_.pool->parallel_for(kPartitions, options_.worker, [&](std::size_t p, std::size_t) { sort_part(p); });
  else
    for (std::size_t p = 0; p < kPartitions; ++p) sort_part(p);
  next.order.clear();
  next.order.reserve(local);
  Links links;
  links.parent_layer.reserve(local);
  links.parent.reserve(local);
  links.hash.reserve(local);
  std::uint64_t global = 0;
  for (std::size_t p = 0; p < kPartitions; ++p) {
    MRDFS_INVARIANT(global + sizes[p] < kEmpty, "more than 2^32-1 states in one layer");
    next.offset[p] = static_cast<std::uint32_t>(global);
    next.first[p] = static_cast<std::uint32_t>(next.order.size());
    global += sizes[p];
    for (std::uint32_t i : sorted[p]) {
      next.order.push_back((std::uint64_t{p} << 32) | i);
      links.parent_layer.push_back(next.parts[p].from[i].layer);
      links.parent.push_back(static_cast<std::uint32_t>(next.parts[p].from[i].key >> 32));
      links.hash.push_back(next.parts[p].hash[i]);
    }
  }
  next.offset[kPartitions] = static_cast<std::uint32_t>(global);
  next.first[kPartitions] = static_cast<std::uint32_t>(next.order.size());
  links.offset = next.offset;
  links.first = next.first;
  links_[next.key] = std::move(links);
}

std::vector<std::uint64_t> LayeredSearch::chain(std::uint32_t key, std::uint32_t state) {
  std::vector<std::uint64_t> hashes;
  std::uint32_t g = state;
  for (std::uint32_t l = key;;) {
    const Links& links = links_.at(l);
    const std::size_t p =
        static_cast<std::size_t>(std::upper_bound(links.offset.begin(), links.offset.end(), g) - links.offset.begin()) - 1;
    std::array<std::uint8_t, 16> mine{};
    const bool here = owner(p) == rank_;
    if (here) {
      const std::uint32_t at = links.first[p] + (g - links.offset[p]);
      std::memcpy(mine.data(), &links.parent_layer[at], 4);
      std::memcpy(mine.data() + 4, &links.parent[at], 4);
      std::memcpy(mine.data() + 8, &links.hash[at], 8);
    }
    if (exchange_) {
      const std::vector<Bytes> all = exchange_->all_gather(here ? std::span<const std::uint8_t>(mine) :
                                                                  std::span<const std::uint8_t>());
      const Bytes& from = all[owner(p)];
      MRDFS_INVARIANT(from.size() == mine.size(), "a parent link missing from its owner");
      std::copy(from.begin(), from.end(), mine.begin());
    }
    std::uint64_t h;
    std::memcpy(&h, mine.data() + 8, 8);
    hashes.push_back(h);
    std::uint32_t parent_layer;
    std::memcpy(&parent_layer, mine.data(), 4);
    if (parent_layer == kEmpty) break;  // genesis
    std::memcpy(&g, mine.data() + 4, 4);
    l = parent_layer;
  }
  std::reverse(hashes.begin(), hashes.end());
  return hashes;
}

Engine::ConcretePath LayeredSearch::read_chain(std::uint32_t key, std::uint32_t state,
                                               std::optional<std::uint32_t> ordinal) {
  const std::vector<std::uint64_t> hashes = chain(key, state);
  return read_back(
      hashes.size() - 1,
      [&](std::size_t s, std::uint32_t, const std::uint8_t* candidate) {
        return hash_bytes(candidate, layout_.identity_bytes) == hashes[s + 1];
      },
      ordinal, por_);
}

std::optional<Counterexample> LayeredSearch::read_seen(std::size_t p, const Seen& s) {
  if (needs_exact_rerun(p)) return exact_counterexample(p);
  ConcretePath path = read_chain(s.layer, s.state, s.at_step ? std::optional<std::uint32_t>(s.ordinal) : std::nullopt);
  Counterexample cx = counterexample_of(path, std::nullopt);
  cx.explanation = explain(p, path, s.at_step);
  return cx;
}

std::optional<Counterexample> LayeredSearch::witness(Property::Witness w) {
  if (!any_final_ || w == Property::Witness::none || w == Property::Witness::lasso) return std::nullopt;
  const bool least = w == Property::Witness::least_time;
  ConcretePath path = read_chain(least ? min_layer_ : max_layer_, least ? min_state_ : max_state_, std::nullopt);
  return counterexample_of(path, std::nullopt);
}

void LayeredSearch::start_pool() {
  if (!options_.pool && options_.threads > 1) {
    own_pool_ = std::make_unique<WorkerPool>(options_.threads - 1);
    options_.pool = own_pool_.get();
    options_.worker = 0;
  }
  workers_ = options_.pool ? options_.pool->workers() : 1;
}

void LayeredSearch::seed_genesis() {
  Context& c = context(options_.worker);
  std::vector<std::uint8_t> g(layout_.bytes);
  genesis_state(g.data());
  c.canon->canonicalize(g.data(), c.canonical.data());
  const std::uint64_t h = hash_bytes(c.canonical.data(), layout_.identity_bytes);
  Layer& first = layer(layer_key(model_, c.canonical.data()));
  Sizes sizes{};
  sizes[h >> 58] = 1;
  if (owner(h >> 58) == rank_)
    insert_here(first.parts[h >> 58], h, c.canonical.data(), CountView{1, nullptr}, From{kEmpty, 0});
  finish_layer(first, sizes);
  current_ = &first;
}

LayeredSearch::Local LayeredSearch::expand_layer() {
  std::vector<Local> locals(workers_);
  for (Local& l : locals) l.seen.assign(properties_.size(), Seen{});
  // A ModelLimit (a departure counter past 255) stops the search where it
  // is met, on whichever thread or rank: what was found before is kept.
  auto guarded = [&](Local& local, auto&& body) {
    try {
      body();
    } catch (const ModelLimit& limit) {
      local.stopped = true;
      if (local.model_limit.empty()) local.model_limit = limit.what();
    }
  };
  const std::uint32_t n = current_->local_size();
  if (options_.pool && n >= kParallelLayer) {
    const std::size_t chunks = (n + kStatesPerChunk - 1) / kStatesPerChunk;
    options_.pool->parallel_for(chunks, options_.worker, [&](std::size_t chunk, std::size_t worker) {
      const std::uint32_t b = static_cast<std::uint32_t>(chunk * kStatesPerChunk);
      guarded(locals[worker], [&] { expand_range(b, std::min<std::uint32_t>(n, b + kStatesPerChunk), worker, locals[worker]); });
    });
  } else {
    Local& local = locals[options_.worker % workers_];
    guarded(local, [&] { expand_range(0, n, options_.worker, local); });
  }
  // Fold the workers' findings: a strictly better time wins, a tie goes
  // to the earlier layer, then to the smaller index, whichever worker saw it.
  Local found;
  found.seen.assign(properties_.size(), Seen{});
  for (const Local& l : locals) merge(found, l);
  return found;
}

LayeredSearch::Local LayeredSearch::exchange_layer(Local found) {
  pending_sizes_.clear();
  if (!exchange_) {
    for (Layer* l : pending())
      for (std::size_t p = 0; p < kPartitions; ++p) pending_sizes_[l->key][p] = l->parts[p].size;
    if (!found.model_limit.empty() && stopped_by_.empty()) stopped_by_ = "model-limit: " + found.model_limit;
    return found;
  }
  receive();
  std::vector<std::pair<std::uint32_t, Sizes>> mine;
  for (Layer* l : pending()) {
    Sizes sizes{};
    for (std::size_t p = 0; p < kPartitions; ++p) sizes[p] = l->parts[p].size;
    mine.emplace_back(l->key, sizes);
  }
  const std::vector<Bytes> all = exchange_->all_gather(encode(found, mine));
  Local agreed;
  agreed.seen.assign(properties_.size(), Seen{});
  for (const Bytes& b : all) {
    Local l;
    std::vector<std::pair<std::uint32_t, Sizes>> theirs;
    decode(b, l, theirs);
    merge(agreed, l);
    for (const auto& [key, sizes] : theirs) {
      Sizes& sum = pending_sizes_[key];
      for (std::size_t p = 0; p < kPartitions; ++p) sum[p] += sizes[p];
    }
    // A reason to stop comes from the first rank that gives one.
    if (l.stopped && stopped_by_.empty()) stopped_by_ = l.stopped_by;
  }
  if (!agreed.model_limit.empty()) stopped_by_ = "model-limit: " + agreed.model_limit;
  return agreed;
}

void LayeredSearch::fold(const Local& found) {
  executions_ += found.executions;
  result_.summary.final_states += found.final_states;
  reduced_ = reduced_ || found.reduced;
  InstanceSummary& summary = result_.summary;
  if (found.any_final) {
    if (!any_final_ || found.min_time < summary.min_exploration_time) {
      summary.min_exploration_time = found.min_time;
      min_layer_ = current_->key;
      min_state_ = found.min_state;
    }
    if (!any_final_ || found.max_time > summary.max_exploration_time) {
      summary.max_exploration_time = found.max_time;
      max_layer_ = current_->key;
      max_state_ = found.max_state;
    }
    any_final_ = true;
  }
  for (std::size_t p = 0; p < properties_.size(); ++p) seen_[p].merge(found.seen[p]);
}

bool LayeredSearch::advance() {
  // The current layer is done: its slot and storage are free again.
  window_[current_->key % kWindow] = nullptr;
  for (std::unique_ptr<Layer>& l : layers_)
    if (l.get() == current_) {
      l->reset();
      free_.push_back(std::move(l));
      std::swap(l, layers_.back());
      layers_.pop_back();
      break;
    }
  current_ = nullptr;
  // The least key any rank holds states of: nothing can reach it any more.
  for (auto& [key, sizes] : pending_sizes_) {
    std::uint64_t n = 0;
    for (std::uint32_t s : sizes) n += s;
    if (n == 0) continue;
    Layer& next = layer(key);
    finish_layer(next, sizes);
    current_ = &next;
    return true;
  }
  return false;
}

SearchResult LayeredSearch::finish(bool complete) {
  InstanceSummary& summary = result_.summary;
  summary.states = expanded_;
  summary.executions = reduced_ ? Count::uncounted() : Count(executions_);
  result_.bytes_per_state = layout_.bytes;
  if (options_.record_largest && complete && any_final_) {
    ConcretePath path = read_chain(max_layer_, max_state_, std::nullopt);
    for (const Label& l : path.labels) result_.largest_execution.push_back(l.joint_move);
  }
  // With stop_at_first_violation only the violated property's verdict means anything.
  assemble(
      result_, seen_, complete, [&](std::size_t p, const Seen& s) { return read_seen(p, s); },
      [&](Property::Witness w) { return witness(w); });
  return std::move(result_);
}

bool LayeredSearch::stop_at_boundary() {
  if (!checkpoint_) return false;
  const char* why = nullptr;
  if (boundary_deadline_ && std::chrono::steady_clock::now() > *boundary_deadline_)
    why = "time-limit";
  else if (boundary_stop_ && boundary_stop_->load())
    why = "interrupted";
  if (!why) return false;
  std::lock_guard<std::mutex> guard(stop_lock_);
  if (stopped_by_.empty()) stopped_by_ = why;
  return true;
}

void LayeredSearch::restore_limits() {
  if (!checkpoint_) return;
  options_.limits.stop = boundary_stop_;
  options_.limits.deadline = boundary_deadline_;
}

std::string LayeredSearch::identity() const {
  const Graph& g = model_.graph();
  std::string edges, claims;
  for (const Edge& e : g.edges()) edges += fmt::format("{}{}-{}", edges.empty() ? "" : ",", e.u, e.v);
  for (const Property* p : properties_) claims += (claims.empty() ? "" : ",") + std::string(p->id());
  return fmt::format(
      "instance {}; graph {} vertices, root {}, edges {}; robots {}; variant {}; reductions {}; claims {}; "
      "max-states {}; exact {}; largest {}; first violation {}; enumeration {}; state bytes {}",
      checkpoint_->instance, g.vertex_count(), g.root(), edges, model_.robots(), model_.rules().variant_name(),
      options_.reductions.names(), claims, options_.limits.max_states, options_.exact_monitors,
      options_.record_largest, options_.stop_at_first_violation, static_cast<int>(options_.enumeration),
      layout_.bytes);
}

namespace {

// The format of a snapshot: this line, the identity, then the fields in the
// order LayeredSearch::save writes them (fixed-width integers as in memory:
// a snapshot is read back on the machine that wrote it, or one alike).
constexpr std::string_view kSnapshotMagic = "mrdfs layered search snapshot 1\n";

struct Put {
  SnapshotWriter& out;
  template <class T>
  void operator()(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.put(&value, sizeof value);
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    (*this)(static_cast<std::uint64_t>(v.size()));
    out.put(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& t) {
    (*this)(static_cast<std::uint64_t>(t.size()));
    out.put(t.data(), t.size());
  }
};

struct Get {
  SnapshotReader& in;
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    in.get(&value, sizeof value);
    return value;
  }
  std::uint64_t length(std::uint64_t most) {
    const auto n = get<std::uint64_t>();
    if (n > most) throw InputError(fmt::format("layer checkpoint {}: damaged (a length of {})", in.path(), n));
    return n;
  }
  template <class T>
  void vector(std::vector<T>& v) {
    v.resize(length(std::uint64_t{1} << 40));
    in.get(v.data(), v.size() * sizeof(T));
  }
  std::string text() {
    std::string t(length(std::uint64_t{1} << 32), '\0');
    in.get(t.data(), t.size());
    return t;
  }
};

}  // namespace

void LayeredSearch::save() {
  const auto start = std::chrono::steady_clock::now();
  SnapshotWriter writer(checkpoint_->store->target(checkpoint_->name));
  Put put{writer};
  writer.put(kSnapshotMagic.data(), kSnapshotMagic.size());
  put.text(identity());
  // The counters and what the search found so far.
  put(stored_), put(expanded_), put(result_.peak_states), put(result_.summary.final_states);
  put(result_.summary.min_exploration_time), put(result_.summary.max_exploration_time);
  put(any_final_), put(reduced_), put(min_layer_), put(max_layer_), put(min_state_), put(max_state_);
  put.text(executions_.str());
  put.vector(seen_);
  // The parent links of every layer expanded (and of the current one).
  put(static_cast<std::uint64_t>(links_.size()));
  for (const auto& [key, links] : links_) {
    put(key), put(links.offset), put(links.first);
    put.vector(links.parent_layer), put.vector(links.parent), put.vector(links.hash);
  }
  // The window: every state of every layer not yet expanded, by partition in
  // the order of insertion (finish_layer sorts them by their first reach).
  put(current_->key);
  put(static_cast<std::uint64_t>(layers_.size()));
  for (const std::unique_ptr<Layer>& l : layers_) {
    put(l->key);
    for (Part& part : l->parts) {
      put(part.size);
      for (std::uint32_t c = 0; c * kChunkStates < part.size; ++c)
        writer.put(part.chunks[c].get(), std::min<std::size_t>(kChunkStates, part.size - c * kChunkStates) * part.record);
      put.vector(part.paths), put.vector(part.from);
      put(static_cast<std::uint64_t>(part.big.size()));
      for (const auto& [i, n] : part.big) put(i), put.text(n.str());
    }
  }
  writer.put(kSnapshotMagic.data(), kSnapshotMagic.size());
  writer.commit();
  last_save_ = std::chrono::steady_clock::now();
  last_save_took_ = last_save_ - start;
}

bool LayeredSearch::resume() {
  if (!checkpoint_) return false;
  const std::optional<std::string> path = checkpoint_->store->existing(checkpoint_->name);
  if (!path) return false;
  SnapshotReader reader(*path);
  Get get{reader};
  auto damaged = [&](const std::string& what) {
    throw InputError(fmt::format("layer checkpoint {}: damaged ({})", *path, what));
  };
  std::string magic(kSnapshotMagic.size(), '\0');
  reader.get(magic.data(), magic.size());
  if (magic != kSnapshotMagic) damaged("not a snapshot of a layered search of this version");
  const std::string theirs = get.text(), mine = identity();
  if (theirs != mine) {
    // Names the settings that differ, one by one.
    auto items = [](const std::string& t) {
      std::vector<std::string> out;
      for (std::size_t at = 0; at <= t.size();) {
        const std::size_t end = std::min(t.find("; ", at), t.size());
        out.push_back(t.substr(at, end - at));
        at = end + 2;
      }
      return out;
    };
    const std::vector<std::string> a = items(theirs), b = items(mine);
    std::string differences;
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
      const std::string x = i < a.size() ? a[i] : "", y = i < b.size() ? b[i] : "";
      if (x != y) differences += fmt::format("{}'{}' in the snapshot, '{}' in this run", differences.empty() ? "" : "; ", x, y);
    }
    throw InputError(fmt::format("layer checkpoint {}: the snapshot is of another search ({})", *path, differences));
  }
  stored_ = get.get<std::uint64_t>(), expanded_ = get.get<std::uint64_t>();
  result_.peak_states = get.get<std::uint64_t>(), result_.summary.final_states = get.get<std::uint64_t>();
  result_.summary.min_exploration_time = get.get<std::uint32_t>();
  result_.summary.max_exploration_time = get.get<std::uint32_t>();
  any_final_ = get.get<bool>(), reduced_ = get.get<bool>();
  min_layer_ = get.get<std::uint32_t>(), max_layer_ = get.get<std::uint32_t>();
  min_state_ = get.get<std::uint32_t>(), max_state_ = get.get<std::uint32_t>();
  try {
    executions_ = BigInt(get.text());
  } catch (const std::runtime_error&) {
    damaged("a count that is no number");
  }
  get.vector(seen_);
  if (seen_.size() != properties_.size()) damaged("the claims' findings");
  for (std::uint64_t n = get.get<std::uint64_t>(); n > 0; --n) {
    const auto key = get.get<std::uint32_t>();
    Links& links = links_[key];
    links.offset = get.get<decltype(links.offset)>(), links.first = get.get<decltype(links.first)>();
    get.vector(links.parent_layer), get.vector(links.parent), get.vector(links.hash);
  }
  const auto current = get.get<std::uint32_t>();
  std::vector<std::uint8_t> state(layout_.bytes);
  for (std::uint64_t n = get.length(kWindow); n > 0; --n) {
    Layer& l = layer(get.get<std::uint32_t>());
    for (Part& part : l.parts) {
      const auto size = get.get<std::uint32_t>();
      std::vector<std::uint8_t> states(std::size_t{size} * layout_.bytes);
      reader.get(states.data(), states.size());
      std::vector<Uint128> paths;
      std::vector<From> from;
      get.vector(paths), get.vector(from);
      if (paths.size() != size || from.size() != size) damaged("a partition's counts");
      std::unordered_map<std::uint32_t, BigInt> big;
      for (std::uint64_t b = get.length(size); b > 0; --b) {
        const auto i = get.get<std::uint32_t>();
        try {
          big.emplace(i, BigInt(get.text()));
        } catch (const std::runtime_error&) {
          damaged("a count that is no number");
        }
      }
      // Inserted again in the same order: the same indices.
      for (std::uint32_t i = 0; i < size; ++i) {
        const std::uint8_t* s = states.data() + std::size_t{i} * layout_.bytes;
        auto it = big.find(i);
        insert_here(part, hash_bytes(s, layout_.identity_bytes), s,
                    it == big.end() ? CountView{paths[i], nullptr} : CountView{0, &it->second}, from[i]);
      }
      if (part.size != size) damaged("a partition holds a state twice");
    }
  }
  std::string end(kSnapshotMagic.size(), '\0');
  reader.get(end.data(), end.size());
  if (end != kSnapshotMagic) damaged("the end mark is missing");
  reader.finish();
  Layer* first = window_[current % kWindow];
  if (!first || first->key != current) damaged("the current layer is missing");
  Sizes sizes{};
  for (std::size_t p = 0; p < kPartitions; ++p) sizes[p] = first->parts[p].size;
  finish_layer(*first, sizes);
  current_ = first;
  last_save_ = std::chrono::steady_clock::now();
  return true;
}

// The driver: layer after layer in increasing key, until none is left, a
// limit stops the search, or a transition shows that the space is not layered.
SearchResult LayeredSearch::run() {
  start_pool();
  seen_.assign(properties_.size(), Seen{});
  if (!resume()) seed_genesis();
  bool stopped = false, saved = false;
  do {
    const std::size_t layer_states = current_->size();
    if (agree_stop(limit_hit(stored_ + layer_states, current_->key) || stop_at_boundary())) {
      // Stopped by the deadline or a signal, a checkpointed search continues from here on resume.
      saved = checkpoint_ && (stopped_by_ == "interrupted" || stopped_by_ == "time-limit");
      if (saved) save();
      stopped = true;
      break;
    }
    // Periodic snapshots take at most a tenth of the time: at least ten times
    // the last one's writing apart, whatever the interval.
    if (checkpoint_ && expanded_ > 0 &&
        std::chrono::steady_clock::now() - last_save_ >= std::max(checkpoint_->store->interval(), 10 * last_save_took_))
      save();
    stored_ += layer_states;
    Local found = exchange_layer(expand_layer());
    if (found.unlayered) {
      restore_limits();
      if (checkpoint_) checkpoint_->store->remove(checkpoint_->name);
      return untimed_search(model_, properties_, options_);
    }
    expanded_ += layer_states;
    std::uint64_t later = 0;
    for (const auto& [key, sizes] : pending_sizes_)
      for (std::uint32_t s : sizes) later += s;
    result_.peak_states = std::max<std::uint64_t>(result_.peak_states, layer_states + later);
    fold(found);
    if (options_.on_layer) options_.on_layer(LayerProgress{current_->key, layer_states, expanded_, later});
    stopped = found.stopped;
    if (options_.stop_at_first_violation &&
        std::any_of(seen_.begin(), seen_.end(), [](const Seen& s) { return s.found; }))
      break;
  } while (!stopped && advance());
  const bool complete = !stopped && current_ == nullptr;
  restore_limits();
  // A snapshot of a search that ended (or stopped for good) is no longer needed.
  if (checkpoint_ && !saved) checkpoint_->store->remove(checkpoint_->name);
  SearchResult result = finish(!stopped);
  result.complete = complete;
  return result;
}

}  // namespace

SearchResult layered_search(const Model& model, std::span<const Property* const> properties,
                            const SearchOptions& options) {
  LayeredSearch s(model, properties, options);
  return s.run();
}

SearchResult search(const Model& model, std::span<const Property* const> properties, const SearchOptions& options) {
  // A search that cannot go on is incomplete, and says why: memory ran out
  // (the search's memory is freed as the exception unwinds, so the sweep goes
  // on with its other searches), or the model cannot represent genesis.
  std::string why;
  try {
    // Without an erasure budget nearly every space has cycles: no layered try first.
    if (options.stored || model.rules().erase_finished == Rules::kUnboundedErasures)
      return untimed_search(model, properties, options);
    return layered_search(model, properties, options);
  } catch (const ModelLimit& limit) {
    why = std::string("model-limit: ") + limit.what();
  } catch (const std::bad_alloc&) {
    why = "memory";
  }
  SearchResult result;
  result.complete = false;
  result.stopped_by = why;
  result.reductions = options.reductions;
  result.properties.resize(properties.size());
  for (std::size_t p = 0; p < properties.size(); ++p)
    if (!properties[p]->applies(model)) {
      result.properties[p].verdict = Verdict::not_applicable;
      result.properties[p].not_applicable_reason = properties[p]->not_applicable_reason(model);
    }
  return result;
}

}  // namespace mrdfs::checker
