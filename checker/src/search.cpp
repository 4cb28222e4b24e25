// The exhaustive search of one instance under a timed reading: layers by
// time, memory bounded by the widest layer (see search.hpp for the method).
//
// A layer is stored in kPartitions partitions chosen by the state's hash,
// each an arena of fixed-length records (the state: world, identity monitors,
// join monitors) with an open-addressing table of record indices, the number
// of histories reaching each state (128 bits, or arbitrary precision past
// that), and the least key (parent's index in its layer, successor ordinal)
// that reached it. Threads expand slices of the current layer and insert into
// the next layer's partitions under a lock per partition; sorting each
// partition by key afterwards makes the next layer's order, and so every
// index, parent link and first violation, independent of the threads.
// Once a layer is expanded only its parent links (index and hash, 12 bytes a
// state) are kept.
#include "mrdfs/checker/search.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <utility>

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

namespace {

using BigInt = boost::multiprecision::cpp_int;

constexpr std::size_t kPartitions = 64;
constexpr std::size_t kChunkStates = 1024;
constexpr std::uint32_t kEmpty = kEmptySlot;
// Layers smaller than this are expanded by one thread.
constexpr std::size_t kParallelLayer = 2048;
constexpr std::size_t kStatesPerChunk = 512;

// The number of histories into a state: 128 bits while it fits.
struct CountView {
  Uint128 small = 0;
  const BigInt* big = nullptr;
};

BigInt big_of(Uint128 n) {
  BigInt high = static_cast<std::uint64_t>(n >> 64);
  return (high << 64) + static_cast<std::uint64_t>(n);
}

// One partition of a layer.
struct Part {
  std::size_t record = 0;
  std::vector<std::unique_ptr<std::uint8_t[]>> chunks;
  std::uint32_t size = 0;
  std::vector<std::uint32_t> table;
  std::size_t mask = 0;
  std::vector<Uint128> paths;
  std::unordered_map<std::uint32_t, BigInt> big;
  std::vector<std::uint64_t> key, hash;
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
    key.clear();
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

class TimedSearch final : public Engine {
 public:
  TimedSearch(const Model& model, std::span<const Property* const> properties, const SearchOptions& options)
      : Engine(model, properties, options),
        exchange_(options.exchange && options.exchange->ranks() > 1 ? options.exchange : nullptr),
        rank_(exchange_ ? exchange_->rank() : 0),
        ranks_(exchange_ ? exchange_->ranks() : 1) {
    MRDFS_INVARIANT(ranks_ <= kPartitions, "a layer split between more ranks than it has partitions");
  }
  SearchResult run();

 private:
  // A layer: this rank's partitions (the others are empty), its states in
  // the layer's global order, and where each partition starts.
  struct Layer {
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
  };
  // What is kept of an expanded layer: per state this rank owns (by local
  // position) its parent's global index and its hash.
  struct Links {
    std::vector<std::uint32_t> parent;
    std::vector<std::uint64_t> hash;
    std::array<std::uint32_t, kPartitions + 1> offset{}, first{};
  };
  // What one worker (and then one rank) found while expanding a layer.
  struct Local {
    BigInt executions = 0;
    std::uint64_t final_states = 0;
    bool any_final = false;
    std::uint32_t min_time = 0, max_time = 0;
    std::uint32_t min_state = 0, max_state = 0;
    std::vector<Seen> seen;
    bool stopped = false;
    std::string stopped_by;   // why it stopped (from another rank)
    std::string model_limit;  // the first ModelLimit met, if any
  };
  static void merge(Local& into, const Local& from);
  Bytes encode(const Local& local, const std::array<std::uint32_t, kPartitions>& sizes) const;
  void decode(const Bytes& bytes, Local& local, std::array<std::uint32_t, kPartitions>& sizes) const;

  std::size_t owner(std::size_t partition) const { return partition % ranks_; }
  void insert(Layer& next, const std::uint8_t* state, const CountView& count, std::uint64_t key);
  void insert_here(Part& part, std::uint64_t h, const std::uint8_t* state, const CountView& count, std::uint64_t key);
  void expand_range(Layer& current, Layer& next, std::uint32_t layer, std::uint32_t begin, std::uint32_t end,
                    std::size_t worker, Local& local);
  void receive(Layer& next);
  // Agrees with the other ranks on whether to stop (`mine`: this rank would),
  // and on why.
  bool agree_stop(bool mine);
  void finish_layer(Layer& next, const std::array<std::uint32_t, kPartitions>& sizes);
  // The hashes of the states on the chain of parents to `state` of `layer`,
  // by layer (collective).
  std::vector<std::uint64_t> chain(std::uint32_t layer, std::uint32_t state);
  ConcretePath read_chain(std::uint32_t layer, std::uint32_t state, std::optional<std::uint32_t> ordinal);
  std::optional<Counterexample> read_seen(std::size_t p, const Seen& s);

