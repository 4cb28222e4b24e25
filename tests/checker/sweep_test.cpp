// The sweep and its report: the same totals with one or two threads, shards
// that add up and merge into the whole, limits and signals that make the
// report incomplete, checkpoints from which a stopped sweep resumes to the
// report of an uninterrupted one, and the JSON fields docs/report-format.md
// promises.
#include <gtest/gtest.h>

#include <stdexcept>

#include <sstream>

#include <fmt/format.h>

#include "instances.hpp"
#include "mrdfs/checker/estimate.hpp"
#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/report/report_reader.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/properties/tightness.hpp"

namespace mrdfs::checker {
namespace {

std::vector<SweepInstance> instances() {
  std::vector<SweepInstance> out;
  for (std::size_t e = 1; e <= 5; ++e) {
    std::size_t index = 0;
    for (Graph& g : test::rooted_trees(e))
      out.push_back({"trees", e, "test-trees:e=" + std::to_string(e) + ",index=" + std::to_string(index++), g, {}});
  }
  for (std::size_t n = 2; n <= 4; ++n) {
    std::size_t index = 0;
    for (Graph& g : test::all_connected_graphs(n))
      out.push_back({"graphs", n, "test-graphs:n=" + std::to_string(n) + ",index=" + std::to_string(index++), g, {}});
  }
  return out;
}

InstanceFeed feed_of(const std::vector<SweepInstance>& all) {
  auto next = std::make_shared<std::size_t>(0);
  return [&all, next](SweepInstance& out) {
    if (*next == all.size()) return false;
    out = all[(*next)++];
    return true;
  };
}

struct AllClaims {
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const Property*> props = properties::properties_of(claims);
  std::vector<ClaimLabel> labels = properties::labels_of(claims);
};

// Returns the totals of the claim with this id.
const ClaimTotals& totals_of(const SweepReport& r, std::string_view id) {
  for (const ClaimTotals& t : r.claims)
    if (t.id == id) return t;
  throw std::logic_error("no claim " + std::string(id));
}

TEST(Sweep, SameReportWithOneOrTwoThreads) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions one;
  one.jobs = 1;
  SweepOptions two = one;
  two.jobs = 2;
  SweepReport a = sweep(feed_of(all), s.props, one);
  SweepReport b = sweep(feed_of(all), s.props, two);
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(a.instances, all.size());
  EXPECT_EQ(a.searches, 3 * all.size());
  nlohmann::json ja = report_json(a, s.labels, {"test"}), jb = report_json(b, s.labels, {"test"});
  EXPECT_EQ(ja["rows"], jb["rows"]);
  EXPECT_EQ(ja["claims"], jb["claims"]);
  EXPECT_EQ(to_string(a.executions), to_string(b.executions));
}

TEST(Sweep, ClaimsTotalsAndSmallestCounterexample) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions o;
  o.jobs = 2;
  SweepReport r = sweep(feed_of(all), s.props, o);
  for (std::size_t c = 0; c < r.claims.size(); ++c) {
    const ClaimTotals& t = r.claims[c];
    if (t.id == "lemma3-statement") {
      EXPECT_EQ(t.verdict(), Verdict::fails);
      ASSERT_TRUE(t.smallest);
      // The smallest: the first tree with two edges at the root, one robot.
      EXPECT_EQ(t.smallest->graph.edge_count(), 2u);
      EXPECT_EQ(t.smallest->robots, 1u);
      EXPECT_EQ(t.smallest->counterexample.time, 4u);
    } else if (t.id == "remark2") {
      // Remark 2's multiplicities (docs/claims.md): the root with a leaf and a
      // child with two leaves, k = 2, the second robot arriving at the first return.
      EXPECT_EQ(t.verdict(), Verdict::fails);
      ASSERT_TRUE(t.smallest);
      EXPECT_EQ(t.smallest->graph.edge_count(), 4u);
      EXPECT_EQ(t.smallest->robots, 2u);
      EXPECT_EQ(t.smallest->counterexample.time, 6u);
    } else if (t.id.ends_with("-scaled")) {
      EXPECT_EQ(t.verdict(), Verdict::not_applicable) << t.id;  // canonical: no durations:D
      EXPECT_FALSE(t.not_applicable_reason.empty()) << t.id;
    } else if (t.id == "crash-tolerance" || t.id == "erasure-nontermination") {
      EXPECT_EQ(t.verdict(), Verdict::not_applicable) << t.id;  // canonical: no crashes, no erasures
      EXPECT_FALSE(t.not_applicable_reason.empty()) << t.id;
    } else {
      EXPECT_EQ(t.verdict(), Verdict::holds) << t.id;
      EXPECT_FALSE(t.smallest) << t.id;
    }
    EXPECT_EQ(t.holds + t.fails + t.unknown, t.instances) << t.id;
  }
  // theorem3 applies to trees with k = 2 only: 1+2+4+9+20 trees, plus the 4+38
  // labelled graphs on <= 4 vertices that are trees (1 + 3 + 16).
  const ClaimTotals& theorem3 = totals_of(r, "theorem3");
  EXPECT_EQ(theorem3.instances, 36u + 1u + 3u + 16u);
  std::uint64_t violations = 0;
  for (const auto& [key, row] : r.rows) {
    auto it = row.violations.find("lemma3-statement");
    if (it != row.violations.end()) violations += it->second;
  }
  EXPECT_EQ(violations, totals_of(r, "lemma3-statement").fails);
}

