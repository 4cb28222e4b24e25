// The stored search of one instance whose space may have cycles
// (erase-finished:inf, seeded faults, literal-bounce under async: wherever the
// layered search met a transition that does not raise its layer key): see
// search.hpp for the method.
//
// Every reachable state is stored once, in discovery order, in an arena with
// an open-addressing table; per state: its parent in the breadth-first
// exploration (the shortest way to it), its number of incoming transitions,
// and (second phase) the number of histories reaching it. The first phase
// explores; the second runs Kahn's algorithm from genesis, so that each state
// is expanded with its monitors final (every predecessor done) and its count
// exact; what it cannot reach is on or after a cycle, where the monitors are
// joined to a fixpoint and Tarjan's algorithm looks for a fair cycle. No
// partial-order reduction is used here (its proviso for cycles would send
// most searches round twice).
#include <algorithm>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <unordered_map>

#include "engine.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

namespace {

using BigInt = boost::multiprecision::cpp_int;
constexpr std::uint32_t kNone = kEmptySlot;
constexpr std::size_t kChunkStates = 1024;

BigInt big_of(Uint128 n) {
  BigInt high = static_cast<std::uint64_t>(n >> 64);
  return (high << 64) + static_cast<std::uint64_t>(n);
}

class UntimedSearch final : public Engine {
 public:
  using Engine::Engine;
  SearchResult run();

 private:
  std::uint8_t* at(std::uint32_t i) { return chunks_[i / kChunkStates].get() + (i % kChunkStates) * layout_.bytes; }
  // Returns the index of the state (identity part), or kNone.
  std::uint32_t find(const std::uint8_t* state, std::uint64_t h) const;
  // Inserts a new state; returns its index.
  std::uint32_t insert(const std::uint8_t* state, std::uint64_t h, std::uint32_t parent);
  void grow();
  void add_count(std::uint32_t to, std::uint32_t from);

  // The successors of state i, as indices, with the ordinal and the label kind.
  struct Edge {
    std::uint32_t to;
    std::uint32_t ordinal;
    int robot;  // async: the robot whose choose or arrive it is, else -1
  };
  std::vector<Edge> edges_of(Context& c, std::uint32_t i);
  bool fair_cycle(std::vector<std::uint32_t>& members, std::uint32_t& entry);
  std::optional<Counterexample> lasso();
  std::vector<std::uint32_t> parent_chain(std::uint32_t i) const;
  ConcretePath read_states(const std::vector<std::uint32_t>& states, std::optional<std::uint32_t> ordinal);

  // The phases of run().
  // Stores every reachable state breadth first, counting incoming transitions.
  void explore();
  // Kahn's algorithm from genesis: exact counts and final monitors where no cycle reaches.
  void evaluate_forwards();
  // Joins the monitors of the states on and after cycles to a fixpoint.
  void join_on_cycles();
  // Looks for a fair cycle (Tarjan) and reads its lasso back, judged on the concrete run.
  void find_lasso();
  // Offers the end-of-run claims of a final state.
  void offer_end(std::uint32_t s);
  // Frees the stored states and everything kept per state.
  void release();