  Exchange* exchange_;  // null: this process alone
  std::size_t rank_, ranks_;
  std::vector<Links> links_;
  std::uint64_t stored_ = 0;
  std::vector<std::vector<std::uint32_t>> sorted_;
};

void TimedSearch::merge(Local& into, const Local& from) {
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
  if (into.model_limit.empty()) into.model_limit = from.model_limit;
}

Bytes TimedSearch::encode(const Local& l, const std::array<std::uint32_t, kPartitions>& sizes) const {
  nlohmann::json seen = nlohmann::json::array();
  for (const Seen& s : l.seen) seen.push_back({s.found, s.at_step, s.layer, s.key, s.state, s.ordinal});
  const nlohmann::json j = {{"executions", l.executions.str()},
                            {"final_states", l.final_states},
                            {"any_final", l.any_final},
                            {"time", {l.min_time, l.min_state, l.max_time, l.max_state}},
                            {"seen", std::move(seen)},
                            {"stopped", l.stopped},
                            {"stopped_by", stopped_by_},
                            {"model_limit", l.model_limit},
                            {"sizes", sizes}};
  return nlohmann::json::to_cbor(j);
}

void TimedSearch::decode(const Bytes& bytes, Local& l, std::array<std::uint32_t, kPartitions>& sizes) const {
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
  l.stopped_by = j.at("stopped_by");
  l.model_limit = j.at("model_limit");
  sizes = j.at("sizes");
}

void TimedSearch::insert_here(Part& part, std::uint64_t h, const std::uint8_t* state, const CountView& count,
                              std::uint64_t key) {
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
        part.key[i] = std::min(part.key[i], key);
        if (layout_.has_join()) join_monitors(layout_, state, s);
        return;
      }
    }
    slot = (slot + 1) & part.mask;
  }
  MRDFS_INVARIANT(part.size < kEmpty, "more than 2^32-1 states in one partition of a layer");
  const std::uint32_t i = part.size++;
  if (i / kChunkStates >= part.chunks.size())
    part.chunks.push_back(std::make_unique_for_overwrite<std::uint8_t[]>(kChunkStates * part.record));
  std::memcpy(part.at(i), state, layout_.bytes);
  part.paths.push_back(count.big ? 0 : count.small);
  if (count.big) part.big.emplace(i, *count.big);
  part.key.push_back(key);
  part.hash.push_back(h);
  part.table[slot] = i;
}

// Every successor is merged into this rank's partitions first, those it does
// not own too, so that a state reached many times crosses to its owner once.
void TimedSearch::insert(Layer& next, const std::uint8_t* state, const CountView& count, std::uint64_t key) {
  const std::uint64_t h = hash_bytes(state, layout_.identity_bytes);
  insert_here(next.parts[h >> 58], h, state, count, key);
}