TEST(Sweep, ShardsAddUp) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions o;
  o.jobs = 2;
  SweepReport whole = sweep(feed_of(all), s.props, o);
  Count executions = 0;
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    SweepOptions shard = o;
    shard.shard_index = i;
    shard.shard_count = 3;
    SweepReport part = sweep(feed_of(all), s.props, shard);
    executions += part.executions;
    count += part.instances;
  }
  EXPECT_EQ(count, whole.instances);
  EXPECT_EQ(to_string(executions), to_string(whole.executions));
}

TEST(Sweep, LimitsMakeTheReportIncomplete) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions tiny;
  tiny.max_states = 2;
  SweepReport r = sweep(feed_of(all), s.props, tiny);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.stopped_by.find("max-states"), std::string::npos);
  SweepOptions late;
  late.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  SweepReport none = sweep(feed_of(all), s.props, late);
  EXPECT_FALSE(none.complete);
  EXPECT_EQ(none.stopped_by, "time-limit");
  EXPECT_EQ(none.instances, 0u);
  nlohmann::json j = report_json(none, s.labels, {});
  EXPECT_EQ(j["complete"], false);
  // Nothing reached: no claim is known not to apply either.
  EXPECT_FALSE(none.all_instances_reached);
  EXPECT_EQ(j["all_instances_reached"], false);
  EXPECT_EQ(j["claims"][0]["verdict"], "unknown");
  EXPECT_EQ(j["claims"][0]["verdict_on_reached"], "not applicable");
  // A state limit reaches every instance: its searches are the unknowns.
  EXPECT_TRUE(r.all_instances_reached);
  EXPECT_EQ(claim_verdict(r, totals_of(r, "lemma1")), Verdict::unknown);
  EXPECT_GT(totals_of(r, "lemma1").unknown, 0u);
}

