// Exhaustive search of one instance: every execution of MR-DFS from genesis.
//
// The layered search (every acyclic reading): every state has a layer key
// that every transition raises, the time under the synchronous readings and
// the progress measure (model/events.hpp) under async, crash:f and
// erase-finished:m with m finite. The search expands the layers in
// increasing key, breadth first, merging equal states of a layer in hash
// tables partitioned by the state's hash, and keeps only the layers not yet
// expanded: a state can only recur within its own layer, so memory is bounded
// by the widest window of layers, plus 16 bytes per state for the parent
// links that read counterexamples back (the parent's layer and index, and
// the state's hash; the path is re-derived from genesis). Each state carries
// the number of distinct joint-move (or event) sequences from genesis to it,
// so each state is expanded once, and the number of executions is the sum of
// that number over final states. A layer is expanded by every thread given
// (`threads`) and split between the ranks of `exchange`; the order of each
// layer (partition, then the least (parent's layer, parent, successor) that
// reached a state) does not depend on threads or ranks, nor does anything
// reported.
//
// The stored search (spaces that may have cycles: erase-finished:inf, seeded
// faults, where a transition that does not raise the layer key is met): every
// reachable state is stored; the claims are evaluated forwards in topological
// order (Kahn's algorithm), which also counts executions exactly. States left
// over lie on or after a cycle: the count is infinite, the claims' monitors
// there are joined to a fixpoint, and the strongly connected components tell
// whether a fair run (every live robot acts again and again) never
// terminates; it is reported as a lasso, a prefix and a loop.
//
// Reductions, each switchable (docs/checker.md, "Reductions"):
//  - robot-symmetry: robots are interchangeable; a state is replaced by its
//    representative with the robot blocks sorted.
//  - automorphisms: root-fixing automorphisms of the instance; a state is
//    replaced by an image in its orbit (canonical.hpp).
//  - partial-order (async only, the layered search only; not under crash:f or
//    erase-finished, nor while a claim whose event monitor reads the whole
//    world is checked): a state is expanded by a persistent set, the enabled
//    events of a set of robots closed under conflicts (an event touches the
//    acting robot and the device at one vertex; a conflict is an event of
//    one robot that another robot may still meet at that vertex, found from
//    an over-approximation of where each robot may still act). Verdicts stay
//    exact; execution counts do not, and are reported as not counted.
// Robot symmetry and automorphisms keep the counts exact by the orbit argument.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrdfs/checker/layer_checkpoint.hpp"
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

// Parses a memory size: a positive number of bytes, or of K, M, G or T
// (powers of 1024), e.g. "512M", "1.5G"; nullopt for anything else.
std::optional<std::uint64_t> parse_memory_size(std::string_view text);

// Returns this process's resident memory (RSS) in bytes, or 0 where the
// system does not say (/proc/self/statm).
std::uint64_t resident_memory();

struct SearchLimits {
  std::uint64_t max_states = 0;  // 0: no limit
  // The process's resident memory (resident_memory()) past which a search
  // stops ("max-memory"), in bytes; 0: no limit. Whatever the limit, a search
  // that cannot allocate stops as at a limit ("memory"), never crashes.
  std::uint64_t max_memory = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline;
  const std::atomic<bool>* stop = nullptr;  // set from outside (SIGINT): stop as at a limit
  // Timed readings: the most steps of time searched ("step-limit" beyond);
  // 0: 16e + 64 (times D under durations:D). A synchronous run that has not terminated by then may never:
  // the search says so as incomplete, never as "holds".
  std::uint64_t max_time = 0;
};

class WorkerPool;
class Exchange;

// What a search reports after each layer it expands (SearchOptions::on_layer):
// enough for a progress line to estimate by states and layers.
struct LayerProgress {
  std::uint32_t layer = 0;         // the layer's key: the time (+1), or the progress measure
  std::uint64_t layer_states = 0;  // the states of the layer just expanded
  std::uint64_t expanded = 0;      // the states this search has expanded so far
  std::uint64_t pending = 0;       // the states of later layers already reached
};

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
  // Split each layer between the ranks of `exchange` (exchange.hpp; null or
  // one rank: this process alone). Every rank calls search() with the same
  // model, properties and options, and each gets the single process's
  // result. The stored search of a space with cycles ignores it: every rank
  // searches the whole space.
  Exchange* exchange = nullptr;
  // Stop at the first violation of any property (the search for a
  // counterexample in exact mode).
  bool stop_at_first_violation = false;
  // Evaluate every monitored property in exact mode (its monitor part of
  // the state): the plain product search, for tests and for counterexamples.
  bool exact_monitors = false;
  // Called on the search's thread after each layer of the layered search
  // (not by the stored search of cyclic spaces); may be empty.
  std::function<void(const LayerProgress&)> on_layer;
  // Search with the stored search (cycles and lassos) even where the layered
  // search applies: the cross-check of the two engines (tests/checker/async_test.cpp).
  bool stored = false;
  // Checkpoint the layered search (layer_checkpoint.hpp): continue from the
  // snapshot of this search if the store has one; stopped by the deadline or
  // `limits.stop`, finish the layer being expanded and write the snapshot
  // (and one at a layer boundary every interval). Not with `exchange` (left
  // out: every rank would write its own part), nor in the stored search.
  std::optional<SearchCheckpoint> checkpoint;
  // Tests only: the partial-order reduction takes every arrival to commute
  // with every other robot's events, a relation too large to be sound, so
  // that the tests can show that their comparisons notice (reductions_test.cpp).
  bool unsound_independence_for_tests = false;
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
  // When incomplete: "max-states", "max-memory", "memory" (an allocation
  // failed), "time-limit", "interrupted", "step-limit" or "model-limit: ...".
  std::string stopped_by;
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
  // Searched by the stored search: the space may have cycles (erase-finished:inf,
  // a transition that did not raise the layer key, or SearchOptions::stored).
  bool stored = false;
};

// Explores every execution of `model` from genesis and evaluates each
// property on it. Requires properties to outlive the call. Never throws for a
// limit: an incomplete result has complete = false and undecided verdicts
// `unknown` (a violation found before the limit is still `fails`).
SearchResult search(const Model& model, std::span<const Property* const> properties,
                    const SearchOptions& options = {});

}  // namespace mrdfs::checker
