// The exhaustive search of one instance (see search.hpp for the method).
//
// States live in one arena of fixed-length byte strings: the world, then the
// shared monitor bytes of every property, then per robot the robot monitor
// bytes of every property. Only the layer being built is hashed: worlds of
// different layers differ in their time, so they never merge. Each state keeps
// its parent's index; the number of joint-move sequences reaching a state is
// kept only for the current and the next layer.
#include "mrdfs/checker/search.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <memory>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/step.hpp"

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
constexpr std::array<std::string_view, 1> kReductionNames{"robot-symmetry"};
}  // namespace

std::span<const std::string_view> reduction_names() { return kReductionNames; }

std::string Reductions::names() const { return robot_symmetry ? "robot-symmetry" : "none"; }

std::optional<Reductions> parse_reductions(std::string_view text) {
  Reductions r;
  r.robot_symmetry = false;
  if (text == "none") return r;
  while (!text.empty()) {
    std::size_t comma = text.find(',');
    std::string_view name = text.substr(0, comma);
    if (name == "robot-symmetry")
      r.robot_symmetry = true;
    else
      return std::nullopt;
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return r;
}

namespace {

constexpr std::uint32_t kNoState = std::numeric_limits<std::uint32_t>::max();

// Returns a 64-bit hash of `bytes` bytes (multiply-rotate over 8-byte words).
std::uint64_t hash_bytes(const std::uint8_t* p, std::size_t bytes) {
  std::uint64_t h = 0x243F6A8885A308D3ull ^ bytes;
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
  }
  if (i < bytes) {
    std::uint64_t w = 0;
    std::memcpy(&w, p + i, bytes - i);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
  }
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return h;
}

// Where each applicable property's monitor lives inside a state.
struct StateLayout {
  std::size_t world_bytes = 0;
  std::size_t robots = 0;
  std::size_t block_bytes = 0;     // the world's robot block
  std::size_t robots_offset = 0;   // of the world's robot blocks
  std::size_t shared_offset = 0;   // == world_bytes
  std::size_t robot_monitor_offset = 0;
  std::size_t robot_stride = 0;    // monitor bytes per robot, all properties
  std::size_t bytes = 0;
  std::vector<std::size_t> shared_at;  // per property
  std::vector<std::size_t> robot_at;   // per property, inside the stride

  Monitor monitor(std::uint8_t* state, std::size_t p) const {
    return Monitor{state + shared_offset + shared_at[p], state + robot_monitor_offset + robot_at[p],
                   robot_stride};
  }
  ConstMonitor monitor(const std::uint8_t* state, std::size_t p) const {
    return monitor(const_cast<std::uint8_t*>(state), p);
  }
};

// The search of one instance with its scratch buffers.
class Search {
 public:
  Search(const Model& model, std::span<const Property* const> properties, const SearchOptions& options)
      : model_(model), properties_(properties), options_(options), enumerator_(model, options.enumeration) {
    const WorldLayout& L = model.layout();
    layout_.world_bytes = L.bytes;
    layout_.robots = L.robots;
    layout_.block_bytes = L.block_bytes;
    layout_.robots_offset = L.robots_offset;
    layout_.shared_offset = L.bytes;
    std::size_t shared = 0, stride = 0;
    for (const Property* p : properties) {
      bool on = p->applies(model);
      applies_.push_back(on);
      layout_.shared_at.push_back(shared);
      layout_.robot_at.push_back(stride);
      if (on) {
        shared += p->shared_monitor_bytes(model);
        stride += p->robot_monitor_bytes(model);
        if (p->observes_steps()) step_properties_.push_back(applies_.size() - 1);
      }
    }
    layout_.robot_monitor_offset = L.bytes + shared;
    layout_.robot_stride = stride;
    layout_.bytes = L.bytes + shared + stride * L.robots;
    current_.resize(layout_.bytes);
    next_.resize(layout_.bytes);
    order_.resize(L.robots);
    failure_.resize(properties.size());
  }

  SearchResult run();

 private:
  struct Failure {
    bool found = false;
    bool at_step = false;
    std::uint32_t parent = kNoState;  // at_step: the state before the violating step
    std::uint32_t state = kNoState;   // the violating state (its canonical form)
    std::string explanation;
  };

  static constexpr std::size_t kChunkShift = 10;  // 1024 states per arena chunk
  static constexpr std::size_t kChunkMask = (std::size_t{1} << kChunkShift) - 1;

  const std::uint8_t* state(std::uint32_t index) const {
    return chunks_[index >> kChunkShift].get() + (index & kChunkMask) * layout_.bytes;
  }
  // Returns the arena slot of the next new state; chunks never move, so
  // pointers to stored states stay valid while states are added.
  std::uint8_t* tail() {
    const std::size_t index = parent_.size();
    if ((index >> kChunkShift) >= chunks_.size())
      chunks_.push_back(std::make_unique_for_overwrite<std::uint8_t[]>((kChunkMask + 1) * layout_.bytes));
    return chunks_[index >> kChunkShift].get() + (index & kChunkMask) * layout_.bytes;
  }
  void genesis_state(std::uint8_t* out) const;
  // Copies the monitors of `from` into `to`, whose world is already written.
  void carry_monitors(const std::uint8_t* from, std::uint8_t* to) const {
    std::memcpy(to + layout_.world_bytes, from + layout_.world_bytes, layout_.bytes - layout_.world_bytes);
  }
  // Writes into `to` the canonical representative of `from` under the active
  // reductions (`to` and `from` do not overlap).
  void canonicalize(const std::uint8_t* from, std::uint8_t* to);
  // Inserts the state written at tail() into the next layer, or merges it
  // with an equal one; returns its index.
  std::uint32_t insert_tail(std::uint32_t parent, Uint128 paths);
  void grow_table();
  bool limit_hit(std::uint64_t expanded);
  // Returns the joint moves of a concrete execution prefix reaching the class
  // of `target`; if `violating` names a property, the last step is a step of
  // `via` into `target` that violates it. `last` receives the concrete final world state.
  // `before` receives the concrete state before the last step.
  std::vector<std::vector<Port>> path_to(std::uint32_t target, std::uint32_t via, std::size_t violating,
                                         std::vector<std::uint8_t>& last, std::vector<std::uint8_t>& before);
  // Applies the step properties to `after` (monitors already copied) and
  // lists the properties the step violates in failed_now_.
  void apply_steps(const std::uint8_t* before, std::span<const Port> move, std::uint8_t* after);

  const Model& model_;
  std::span<const Property* const> properties_;
  SearchOptions options_;
  SuccessorEnumerator enumerator_;
  StateLayout layout_;
  std::vector<bool> applies_;
  std::vector<std::size_t> step_properties_;
  std::vector<std::uint8_t> failed_now_;

  std::vector<std::unique_ptr<std::uint8_t[]>> chunks_;
  std::vector<std::uint32_t> parent_;
  std::vector<Uint128> current_paths_, next_paths_;
  std::uint32_t next_begin_ = 0;
  std::vector<std::uint32_t> table_;
  std::size_t table_mask_ = 0;
  std::size_t next_count_ = 0;

  std::vector<std::uint8_t> current_, next_;
  std::vector<std::uint32_t> order_;
  std::vector<Failure> failure_;
  std::string stopped_by_;
};

void Search::genesis_state(std::uint8_t* out) const {
  World g = model_.genesis();
  std::memset(out, 0, layout_.bytes);
  std::memcpy(out, g.data(), g.size());
  for (std::size_t p = 0; p < properties_.size(); ++p)
    if (applies_[p]) properties_[p]->start(model_, out, layout_.monitor(out, p));
}

// Returns true iff block a orders before block b: words compared as
// integers, a total order that is equality exactly when the bytes are equal
// (any such order gives a canonical representative; it need not be memcmp's).
inline bool block_less(const std::uint8_t* a, const std::uint8_t* b, std::size_t bytes) {
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    if (x != y) return x < y;
  }
  for (; i < bytes; ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
}

void Search::canonicalize(const std::uint8_t* from, std::uint8_t* to) {
  const std::size_t k = layout_.robots;
  if (!options_.reductions.robot_symmetry || k < 2) {
    std::memcpy(to, from, layout_.bytes);
    return;
  }
  const std::size_t block = layout_.block_bytes, stride = layout_.robot_stride;
  const std::uint8_t* blocks = from + layout_.robots_offset;
  const std::uint8_t* monitors = from + layout_.robot_monitor_offset;
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint8_t* x = blocks + a * block;
    const std::uint8_t* y = blocks + b * block;
    if (block_less(x, y, block)) return true;
    if (block_less(y, x, block)) return false;
    return stride != 0 && block_less(monitors + a * stride, monitors + b * stride, stride);
  };
  bool sorted = true;
  for (std::uint32_t i = 1; i < k && sorted; ++i)
    if (less(i, i - 1)) sorted = false;
  if (sorted) {
    std::memcpy(to, from, layout_.bytes);
    return;
  }
  for (std::uint32_t i = 0; i < k; ++i) order_[i] = i;
  // Insertion sort: k is small.
  for (std::size_t i = 1; i < k; ++i) {
    std::uint32_t x = order_[i];
    std::size_t j = i;
    while (j > 0 && less(x, order_[j - 1])) {
      order_[j] = order_[j - 1];
      --j;
    }
    order_[j] = x;
  }
  const std::size_t blocks_end = layout_.robots_offset + k * block;
  std::memcpy(to, from, layout_.robots_offset);
  for (std::size_t i = 0; i < k; ++i) std::memcpy(to + layout_.robots_offset + i * block, blocks + order_[i] * block, block);
  std::memcpy(to + blocks_end, from + blocks_end, layout_.robot_monitor_offset - blocks_end);
  for (std::size_t i = 0; i < k; ++i)
    std::memcpy(to + layout_.robot_monitor_offset + i * stride, monitors + order_[i] * stride, stride);
}