// A sweep stopped after some instances (issue 20, defect 5): a claim that
// held on every instance reached is unknown in the table, the JSON and the
// JUnit file, never "holds"; a counterexample found stands.
TEST(Sweep, AClaimHoldingOnTheInstancesReachedOfAStoppedSweepIsUnknown) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  std::atomic<bool> stop{false};
  SweepOptions o;
  o.stop = &stop;
  o.progress = [&](const SweepProgress& p) {
    if (p.instances >= 20) stop = true;  // among the trees: graphs are never reached
  };
  SweepReport r = sweep(feed_of(all), s.props, o);
  ASSERT_FALSE(r.all_instances_reached);
  EXPECT_LT(r.instances, all.size());
  r.sweep_instances = all.size();
  const ClaimTotals& theorem1 = totals_of(r, "theorem1");
  ASSERT_EQ(theorem1.verdict(), Verdict::holds);  // on what was searched
  EXPECT_EQ(theorem1.unknown, 0u);
  EXPECT_EQ(claim_verdict(r, theorem1), Verdict::unknown);
  EXPECT_EQ(claim_verdict_text(r, theorem1), fmt::format("unknown (holds on {} of {} instances)", r.instances, all.size()));
  const ClaimTotals& lemma3 = totals_of(r, "lemma3-statement");
  EXPECT_EQ(claim_verdict(r, lemma3), Verdict::fails);  // its counterexample is on a tree of 2 edges
  // A claim that applied to nothing reached is unknown too: the rest might be its.
  const ClaimTotals& crashes = totals_of(r, "crash-tolerance");
  ASSERT_EQ(crashes.verdict(), Verdict::not_applicable);
  EXPECT_EQ(claim_verdict(r, crashes), Verdict::unknown);

  std::ostringstream table;
  print_claims_table(table, r, s.labels);
  EXPECT_NE(table.str().find("| unknown (holds on "), std::string::npos) << table.str();
  EXPECT_EQ(table.str().find("| holds "), std::string::npos) << table.str();

  const nlohmann::json j = report_json(r, s.labels, {"test"});
  EXPECT_EQ(j["all_instances_reached"], false);
  EXPECT_EQ(j["sweep_instances"], all.size());
  for (const nlohmann::json& c : j["claims"]) {
    EXPECT_NE(c["verdict"], "holds") << c["id"];
    if (c["id"] == "theorem1") {
      EXPECT_EQ(c["verdict_on_reached"], "holds");
    }
  }
  // Read back, the same verdicts.
  const ReadReport read = read_report(j, "stopped");
  EXPECT_FALSE(read.report.all_instances_reached);
  EXPECT_EQ(read.report.sweep_instances, all.size());
  EXPECT_EQ(report_json(read.report, read.labels(), read.specs), j);

  std::ostringstream junit;
  write_junit(junit, r, s.labels);
  const std::string xml = junit.str();
  const std::size_t at = xml.find("name=\"theorem1\">");
  ASSERT_NE(at, std::string::npos) << xml;
  const std::string expected = fmt::format(
      "name=\"theorem1\"><skipped message=\"incomplete (stopped by interrupted): holds on {} of {} instances, the "
      "rest not searched\"/>",
      r.instances, all.size());
  EXPECT_EQ(xml.substr(at, expected.size()), expected);
  EXPECT_EQ(xml.find("\"></testcase>"), std::string::npos) << xml;  // no claim passes
}

TEST(Sweep, ASweepStoppedAfterItsLastInstanceReachedThemAll) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  std::atomic<bool> stop{false};
  SweepOptions o;
  o.stop = &stop;
  o.progress = [&](const SweepProgress& p) {
    if (p.instances == all.size()) stop = true;
  };
  const SweepReport r = sweep(feed_of(all), s.props, o);
  EXPECT_TRUE(r.all_instances_reached);
  EXPECT_EQ(claim_verdict(r, totals_of(r, "theorem1")), Verdict::holds);
}