// The partitions other ranks own are sent to them, each state as its bytes,
// its key and its count (a tag byte, then 16 bytes, or the length and bytes
// of a big count), and merged there into the owner's.
void TimedSearch::receive(Layer& next) {
  std::vector<Bytes> outgoing(ranks_);
  for (std::size_t p = 0; p < kPartitions; ++p) {
    if (owner(p) == rank_) continue;
    Part& part = next.parts[p];
    Bytes& out = outgoing[owner(p)];
    auto put = [&out](const void* data, std::size_t n) {
      const auto* b = static_cast<const std::uint8_t*>(data);
      out.insert(out.end(), b, b + n);
    };
    for (std::uint32_t i = 0; i < part.size; ++i) {
      put(part.at(i), layout_.bytes);
      put(&part.key[i], sizeof(std::uint64_t));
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
  // Where each record starts, then the records inserted in parallel.
  std::vector<const std::uint8_t*> records;
  for (std::size_t r = 0; r < ranks_; ++r) {
    if (r == rank_) continue;
    const std::uint8_t* at = incoming[r].data();
    const std::uint8_t* end = at + incoming[r].size();
    while (at < end) {
      records.push_back(at);
      at += layout_.bytes + sizeof(std::uint64_t);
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
  auto insert_range = [&](std::size_t begin, std::size_t end) {
    BigInt big;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint8_t* at = records[i];
      std::uint64_t key;
      std::memcpy(&key, at + layout_.bytes, sizeof key);
      const std::uint8_t* c = at + layout_.bytes + sizeof key;
      CountView count;
      if (*c == 0) {
        std::memcpy(&count.small, c + 1, sizeof count.small);
      } else {
        std::uint32_t n;
        std::memcpy(&n, c + 1, sizeof n);
        boost::multiprecision::import_bits(big, c + 1 + sizeof n, c + 1 + sizeof n + n, 8);
        count.big = &big;
      }
      const std::uint64_t h = hash_bytes(at, layout_.identity_bytes);
      insert_here(next.parts[h >> 58], h, at, count, key);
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

bool TimedSearch::agree_stop(bool mine) {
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

void TimedSearch::expand_range(Layer& current, Layer& next, std::uint32_t layer, std::uint32_t begin,
                               std::uint32_t end, std::size_t worker, Local& local) {
  Context& c = context(worker);
  for (std::uint32_t at = begin; at < end; ++at) {
    if ((at & 255) == 0 && limit_hit(stored_, layer)) {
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
          local.seen[p].offer(false, g, layer, g, 0);
      continue;
    }
    expand(c, s, false, nullptr, [&](std::uint32_t ordinal, const std::uint8_t* succ, std::span<const std::uint8_t> failed) {
      const std::uint64_t key = (std::uint64_t{g} << 32) | ordinal;
      insert(next, succ, count, key);
      for (std::uint8_t p : failed) local.seen[p].offer(true, key, layer, g, ordinal);
    });
  }
}

void TimedSearch::finish_layer(Layer& next, const std::array<std::uint32_t, kPartitions>& sizes) {
  // Each partition in the order of its keys, the partitions one after another.
  std::vector<std::vector<std::uint32_t>>& sorted = sorted_;
  sorted.resize(kPartitions);
  auto sort_part = [&](std::size_t p) {
    Part& part = next.parts[p];
    std::vector<std::uint32_t>& idx = sorted[p];
    idx.resize(part.size);
    std::iota(idx.begin(), idx.end(), 0u);
    std::sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return part.key[a] < part.key[b]; });
  };
  std::size_t local = 0;
  for (std::size_t p = 0; p < kPartitions; ++p) local += next.parts[p].size;
  if (options_.pool && local >= kParallelLayer)
    options_.pool->parallel_for(kPartitions, options_.worker, [&](std::size_t p, std::size_t) { sort_part(p); });
  else
    for (std::size_t p = 0; p < kPartitions; ++p) sort_part(p);
  next.order.clear();
  next.order.reserve(local);
  Links links;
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
      links.parent.push_back(static_cast<std::uint32_t>(next.parts[p].key[i] >> 32));
      links.hash.push_back(next.parts[p].hash[i]);
    }
  }
  next.offset[kPartitions] = static_cast<std::uint32_t>(global);
  next.first[kPartitions] = static_cast<std::uint32_t>(next.order.size());
  links.offset = next.offset;
  links.first = next.first;
  links_.push_back(std::move(links));
}

std::vector<std::uint64_t> TimedSearch::chain(std::uint32_t layer, std::uint32_t state) {
  std::vector<std::uint64_t> hashes(layer + 1);
  std::uint32_t g = state;
  for (std::uint32_t l = layer;; --l) {
    const Links& links = links_[l];
    const std::size_t p =
        static_cast<std::size_t>(std::upper_bound(links.offset.begin(), links.offset.end(), g) - links.offset.begin()) - 1;
    std::array<std::uint8_t, 12> mine{};
    const bool here = owner(p) == rank_;
    if (here) {
      const std::uint32_t at = links.first[p] + (g - links.offset[p]);
      std::memcpy(mine.data(), &links.parent[at], 4);
      std::memcpy(mine.data() + 4, &links.hash[at], 8);
    }
    if (exchange_) {
      const std::vector<Bytes> all = exchange_->all_gather(here ? std::span<const std::uint8_t>(mine) :
                                                                  std::span<const std::uint8_t>());
      const Bytes& from = all[owner(p)];
      MRDFS_INVARIANT(from.size() == mine.size(), "a parent link missing from its owner");
      std::copy(from.begin(), from.end(), mine.begin());
    }
    std::memcpy(&hashes[l], mine.data() + 4, 8);
    if (l == 0) break;
    std::memcpy(&g, mine.data(), 4);
  }
  return hashes;
}

Engine::ConcretePath TimedSearch::read_chain(std::uint32_t layer, std::uint32_t state,
                                             std::optional<std::uint32_t> ordinal) {
  const std::vector<std::uint64_t> hashes = chain(layer, state);
  return read_back(
      layer,
      [&](std::size_t s, std::uint32_t, const std::uint8_t* candidate) {
        return hash_bytes(candidate, layout_.identity_bytes) == hashes[s + 1];
      },
      ordinal, false);
}

std::optional<Counterexample> TimedSearch::read_seen(std::size_t p, const Seen& s) {
  if (needs_exact_rerun(p)) return exact_counterexample(p);
  ConcretePath path = read_chain(s.layer, s.state, s.at_step ? std::optional<std::uint32_t>(s.ordinal) : std::nullopt);
  Counterexample cx = counterexample_of(path, std::nullopt);
  cx.explanation = explain(p, path, s.at_step);
  return cx;
}

SearchResult TimedSearch::run() {
  SearchResult result;
  InstanceSummary& summary = result.summary;
  std::unique_ptr<WorkerPool> own_pool;
  if (!options_.pool && options_.threads > 1) {
    own_pool = std::make_unique<WorkerPool>(options_.threads - 1);
    options_.pool = own_pool.get();
    options_.worker = 0;
  }
  const std::size_t workers = options_.pool ? options_.pool->workers() : 1;
  auto current = std::make_unique<Layer>();
  auto next = std::make_unique<Layer>();
  for (Layer* l : {current.get(), next.get()})
    for (Part& p : l->parts) p.record = layout_.bytes;
  auto local_sizes = [&](const Layer& layer) {
    std::array<std::uint32_t, kPartitions> sizes{};
    for (std::size_t p = 0; p < kPartitions; ++p) sizes[p] = layer.parts[p].size;
    return sizes;
  };

  // Layer 0: genesis, on the rank that owns it.
  {
    Context& c = context(options_.worker);
    std::vector<std::uint8_t> g(layout_.bytes);
    genesis_state(g.data());
    c.canon->canonicalize(g.data(), c.canonical.data());
    const std::uint64_t h = hash_bytes(c.canonical.data(), layout_.identity_bytes);
    std::array<std::uint32_t, kPartitions> sizes{};
    sizes[h >> 58] = 1;
    if (owner(h >> 58) == rank_) insert_here(next->parts[h >> 58], h, c.canonical.data(), CountView{1, nullptr}, 0);
    finish_layer(*next, sizes);
    if (!links_.back().parent.empty()) links_.back().parent[0] = kEmpty;
  }
  std::vector<Seen> seen(properties_.size());
  BigInt executions = 0;
  bool any_final = false, stopped = false;
  std::uint32_t min_layer = 0, max_layer = 0, min_state = 0, max_state = 0;
  std::uint64_t expanded = 0;
  std::vector<Local> locals(workers);
  for (std::uint32_t layer = 0; next->size() > 0 && !stopped; ++layer) {
    std::swap(current, next);
    for (Part& p : next->parts) p.reset();
    next->order.clear();
    next->offset.fill(0);
    next->first.fill(0);
    const std::uint32_t n = current->local_size();
    const std::size_t layer_states = current->size();
    stored_ += layer_states;
    if (agree_stop(limit_hit(stored_, layer))) {
      stopped = true;
      break;
    }
    result.peak_states = std::max<std::uint64_t>(result.peak_states, layer_states);
    for (Local& l : locals) {
      l = Local{};
      l.seen.assign(properties_.size(), Seen{});
    }
    // A ModelLimit is met by one rank alone: it is passed on to all.
    auto guarded = [&](Local& local, auto&& body) {
      if (!exchange_) return body();
      try {
        body();
      } catch (const ModelLimit& limit) {
        local.stopped = true;
        if (local.model_limit.empty()) local.model_limit = limit.what();
      }
    };
    if (options_.pool && n >= kParallelLayer) {
      const std::size_t chunks = (n + kStatesPerChunk - 1) / kStatesPerChunk;
      options_.pool->parallel_for(chunks, options_.worker, [&](std::size_t chunk, std::size_t worker) {
        const std::uint32_t b = static_cast<std::uint32_t>(chunk * kStatesPerChunk);
        guarded(locals[worker], [&] {
          expand_range(*current, *next, layer, b, std::min<std::uint32_t>(n, b + kStatesPerChunk), worker,
                       locals[worker]);
        });
      });
    } else {
      Local& local = locals[options_.worker % workers];
      guarded(local, [&] { expand_range(*current, *next, layer, 0, n, options_.worker, local); });
    }
    expanded += layer_states;
    // Fold the workers' findings: a strictly better time wins, a tie goes
    // to the earlier layer, then to the smaller index, whichever worker (or
    // rank) saw it.
    Local found;
    found.seen.assign(properties_.size(), Seen{});
    for (const Local& l : locals) merge(found, l);
    std::array<std::uint32_t, kPartitions> sizes;
    if (exchange_) {
      receive(*next);
      const std::vector<Bytes> all = exchange_->all_gather(encode(found, local_sizes(*next)));
      found = Local{};
      found.seen.assign(properties_.size(), Seen{});
      sizes.fill(0);
      for (const Bytes& b : all) {
        Local l;
        std::array<std::uint32_t, kPartitions> s;
        decode(b, l, s);
        merge(found, l);
        for (std::size_t p = 0; p < kPartitions; ++p) sizes[p] += s[p];
        // A reason to stop comes from the first rank that gives one.
        if (l.stopped && stopped_by_.empty()) stopped_by_ = l.stopped_by;
      }
      if (!found.model_limit.empty()) throw ModelLimit(found.model_limit);
    } else {
      sizes = local_sizes(*next);
    }
    std::size_t next_states = 0;
    for (std::uint32_t s : sizes) next_states += s;
    result.peak_states = std::max<std::uint64_t>(result.peak_states, layer_states + next_states);
    stopped = found.stopped;
    executions += found.executions;
    summary.final_states += found.final_states;
    if (found.any_final) {
      if (!any_final || found.min_time < summary.min_exploration_time) {
        summary.min_exploration_time = found.min_time;
        min_layer = layer;
        min_state = found.min_state;
      }
      if (!any_final || found.max_time > summary.max_exploration_time) {
        summary.max_exploration_time = found.max_time;
        max_layer = layer;
        max_state = found.max_state;
      }
      any_final = true;
    }
    for (std::size_t p = 0; p < properties_.size(); ++p) seen[p].merge(found.seen[p]);
    if (stopped) break;
    if (next_states > 0) finish_layer(*next, sizes);
    if (options_.stop_at_first_violation &&
        std::any_of(seen.begin(), seen.end(), [](const Seen& s) { return s.found; }))
      break;
  }
  const bool complete = !stopped && next->size() == 0;
  summary.states = expanded;
  summary.executions = Count(executions);
  result.bytes_per_state = layout_.bytes;
  if (options_.record_largest && complete && any_final) {
    ConcretePath path = read_chain(max_layer, max_state, std::nullopt);
    for (const Label& l : path.labels) result.largest_execution.push_back(l.joint_move);
  }
  // With stop_at_first_violation only the violated property's verdict means anything.
  assemble(
      result, seen, !stopped,
      [&](std::size_t p, const Seen& s) { return read_seen(p, s); },
      [&](Property::Witness w) -> std::optional<Counterexample> {
        if (!any_final || w == Property::Witness::none || w == Property::Witness::lasso) return std::nullopt;
        const bool least = w == Property::Witness::least_time;
        ConcretePath path = read_chain(least ? min_layer : max_layer, least ? min_state : max_state, std::nullopt);
        return counterexample_of(path, std::nullopt);
      });
  result.complete = complete;
  return result;
}

}  // namespace

SearchResult timed_search(const Model& model, std::span<const Property* const> properties,
                          const SearchOptions& options) {
  TimedSearch s(model, properties, options);
  return s.run();
}

SearchResult search(const Model& model, std::span<const Property* const> properties, const SearchOptions& options) {
  // A search that cannot go on is incomplete, and says why: the model cannot
  // represent a world of this instance (a departure counter past 255), or
  // memory ran out (the search's memory is freed as the exception unwinds,
  // so the sweep goes on with its other searches).
  std::string why;
  try {
    if (model.rules().timed()) return timed_search(model, properties, options);
    return untimed_search(model, properties, options);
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