  std::vector<std::unique_ptr<std::uint8_t[]>> chunks_;
  std::uint32_t size_ = 0;
  std::vector<std::uint32_t> table_;
  std::size_t mask_ = 0;
  std::vector<std::uint64_t> hash_;
  std::vector<std::uint32_t> parent_, indegree_;
  std::vector<Uint128> paths_;
  std::unordered_map<std::uint32_t, BigInt> big_;
  std::vector<std::uint8_t> leftover_;  // 1: on or after a cycle (after a limit: expanded)
  std::vector<std::uint8_t> final_;     // 1: a final state already counted
  std::uint32_t expanded_ = 0;          // the states whose successors are all stored
  bool stopped_ = false, cyclic_ = false;
  SearchResult result_;
  std::vector<Seen> seen_;
  BigInt executions_ = 0;
  // A fair cycle, once found: its members and the state where the loop starts.
  std::vector<std::uint32_t> cycle_;
  std::uint32_t cycle_entry_ = kNone;
  bool inconclusive_ = false;  // a cycle exists but its fairness is hidden by robot symmetry
  std::optional<Counterexample> lasso_;  // the fair lasso, concrete, once read back
};

std::uint32_t UntimedSearch::find(const std::uint8_t* state, std::uint64_t h) const {
  if (table_.empty()) return kNone;
  std::size_t slot = h & mask_;
  while (table_[slot] != kNone) {
    const std::uint32_t i = table_[slot];
    if (hash_[i] == h &&
        std::memcmp(chunks_[i / kChunkStates].get() + (i % kChunkStates) * layout_.bytes, state,
                    layout_.identity_bytes) == 0)
      return i;
    slot = (slot + 1) & mask_;
  }
  return kNone;
}

void UntimedSearch::grow() { rebuild_table(table_, mask_, table_.empty() ? 1024 : table_.size() * 2, hash_.data(), size_); }

std::uint32_t UntimedSearch::insert(const std::uint8_t* state, std::uint64_t h, std::uint32_t parent) {
  if (2 * (std::size_t{size_} + 1) > table_.size()) grow();
  MRDFS_INVARIANT(size_ < kNone - 1, "more than 2^32-2 states");
  const std::uint32_t i = size_++;
  if (i / kChunkStates >= chunks_.size())
    chunks_.push_back(std::make_unique_for_overwrite<std::uint8_t[]>(kChunkStates * layout_.bytes));
  std::memcpy(at(i), state, layout_.bytes);
  hash_.push_back(h);
  parent_.push_back(parent);
  indegree_.push_back(0);
  std::size_t slot = h & mask_;
  while (table_[slot] != kNone) slot = (slot + 1) & mask_;
  table_[slot] = i;
  return i;
}

void UntimedSearch::add_count(std::uint32_t to, std::uint32_t from) {
  auto from_big = big_.find(from);
  auto to_big = big_.find(to);
  if (from_big == big_.end() && to_big == big_.end()) {
    Uint128 r;
    if (!__builtin_add_overflow(paths_[to], paths_[from], &r)) {
      paths_[to] = r;
      return;
    }
  }
  BigInt add = from_big == big_.end() ? big_of(paths_[from]) : from_big->second;
  if (to_big == big_.end()) to_big = big_.emplace(to, big_of(paths_[to])).first;
  to_big->second += add;
}

std::vector<UntimedSearch::Edge> UntimedSearch::edges_of(Context& c, std::uint32_t i) {
  std::vector<Edge> out;
  expand(c, at(i), false, nullptr,
         [&](std::uint32_t ordinal, const std::uint8_t* succ, std::span<const std::uint8_t>) {
           const std::uint32_t t = find(succ, hash_bytes(succ, layout_.identity_bytes));
           MRDFS_INVARIANT(t != kNone, "a successor of a stored state is not stored");
           int robot = -1;
           if (model_.rules().async && (c.label.event.kind == EventKind::choose || c.label.event.kind == EventKind::arrive))
             robot = c.label.event.robot;
           out.push_back({t, ordinal, robot});
         });
  return out;
}

std::vector<std::uint32_t> UntimedSearch::parent_chain(std::uint32_t i) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t s = i; s != kNone; s = parent_[s]) out.push_back(s);
  std::reverse(out.begin(), out.end());
  return out;
}

Engine::ConcretePath UntimedSearch::read_states(const std::vector<std::uint32_t>& states,
                                                std::optional<std::uint32_t> ordinal) {
  return read_back(
      states.size() - 1,
      [&](std::size_t s, std::uint32_t, const std::uint8_t* candidate) {
        return std::memcmp(candidate, at(states[s + 1]), layout_.identity_bytes) == 0;
      },
      ordinal, false);  // no partial-order reduction in the stored search
}

