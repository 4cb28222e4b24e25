// The sweep and its report: the same totals with one or two threads, shards
// that add up, limits that make the report incomplete, and the JSON fields
// docs/report-format.md promises.
#include <gtest/gtest.h>

#include <stdexcept>

#include <sstream>

#include "instances.hpp"
#include "mrdfs/checker/report.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/properties/registry.hpp"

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
  EXPECT_EQ(j["claims"][0]["verdict"], "not applicable");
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
  EXPECT_NE(table.str().find("lemma3-statement       | trees"), std::string::npos) << table.str();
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
  EXPECT_NE(xml.str().find("tests=\"" + std::to_string(properties::claims().size()) + "\" failures=\"1\""), std::string::npos)
      << xml.str();
  EXPECT_NE(xml.str().find("name=\"lemma3-statement\"><failure"), std::string::npos) << xml.str();
  nlohmann::json j = report_json(r, s.labels, {});
  EXPECT_TRUE(compare_rows(j, j).empty());
  nlohmann::json changed = j;
  changed["rows"][0]["executions"] = "12345";
  std::vector<std::string> differences = compare_rows(j, changed);
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_NE(differences[0].find("executions"), std::string::npos) << differences[0];
  changed["rows"].erase(0);
  EXPECT_EQ(compare_rows(j, changed).size(), 1u);
}

}  // namespace
}  // namespace mrdfs::checker