TEST(Sweep, JsonRowsAndTable) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepReport r = sweep(feed_of(all), s.props, SweepOptions{});
  nlohmann::json j = report_json(r, s.labels, {"test"});
  EXPECT_EQ(j["version"], kReportVersion);
  ASSERT_TRUE(j["rows"].is_array());
  const nlohmann::json& first = j["rows"][0];
  for (const char* key : {"family", "size", "robots", "variant", "instances", "executions", "states", "sum_min_time",
                          "sum_max_time", "violations"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_TRUE(first["executions"].is_string());
  // The row of graphs on 2 vertices with one robot: the single edge, t_c = 2.
  bool found = false;
  for (const nlohmann::json& row : j["rows"])
    if (row["family"] == "graphs" && row["size"] == 2 && row["robots"] == 1) {
      found = true;
      EXPECT_EQ(row["instances"], 1);
      EXPECT_EQ(row["executions"], "1");
      EXPECT_EQ(row["sum_min_time"], 2);
      EXPECT_EQ(row["variant"], "canonical");
    }
  EXPECT_TRUE(found);
  std::ostringstream table;
  print_claims_table(table, r, s.labels);
  EXPECT_NE(table.str().find("claim"), std::string::npos);
  EXPECT_NE(table.str().find("lemma3-statement            | trees"), std::string::npos) << table.str();
}

TEST(Sweep, CounterexampleRecordsItsGraph) {
  // The smallest counterexample of lemma3-statement is on the star 0-1, 0-2
  // (docs/findings.md); the report holds the graph as a trace header does.
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepReport r = sweep(feed_of(all), s.props, SweepOptions{});
  nlohmann::json j = report_json(r, s.labels, {});
  bool found = false;
  for (const nlohmann::json& c : j["claims"]) {
    if (c["smallest_counterexample"].is_null()) continue;
    found = true;
    const nlohmann::json& cx = c["smallest_counterexample"];
    ASSERT_TRUE(cx.contains("graph")) << c["id"];
    for (const ClaimTotals& t : r.claims)
      if (t.id == c["id"]) {
        const Graph& g = t.smallest->graph;
        EXPECT_EQ(cx["graph"]["vertices"], g.vertex_count());
        EXPECT_EQ(cx["graph"]["root"], g.root());
        ASSERT_EQ(cx["graph"]["edges"].size(), g.edge_count());
        for (EdgeId e = 0; e < g.edge_count(); ++e)
          EXPECT_EQ(cx["graph"]["edges"][e], (nlohmann::json{g.edge(e).u, g.edge(e).v}));
      }
  }
  EXPECT_TRUE(found);
}

TEST(Sweep, JunitAndBaseline) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepReport r = sweep(feed_of(all), s.props, SweepOptions{});
  std::ostringstream xml;
  write_junit(xml, r, s.labels);
  EXPECT_NE(xml.str().find("tests=\"" + std::to_string(properties::claims().size()) + "\" failures=\"2\""), std::string::npos)
      << xml.str();
  EXPECT_NE(xml.str().find("name=\"lemma3-statement\"><failure"), std::string::npos) << xml.str();
  EXPECT_NE(xml.str().find("name=\"remark2\"><failure"), std::string::npos) << xml.str();
  EXPECT_TRUE(compare_rows(r.rows, r.rows).empty());
  std::map<RowKey, Row> changed = r.rows;
  changed.begin()->second.executions = 12345;
  std::vector<std::string> differences = compare_rows(r.rows, changed);
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_NE(differences[0].find("executions \"1\" -> \"12345\""), std::string::npos) << differences[0];
  changed.erase(changed.begin());
  differences = compare_rows(r.rows, changed);
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_NE(differences[0].find("in the baseline only"), std::string::npos) << differences[0];
}

// Returns the report as JSON without what may differ between equal sweeps:
// the time taken, the threads and processes, the shard.
nlohmann::json without_timings(const SweepReport& r, const std::vector<ClaimLabel>& labels) {
  nlohmann::json j = report_json(r, labels, {"test"});
  for (const char* key : {"seconds", "jobs", "ranks", "shard"}) j.erase(key);
  return j;
}

TEST(Sweep, MergedShardsEqualTheWholeSweep) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions o;
  o.jobs = 2;
  o.tightness = properties::tightness_measures();
  const nlohmann::json whole = without_timings(sweep(feed_of(all), s.props, o), s.labels);
  SweepReport merged;
  for (std::size_t i = 0; i < 3; ++i) {
    SweepOptions shard = o;
    shard.shard_index = i;
    shard.shard_count = 3;
    // Each shard's report goes through its JSON, as `mrdfs merge` reads it.
    SweepReport part = read_report(report_json(sweep(feed_of(all), s.props, shard), s.labels, {"test"}), "shard").report;
    if (i == 0)
      merged = part;
    else
      merge_reports(merged, part);
  }
  EXPECT_EQ(without_timings(merged, s.labels), whole);
  EXPECT_TRUE(whole.contains("tightness"));
}

