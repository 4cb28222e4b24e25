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

#include "engine.hpp"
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
  using Engine::Engine;
  SearchResult run();

 private:
  struct Layer {
    std::array<Part, kPartitions> parts;
    std::vector<std::uint64_t> order;  // global index -> (partition << 32 | local index)
    std::uint8_t* state(std::uint32_t g) { return parts[order[g] >> 32].at(static_cast<std::uint32_t>(order[g])); }
    CountView count(std::uint32_t g) const {
      return parts[order[g] >> 32].count(static_cast<std::uint32_t>(order[g]));
    }
    std::size_t size() const { return order.size(); }
  };
  struct Links {
    std::vector<std::uint32_t> parent;
    std::vector<std::uint64_t> hash;
  };
  // What one worker found while expanding a layer.
  struct Local {
    BigInt executions = 0;
    std::uint64_t final_states = 0;
    bool any_final = false;
    std::uint32_t min_time = 0, max_time = 0;
    std::uint32_t min_state = 0, max_state = 0;
    std::vector<Seen> seen;
    bool stopped = false;
  };

  void insert(Layer& next, const std::uint8_t* state, const CountView& count, std::uint64_t key);
  void expand_range(Layer& current, Layer& next, std::uint32_t layer, std::uint32_t begin, std::uint32_t end,
                    std::size_t worker, Local& local);
  void finish_layer(Layer& next);
  std::vector<std::uint32_t> chain(std::uint32_t layer, std::uint32_t state) const;
  ConcretePath read_chain(std::uint32_t layer, std::uint32_t state, std::optional<std::uint32_t> ordinal);
  std::optional<Counterexample> read_seen(std::size_t p, const Seen& s);
  std::vector<Links> links_;
  std::uint64_t stored_ = 0;
  std::vector<std::vector<std::uint32_t>> sorted_;
};

