// The checks of live certification's order search against the enumeration
// of live_orders.hpp, shared by the default tier (live_orders_test.cpp) and
// the heavy one (live_orders_slow_test.cpp, label slow). On every instance of
// the specs with each k in range:
//  - optimal DPOR (orders all) plays exactly one run per equivalence class
//    (as many as the enumeration counts), abandons none, and reaches exactly
//    the final worlds of every order: wherever the classes number at most
//    `max_classes` (beyond, it cannot finish in a test's time: see
//    docs/performance.md, "Live async certification");
//  - the plain depth-first enumeration of orders (orders interleavings)
//    reaches the same final worlds, wherever it finishes within `plain_cap`
//    runs;
//  - for every seeded fault, DPOR departs iff some order departs (the
//    enumeration's verdict), within `fault_cap` runs: a fault that shows on
//    the instance must be found by then (with `missed_at_two`: or else, with
//    k = 3 where the classes are too many to explore, on the same instance
//    with k = 2; such faults are counted), and one that does not must never
//    be reported; the plain enumeration agrees wherever it finishes or
//    departs.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "live_orders.hpp"
#include "mrdfs/generators/instances.hpp"

namespace mrdfs::test {

struct OrderScope {
  std::vector<std::string> specs;
  std::size_t min_k = 1, max_k = 2;
  const char* variant = "async";
  std::uint64_t max_classes = 200'000;  // full DPOR runs only where the classes number at most this
  std::uint64_t plain_cap = 20'000;     // runs of the plain enumeration
  std::uint64_t fault_cap = 200'000;    // runs of DPOR per seeded fault
  bool faults = true;
  bool missed_at_two = false;           // a fault not found within fault_cap must depart with k = 2
};

struct OrderTally {
  std::size_t checks = 0, optimal = 0, compared_with_plain = 0, fault_checks = 0, faults_found = 0;
  std::size_t faults_found_at_two = 0;  // showing faults not found within fault_cap, found with k = 2
  std::uint64_t runs = 0, plain_runs = 0, fault_runs_dpor = 0, fault_runs_plain = 0;
};

inline LiveResult certify_with(const Model& model, Implementation& robots, OrderSearch orders,
                               std::uint64_t max_runs, std::set<World>* finals) {
  LiveOptions options;
  options.orders = orders;
  options.max_runs = max_runs;
  if (finals) options.final_world = [finals](std::span<const std::uint8_t> w) { finals->insert(World(w.begin(), w.end())); };
  return certify_live(model, "instance", robots, options);
}

inline OrderTally check_orders(const OrderScope& scope) {
  OrderTally tally;
  generators::InstanceSource source = generators::InstanceSource::parse(scope.specs);
  generators::Instance instance{"", 0, "", Graph::from_edges(1, {})};
  const Rules rules = *parse_variant(scope.variant);
  while (source.next(instance))
    for (std::size_t k = scope.min_k; k <= scope.max_k; ++k) {
      if (rules.crash >= k) continue;
      const Model model(instance.graph, k, rules);
      const std::string where = instance.name + " k=" + std::to_string(k) + " " + scope.variant;
      ++tally.checks;
      AsyncEnumeration enumeration(model, Fault::none);
      const Enumeration every = enumeration.run(true);
      EXPECT_FALSE(every.departs) << where;
      if (every.classes <= scope.max_classes) {
        TestRobots robots;
        std::set<World> finals;
        const LiveResult dpor = certify_with(model, robots, OrderSearch::all, every.classes + 1, &finals);
        EXPECT_TRUE(dpor.conforms) << where << ": " << (dpor.departure ? dpor.departure->message : dpor.failure);
        EXPECT_EQ(dpor.verdict(), LiveVerdict::conforms) << where;
        EXPECT_EQ(dpor.runs, every.classes) << where << ": not one run per equivalence class";
        EXPECT_EQ(dpor.blocked_runs, 0u) << where;
        EXPECT_TRUE(finals == every.finals) << where << ": " << finals.size() << " final worlds, the enumeration "
                                            << every.finals.size();
        ++tally.optimal;
        tally.runs += dpor.runs;
        std::set<World> plain_finals;
        const LiveResult plain =
            certify_with(model, robots, OrderSearch::interleavings, scope.plain_cap, &plain_finals);
        if (plain.exhaustive) {
          EXPECT_TRUE(plain_finals == every.finals) << where;
          EXPECT_GE(plain.runs, dpor.runs) << where;
          ++tally.compared_with_plain;
          tally.plain_runs += plain.runs;
        }
      }
      if (!scope.faults) continue;
      for (Fault fault : all_faults()) {
        if (fault == Fault::quits_on_crash && rules.crash == 0) continue;  // shows only under crash:f
        const std::string with = where + " fault " + fault_name(fault);
        AsyncEnumeration faulty(model, fault);
        const Enumeration truth = faulty.run(false);
        TestRobots robots(fault);
        const LiveResult dpor = certify_with(model, robots, OrderSearch::all, scope.fault_cap, nullptr);
        ++tally.fault_checks;
        EXPECT_TRUE(dpor.failure.empty()) << with << ": " << dpor.failure;
        EXPECT_FALSE(dpor.nondeterminism) << with;  // deterministic robots never contradict themselves
        if (truth.departs && !dpor.departure && scope.missed_at_two && k == 3 && rules.crash < 2) {
          TestRobots two(fault);
          const Model smaller(instance.graph, 2, rules);
          EXPECT_TRUE(certify_with(smaller, two, OrderSearch::all, 100'000'000, nullptr).departure)
              << with << ": not found in " << dpor.runs << " runs, nor with k = 2";
          ++tally.faults_found_at_two;
        } else if (truth.departs) {
          EXPECT_TRUE(dpor.departure) << with << ": a fault that shows is not found in " << dpor.runs << " runs";
        } else {
          EXPECT_FALSE(dpor.departure) << with << ": " << dpor.departure->message;
        }
        if (dpor.departure) {
          ++tally.faults_found;
          tally.fault_runs_dpor += dpor.runs;
        }
        const LiveResult plain = certify_with(model, robots, OrderSearch::interleavings, scope.plain_cap, nullptr);
        if (plain.exhaustive || plain.departure) {
          EXPECT_EQ(plain.departure.has_value(), truth.departs) << with;
          if (plain.departure) tally.fault_runs_plain += plain.runs;
        }
      }
    }
  return tally;
}

}  // namespace mrdfs::test
