// What the timed and the untimed search share: the per-thread machinery that
// expands one state into its successors (building each successor's state,
// carrying and joining the monitors, applying the per-step properties,
// canonicalising), the bookkeeping of violations, the reading back of a path
// from representatives to a concrete execution, and the assembly of the
// result. See search.hpp for the methods.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "canonical.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/successors.hpp"
#include "state.hpp"

namespace mrdfs::checker {

// One transition's label, as the path records it.
struct Label {
  std::vector<Port> joint_move;      // synchronous
  std::uint32_t erased = kNoSlot;    // synchronous: the erasure before the step
  Event event;                       // async
};

// A violation seen during a search. The first in the search's deterministic
// order is kept: by layer (timed; 0 untimed), then violations at the end of an
// execution before those of a step, then by key (the state's index, or its
// index and the successor's ordinal).
struct Seen {
  bool found = false;
  bool at_step = false;
  std::uint32_t layer = 0;                // timed: the layer of the state (before the step)
  std::uint64_t key = 0;
  std::uint32_t state = 0;                // the state's index (in its layer, or global)
  std::uint32_t ordinal = 0;              // at_step: which successor
  void offer(bool step, std::uint64_t k, std::uint32_t lay, std::uint32_t st, std::uint32_t ord) {
    if (found && std::tuple(layer, at_step, key) <= std::tuple(lay, step, k)) return;
    found = true;
    at_step = step;
    key = k;
    layer = lay;
    state = st;
    ordinal = ord;
  }
  void merge(const Seen& other) {
    if (other.found) offer(other.at_step, other.key, other.layer, other.state, other.ordinal);
  }
};

// The search of one instance, common part.
class Engine {
 public:
  Engine(const Model& model, std::span<const Property* const> properties, const SearchOptions& options);
  virtual ~Engine();

  const Model& model() const { return model_; }
  const StateLayout& layout() const { return layout_; }
  bool exact() const { return options_.exact_monitors; }

  // The per-thread machinery.
  struct Context {
    std::unique_ptr<SuccessorEnumerator> steps;
    std::unique_ptr<EventEnumerator> events;
    std::unique_ptr<Canonicalizer> canon;
    std::vector<std::uint8_t> full, canonical, scratch;
    std::vector<std::uint8_t> failed;  // the properties the current transition violates
    Label label;                       // the current transition's label, during a visit
    // Partial-order reduction (persistent_set()): per robot, whether it is
    // in the set, the vertices where it may still choose and the port slots
    // it may still arrive through, and the conflicts between robots.
    std::vector<std::uint8_t> persistent, may_choose, may_arrive, conflicts;
  };
  Context& context(std::size_t worker);

  // Writes the genesis state (world and started monitors), not canonical.
  void genesis_state(std::uint8_t* out) const;

  // Calls visit(ordinal, canonical successor, failed properties) for every
  // successor of the state `state` (a representative), in the enumerators'
  // order; `full` (only if `partial` is false) restricts nothing. With
  // `reduce`, an async state is expanded by its persistent set only (see
  // search.hpp) when it has one; `*reduced` says whether it did.
  template <class Visit>
  std::size_t expand(Context& c, const std::uint8_t* state, bool reduce, bool* reduced, Visit&& visit);

  // The label of successor `ordinal` of `state` (and the raw successor in c.full).
  Label label_of(Context& c, const std::uint8_t* state, std::uint32_t ordinal, bool reduce);

  // Reads a path back: given the representatives' chain (as a function that
  // says whether a successor, by its ordinal and canonical state, is the next
  // one on it) from genesis,
  // returns the concrete labels, the concrete states before and after the
  // last transition, and the concrete last state. `next(c, candidate)` returns
  // true for the successor to take at step c; `steps` is the chain's length;
  // a final transition `last_ordinal` (if any) is taken from the last
  // representative.
  struct ConcretePath {
    std::vector<Label> labels;
    std::vector<std::uint8_t> before, last;  // full states, concrete
    std::vector<Symmetry> frames;            // per state on the path: representative = frames[c](concrete)
    std::vector<std::vector<std::uint8_t>> representatives;
  };
  ConcretePath read_back(
      std::size_t steps,
      const std::function<bool(std::size_t step, std::uint32_t ordinal, const std::uint8_t* canonical)>& next,
      std::optional<std::uint32_t> last_ordinal, bool last_reduce);

  // Maps a label of representative state `rep` (whose successor by it is
  // `after`) to the concrete state `frame`^-1(rep).
  Label concrete_label(const Symmetry& frame, const std::uint8_t* rep, const std::uint8_t* after,
                       const Label& label) const;

  // Partial-order reduction of an async state (docs/checker.md,
  // "Partial-order reduction"): requires por_. Marks in c.persistent a set
  // of robots whose enabled events form a persistent set (no sequence of
  // the other robots' events can touch what they read or write), the one
  // with the fewest events; returns false (and marks nothing) when that set
  // is every live robot's.
  bool persistent_set(Context& c, const std::uint8_t* world) const;

  // Returns true iff the lasso `cx` (concrete, async) is a fair run: every
  // robot live where its loop starts acts in the loop. Synchronous lassos
  // are fair (every live robot moves in every step).
  bool concretely_fair(const Counterexample& cx) const;

  // Fills a Counterexample from a concrete path.
  Counterexample counterexample_of(const ConcretePath& path, std::optional<std::size_t> loop_start) const;

  // Returns the explanation of a violation of property p found at the end of
  // `path` (at its last transition iff at_step).
  std::string explain(std::size_t p, const ConcretePath& path, bool at_step) const;

