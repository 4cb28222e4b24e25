// The one interface through which a claim of the paper reaches the checker.
//
// The checker knows no claim by name. A property is evaluated at up to three
// moments of the exhaustive search:
//  - per step, given the world before the step, the joint move announced in it
//    and the world after it (e.g. Lemma 1: no robot uses a directed edge twice);
//  - at the end of each execution, given the final world (e.g. Theorem 1:
//    t_c <= 2e);
//  - once per instance, given what holds over all executions together (e.g.
//    "every announcement order and tie gives the same exploration time").
// A per-step property may keep a small monitor: bytes that the checker appends
// to the world, hashes and merges with it, so two histories reaching the same
// world are told apart only where the monitor differs. A monitor has a shared
// part and a part per robot; the per-robot part is permuted together with the
// robot's block of the world when the checker merges states that differ only
// by a renaming of the robots (robot symmetry). Every property must therefore
// be symmetric in the robots: renaming robots never changes its verdict.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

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

  // Returns robot i's robot_monitor_bytes() bytes.
  std::uint8_t* robot(std::size_t i) const { return robot_base + i * robot_stride; }
};

// A read-only view of a property's monitor bytes.
struct ConstMonitor {
  const std::uint8_t* shared = nullptr;
  const std::uint8_t* robot_base = nullptr;
  std::size_t robot_stride = 0;

  ConstMonitor() = default;
  ConstMonitor(const Monitor& m) : shared(m.shared), robot_base(m.robot_base), robot_stride(m.robot_stride) {}
  // Returns robot i's robot_monitor_bytes() bytes.
  const std::uint8_t* robot(std::size_t i) const { return robot_base + i * robot_stride; }
};

// What the search knows about all executions of one instance together.
struct InstanceSummary {
  Uint128 executions = 0;              // distinct joint-move sequences to termination
  std::uint64_t states = 0;            // distinct states expanded
  std::uint32_t min_exploration_time = 0;
  std::uint32_t max_exploration_time = 0;
};

// One claim, as the checker sees it. Stateless and thread-safe: all state of a
// run lives in the monitor bytes, so one object serves every search at once.
class Property {
 public:
  virtual ~Property() = default;

  // Returns the claim id, e.g. "lemma1".
  virtual std::string_view id() const = 0;

  // Returns true iff the claim speaks about this instance (scope, robot count).
  virtual bool applies(const Model& model) const = 0;

  // Returns true iff step() must be called on every step (costs time).
  virtual bool observes_steps() const { return false; }
  // Returns the number of shared monitor bytes for this instance.
  virtual std::size_t shared_monitor_bytes(const Model&) const { return 0; }
  // Returns the number of monitor bytes per robot for this instance.
  virtual std::size_t robot_monitor_bytes(const Model&) const { return 0; }
  // Fills the monitor for the genesis world (the checker zeroes it first).
  virtual void start(const Model&, const std::uint8_t* /*genesis*/, Monitor) const {}

  // Updates the monitor for one step and returns false iff the step violates
  // the claim. `before` and `after` are worlds of the model's layout;
  // joint_move[i] is the port robot i announced in this step.
  virtual bool step(const Model&, const std::uint8_t* /*before*/, std::span<const Port> /*joint_move*/,
                    const std::uint8_t* /*after*/, Monitor) const {
    return true;
  }

  // Returns false iff the execution that ended in the final world `world`
  // (with its monitor) violates the claim.
  virtual bool at_end(const Model&, const std::uint8_t* /*world*/, ConstMonitor) const { return true; }

  // Returns false iff the claim fails over all executions together.
  virtual bool over_all_executions(const Model&, const InstanceSummary&) const { return true; }

  // Which execution the counterexample of an over_all_executions() failure
  // is: one with the largest exploration time (the default) or the least.
  enum class Witness : std::uint8_t { largest_time, least_time };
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
  // Returns a sentence saying why the claim fails over all executions.
  virtual std::string explain_over_all(const Model&, const InstanceSummary&) const {
    return "the executions together violate the claim";
  }
};

}  // namespace mrdfs::checker
