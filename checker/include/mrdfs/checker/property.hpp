// The one interface through which a claim of the paper reaches the checker.
//
// The checker knows no claim by name. A property is evaluated at up to three
// moments of the exhaustive search:
//  - per step (synchronous readings), given the world before the step, the
//    joint move announced in it and the world after it (e.g. Lemma 1: no robot
//    uses a directed edge twice); per event under `async`, given the event;
//  - at the end of each execution, given the final world (e.g. Theorem 1:
//    t_c <= 2e);
//  - once per instance, given what holds over all executions together (e.g.
//    "every announcement order and tie gives the same exploration time").
//
// Monitors. A per-step property may keep a small monitor: a shared part and a
// part per robot; the per-robot part is renamed with the robot's block of the
// world when the checker merges states that differ by a renaming of the robots
// (robot symmetry), and `transform_monitor` maps it under a root-fixing
// automorphism of the instance. A monitor is not part of a state: two
// histories that reach the same world are one state, and the state's monitor
// is the *join* of their monitors (bitwise or, or bytewise max: `join()`), so a
// claim never multiplies the number of states (docs/checker.md, "Monitors").
// This is exact when the property's effect on its monitor distributes over the
// join (setting or clearing fixed bits, adding to a counter) and its violation
// is a disjunction over bits, or a counter above a bound: then a joined monitor
// violates iff some history's monitor does. A property whose monitor cannot be
// joined declares `exact_monitor()`, and its monitor becomes part of the state.
//
// Exact mode. To read back a counterexample of a monitored property, the
// checker searches again with that property alone in exact mode: its monitor
// is then part of the state, so the first violating history is found as a
// path. `monitor_bytes(..., exact)` may differ between the modes (the
// execution-equivalence claims keep nothing in the fast search, where they
// compare against a projection of the world, and the counterpart's whole world
// in exact mode); a fast-search violation that exact mode does not confirm is
// no violation.
//
// Every property must be symmetric in the robots and under automorphisms:
// renaming robots or mapping the instance onto itself never changes its verdict.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/checker/count.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/uint128.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::checker {

// Where a claim speaks: about trees only, or about every connected graph.
enum class Scope : std::uint8_t { trees, graphs };

// The verdict of one property on one instance (or on a set of instances).
enum class Verdict : std::uint8_t {
  holds,           // checked on every execution, never violated
  fails,           // a counterexample was found
  not_applicable,  // the claim says nothing about this instance (e.g. a tree claim on a cycle)
  unknown,         // the search stopped at a limit before deciding
};

// Returns "holds", "fails", "not applicable" or "unknown".
std::string_view verdict_name(Verdict verdict);

// Returns "trees" or "graphs".
std::string_view scope_name(Scope scope);

// A property's monitor bytes inside one search state.
struct Monitor {
  std::uint8_t* shared = nullptr;      // shared_monitor_bytes() bytes
  std::uint8_t* robot_base = nullptr;  // robot i's part: robot_base + i * robot_stride
  std::size_t robot_stride = 0;
  bool exact = false;                  // exact mode: the monitor is part of the state

  // Returns robot i's robot_monitor_bytes() bytes.
  std::uint8_t* robot(std::size_t i) const { return robot_base + i * robot_stride; }
};

// A read-only view of a property's monitor bytes.
struct ConstMonitor {
  const std::uint8_t* shared = nullptr;
  const std::uint8_t* robot_base = nullptr;
  std::size_t robot_stride = 0;
  bool exact = false;

  ConstMonitor() = default;
  ConstMonitor(const Monitor& m)
      : shared(m.shared), robot_base(m.robot_base), robot_stride(m.robot_stride), exact(m.exact) {}
  // Returns robot i's robot_monitor_bytes() bytes.
  const std::uint8_t* robot(std::size_t i) const { return robot_base + i * robot_stride; }
};

// What the search knows about all executions of one instance together.
struct InstanceSummary {
  Count executions = 0;                // distinct joint-move (or event) sequences to termination
  std::uint64_t states = 0;            // distinct states expanded
  std::uint32_t min_exploration_time = 0;
  std::uint32_t max_exploration_time = 0;
  // Untimed spaces: a reachable cycle on which every robot that is still live
  // acts (a fair run that never terminates).
  bool nonterminating = false;
  // Final states reached (0 in a space where every run cycles).
  std::uint64_t final_states = 0;
};

// How a property's monitor bytes are joined when histories merge.
enum class MonitorJoin : std::uint8_t {
  bitwise_or,  // each bit: "on some history"
  byte_max,    // each byte: the largest value over the histories (a saturating counter)
};

// A root-fixing automorphism of the instance combined with a renaming of the
// robots, as the checker applies it to a state: robot `robot_from[j]` of the
// old state becomes robot j, vertex v becomes vertex_to[v], port slot s
// becomes slot_to[s], edge id x becomes edge_to[x].
struct Symmetry {
  std::vector<std::uint8_t> robot_from;
  std::vector<Vertex> vertex_to;
  std::vector<std::uint32_t> slot_to;
  std::vector<EdgeId> edge_to;
  bool identity_graph = true;  // vertex_to, slot_to, edge_to are the identity
};

// What a claim says, by quantifier: of every execution (the default), or that
// some execution exists (erasure-nontermination: "erasure of finished marks can
// keep the algorithm from terminating"). For an existential claim "holds" on
// an instance means a witness was found, and a sweep confirms the claim where
// any instance holds, with the smallest witness.
enum class Quantifier : std::uint8_t { universal, existential };