void Search::grow_table() {
  std::size_t capacity = table_.empty() ? 256 : table_.size() * 2;
  table_.assign(capacity, kNoState);
  table_mask_ = capacity - 1;
  for (std::uint32_t i = next_begin_; i < parent_.size(); ++i) {
    std::size_t h = hash_bytes(state(i), layout_.bytes) & table_mask_;
    while (table_[h] != kNoState) h = (h + 1) & table_mask_;
    table_[h] = i;
  }
}

std::uint32_t Search::insert_tail(std::uint32_t parent, Uint128 paths) {
  if (2 * (next_count_ + 1) > table_.size()) grow_table();
  const std::uint8_t* s = tail();
  std::size_t h = hash_bytes(s, layout_.bytes) & table_mask_;
  // A slot holding a state of an earlier layer is free: indices only grow,
  // so the table needs no clearing between layers.
  while (table_[h] != kNoState && table_[h] >= next_begin_) {
    std::uint32_t i = table_[h];
    if (std::memcmp(state(i), s, layout_.bytes) == 0) {
      next_paths_[i - next_begin_] += paths;
      return i;
    }
    h = (h + 1) & table_mask_;
  }
  MRDFS_INVARIANT(parent_.size() < kNoState, "more than 2^32-1 states");
  std::uint32_t index = static_cast<std::uint32_t>(parent_.size());
  parent_.push_back(parent);
  next_paths_.push_back(paths);
  table_[h] = index;
  ++next_count_;
  return index;
}

