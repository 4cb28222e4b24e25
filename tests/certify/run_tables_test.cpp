// certify/run_tables.hpp: the step and event tables and the summary of one
// run, as `mrdfs simulate` and `mrdfs replay` print them.
#include "mrdfs/certify/run_tables.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "mrdfs/certify/simulation.hpp"

namespace mrdfs {
namespace {

// The root 0 with two leaves 1 and 2.
Graph star() { return Graph::from_edges(3, {{0, 1}, {0, 2}}); }

TEST(RunTables, TheStepTableOfTwoRobotsOnAStar) {
  const Model model(star(), 2);
  std::ostringstream out;
  print_step_table_header(out, model);
  const RunRecord run = simulate_run(model, SimulationOptions{"first", 1, 0}, nullptr,
                                     [&](const StepRecord& record, const std::uint8_t* w) {
                                       print_step_table_row(out, model, record, w);
                                     });
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(out.str(),
            "    t  robot 0       robot 1       new finished marks\n"
            "    0  0>1 p0 e      0>2 p1 e      \n"
            "    1  1>0 p0 r      2>0 p0 r      \n"
            "    2  0 done        0 done        0:0-1 0:0-2\n");
}

TEST(RunTables, TheSummarySaysTheTimesTheMultiplicitiesAndTheBounds) {
  const Model model(star(), 2);
  const RunRecord run = simulate_run(model, SimulationOptions{"first", 1, 0}, nullptr);
  std::ostringstream out;
  print_summary(out, model, run.summary);
  EXPECT_EQ(out.str(),
            "instance: 3 vertices, e = 2 edges, radius r = 1, a tree; k = 2 robots; rules: Algorithm 1, canonical\n"
            "exploration time t_c = 2\n"
            "finishing times: r0=2 r1=2\n"
            "multiplicity (distinct robots per edge): 0-1:1 0-2:1\n"
            "lower bound max(2e/k, 2r) = 2\n"
            "single-robot DFS 2e = 4\n"
            "Theorem 2 min(2e, 2e/k + (2/k)C(k+r,k-1)) = 4\n"
            "Theorem 3 e + r = 3\n");
  const nlohmann::json j = nlohmann::json::parse(summary_json(model, run.summary, "first"));
  EXPECT_EQ(j["exploration_time"], 2);
  EXPECT_EQ(j["policy"], "first");
  EXPECT_EQ(j["bounds"]["theorem3"], 3);
  EXPECT_EQ(j["bounds"]["single_robot_dfs"], 4);
}

TEST(RunTables, AnIncompleteRunClaimsNoExplorationTime) {
  const Model model(star(), 1);
  RunSummary cut;
  cut.steps = 1;
  cut.finish_times = {0};
  cut.multiplicity = {1, 0};
  std::ostringstream out;
  print_summary(out, model, cut);
  EXPECT_EQ(out.str(),
            "instance: 3 vertices, e = 2 edges, radius r = 1, a tree; k = 1 robots; rules: Algorithm 1, canonical\n"
            "incomplete: stopped after 1 steps with robots still active\n");
  const nlohmann::json j = nlohmann::json::parse(summary_json(model, cut, "first"));
  EXPECT_FALSE(j["complete"]);
  EXPECT_TRUE(j["exploration_time"].is_null());
}

TEST(RunTables, EventRowsAndFaultRowsSayWhatHappened) {
  const Model model(star(), 2);
  const World genesis = model.genesis();
  std::ostringstream out;
  print_event_table_header(out);
  print_event_table_row(out, model, 1, Event{EventKind::choose, 1, 1, 0}, genesis.data(), genesis.data());
  print_event_table_row(out, model, 2, Event{EventKind::crash, 0, kNoPort, 0}, genesis.data(), genesis.data());
  print_event_table_row(out, model, 3, Event{EventKind::erase, 0, 0, 1}, genesis.data(), genesis.data());
  EXPECT_EQ(out.str(),
            " event  robot  kind    what\n"
            "     1      1  choose  at 0 takes port 1 (to 2)\n"
            "     2      0  crash   crashes at 0\n"
            "     3      -  erase   finished mark of port 0 at 1 erased\n");
  std::ostringstream faults;
  print_fault_row(faults, 4, Event{EventKind::crash, 1, kNoPort, 0});
  print_fault_row(faults, 5, Event{EventKind::erase, 0, 0, 1});
  EXPECT_EQ(faults.str(),
            "  (before t = 4: robot 1 crashes)\n"
            "  (before t = 5: the finished mark of port 0 at 1 is erased)\n");
}

TEST(RunTables, ACrashIsPrintedBeforeTheStepItPrecedes) {
  Rules rules;
  rules.crash = 1;
  const Model model(star(), 2, rules);
  std::ostringstream out;
  const RunRecord run = simulate_run(model, SimulationOptions{"random", 1, 0}, nullptr,
                                     [&](const StepRecord& record, const std::uint8_t* w) {
                                       print_step_with_faults(out, model, record, w);
                                     });
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(out.str(),
            "    0  0>2 p1 e      0>1 p0 e      \n"
            "    1  2>0 p0 r      1>0 p0 r      \n"
            "  (before t = 2: robot 0 crashes)\n"
            "    2  2 crashed     0>2 p1 e      0:0-1\n"
            "    3  2 crashed     2>0 p0 r      \n"
            "    4  2 crashed     0 done        0:0-2\n");
  const nlohmann::json j = nlohmann::json::parse(run_json(model, run));
  EXPECT_EQ(j["exploration_time"], 4);
  EXPECT_EQ(j["policy"], "random(seed=1)");
  EXPECT_EQ(j["finish_times"], (std::vector<int>{0, 4}));
}

TEST(RunTables, AnAsyncRunIsSummedUpByItsWork) {
  Rules rules;
  rules.async = true;
  const Model model(star(), 2, rules);
  const RunRecord run = simulate_run(model, SimulationOptions{"first", 1, 0}, nullptr);
  std::ostringstream out;
  print_run_summary(out, model, run, "first");
  EXPECT_EQ(out.str(),
            "async (first): every robot has terminated or crashed after 10 events; work (edge traversals) per "
            "robot: 4 0, total 4; 2e = 4\n");
  EXPECT_EQ(run_json(model, run),
            R"({"complete":true,"events":10,"multiplicity":[1,1],"reading":"async","status":["terminated",)"
            R"("terminated"],"total_work":4,"work":[4,0]})");
}

}  // namespace
}  // namespace mrdfs