// Tarjan's algorithm over the states left over, iteratively; returns true and
// the first fair component (by its least index) if there is one.
bool UntimedSearch::fair_cycle(std::vector<std::uint32_t>& members, std::uint32_t& entry) {
  Context& c = context(options_.worker);
  std::vector<std::uint32_t> index(size_, kNone), low(size_, 0), component(size_, kNone);
  std::vector<std::uint8_t> on_stack(size_, 0);
  std::vector<std::uint32_t> stack;
  // The frames' successors on one stack (a frame's are [begin, end)): a
  // depth-first path through a component of millions of states keeps one
  // array, not one allocation per frame.
  std::vector<Edge> edge_stack;
  struct Frame {
    std::uint32_t state;
    std::size_t begin, end;
    std::size_t next;
  };
  std::uint32_t counter = 0, components = 0;
  bool any_cycle = false;
  std::vector<std::vector<std::uint32_t>> fair;
  for (std::uint32_t root = 0; root < size_; ++root) {
    if (!leftover_[root] || index[root] != kNone) continue;
    std::vector<Frame> frames;
    auto push = [&](std::uint32_t v) {
      index[v] = low[v] = counter++;
      stack.push_back(v);
      on_stack[v] = 1;
      const std::size_t begin = edge_stack.size();
      for (const Edge& e : edges_of(c, v)) edge_stack.push_back(e);
      frames.push_back(Frame{v, begin, edge_stack.size(), begin});
    };
    push(root);
    while (!frames.empty()) {
      Frame& f = frames.back();
      if (f.next < f.end) {
        const std::uint32_t w = edge_stack[f.next++].to;
        if (!leftover_[w]) continue;
        if (index[w] == kNone) {
          push(w);
        } else if (on_stack[w]) {
          low[f.state] = std::min(low[f.state], index[w]);
        }
        continue;
      }
      const std::uint32_t v = f.state;
      if (low[v] == index[v]) {
        std::vector<std::uint32_t> scc;
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          component[w] = components;
          scc.push_back(w);
        } while (w != v);
        // Fair: a cycle inside, on which every live robot acts (async), or any
        // cycle (synchronous steps move every live robot).
        std::vector<std::uint8_t> acts(layout_.robots, 0);
        bool internal = false;
        for (std::uint32_t s : scc)
          for (const Edge& e : edges_of(c, s))
            if (component[e.to] == components) {
              internal = true;
              if (e.robot >= 0) acts[static_cast<std::size_t>(e.robot)] = 1;
            }
        if (internal) {
          any_cycle = true;
          bool is_fair = true;
          if (model_.rules().async)
            for (std::size_t r = 0; r < layout_.robots; ++r)
              if (model_.live(at(scc.front()), r) && !acts[r]) is_fair = false;
          if (is_fair) {
            std::sort(scc.begin(), scc.end());
            fair.push_back(std::move(scc));
          }
        }
        ++components;
      }
      edge_stack.resize(frames.back().begin);
      frames.pop_back();
      if (!frames.empty()) low[frames.back().state] = std::min(low[frames.back().state], low[v]);
    }
  }
  if (fair.empty()) {
    inconclusive_ = any_cycle && model_.rules().async && options_.reductions.robot_symmetry && layout_.robots > 1;
    return false;
  }
  std::sort(fair.begin(), fair.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  members = fair.front();
  entry = members.front();
  return true;
}