bool Search::limit_hit(std::uint64_t expanded) {
  const SearchLimits& limits = options_.limits;
  if (limits.max_states != 0 && parent_.size() > limits.max_states) {
    stopped_by_ = "max-states";
    return true;
  }
  if (limits.deadline && (expanded & 1023) == 0 && std::chrono::steady_clock::now() > *limits.deadline) {
    stopped_by_ = "time-limit";
    return true;
  }
  if (limits.stop && (expanded & 1023) == 0 && limits.stop->load(std::memory_order_relaxed)) {
    stopped_by_ = "interrupted";
    return true;
  }
  return false;
}

void Search::apply_steps(const std::uint8_t* before, std::span<const Port> move, std::uint8_t* after) {
  failed_now_.clear();
  for (std::size_t p : step_properties_)
    if (!properties_[p]->step(model_, before, move, after, layout_.monitor(after, p)))
      failed_now_.push_back(static_cast<std::uint8_t>(p));
}

std::vector<std::vector<Port>> Search::path_to(std::uint32_t target, std::uint32_t via, std::size_t violating,
                                               std::vector<std::uint8_t>& last, std::vector<std::uint8_t>& before) {
  // The chain of canonical states from genesis.
  std::vector<std::uint32_t> chain;
  std::uint32_t end = via != kNoState ? via : target;
  for (std::uint32_t i = end; i != kNoState; i = parent_[i]) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  if (via != kNoState) chain.push_back(target);

  std::vector<std::vector<Port>> moves;
  std::vector<std::uint8_t> concrete(layout_.bytes), found(layout_.bytes), candidate(layout_.bytes),
      canonical(layout_.bytes);
  genesis_state(concrete.data());
  before = concrete;
  for (std::size_t c = 1; c < chain.size(); ++c) {
    const std::uint8_t* want = state(chain[c]);
    const bool last_step = c + 1 == chain.size();
    bool ok = false;
    std::vector<Port> move_found;
    enumerator_.for_each(concrete.data(), [&](std::span<const Port> move, std::span<const std::uint8_t> succ) {
      if (ok) return;
      std::memcpy(candidate.data(), succ.data(), succ.size());
      carry_monitors(concrete.data(), candidate.data());
      bool violates = false;
      for (std::size_t p : step_properties_)
        if (!properties_[p]->step(model_, concrete.data(), move, candidate.data(), layout_.monitor(candidate.data(), p)))
          violates |= p == violating;
      if (last_step && via != kNoState && !violates) return;
      canonicalize(candidate.data(), canonical.data());
      if (std::memcmp(canonical.data(), want, layout_.bytes) != 0) return;
      ok = true;
      found = candidate;
      move_found.assign(move.begin(), move.end());
    });
    MRDFS_INVARIANT(ok, "counterexample path: no concrete successor reaches the next canonical state");
    moves.push_back(std::move(move_found));
    before = concrete;
    concrete.swap(found);
  }
  last = concrete;
  return moves;
}

