// The report reader: a report (or checkpoint) read back is the report that
// was written, and a report that is wrong anywhere is refused with the file,
// the JSON path and what was expected there.
#include <gtest/gtest.h>

#include <sstream>

#include "../checker/instances.hpp"
#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/report/report_reader.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/properties/tightness.hpp"

namespace mrdfs::checker {
namespace {

using nlohmann::json;

struct Swept {
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const Property*> props = properties::properties_of(claims);
  std::vector<ClaimLabel> labels = properties::labels_of(claims);
  SweepReport report;
  json j;

  Swept() {
    std::vector<SweepInstance> all;
    for (std::size_t e = 1; e <= 3; ++e) {
      std::size_t index = 0;
      for (Graph& g : test::rooted_trees(e))
        all.push_back({"trees", e, "trees:e=" + std::to_string(e) + ",index=" + std::to_string(index++), g, {}});
    }
    std::size_t index = 0;
    for (Graph& g : test::all_connected_graphs(4))
      all.push_back({"graphs", 4, "graphs:n=4,index=" + std::to_string(index++), g, {}});
    auto next = std::make_shared<std::size_t>(0);
    InstanceFeed feed = [all, next](SweepInstance& out) {
      if (*next == all.size()) return false;
      out = all[(*next)++];
      return true;
    };
    SweepOptions options;
    options.robots = {1, 2};
    options.jobs = 2;
    options.tightness = properties::tightness_measures();
    report = sweep(feed, props, options);
    j = report_json(report, labels, {"test"});
  }
};

const Swept& swept() {
  static const Swept s;
  return s;
}

// Returns the message of the InputError that reading `j` throws ("" if none).
std::string refusal(const json& j, ReportParts parts = ReportParts::all) {
  try {
    read_report(j, "r.json", parts);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Expects reading `j` to be refused with a message containing `text`.
void expect(const json& j, const std::string& text) {
  const std::string message = refusal(j);
  EXPECT_NE(message.find(text), std::string::npos) << message;
}

// Returns the index in /claims of the first claim with a counterexample.
std::size_t failing_claim(const json& j) {
  for (std::size_t c = 0; c < j["claims"].size(); ++c)
    if (!j["claims"][c]["smallest_counterexample"].is_null()) return c;
  throw std::logic_error("no claim fails");
}

TEST(ReportReader, AReportReadBackIsWrittenAgainUnchanged) {
  const Swept& s = swept();
  ASSERT_TRUE(s.j.contains("tightness"));
  ReadReport r = read_report(s.j, "r.json");
  EXPECT_EQ(report_json(r.report, r.labels(), r.specs), s.j);
  EXPECT_FALSE(r.done);
  // The counterexample's graph and place in the feed survive too.
  const std::size_t c = failing_claim(s.j);
  ASSERT_TRUE(r.report.claims[c].smallest);
  EXPECT_EQ(r.report.claims[c].smallest->graph.edge_count(), s.report.claims[c].smallest->graph.edge_count());
  EXPECT_EQ(r.report.claims[c].smallest->position, s.report.claims[c].smallest->position);
  // From text and from a stream alike.
  std::istringstream in(s.j.dump(2));
  EXPECT_EQ(report_json(read_report(in, "r.json").report, r.labels(), r.specs), s.j);
}

TEST(ReportReader, ACheckpointReadBackKeepsItsInstances) {
  const Swept& s = swept();
  SweepCheckpoint c{s.report, {}};
  c.done.insert_range(0, s.report.instances);
  const json j = checkpoint_json(c, s.labels, {"test"});
  ReadReport r = read_report_text(j.dump(), "c.json");
  SweepCheckpoint back = read_checkpoint(r, "c.json");
  EXPECT_EQ(back.done.size(), s.report.instances);
  EXPECT_EQ(checkpoint_json(back, r.labels(), r.specs), j);
  // A report is not a checkpoint.
  EXPECT_THROW(read_checkpoint(read_report(s.j, "r.json"), "r.json"), InputError);
  // The ranges must hold as many instances as the report.
  json fewer = j;
  fewer["checkpoint"]["done"] = json::array({json::array({0, 1})});
  EXPECT_NE(refusal(fewer).find("r.json: at /checkpoint/done: the ranges hold 1 instances"), std::string::npos)
      << refusal(fewer);
  json overlapping = j;
  overlapping["checkpoint"]["done"] = json::array({json::array({0, 3}), json::array({2, 5})});
  EXPECT_NE(refusal(overlapping).find("at /checkpoint/done/1: expected ranges [begin, end)"), std::string::npos)
      << refusal(overlapping);
}

TEST(ReportReader, BadJsonAndMissingKeysAreNamed) {
  const Swept& s = swept();
  try {
    read_report_text("{\"version\": 1,", "broken.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not JSON"), std::string::npos) << e.what();
  }
  EXPECT_NE(refusal(json::array()).find("r.json: at /: expected a report of mrdfs verify --json (a JSON object), got "
                                        "array"),
            std::string::npos)
      << refusal(json::array());
  json j = s.j;
  j.erase("version");
  EXPECT_NE(refusal(j).find("r.json: at /version: missing (expected a non-negative integer)"), std::string::npos)
      << refusal(j);
  j = s.j;
  j["version"] = 7;
  EXPECT_NE(refusal(j).find("report version 7 is not supported"), std::string::npos) << refusal(j);
  j = s.j;
  j["rows"][2].erase("sum_max_time");
  EXPECT_NE(refusal(j).find("at /rows/2/sum_max_time: missing"), std::string::npos) << refusal(j);
}

// Issue 20, defect 9: JSON nested 100,000 deep is refused with a message of
// its first characters, not written out whole (which recursed as deep and
// overflowed the stack).
TEST(ReportReader, DeeplyNestedJsonIsRefusedWithAShortMessage) {
  const std::size_t depth = 100000;
  const std::string nested = std::string(depth, '[') + std::string(depth, ']');
  for (const std::string& text : {nested, "{\"version\": " + nested + "}", "{\"version\": 1, \"mode\": " + nested + "}"}) {
    try {
      read_report_text(text, "deep.json");
      FAIL() << "no error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_LT(message.size(), 200u) << message.substr(0, 300);
      EXPECT_NE(message.find("deep.json: at /"), std::string::npos) << message.substr(0, 300);
      EXPECT_NE(message.find("array [[[[[[[["), std::string::npos) << message.substr(0, 300);
    }
  }
}

// A report of a sweep cut short (all_instances_reached false) must say
// "unknown" where its searches say "holds", and keep what they say.
TEST(ReportReader, AStoppedSweepsVerdictsMustFollowFromIt) {
  const Swept& s = swept();
  SweepReport cut = s.report;
  cut.all_instances_reached = false;
  mark_incomplete(cut, "time-limit");
  cut.sweep_instances = cut.instances + 5;
  const json j = report_json(cut, s.labels, {"test"});
  EXPECT_EQ(refusal(j), "");
  json k = j;
  for (json& c : k["claims"])
    if (c.contains("verdict_on_reached")) {
      c["verdict"] = c["verdict_on_reached"];
      c.erase("verdict_on_reached");
      break;
    }
  expect(k, "does not follow from holds");
  expect(k, "on a sweep that did not reach every instance");
  k = j;
  for (json& c : k["claims"])
    if (c.contains("verdict_on_reached")) {
      c.erase("verdict_on_reached");
      break;
    }
  expect(k, "verdict_on_reached: missing");
  k = j;
  k["all_instances_reached"] = true;
  expect(k, "at /all_instances_reached: expected false");
  k = j;
  k["sweep_instances"] = 1;
  expect(k, "at /sweep_instances: 1 is fewer than the");
  k = s.j;
  k["sweep_instances"] = 100;
  expect(k, "at /sweep_instances: only a report with");
  k = s.j;
  k["claims"][0]["verdict_on_reached"] = "holds";
  expect(k, "/verdict_on_reached: expected only where it differs");
}

TEST(ReportReader, ValuesOfTheWrongTypeOrRangeAreNamed) {
  const Swept& s = swept();
  json j = s.j;
  j["rows"][0]["instances"] = "3";
  expect(j, "at /rows/0/instances: expected a non-negative integer, got string \"3\"");
  j = s.j;
  j["rows"][1]["instances"] = -1;
  expect(j, "at /rows/1/instances: expected a non-negative integer, got number -1");
  j = s.j;
  j["executions"] = "012";
  expect(j, "at /executions: expected a decimal number as a string without leading zeros");
  j = s.j;
  // Counts are of any size (async counts pass 2^128): 2^128 reads, and then
  // disagrees with the rows; 5000 digits are past any count.
  j["executions"] = "340282366920938463463374607431768211456";  // 2^128
  expect(j, "at /executions: 340282366920938463463374607431768211456, but the rows add up to");
  j["executions"] = std::string(5000, '9');
  expect(j, "at /executions: a number of 5000 digits is past any count");
  j["executions"] = "countless";
  expect(j, "or \"infinite\" or \"not counted\", got \"countless\"");
  j = s.j;
  j["rows"][0]["robots"] = 300;
  expect(j, "at /rows/0/robots: expected at most 254, got 300");
  j = s.j;
  j["rows"][0]["variant"] = "canonical+bogus";
  expect(j, "at /rows/0/variant: \"canonical+bogus\" is not a rule variant");
  j = s.j;
  j["reductions"] = "all";
  expect(j, "at /reductions: \"all\" is not a list of reductions");
  j = s.j;
  j["shard"] = "3/3";
  expect(j, "at /shard: expected \"i/N\" with 0 <= i < N, got \"3/3\"");
  j = s.j;
  j["complete"] = false;
  expect(j, "at /stopped_by: missing");
  j["stopped_by"] = "time-limit,max-states";
  expect(j, "at /stopped_by: expected limit names");
  j = s.j;
  j["rows"][0]["violations"]["a/b~c"] = 1;
  expect(j, "at /rows/0/violations/a~1b~0c: \"a/b~c\" is not one of the report's claims");
}

TEST(ReportReader, SumsThatDisagreeAreRefused) {
  const Swept& s = swept();
  json j = s.j;
  j["claims"][0]["holds"] = j["claims"][0]["holds"].get<std::uint64_t>() + 1;
  expect(j, "at /claims/0: holds + fails + unknown =");
  j = s.j;
  const std::size_t c = failing_claim(j);
  j["claims"][c]["verdict"] = "holds";
  expect(j, "at /claims/" + std::to_string(c) + "/verdict: \"holds\" does not follow from");
  j = s.j;
  j["claims"][c]["smallest_counterexample"] = nullptr;
  expect(j, "a claim that fails needs its smallest counterexample");
  j = s.j;
  j["searches"] = j["searches"].get<std::uint64_t>() + 1;
  expect(j, "at /searches:");
  j = s.j;
  j["rows"][0]["states"] = j["rows"][0]["states"].get<std::uint64_t>() + 1;
  expect(j, "at /states:");
  j = s.j;
  j["rows"][0]["sum_min_time"] = j["rows"][0]["sum_max_time"].get<std::uint64_t>() + 1;
  expect(j, "at /rows/0/sum_min_time: the sum of least times");
  j = s.j;
  std::swap(j["rows"][0], j["rows"][1]);
  expect(j, "at /rows/1: rows must be sorted");
}

TEST(ReportReader, CounterexamplesMustReplayOnTheirGraph) {
  const Swept& s = swept();
  const std::size_t c = failing_claim(s.j);
  const std::string path = "/claims/" + std::to_string(c) + "/smallest_counterexample";
  json j = s.j;
  json& found = j["claims"][c]["smallest_counterexample"];
  found["joint_moves"][0][0] = 200;
  expect(j, "at " + path + "/joint_moves/0: not a joint move the model allows");
  j = s.j;
  j["claims"][c]["smallest_counterexample"]["time"] = 99;
  expect(j, "at " + path + "/time: the joint moves reach time");
  j = s.j;
  j["claims"][c]["smallest_counterexample"]["graph"]["edges"].push_back(json::array({0, 0}));
  expect(j, "r.json: at " + path + "/graph: edge");
  j = s.j;
  j["claims"][c]["smallest_counterexample"]["graph"]["vertices"] = 1000000000;
  expect(j, "at " + path + "/graph/vertices: expected at most");
  j = s.j;
  j["claims"][c]["smallest_counterexample"].erase("graph");
  expect(j, "at " + path + "/graph: missing");
}

TEST(ReportReader, TightnessEntriesAreChecked) {
  const Swept& s = swept();
  json j = s.j;
  json& entry = j["tightness"]["rows"][0]["worst"].begin().value();
  entry["ratio"] = "6/4";
  EXPECT_NE(refusal(j).find("expected a fraction in lowest terms"), std::string::npos) << refusal(j);
  entry["ratio"] = "99";
  EXPECT_NE(refusal(j).find("99 is not time / reference"), std::string::npos) << refusal(j);
  j = s.j;
  j["tightness"]["rows"][0]["size"] = 77;
  EXPECT_NE(refusal(j).find("at /tightness/rows/0: the tightness row has no row in /rows"), std::string::npos)
      << refusal(j);
}

TEST(ReportReader, ABaselineNeedsOnlyItsRows) {
  // A report of an earlier mrdfs: no mode, no settings, no "decided", no
  // counterexample graphs. Its rows are what --baseline compares.
  const json old = json::parse(R"({"version": 1, "specs": ["trees:e=1"], "claims": [{"id": "lemma1"}],
    "rows": [{"family": "trees", "size": 1, "robots": 1, "variant": "canonical", "instances": 1, "incomplete": 0,
              "executions": "1", "states": 3, "sum_min_time": 2, "sum_max_time": 2, "violations": {}}]})");
  ReadReport r = read_report(old, "old.json", ReportParts::rows);
  ASSERT_EQ(r.report.rows.size(), 1u);
  EXPECT_EQ(r.report.rows.begin()->second.sum_max_time, 2u);
  EXPECT_NE(refusal(old).find("at /mode: missing"), std::string::npos) << refusal(old);
  json bad = old;
  bad["rows"][0]["executions"] = 1;
  EXPECT_NE(refusal(bad, ReportParts::rows).find("at /rows/0/executions: expected a decimal string (a string)"),
            std::string::npos)
      << refusal(bad, ReportParts::rows);
}

TEST(PositionSet, RangesMergeAndRefuseOverlaps) {
  PositionSet set;
  for (std::uint64_t p : {5, 3, 4, 9, 0}) set.insert(p);
  set.insert(4);
  EXPECT_EQ(set.size(), 5u);
  EXPECT_EQ(set.ranges(), (std::map<std::uint64_t, std::uint64_t>{{0, 1}, {3, 6}, {9, 10}}));
  EXPECT_TRUE(set.contains(3));
  EXPECT_FALSE(set.contains(6));
  EXPECT_FALSE(set.insert_range(5, 7));
  EXPECT_TRUE(set.insert_range(6, 9));
  EXPECT_EQ(set.ranges(), (std::map<std::uint64_t, std::uint64_t>{{0, 1}, {3, 10}}));
  EXPECT_EQ(set.size(), 8u);
}

}  // namespace
}  // namespace mrdfs::checker