TEST(Sweep, AStopFlagInterruptsTheSweep) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  std::atomic<bool> stop{true};
  SweepOptions o;
  o.stop = &stop;
  SweepReport r = sweep(feed_of(all), s.props, o);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.stopped_by, "interrupted");
  EXPECT_EQ(r.instances, 0u);
  // A search sees it too.
  Model model(test::rooted_trees(4).back(), 3);
  SearchOptions search_options;
  search_options.limits.stop = &stop;
  SearchResult result = search(model, s.props, search_options);
  EXPECT_FALSE(result.complete);
  EXPECT_EQ(result.stopped_by, "interrupted");
}

TEST(Sweep, LimitsAreNamedInOneOrder) {
  SweepReport r;
  mark_incomplete(r, "time-limit");
  mark_incomplete(r, "max-states");
  mark_incomplete(r, "time-limit");
  EXPECT_EQ(r.stopped_by, "max-states,time-limit");
  mark_incomplete(r, "interrupted,max-states");
  EXPECT_EQ(r.stopped_by, "interrupted,max-states,time-limit");
  EXPECT_FALSE(repeatable(r));
  SweepReport states;
  mark_incomplete(states, "max-states");
  EXPECT_TRUE(repeatable(states));
  // A search's reason with details is recorded by its name, which reads back
  // (a report with the details could not be merged, resumed or sent by a rank).
  EXPECT_EQ(limit_name("model-limit: departure counter of port 2 at vertex 0 would exceed 255"), "model-limit");
  EXPECT_EQ(limit_name("max-states"), "max-states");
  mark_incomplete(states, limit_name("model-limit: departure counter of port 2 at vertex 0 would exceed 255"));
  EXPECT_EQ(states.stopped_by, "max-states,model-limit");
  AllClaims s;
  SweepReport limited = empty_report(s.props, SweepOptions{});
  mark_incomplete(limited, limit_name("model-limit: departure counter of port 2 at vertex 0 would exceed 255"));
  EXPECT_EQ(read_report(report_json(limited, s.labels, {}), "r.json").report.stopped_by, "model-limit");
}

// Stops a sweep after `after` instances (from the progress callback, as a
// signal would), keeping its last checkpoint; resumes from that checkpoint,
// read back from its JSON; and returns both reports.
std::pair<SweepReport, SweepReport> stop_and_resume(const std::vector<SweepInstance>& all, const AllClaims& s,
                                                    SweepOptions o, std::uint64_t after) {
  std::atomic<bool> stop{false};
  std::optional<nlohmann::json> last;
  o.stop = &stop;
  o.checkpoint_interval = std::chrono::duration<double>(0);
  o.checkpoint = [&](const SweepCheckpoint& c) { last = checkpoint_json(c, s.labels, {"test"}); };
  o.progress = [&](const SweepProgress& p) {
    if (p.instances >= after) stop = true;
  };
  SweepReport stopped = sweep(feed_of(all), s.props, o);
  EXPECT_TRUE(last.has_value());
  ReadReport read = read_report(*last, "checkpoint");
  SweepCheckpoint checkpoint = read_checkpoint(read, "checkpoint");
  EXPECT_GE(checkpoint.done.size(), after);
  EXPECT_LT(checkpoint.done.size(), all.size());
  SweepOptions again = o;
  again.stop = nullptr;
  again.progress = {};
  again.checkpoint = {};
  again.resume = &checkpoint;
  return {stopped, sweep(feed_of(all), s.props, again)};
}

