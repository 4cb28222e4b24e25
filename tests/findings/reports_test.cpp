// Reading reports (findings/reports.hpp): ranges, where a claim was decided,
// the variant x claim matrix, Remark 3's worst ratios, and messages that
// name the file and the missing field.
#include <gtest/gtest.h>

#include "mrdfs/model/errors.hpp"
#include "reports.hpp"

namespace mrdfs::findings {
namespace {

TEST(Reports, RangesJoinConsecutiveValues) {
  EXPECT_EQ(ranges({1, 2, 3, 5, 7, 8}), "1..3, 5, 7..8");
  EXPECT_EQ(ranges({4}), "4");
  EXPECT_EQ(ranges({}), "");
}

TEST(Reports, CheckedOnListsSizesAndRobotsPerFamilyUnderOneVariant) {
  const Report r = test::two_variant_report();
  EXPECT_EQ(checked_on(r.json["rows"], "lemma1", "canonical"), "trees e = 1..2, k = 1..2");
  EXPECT_EQ(checked_on(r.json["rows"], "lemma3-statement", "canonical"), "trees e = 1..2, k = 1");
  EXPECT_EQ(checked_on(r.json["rows"], "lemma1", "no-preference"), "trees e = 2, k = 1");
  EXPECT_EQ(checked_on(r.json["rows"], "lemma3-statement", "no-preference"), "nowhere");
}

TEST(Reports, VariantMatrixCountsDecidedAndFailingSearches) {
  const VariantMatrix m = variant_matrix(test::two_variant_report());
  EXPECT_EQ(m.variants, (std::vector<std::string>{"canonical", "no-preference"}));
  EXPECT_EQ(m.claims, (std::vector<std::string>{"lemma1", "lemma3-statement"}));
  EXPECT_EQ(m.cell("lemma1", "canonical").decided, 5u);
  EXPECT_EQ(m.cell("lemma1", "canonical").fails, 0u);
  EXPECT_EQ(m.cell("lemma1", "no-preference").fails, 2u);
  EXPECT_EQ(m.cell("lemma3-statement", "canonical").fails, 1u);
  EXPECT_EQ(m.cell("lemma3-statement", "no-preference").decided, 0u);
  EXPECT_EQ(m.cell("theorem1", "canonical").decided, 0u);
  // Cells nobody decided say why: here no instance of the sweep was in scope.
  EXPECT_EQ(m.cell("lemma3-statement", "no-preference").not_applicable, "no instance of the sweep is in the claim's scope");
  EXPECT_EQ(m.cell("lemma1", "canonical").not_applicable, "");
}

// Issue 21, item 5: a cell whose searches a limit cut short never reads
// "holds": it says how many were left undecided, unless the claim fails.
TEST(Reports, ACellWithSearchesCutShortIsUndecided) {
  const Report r{nlohmann::json::parse(R"({"rows": [
      {"family": "trees", "size": 1, "robots": 2, "variant": "async", "incomplete": 3, "violations": {},
       "decided": {"lemma1": 4}, "undecided": {"lemma1": 3, "termination": 3}},
      {"family": "trees", "size": 2, "robots": 2, "variant": "async", "incomplete": 1,
       "violations": {"lemma3-statement": 1}, "decided": {"lemma3-statement": 1},
       "undecided": {"lemma3-statement": 1}},
      {"family": "trees", "size": 1, "robots": 2, "variant": "canonical", "incomplete": 0, "violations": {},
       "decided": {"lemma1": 2}}],
    "claims": [{"id": "lemma1"}, {"id": "lemma3-statement"}, {"id": "termination"}]})"),
                 "cut.json"};
  const VariantMatrix m = variant_matrix(r);
  EXPECT_EQ(m.cell("lemma1", "async").undecided, 3u);
  EXPECT_EQ(cell_text(m.cell("lemma1", "async"), "fails ({})"), "undecided (3 searches cut short)");
  // Decided nowhere, but in scope: undecided, not "n/a".
  EXPECT_EQ(cell_text(m.cell("termination", "async"), "fails ({})"), "undecided (3 searches cut short)");
  EXPECT_EQ(m.cell("termination", "async").not_applicable, "");
  EXPECT_EQ(cell_text(m.cell("lemma3-statement", "async"), "fails ({})"), "fails (1)");
  EXPECT_EQ(cell_text(m.cell("lemma1", "canonical"), "fails ({})"), "holds");
  VariantCell one;
  one.decided = 1;
  one.undecided = 1;
  EXPECT_EQ(cell_text(one, "fails ({})"), "undecided (1 search cut short)");
}

TEST(Reports, NotApplicableNamesTheReadingThatExcludesTheClaim) {
  EXPECT_NE(not_applicable_reason("lemma2", "async").find("needs a clock, and async has none"), std::string::npos);
  EXPECT_NE(not_applicable_reason("theorem1", "erase-finished:1").find("erase-finished has none"), std::string::npos);
  EXPECT_NE(not_applicable_reason("lemma3-proof", "async+crash:1").find("under crash:f robots stop"),
            std::string::npos);
  EXPECT_NE(not_applicable_reason("crash-tolerance", "canonical").find("has no crash:f"), std::string::npos);
  EXPECT_NE(not_applicable_reason("sync-in-async", "async").find("is async itself"), std::string::npos);
  EXPECT_EQ(not_applicable_reason("lemma1", "canonical"), "no instance of the sweep is in the claim's scope");
  EXPECT_EQ(not_applicable_reason("lemma1", "mutant:no-such"), "no instance of the sweep is in the claim's scope");
}

TEST(Reports, MovesAndReplayCommandAreWrittenOut) {
  const nlohmann::json cx = test::star_counterexample();
  EXPECT_EQ(moves_text(cx["joint_moves"]), "0:(0) 1:(0) 2:(1) 3:(0) 4:(-)");
  EXPECT_EQ(replay_command(cx, "lemma3-statement"),
            "mrdfs verify trees:e=2,index=1 --robots 1 --variant canonical --claims lemma3-statement "
            "--counterexamples DIR");
}

TEST(Reports, Remark3TakesTheWorstOptRatioPerRobotCount) {
  // docs/findings/verify.json: with k = 2 the worst is 3/2 (Theorem 3 attained), with k = 3 5/3.
  const auto worst = remark3_worst(test::read_report(test::docs("findings/verify.json")));
  ASSERT_EQ(worst.count(2), 1u);
  EXPECT_EQ(worst.at(2).ratio, "3/2");
  EXPECT_EQ(worst.at(3).ratio, "5/3");
  EXPECT_EQ(worst.at(1).ratio, "1");
  EXPECT_TRUE(remark3_worst(test::two_variant_report()).empty());
}

TEST(Reports, AMissingFieldIsNamedWithItsFile) {
  Report r{nlohmann::json::parse(R"({"version": 1})"), "bad.json"};
  try {
    variant_matrix(r);
    FAIL() << "a report without rows was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.json: missing \"rows\"");
  }
  r.json["version"] = 7;
  EXPECT_THROW(check_verify_report(r), InputError);
}

}  // namespace
}  // namespace mrdfs::findings
