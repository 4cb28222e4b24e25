// Exhaustive search of one instance: every execution of MR-DFS from genesis.
//
// The executions form a DAG over worlds (a world holds the time, which grows
// by one per step). The search walks it breadth first, one time layer at a
// time, merging equal states of a layer in a hash set (a state is the world's
// bytes plus the properties' monitor bytes, kept in one arena). Instead of
// memoizing per-state summaries backwards, it pushes them forwards: each state
// carries the number of distinct joint-move sequences from genesis to it, so
// each state is expanded exactly once, and the number of executions is the sum
// of that number over the final states (SEMANTICS.md: an execution is a
// distinct sequence of joint moves to termination). Layers by time make the
// first violation found one of a shortest execution prefix reaching it; every
// state keeps a parent pointer, so the counterexample path is read back.
//
// Reductions, each switchable:
//  - robot-symmetry: robots are interchangeable. A state is replaced by its
//    canonical representative, the robot blocks (world block plus the robot's
//    monitor bytes) sorted by memcmp. The successor relation commutes with
//    renaming robots, so every member of a class has the same number of
//    successors into each class; the number of concrete sequences into a class
//    is then the sum, over the successors of the representative, of the number
//    into its class. The counts stay exact (tests/checker/symmetry_test.cpp).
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

  friend bool operator==(const Reductions&, const Reductions&) = default;
  // Returns "robot-symmetry" or "none" (a comma-separated list in general).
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
  // Stops the search once true (SIGINT, SIGTERM): stopped_by "interrupted".
  const std::atomic<bool>* stop = nullptr;
};

struct SearchOptions {
  Reductions reductions;
  SearchLimits limits;
  Enumeration enumeration = Enumeration::fast;
  // Read back the joint moves of one execution with the largest exploration
  // time into SearchResult::largest_execution (for the tightness table).
  bool record_largest = false;
};

// A sequence of joint moves from genesis: moves[t][i] is the port robot i
// announced at time t (kNoPort: terminated or none). Replaying it step by step
// with the enumerator reaches the violation.
struct Counterexample {
  std::vector<std::vector<Port>> joint_moves;
  std::uint32_t time = 0;       // the time of the violating world
  std::string explanation;      // a sentence from the property
};

struct PropertyResult {
  Verdict verdict = Verdict::unknown;
  std::optional<Counterexample> counterexample;  // set iff verdict == fails
};

struct SearchResult {
  bool complete = false;        // false: a limit stopped the search
  std::string stopped_by;       // "max-states" or "time-limit" when incomplete
  InstanceSummary summary;      // executions, states, min/max exploration time
  std::vector<PropertyResult> properties;  // in the order given
  Reductions reductions;
  // With record_largest and a complete search: the joint moves of an
  // execution whose exploration time is summary.max_exploration_time.
  std::vector<std::vector<Port>> largest_execution;
};

// Explores every execution of `model` from genesis and evaluates each
// property on it. Requires properties to outlive the call. Never throws for a
// limit: an incomplete result has complete = false and undecided verdicts
// `unknown` (a violation found before the limit is still `fails`).
SearchResult search(const Model& model, std::span<const Property* const> properties,
                    const SearchOptions& options = {});

}  // namespace mrdfs::checker