std::optional<Counterexample> UntimedSearch::lasso() {
  if (cycle_entry_ == kNone) return std::nullopt;
  Context& c = context(options_.worker);
  std::vector<std::uint8_t> in(size_, 0);
  for (std::uint32_t s : cycle_) in[s] = 1;
  struct Step {
    std::uint32_t from, ordinal, to;
    int robot;
  };
  // Breadth first inside the component from `from`, the edges of a shortest
  // way ending with an edge that satisfies `goal`.
  auto bfs = [&](std::uint32_t from, const std::function<bool(const Edge&)>& goal) {
    std::unordered_map<std::uint32_t, Step> via;
    std::deque<std::uint32_t> queue{from};
    std::vector<std::uint8_t> seen(size_, 0);
    seen[from] = 1;
    while (!queue.empty()) {
      const std::uint32_t s = queue.front();
      queue.pop_front();
      for (const Edge& e : edges_of(c, s)) {
        if (!in[e.to]) continue;
        if (goal(e)) {
          std::vector<Step> path{Step{s, e.ordinal, e.to, e.robot}};
          for (std::uint32_t u = s; u != from; u = via.at(u).from) path.push_back(via.at(u));
          std::reverse(path.begin(), path.end());
          return path;
        }
        if (!seen[e.to]) {
          seen[e.to] = 1;
          via[e.to] = Step{s, e.ordinal, e.to, e.robot};
          queue.push_back(e.to);
        }
      }
    }
    MRDFS_UNREACHABLE("no way inside a strongly connected component");
  };
  // The loop: from the entry, an edge of every live robot (async), then back.
  std::vector<Step> loop;
  std::vector<std::uint8_t> covered(layout_.robots, 0);
  std::uint32_t cur = cycle_entry_;
  auto append = [&](const std::vector<Step>& steps) {
    for (const Step& st : steps) {
      loop.push_back(st);
      if (st.robot >= 0) covered[static_cast<std::size_t>(st.robot)] = 1;
      cur = st.to;
    }
  };
  if (model_.rules().async)
    for (std::size_t r = 0; r < layout_.robots; ++r)
      if (model_.live(at(cycle_entry_), r) && !covered[r])
        append(bfs(cur, [&](const Edge& e) { return e.robot == static_cast<int>(r); }));
  if (loop.empty() || cur != cycle_entry_) append(bfs(cur, [&](const Edge& e) { return e.to == cycle_entry_; }));
  // Lift it: the concrete loop repeats the loop until the concrete state is
  // the one it started from (robot renamings and automorphisms have finite order).
  const std::vector<std::uint32_t> prefix = parent_chain(cycle_entry_);
  const std::size_t p = prefix.size() - 1;
  auto lift = [&](std::size_t repeats) {
    return read_back(
        p + repeats * loop.size(),
        [&](std::size_t s, std::uint32_t ordinal, const std::uint8_t* candidate) {
          if (s < p) return std::memcmp(candidate, at(prefix[s + 1]), layout_.identity_bytes) == 0;
          return ordinal == loop[(s - p) % loop.size()].ordinal;
        },
        std::nullopt, false);
  };
  ConcretePath once = lift(1);
  const Symmetry delta = compose(inverse(once.frames.back()), once.frames[p]);
  std::vector<std::uint8_t> start(layout_.bytes), x(layout_.bytes), y(layout_.bytes);
  c.canon->apply(inverse(once.frames[p]), once.representatives[p].data(), start.data());
  x = start;
  std::size_t repeats = 0;
  do {
    c.canon->apply(delta, x.data(), y.data());
    std::swap(x, y);
    ++repeats;
    MRDFS_INVARIANT(repeats <= 100000, "a lifted loop does not close");
  } while (std::memcmp(x.data(), start.data(), layout_.identity_bytes) != 0);
  ConcretePath path = repeats == 1 ? std::move(once) : lift(repeats);
  return counterexample_of(path, p);
}