// What a claim's event() reads and writes under async, so that the
// partial-order reduction (docs/checker.md, "Partial-order reduction") knows
// which orders of independent events it may leave out without changing the
// claim's verdict.
enum class EventFootprint : std::uint8_t {
  // Anything in the world: the reduction is off while the claim is checked.
  world,
  // The acting robot's own block of `before` and `after`, its own monitor
  // part, and shared monitor bits it only sets or only clears, never failing
  // on the shared part: the verdict is a function of each robot's own
  // sequence of events, which every reordering of independent events keeps.
  robot,
  // As `robot`, and also the device (port slots and every robot's entrance
  // there) at the vertex the event touches, for the vertices that
  // observes_device() names: there every arrival and every exploring choice
  // is kept in its order with the other robots' events. A vertex named in a
  // world must be named in every world before it (what a claim reads at v
  // may end, never begin), since the reduction asks once for what follows.
  device,
};

// One claim, as the checker sees it. Stateless and thread-safe: all state of a
// run lives in the monitor bytes, so one object serves every search at once.
class Property {
 public:
  virtual ~Property() = default;

  // Returns the claim id, e.g. "lemma1".
  virtual std::string_view id() const = 0;

  // Returns true iff the claim speaks about this instance (scope, robot count,
  // reading).
  virtual bool applies(const Model& model) const = 0;
  // Returns why the claim does not apply (for the report), when applies() is false.
  virtual std::string not_applicable_reason(const Model&) const { return "outside the claim's scope"; }

  virtual Quantifier quantifier() const { return Quantifier::universal; }

  // Returns true iff step() (synchronous) or event() (async) must be called
  // on every transition (costs time).
  virtual bool observes_steps() const { return false; }
  // Returns what event() reads and writes (see EventFootprint); the default,
  // `world`, is always safe.
  virtual EventFootprint event_footprint() const { return EventFootprint::world; }
  // For EventFootprint::device: returns true iff event() may read the device
  // at v in `world` or in any world after it.
  virtual bool observes_device(const Model&, const std::uint8_t* /*world*/, Vertex /*v*/) const { return true; }
  // Returns the number of shared monitor bytes for this instance.
  virtual std::size_t shared_monitor_bytes(const Model&) const { return 0; }
  // Returns the number of monitor bytes per robot for this instance.
  virtual std::size_t robot_monitor_bytes(const Model&) const { return 0; }
  // The same in exact mode (see above); by default as in the fast search.
  virtual std::size_t exact_shared_monitor_bytes(const Model& model) const { return shared_monitor_bytes(model); }
  virtual std::size_t exact_robot_monitor_bytes(const Model& model) const { return robot_monitor_bytes(model); }
  // Returns how monitors of merged histories are joined (fast search).
  virtual MonitorJoin join() const { return MonitorJoin::bitwise_or; }
  // Returns true iff the monitor must be part of the state even in the fast search.
  virtual bool exact_monitor() const { return false; }
  // Fills the monitor for the genesis world (the checker zeroes it first).
  virtual void start(const Model&, const std::uint8_t* /*genesis*/, Monitor) const {}
  // Writes into `out` the monitor `in` of a state mapped by `symmetry`'s graph
  // part (the robots are renamed by the checker). The default copies: right
  // for monitors that index neither vertices, slots nor edges.
  virtual void transform_monitor(const Model& model, const Symmetry& symmetry, ConstMonitor in, Monitor out) const;

  // Updates the monitor for one step and returns false iff the step violates
  // the claim. `before` and `after` are worlds of the model's layout;
  // joint_move[i] is the port robot i announced in this step (kCrashed: it
  // crashed before the step).
  virtual bool step(const Model&, const std::uint8_t* /*before*/, std::span<const Port> /*joint_move*/,
                    const std::uint8_t* /*after*/, Monitor) const {
    return true;
  }
  // The same for one event of an asynchronous run.
  virtual bool event(const Model&, const std::uint8_t* /*before*/, const Event&, const std::uint8_t* /*after*/,
                     Monitor) const {
    return true;
  }

  // Returns false iff the execution that ended in the final world `world`
  // (with its monitor) violates the claim.
  virtual bool at_end(const Model&, const std::uint8_t* /*world*/, ConstMonitor) const { return true; }

  // Returns false iff the claim fails over all executions together (for an
  // existential claim: iff no witness exists).
  virtual bool over_all_executions(const Model&, const InstanceSummary&) const { return true; }

  // Which execution the counterexample of an over_all_executions() failure
  // is: one with the largest exploration time (the default), the least, or
  // (untimed spaces) a lasso: a prefix and a loop that repeats forever. A
  // claim whose witness is a lasso decides from summary.nonterminating alone
  // (so a fair lasso found before a limit decides it).
  enum class Witness : std::uint8_t { largest_time, least_time, lasso, none };
  virtual Witness over_all_witness() const { return Witness::largest_time; }

  // Returns a sentence saying why the final world violates the claim
  // (called once per counterexample, after at_end returned false).
  virtual std::string explain_end(const Model&, const std::uint8_t* /*world*/, ConstMonitor) const {
    return "the execution violates the claim";
  }
  // Returns a sentence saying why the step violates the claim (after step() returned false;
  // `monitor` is the monitor before the step, as step() received it).
  virtual std::string explain_step(const Model&, const std::uint8_t* /*before*/,
                                   std::span<const Port> /*joint_move*/, const std::uint8_t* /*after*/,
                                   ConstMonitor) const {
    return "the step violates the claim";
  }
  // The same for an event.
  virtual std::string explain_event(const Model&, const std::uint8_t* /*before*/, const Event&,
                                    const std::uint8_t* /*after*/, ConstMonitor) const {
    return "the event violates the claim";
  }
  // Returns a sentence saying why the claim fails over all executions.
  virtual std::string explain_over_all(const Model&, const InstanceSummary&) const {
    return "the executions together violate the claim";
  }
};

}  // namespace mrdfs::checker