SearchResult Search::run() {
  SearchResult result;
  result.reductions = options_.reductions;
  InstanceSummary& summary = result.summary;
  std::uint32_t max_final = kNoState, min_final = kNoState;
  bool any_final = false;

  genesis_state(current_.data());
  next_begin_ = 0;
  next_paths_.clear();
  canonicalize(current_.data(), tail());
  insert_tail(kNoState, 1);

  bool stopped = false;
  std::uint64_t expanded = 0;

  while (next_count_ > 0 && !stopped) {
    // The next layer becomes the current one.
    const std::uint32_t begin = next_begin_;
    const std::uint32_t end = static_cast<std::uint32_t>(parent_.size());
    current_paths_.swap(next_paths_);
    next_paths_.clear();
    next_begin_ = end;
    next_count_ = 0;

    for (std::uint32_t s = begin; s < end; ++s) {
      if (limit_hit(expanded)) {
        stopped = true;
        break;
      }
      ++expanded;
      const std::uint8_t* const current = state(s);
      const Uint128 paths = current_paths_[s - begin];
      if (model_.is_final(current)) {
        summary.executions += paths;
        const std::uint32_t t = model_.exploration_time(current);
        if (!any_final || t < summary.min_exploration_time) {
          summary.min_exploration_time = t;
          min_final = s;
        }
        if (!any_final || t > summary.max_exploration_time) {
          summary.max_exploration_time = t;
          max_final = s;
        }
        any_final = true;
        for (std::size_t p = 0; p < properties_.size(); ++p) {
          if (!applies_[p] || failure_[p].found) continue;
          if (!properties_[p]->at_end(model_, current, layout_.monitor(current, p))) {
            failure_[p].found = true;
            failure_[p].state = s;
          }
        }
        continue;
      }
      const bool monitors = layout_.bytes != layout_.world_bytes;
      enumerator_.for_each(current, [&](std::span<const Port> move, std::span<const std::uint8_t> succ) {
        if (monitors) {
          std::memcpy(next_.data(), succ.data(), succ.size());
          carry_monitors(current, next_.data());
          if (!step_properties_.empty()) apply_steps(current, move, next_.data());
          canonicalize(next_.data(), tail());
        } else {
          canonicalize(succ.data(), tail());
        }
        std::uint32_t child = insert_tail(s, paths);
        for (std::uint8_t p : failed_now_)
          if (!failure_[p].found) {
            failure_[p].found = true;
            failure_[p].at_step = true;
            failure_[p].parent = s;
            failure_[p].state = child;
          }
      });
    }
  }

  summary.states = expanded;
  result.complete = !stopped;
  result.stopped_by = stopped_by_;

  if (options_.record_largest && result.complete && any_final) {
    std::vector<std::uint8_t> last, before;
    result.largest_execution = path_to(max_final, kNoState, properties_.size(), last, before);
  }

  result.properties.resize(properties_.size());
  for (std::size_t p = 0; p < properties_.size(); ++p) {
    PropertyResult& r = result.properties[p];
    const Property& property = *properties_[p];
    if (!applies_[p]) {
      r.verdict = Verdict::not_applicable;
      continue;
    }
    Failure& f = failure_[p];
    if (!f.found && result.complete && any_final && !property.over_all_executions(model_, summary)) {
      f.found = true;
      f.state = property.over_all_witness() == Property::Witness::least_time ? min_final : max_final;
      f.explanation = property.explain_over_all(model_, summary);
    }
    if (!f.found) {
      r.verdict = result.complete ? Verdict::holds : Verdict::unknown;
      continue;
    }
    r.verdict = Verdict::fails;
    Counterexample cx;
    std::vector<std::uint8_t> last;
    if (f.at_step) {
      std::vector<std::uint8_t> before;
      cx.joint_moves = path_to(f.state, f.parent, p, last, before);
      f.explanation = property.explain_step(model_, before.data(), cx.joint_moves.back(), last.data(),
                                            layout_.monitor(before.data(), p));
    } else {
      std::vector<std::uint8_t> before;
      cx.joint_moves = path_to(f.state, kNoState, p, last, before);
      if (f.explanation.empty())
        f.explanation = property.explain_end(model_, last.data(), layout_.monitor(last.data(), p));
    }
    cx.time = model_.layout().time(last.data());
    cx.explanation = f.explanation;
    r.counterexample = std::move(cx);
  }
  return result;
}

}  // namespace

SearchResult search(const Model& model, std::span<const Property* const> properties, const SearchOptions& options) {
  Search s(model, properties, options);
  return s.run();
}

}  // namespace mrdfs::checker