void UntimedSearch::explore() {
  Context& c = context(options_.worker);
  std::vector<std::uint8_t> genesis(layout_.bytes);
  genesis_state(genesis.data());
  c.canon->canonicalize(genesis.data(), c.canonical.data());
  insert(c.canonical.data(), hash_bytes(c.canonical.data(), layout_.identity_bytes), kNone);
  try {
    for (expanded_ = 0; expanded_ < size_; ++expanded_) {
      if ((expanded_ & 255) == 0 && limit_hit(size_, 0)) {
        stopped_ = true;
        return;
      }
      if (model_.is_final(at(expanded_))) continue;
      expand(c, at(expanded_), false, nullptr, [&](std::uint32_t, const std::uint8_t* succ, std::span<const std::uint8_t>) {
        const std::uint64_t h = hash_bytes(succ, layout_.identity_bytes);
        std::uint32_t t = find(succ, h);
        if (t == kNone) t = insert(succ, h, expanded_);
        ++indegree_[t];
      });
    }
  } catch (const ModelLimit& limit) {
    // A departure counter past 255 (erase-finished:inf): the states expanded
    // so far are kept, and a fair lasso among them still decides.
    stopped_ = true;
    if (stopped_by_.empty()) stopped_by_ = std::string("model-limit: ") + limit.what();
  }
}

void UntimedSearch::release() {
  chunks_.clear();
  chunks_.shrink_to_fit();
  table_ = {};
  hash_ = {};
  parent_ = {};
  indegree_ = {};
  paths_ = {};
  big_.clear();
  leftover_ = {};
  final_ = {};
  cycle_ = {};
  size_ = 0;
}

void UntimedSearch::offer_end(std::uint32_t s) {
  const std::uint8_t* w = at(s);
  if (model_.is_final(w) && !final_[s]) {
    final_[s] = 1;
    ++result_.summary.final_states;
  }
  for (std::size_t p = 0; p < properties_.size(); ++p)
    if (layout_.slots[p].applies && !properties_[p]->at_end(model_, w, layout_.monitor(w, p, exact())))
      seen_[p].offer(false, s, 0, s, 0);
}

void UntimedSearch::evaluate_forwards() {
  Context& c = context(options_.worker);
  paths_.assign(size_, 0);
  paths_[0] = 1;
  leftover_.assign(size_, 1);
  std::deque<std::uint32_t> ready{0};
  // The incoming transitions are needed only here: counted down in place.
  std::vector<std::uint32_t> remaining = std::move(indegree_);
  indegree_ = {};
  while (!ready.empty()) {
    const std::uint32_t s = ready.front();
    ready.pop_front();
    leftover_[s] = 0;
    if (model_.is_final(at(s))) {
      auto it = big_.find(s);
      executions_ += it == big_.end() ? big_of(paths_[s]) : it->second;
      offer_end(s);
      continue;
    }
    expand(c, at(s), false, nullptr, [&](std::uint32_t ordinal, const std::uint8_t* succ, std::span<const std::uint8_t> failed) {
      const std::uint32_t t = find(succ, hash_bytes(succ, layout_.identity_bytes));
      MRDFS_INVARIANT(t != kNone, "a successor of a stored state is not stored");
      add_count(t, s);
      if (layout_.has_join()) join_monitors(layout_, succ, at(t));
      for (std::uint8_t p : failed) seen_[p].offer(true, (std::uint64_t{s} << 32) | ordinal, 0, s, ordinal);
      if (--remaining[t] == 0) ready.push_back(t);
    });
  }
  cyclic_ = std::any_of(leftover_.begin(), leftover_.end(), [](std::uint8_t b) { return b != 0; });
  // The counts are summed into executions_: their 16 bytes per state are
  // free for the cycle phases.
  paths_ = {};
  big_.clear();
}