  // Returns true iff a fast-search violation of property p must be read back
  // by searching again in exact mode (its monitor is joined, or differs in
  // exact mode: property.hpp).
  bool needs_exact_rerun(std::size_t p) const;
  // Searches again with property p alone in exact mode and returns its first
  // violation, nullopt if exact mode confirms none, or a counterexample that
  // says the read-back stopped at a limit.
  std::optional<Counterexample> exact_counterexample(std::size_t p) const;

  // Returns true iff a limit stops the search now (stopped_by_ says which).
  bool limit_hit(std::uint64_t states_stored, std::uint64_t depth);
  // Returns true iff the process's resident memory is past max_memory (read
  // at most every 10 ms).
  bool memory_exceeded();

  // The verdicts and counterexamples once the search is over; `seen` per
  // property; `witness` reads back the execution of an over-all failure.
  void assemble(SearchResult& result, std::vector<Seen>& seen, bool complete,
                const std::function<std::optional<Counterexample>(std::size_t p, const Seen& s)>& read_seen,
                const std::function<std::optional<Counterexample>(Property::Witness)>& witness);

 protected:
  const Model& model_;
  std::span<const Property* const> properties_;
  SearchOptions options_;
  StateLayout layout_;
  std::vector<std::size_t> step_properties_;
  std::vector<std::unique_ptr<Context>> contexts_;
  std::string stopped_by_;
  std::mutex stop_lock_;
  bool por_ = false;  // partial-order reduction in effect for this model
  // The claims whose event() reads the device at some vertices
  // (EventFootprint::device): there arrivals and explorations keep their order.
  std::vector<std::size_t> device_observers_;
  std::uint64_t horizon_ = 0;
  std::atomic<std::int64_t> next_memory_check_{0};
  std::atomic<bool> memory_over_{false};
};

template <class Visit>
std::size_t Engine::expand(Context& c, const std::uint8_t* state, bool reduce, bool* reduced, Visit&& visit) {
  const std::size_t world = layout_.world_bytes;
  const std::size_t rest = layout_.bytes - world;
  std::uint32_t ordinal = 0;
  if (reduced) *reduced = false;
  if (model_.rules().async) {
    auto one = [&](const Event& e, std::span<const std::uint8_t> succ) {
      c.label.event = e;
      std::memcpy(c.full.data(), succ.data(), world);
      std::memcpy(c.full.data() + world, state + world, rest);
      c.failed.clear();
      for (std::size_t p : step_properties_)
        if (!properties_[p]->event(model_, state, e, c.full.data(), layout_.monitor(c.full.data(), p, exact())))
          c.failed.push_back(static_cast<std::uint8_t>(p));
      c.canon->canonicalize(c.full.data(), c.canonical.data());
      visit(ordinal++, static_cast<const std::uint8_t*>(c.canonical.data()), std::span<const std::uint8_t>(c.failed));
    };
    if (!(reduce && por_ && persistent_set(c, state))) return c.events->for_each(state, one);
    // The persistent set: every event of its robots, in the enumerator's order.
    if (reduced) *reduced = true;
    const WorldLayout& L = model_.layout();
    Port allowed[256];
    for (std::size_t i = 0; i < L.robots; ++i) {
      if (!c.persistent[i]) continue;
      const RobotId r = static_cast<RobotId>(i);
      const std::size_t n = L.status(state, i) == RobotStatus::ready ? allowed_ports(model_, state, r, allowed) : 1;
      for (std::size_t a = 0; a < n; ++a) {
        const Event e = L.status(state, i) == RobotStatus::ready ? Event{EventKind::choose, r, allowed[a], 0}
                                                                 : Event{EventKind::arrive, r, kNoPort, 0};
        std::memcpy(c.scratch.data(), state, world);
        apply_event(model_, c.scratch.data(), e);
        one(e, std::span<const std::uint8_t>(c.scratch.data(), world));
      }
    }
    return ordinal;
  }
  return c.steps->for_each(state, [&](std::span<const Port> move, std::span<const std::uint8_t> succ) {
    c.label.joint_move.assign(move.begin(), move.end());
    c.label.erased = c.steps->erased_slot();
    std::memcpy(c.full.data(), succ.data(), world);
    std::memcpy(c.full.data() + world, state + world, rest);
    c.failed.clear();
    for (std::size_t p : step_properties_)
      if (!properties_[p]->step(model_, state, move, c.full.data(), layout_.monitor(c.full.data(), p, exact())))
        c.failed.push_back(static_cast<std::uint8_t>(p));
    c.canon->canonicalize(c.full.data(), c.canonical.data());
    visit(ordinal++, static_cast<const std::uint8_t*>(c.canonical.data()), std::span<const std::uint8_t>(c.failed));
  });
}

// Returns the layer key of a world: under the timed readings its time (one
// more once running, so that the first step from genesis at time 0 raises it
// too), under the others the progress measure (model/events.hpp). Every
// transition of an acyclic reading raises it; a future clocked reading (a
// traversal of several time units) keys its layers by the time the same way.
std::uint32_t layer_key(const Model& model, const std::uint8_t* world);

// The layered search (search.cpp), and the stored search for spaces that may
// have cycles (untimed_search.cpp), which the layered one calls when a
// transition does not raise the layer key.
SearchResult layered_search(const Model& model, std::span<const Property* const> properties,
                            const SearchOptions& options);
SearchResult untimed_search(const Model& model, std::span<const Property* const> properties,
                            const SearchOptions& options);

}  // namespace mrdfs::checker