TEST(Sweep, AResumedSweepEndsWithTheReportOfAnUninterruptedOne) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  for (std::size_t jobs : {1, 2}) {
    SweepOptions o;
    o.jobs = jobs;
    o.tightness = properties::tightness_measures();
    const nlohmann::json whole = without_timings(sweep(feed_of(all), s.props, o), s.labels);
    for (std::uint64_t after : {1, 40, 70}) {
      auto [stopped, resumed] = stop_and_resume(all, s, o, after);
      EXPECT_FALSE(stopped.complete);
      EXPECT_EQ(stopped.stopped_by, "interrupted");
      EXPECT_TRUE(resumed.complete) << resumed.stopped_by;
      EXPECT_EQ(without_timings(resumed, s.labels), whole) << "jobs " << jobs << ", stopped after " << after;
    }
  }
}

TEST(Sweep, AShardResumesToo) {
  AllClaims s;
  std::vector<SweepInstance> all = instances();
  SweepOptions o;
  o.jobs = 2;
  o.shard_index = 1;
  o.shard_count = 2;
  const nlohmann::json whole = without_timings(sweep(feed_of(all), s.props, o), s.labels);
  auto [stopped, resumed] = stop_and_resume(all, s, o, 20);
  EXPECT_EQ(without_timings(resumed, s.labels), whole);
}

// The time left of a sweep is a lower bound by states (estimate.hpp), or
// unknown, never a guess by instances.
TEST(SweepEstimate, BoundsTheStatesLeftFromWhatWasMeasured) {
  SweepEstimate e({{"trees", 1, 1}, {"trees", 2, 2}, {"trees", 3, 4}, {"graphs", 3, 2}});
  EXPECT_EQ(e.left().unknown, "trees of size 1: nothing of its family measured yet");
  EXPECT_EQ(e.eta_text(100), "ETA unknown (trees of size 1: nothing of its family measured yet)");
  e.add("trees", 1, 1, 10);
  e.add("trees", 2, 1, 30);
  // trees of size 2: one left at its own mean 30 (a); size 3: four left at
  // the mean of size 2 (b); graphs: no measure, so no bound.
  EXPECT_DOUBLE_EQ(e.left().states, 30 + 4 * 30);
  EXPECT_EQ(e.left().unknown, "graphs of size 3: nothing of its family measured yet");
  EXPECT_EQ(e.eta_text(1), "ETA > 2:30 + unknown (graphs of size 3: nothing of its family measured yet)");
  e.add("graphs", 3, 1, 5);
  EXPECT_DOUBLE_EQ(e.left().states, 30 + 4 * 30 + 5);
  EXPECT_EQ(e.left().unknown, "");
  EXPECT_EQ(e.eta_text(1), "ETA > 2:35");
  EXPECT_EQ(e.eta_text(0), "ETA unknown (nothing measured takes time yet)");
  e.add("trees", 3, 2, 1000);  // size 3 begun: its own mean now, 500
  EXPECT_DOUBLE_EQ(e.left().states, 30 + 2 * 500 + 5);
  e.add("trees", 2, 1, 30);
  e.add("trees", 3, 2, 2000);
  e.add("graphs", 3, 1, 7);
  EXPECT_FALSE(e.left().anything);
  EXPECT_EQ(e.eta_text(1), "");  // nothing left
  EXPECT_EQ(e.eta_text(0), "");
}

TEST(SweepEstimate, ClassesOfOneFamilyAndSizeAddUp) {
  // Two specs of the same trees: one class of 3 + 1.
  SweepEstimate e({{"trees", 2, 3}, {"path", 4, 1}, {"trees", 2, 1}});
  e.add("trees", 2, 2, 40);
  e.add("path", 4, 1, 9);
  EXPECT_DOUBLE_EQ(e.left().states, 2 * 20);
  EXPECT_EQ(e.eta_text(10), "ETA > 0:04");
  EXPECT_EQ(duration_text(3723), "1:02:03");
  EXPECT_EQ(duration_text(1e300), "a very long time");
}

}  // namespace
}  // namespace mrdfs::checker