void UntimedSearch::join_on_cycles() {
  Context& c = context(options_.worker);
  std::deque<std::uint32_t> work;
  std::vector<std::uint8_t> queued(size_, 0);
  for (std::uint32_t s = 0; s < size_; ++s)
    if (leftover_[s]) work.push_back(s), queued[s] = 1;
  while (!work.empty()) {
    if (limit_hit(size_, 0)) {
      stopped_ = true;
      return;
    }
    const std::uint32_t s = work.front();
    work.pop_front();
    queued[s] = 0;
    if (model_.is_final(at(s))) {
      offer_end(s);
      continue;
    }
    expand(c, at(s), false, nullptr, [&](std::uint32_t ordinal, const std::uint8_t* succ, std::span<const std::uint8_t> failed) {
      const std::uint32_t t = find(succ, hash_bytes(succ, layout_.identity_bytes));
      for (std::uint8_t p : failed) seen_[p].offer(true, (std::uint64_t{s} << 32) | ordinal, 0, s, ordinal);
      if (layout_.has_join() && join_changes(layout_, succ, at(t))) {
        join_monitors(layout_, succ, at(t));
        if (!queued[t]) work.push_back(t), queued[t] = 1;
      }
    });
  }
}

void UntimedSearch::find_lasso() {
  if (stopped_) {
    // Stopped by a limit: only the states expanded before it have all their
    // transitions; a fair cycle among them is a run all the same.
    const std::string why = stopped_by_;
    if (why != "max-states" && why.rfind("model-limit", 0) != 0) return;
    leftover_.assign(size_, 0);
    std::fill(leftover_.begin(), leftover_.begin() + expanded_, 1);
  }
  result_.summary.nonterminating = fair_cycle(cycle_, cycle_entry_);
  // A cycle of representatives that is fair by their robots' positions need
  // not lift to a fair concrete run (a position is no robot): the lasso is
  // read back now and judged on the concrete run.
  if (result_.summary.nonterminating) {
    lasso_ = lasso();
    if (!concretely_fair(*lasso_)) {
      inconclusive_ = true;
      result_.summary.nonterminating = false;
    }
  }
}

// The driver: explore, evaluate in topological order, join the monitors on
// the cycles, look for a fair lasso, and decide without robot symmetry if it
// hides whether one is fair.
SearchResult UntimedSearch::run() {
  seen_.assign(properties_.size(), Seen{});
  explore();
  final_.assign(size_, 0);
  if (!stopped_) evaluate_forwards();
  if (!stopped_ && cyclic_) join_on_cycles();
  if (stopped_ || cyclic_) find_lasso();
  if (inconclusive_) {
    MRDFS_INVARIANT(options_.reductions.robot_symmetry && layout_.robots > 1,
                    "a lasso read back without robot symmetry is not fair");
    // Nothing of this search is reported: its states are freed before the
    // search without robot symmetry stores its own.
    release();
    SearchOptions o = options_;
    o.reductions.robot_symmetry = false;
    SearchResult r = untimed_search(model_, properties_, o);
    r.reductions = options_.reductions;
    return r;
  }
  result_.stored = true;
  result_.summary.states = size_;
  result_.peak_states = size_;
  result_.bytes_per_state = layout_.bytes;
  // Stopped before the forwards pass, nothing was counted: infinite if a fair
  // lasso was found among the states explored, else not counted (never 0).
  result_.summary.executions = cyclic_ || result_.summary.nonterminating ? Count::infinite()
                               : stopped_                               ? Count::uncounted()
                                                                        : Count(executions_);
  assemble(
      result_, seen_, !stopped_,
      [&](std::size_t p, const Seen& s) -> std::optional<Counterexample> {
        if (needs_exact_rerun(p)) return exact_counterexample(p);
        ConcretePath path = read_states(parent_chain(s.state),
                                        s.at_step ? std::optional<std::uint32_t>(s.ordinal) : std::nullopt);
        Counterexample cx = counterexample_of(path, std::nullopt);
        cx.explanation = explain(p, path, s.at_step);
        return cx;
      },
      [&](Property::Witness w) -> std::optional<Counterexample> {
        if (w == Property::Witness::lasso) return lasso_;
        return std::nullopt;
      });
  return std::move(result_);
}

}  // namespace

SearchResult untimed_search(const Model& model, std::span<const Property* const> properties,
                            const SearchOptions& options) {
  UntimedSearch s(model, properties, options);
  return s.run();
}

}  // namespace mrdfs::checker