void TimedSearch::insert(Layer& next, const std::uint8_t* state, const CountView& count, std::uint64_t key) {
  const std::size_t identity = layout_.identity_bytes;
  const std::uint64_t h = hash_bytes(state, identity);
  Part& part = next.parts[h >> 58];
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

void TimedSearch::expand_range(Layer& current, Layer& next, std::uint32_t layer, std::uint32_t begin,
                               std::uint32_t end, std::size_t worker, Local& local) {
  Context& c = context(worker);
  for (std::uint32_t g = begin; g < end; ++g) {
    if ((g & 255) == 0 && limit_hit(stored_, layer)) {
      local.stopped = true;
      return;
    }
    const std::uint8_t* s = current.state(g);
    const CountView count = current.count(g);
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

void TimedSearch::finish_layer(Layer& next) {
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
  std::size_t total = 0;
  for (std::size_t p = 0; p < kPartitions; ++p) total += next.parts[p].size;
  if (options_.pool && total >= kParallelLayer)
    options_.pool->parallel_for(kPartitions, options_.worker, [&](std::size_t p, std::size_t) { sort_part(p); });
  else
    for (std::size_t p = 0; p < kPartitions; ++p) sort_part(p);
  next.order.clear();
  next.order.reserve(total);
  Links links;
  links.parent.reserve(total);
  links.hash.reserve(total);
  for (std::size_t p = 0; p < kPartitions; ++p)
    for (std::uint32_t i : sorted[p]) {
      next.order.push_back((std::uint64_t{p} << 32) | i);
      links.parent.push_back(static_cast<std::uint32_t>(next.parts[p].key[i] >> 32));
      links.hash.push_back(next.parts[p].hash[i]);
    }
  links_.push_back(std::move(links));
}

std::vector<std::uint32_t> TimedSearch::chain(std::uint32_t layer, std::uint32_t state) const {
  std::vector<std::uint32_t> out(layer + 1);
  out[layer] = state;
  for (std::uint32_t l = layer; l > 0; --l) out[l - 1] = links_[l].parent[out[l]];
  return out;
}

Engine::ConcretePath TimedSearch::read_chain(std::uint32_t layer, std::uint32_t state,
                                             std::optional<std::uint32_t> ordinal) {
  const std::vector<std::uint32_t> c = chain(layer, state);
  return read_back(
      layer,
      [&](std::size_t s, std::uint32_t, const std::uint8_t* candidate) {
        return hash_bytes(candidate, layout_.identity_bytes) == links_[s + 1].hash[c[s + 1]];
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
  auto current = std::make_unique<Layer>();
  auto next = std::make_unique<Layer>();
  for (Layer* l : {current.get(), next.get()})
    for (Part& p : l->parts) p.record = layout_.bytes;

  // Layer 0: genesis.
  {
    Context& c = context(options_.worker);
    std::vector<std::uint8_t> g(layout_.bytes);
    genesis_state(g.data());
    c.canon->canonicalize(g.data(), c.canonical.data());
    insert(*next, c.canonical.data(), CountView{1, nullptr}, 0);
    finish_layer(*next);
    links_.back().parent[0] = kEmpty;
  }
  std::vector<Seen> seen(properties_.size());
  BigInt executions = 0;
  bool any_final = false, stopped = false;
  std::uint32_t min_layer = 0, max_layer = 0, min_state = 0, max_state = 0;
  std::uint64_t expanded = 0;
  const std::size_t workers = options_.pool ? options_.pool->workers() : 1;
  std::vector<Local> locals(workers);
  for (std::uint32_t layer = 0; next->size() > 0 && !stopped; ++layer) {
    std::swap(current, next);
    for (Part& p : next->parts) p.reset();
    next->order.clear();
    const std::uint32_t n = static_cast<std::uint32_t>(current->size());
    stored_ += n;
    if (limit_hit(stored_, layer)) {
      stopped = true;
      break;
    }
    result.peak_states = std::max<std::uint64_t>(result.peak_states, n);
    for (Local& l : locals) {
      l = Local{};
      l.seen.assign(properties_.size(), Seen{});
    }
    if (options_.pool && n >= kParallelLayer) {
      const std::size_t chunks = (n + kStatesPerChunk - 1) / kStatesPerChunk;
      options_.pool->parallel_for(chunks, options_.worker, [&](std::size_t chunk, std::size_t worker) {
        const std::uint32_t b = static_cast<std::uint32_t>(chunk * kStatesPerChunk);
        expand_range(*current, *next, layer, b, std::min<std::uint32_t>(n, b + kStatesPerChunk), worker,
                     locals[worker]);
      });
    } else {
      expand_range(*current, *next, layer, 0, n, options_.worker, locals[options_.worker % workers]);
    }
    expanded += n;
    std::size_t next_states = 0;
    for (const Part& p : next->parts) next_states += p.size;
    result.peak_states = std::max<std::uint64_t>(result.peak_states, n + next_states);
    // Fold the workers' findings: a strictly better time wins, a tie goes
    // to the earlier layer, then to the smaller index, whichever worker saw it.
    for (Local& l : locals) {
      stopped = stopped || l.stopped;
      executions += l.executions;
      summary.final_states += l.final_states;
      if (l.any_final) {
        if (!any_final || l.min_time < summary.min_exploration_time ||
            (l.min_time == summary.min_exploration_time && layer == min_layer && l.min_state < min_state)) {
          summary.min_exploration_time = l.min_time;
          min_layer = layer;
          min_state = l.min_state;
        }
        if (!any_final || l.max_time > summary.max_exploration_time ||
            (l.max_time == summary.max_exploration_time && layer == max_layer && l.max_state < max_state)) {
          summary.max_exploration_time = l.max_time;
          max_layer = layer;
          max_state = l.max_state;
        }
        any_final = true;
      }
      for (std::size_t p = 0; p < properties_.size(); ++p) seen[p].merge(l.seen[p]);
    }
    if (stopped) break;
    if (next_states > 0) finish_layer(*next);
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
  try {
    if (model.rules().timed()) return timed_search(model, properties, options);
    return untimed_search(model, properties, options);
  } catch (const ModelLimit& limit) {
    // The model cannot represent a world of this instance (a departure
    // counter past 255): the search is incomplete, and says why.
    SearchResult result;
    result.complete = false;
    result.stopped_by = std::string("model-limit: ") + limit.what();
    result.reductions = options.reductions;
    result.properties.resize(properties.size());
    for (std::size_t p = 0; p < properties.size(); ++p)
      if (!properties[p]->applies(model)) {
        result.properties[p].verdict = Verdict::not_applicable;
        result.properties[p].not_applicable_reason = properties[p]->not_applicable_reason(model);
      }
    return result;
  }
}

}  // namespace mrdfs::checker
