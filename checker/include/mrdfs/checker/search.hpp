// Exhaustive search of one instance: every execution of MR-DFS from genesis.
//
// Timed readings (synchronous steps, a clock in the world): the executions
// form a DAG whose layers are the times. The search walks it breadth first,
// one time layer at a time, merging equal states of a layer in hash tables
// partitioned by the state's hash, and keeps only the layer being expanded and
// the one being built: a state can only recur within its own layer, so memory
// is bounded by the widest layer, plus 12 bytes per state for the parent links
// that read counterexamples back (the parent's index and the state's hash; the
// path is re-derived from genesis). Each state carries the number of distinct
// joint-move sequences from genesis to it, so each state is expanded once, and
// the number of executions is the sum of that number over final states. A
// layer is expanded by every thread given (`threads`); the order of the next
// layer (partition, then the least (parent, successor) that reached a state)
// does not depend on the number of threads, nor does anything reported.
//
// Untimed readings (async, erase-finished): states recur at any depth, and a
// run may never end. The search first explores every reachable state
// breadth first (one hash set), counting each state's incoming transitions;
// then it evaluates the claims forwards in topological order (Kahn's
// algorithm), which also counts executions exactly (in arbitrary precision:
// interleavings multiply). States left over lie on or after a cycle: the count
// is infinite, the claims' monitors there are joined to a fixpoint, and the
// strongly connected components tell whether a fair run (every live robot acts
// again and again) never terminates; it is reported as a lasso, a prefix and a
// loop.
//
// Reductions, each switchable (docs/checker.md, "Reductions"):
//  - robot-symmetry: robots are interchangeable; a state is replaced by its
//    representative with the robot blocks sorted.
//  - automorphisms: root-fixing automorphisms of the instance; a state is
//    replaced by an image in its orbit (canonical.hpp).
//  - partial-order (async only, not under erase-finished): where a robot's
//    next event commutes with every other robot's events forever (a retreat or
//    termination, whose choice no later mark can change, or an arrival that
//    changes no mark other robots read), only that event is explored (with the
//    robot's crash, under crash:f). Verdicts stay exact; execution counts do
//    not, and are reported as not counted.
// Robot symmetry and automorphisms keep the counts exact by the orbit argument.
#pragma once


#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/model/uint128.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::checker {

// The reductions the search may use; all off is the plain search.
struct Reductions {
  bool robot_symmetry = true;
  bool automorphisms = true;
  bool partial_order = true;

  friend bool operator==(const Reductions&, const Reductions&) = default;
  // Returns "robot-symmetry,automorphisms,partial-order", "none", or the
  // comma-separated list of those that are on.
  std::string names() const;
};

// Parses "none" or a comma-separated list of reduction names; nullopt if a
// name is unknown.
std::optional<Reductions> parse_reductions(std::string_view text);

// The names of all reductions, for help texts.
std::span<const std::string_view> reduction_names();

struct SearchLimits {
  std::uint64_t max_states = 0;  // 0: no limit
  std::optional<std::chrono::steady_clock::time_point> deadline;
  const std::atomic<bool>* stop = nullptr;  // set from outside (SIGINT): stop as at a limit
  // Timed readings: the most steps of time searched ("step-limit" beyond);
  // 0: 16e + 64 (times D under durations:D). A synchronous run that has not terminated by then may never:
  // the search says so as incomplete, never as "holds".
  std::uint64_t max_time = 0;
};

class WorkerPool;
class Exchange;

struct SearchOptions {
  Reductions reductions;
  SearchLimits limits;
  Enumeration enumeration = Enumeration::fast;
  // Read back the joint moves of one execution with the largest exploration
  // time into SearchResult::largest_execution (for the tightness table).
  bool record_largest = false;
  // Generators of the root-fixing automorphism group of the instance's graph
  // (for the automorphisms reduction on graphs that are not trees; a tree's
  // are found from its shape). Each maps vertex v to generators[g][v].
  std::vector<std::vector<Vertex>> automorphism_generators;
  // Threads that expand a layer: with a pool, those of the pool (the caller
  // is worker `worker` of it); without one, `threads` threads of the search's own.
  std::size_t threads = 1;
  WorkerPool* pool = nullptr;
  std::size_t worker = 0;
  // Timed readings: split each layer between the ranks of `exchange`
  // (exchange.hpp; null or one rank: this process alone). Every rank calls
  // search() with the same model, properties and options, and each gets the
  // single process's result. Untimed readings ignore it: every rank searches
  // the whole space.
  Exchange* exchange = nullptr;
  // Stop at the first violation of any property (the search for a
  // counterexample in exact mode).
  bool stop_at_first_violation = false;
  // Evaluate every monitored property in exact mode (its monitor part of
  // the state): the plain product search, for tests and for counterexamples.
  bool exact_monitors = false;
};

// A sequence of joint moves from genesis: moves[t][i] is the port robot i
// announced at time t (kNoPort: terminated or none; kCrashed: it crashed
// before the step). Replaying it step by step with the enumerator reaches the
// violation. Under async it is a sequence of events instead. A lasso (a run
// that never ends) repeats its moves or events from loop_start on forever.
struct Counterexample {
  std::vector<std::vector<Port>> joint_moves;
  std::vector<std::uint32_t> erasures;  // per joint move: the slot erased before it (kNoSlot: none); empty without erasures
  std::vector<Event> events;            // async
  std::optional<std::size_t> loop_start;
  std::uint32_t time = 0;       // the time of the violating world (steps or events taken)
  std::string explanation;      // a sentence from the property
};

struct PropertyResult {
  Verdict verdict = Verdict::unknown;
  // Set iff verdict == fails (universal claims), or holds with a witness
  // (existential claims).
  std::optional<Counterexample> counterexample;
  std::string not_applicable_reason;  // verdict == not_applicable
};

struct SearchResult {
  bool complete = false;        // false: a limit stopped the search
  std::string stopped_by;       // "max-states", "time-limit" or "interrupted" when incomplete
  InstanceSummary summary;      // executions, states, min/max exploration time
  std::vector<PropertyResult> properties;  // in the order given
  Reductions reductions;
  // With record_largest and a complete search: the joint moves of an
  // execution whose exploration time is summary.max_exploration_time.
  std::vector<std::vector<Port>> largest_execution;
  // The largest number of states held at once (a layer and the next, or
  // every state of an untimed space), and the bytes each took, for reports
  // on memory.
  std::uint64_t peak_states = 0;
  std::size_t bytes_per_state = 0;
};

// Explores every execution of `model` from genesis and evaluates each
// property on it. Requires properties to outlive the call. Never throws for a
// limit: an incomplete result has complete = false and undecided verdicts
// `unknown` (a violation found before the limit is still `fails`).
SearchResult search(const Model& model, std::span<const Property* const> properties,
                    const SearchOptions& options = {});

}  // namespace mrdfs::checker
