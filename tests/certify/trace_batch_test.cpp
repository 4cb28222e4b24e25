// certify/certification.hpp: a batch of trace files (`mrdfs certify TRACE...`)
// and the JUnit of a live certification: the batch's verdict by precedence,
// its exit code, summary line and certificate, and the live cases' counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mrdfs/certify/certification.hpp"

namespace mrdfs {
namespace {

// The run `mrdfs simulate --family path:n=2 -k 1 --trace` writes: it conforms.
constexpr const char* kHeader =
    R"({"format":"mrdfs-trace","graph":{"edges":[[0,1],[1,2]],"root":0,"vertices":3},"policy":"first",)"
    R"("robots":1,"rules":{"algorithm":1,"variant":"canonical"},"version":1})";
constexpr const char* kSteps[] = {
    R"({"choices":[{"order":[0],"ports":[0],"vertex":0}],"moves":[0],"t":0})",
    R"({"choices":[{"order":[0],"ports":[1],"vertex":1}],"moves":[1],"t":1})",
    R"({"choices":[{"order":[0],"ports":[0],"vertex":2}],"moves":[0],"t":2})",
    R"({"choices":[{"order":[0],"ports":[0],"vertex":1}],"moves":[0],"t":3})",
    R"({"choices":[{"order":[0],"ports":[null],"vertex":0}],"moves":[null],"t":4})",
};
constexpr const char* kEnd = R"({"end":{"exploration_time":4,"finish_times":[4]}})";

class TraceBatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("mrdfs_trace_batch_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes the header, the first `steps` step lines and (if `end`) the end line.
  std::string write(const std::string& name, std::size_t steps, bool end) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path);
    out << kHeader << '\n';
    for (std::size_t s = 0; s < steps; ++s) out << kSteps[s] << '\n';
    if (end) out << kEnd << '\n';
    return path;
  }

  TraceBatch certify(const std::vector<std::string>& paths) {
    std::ostringstream out, err;
    return certify_trace_files(paths, {}, AskedRules{}, out, err);
  }

  std::filesystem::path dir_;
};

TEST_F(TraceBatchTest, AWholeRunConformsAndIsCountedLineByLine) {
  const TraceBatch batch = certify({write("whole.jsonl", 5, true)});
  EXPECT_EQ(batch.verdict(), "conforms");
  EXPECT_EQ(batch.exit_code(), 0);
  EXPECT_EQ(batch.steps, 5u);
  EXPECT_EQ(batch.summary(), "1 trace: 1 conforms, 0 depart, 0 incomplete, 0 unreadable; 5 steps checked");
  const nlohmann::json c = trace_certificate_json(batch, "someone's robots", AskedRules{});
  EXPECT_EQ(c["verdict"], "conforms");
  EXPECT_EQ(c["mode"], "trace");
  EXPECT_EQ(c["runs"], 1);
  EXPECT_EQ(c["steps_checked"], 5);
  EXPECT_EQ(c["implementation"], "someone's robots");
  EXPECT_TRUE(c["rules_asked"].is_null());
  ASSERT_EQ(c["traces"].size(), 1u);
  EXPECT_EQ(c["traces"][0]["verdict"], "conforms");
}

TEST_F(TraceBatchTest, AnUnreadableTraceOutranksAnIncompleteOneAndNeverConforms) {
  const std::string cut = write("cut.jsonl", 3, false);
  const std::string missing = (dir_ / "missing.jsonl").string();
  const TraceBatch incomplete = certify({write("whole.jsonl", 5, true), cut});
  EXPECT_EQ(incomplete.verdict(), "incomplete");
  EXPECT_EQ(incomplete.exit_code(), 3);
  const TraceBatch batch = certify({cut, missing});
  EXPECT_EQ(batch.verdict(), "unreadable");
  EXPECT_EQ(batch.exit_code(), 2);
  EXPECT_EQ(batch.traces_with("incomplete"), 1u);
  EXPECT_EQ(batch.traces_with("unreadable"), 1u);
  EXPECT_EQ(batch.traces_with("conforms"), 0u);
  EXPECT_EQ(batch.summary(), "2 traces: 0 conform, 0 depart, 1 incomplete, 1 unreadable; 3 steps checked");
  EXPECT_NE(batch.junit_cases.find("missing.jsonl"), std::string::npos);
  EXPECT_NE(batch.junit_xml("impl").find(R"(tests="2" failures="2" skipped="0")"), std::string::npos);
}

TEST_F(TraceBatchTest, AnEmptyBatchChecksNothingAndNeverConforms) {
  const TraceBatch batch = certify({});
  EXPECT_EQ(batch.verdict(), "nothing checked");
  EXPECT_EQ(batch.exit_code(), 3);
  EXPECT_EQ(trace_certificate_json(batch, "x", AskedRules{})["verdict"], "nothing checked");
}

TEST_F(TraceBatchTest, ADepartureOutranksEverything) {
  const std::string path = (dir_ / "wrong.jsonl").string();
  {
    std::ofstream out(path);
    out << kHeader << '\n' << kSteps[0] << '\n';
    out << R"({"choices":[{"order":[0],"ports":[0],"vertex":1}],"moves":[0],"t":1})" << '\n';  // a retreat too early
  }
  const TraceBatch batch = certify({write("whole.jsonl", 5, true), (dir_ / "missing.jsonl").string(), path});
  EXPECT_EQ(batch.verdict(), "departs");
  EXPECT_EQ(batch.exit_code(), 1);
  EXPECT_EQ(trace_certificate_json(batch, "x", AskedRules{})["verdict"], "departs");
}

TEST(LiveJUnit, CountsFailuresAndChecksCutShort) {
  LiveJUnit junit;
  LiveResult ok;
  ok.instance = "star:n=3";
  ok.robots = 2;
  LiveResult capped = ok;
  capped.capped = true;
  LiveResult failed = ok;
  failed.failure = "the implementation exited";
  junit.add(ok, 10);
  junit.add(capped, 10);
  junit.add(failed, 10);
  EXPECT_EQ(junit.failed, 1u);
  EXPECT_EQ(junit.skipped, 1u);
  EXPECT_NE(junit.cases.find("stopped at --max-runs 10 with orders left"), std::string::npos);
  LiveCertificate certificate;
  certificate.checks = 3;
  const std::string xml = junit.xml("impl", certificate);
  EXPECT_NE(xml.find(R"(tests="3" failures="1" skipped="1")"), std::string::npos) << xml;
}

TEST(LiveJUnit, ACertificationWithNoCheckSaysNothingWasChecked) {
  const LiveCertificate none;
  ASSERT_EQ(none.verdict(), LiveVerdict::nothing_checked);
  const std::string xml = LiveJUnit{}.xml("impl", none);
  EXPECT_NE(xml.find(R"(tests="1" failures="0" skipped="1")"), std::string::npos) << xml;
  EXPECT_NE(xml.find("nothing checked: no instance x k check in scope"), std::string::npos);
}

}  // namespace
}  // namespace mrdfs
