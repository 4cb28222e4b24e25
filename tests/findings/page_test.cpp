// The findings page (findings/page.hpp): docs/findings.md is what the
// committed reports give, byte for byte, and its sections and links.
#include <gtest/gtest.h>

#include "mrdfs/findings/page.hpp"
#include "mrdfs/model/errors.hpp"
#include "reports.hpp"

namespace mrdfs::findings {
namespace {

Reports committed() {
  return Reports{test::read_report(test::docs("findings/verify.json")),
                 test::read_report(test::docs("findings/variants.json")),
                 test::read_report(test::docs("findings/prove.json")),
                 test::read_report(test::docs("findings/durations.json")),
                 {test::read_report(test::docs("findings/linear-bound-k2.json")),
                  test::read_report(test::docs("findings/linear-bound-k3.json")),
                  test::read_report(test::docs("findings/linear-bound-k4.json"))}};
}

TEST(Page, DocsFindingsIsWhatTheCommittedReportsGive) {
  // As scripts/findings writes it: drawings in findings/, the HTML version beside the page.
  const std::string page =
      findings_page(committed(), PageLinks{true, "findings", "findings.html", "findings-durations.html"});
  EXPECT_EQ(page, test::read_text(test::docs("findings.md"))) << "docs/findings.md is stale: run scripts/findings";
}

TEST(Page, LinksAppearOnlyWhenAsked) {
  const std::string plain = findings_page(committed(), PageLinks{});
  EXPECT_EQ(plain.find("findings.html"), std::string::npos);
  EXPECT_EQ(plain.find("Drawn (the violating world)"), std::string::npos);
  const std::string linked = findings_page(committed(), PageLinks{true, "figs", "report.html"});
  EXPECT_NE(linked.find("[report.html](report.html)"), std::string::npos);
  EXPECT_NE(linked.find("[`figs/lemma2.dot`](figs/lemma2.dot), [svg](figs/lemma2.svg)"), std::string::npos);
}

TEST(Page, SectionsFollowTheReports) {
  Reports only_verify{committed().verify, {}, {}, {}, {}};
  const std::string page = findings_page(only_verify, PageLinks{});
  EXPECT_NE(page.find("## Verdicts, claim by claim"), std::string::npos);
  EXPECT_NE(page.find("### `lemma2`"), std::string::npos);
  EXPECT_NE(page.find("## Tightness"), std::string::npos);
  EXPECT_EQ(page.find("## Under the rule variants"), std::string::npos);
  EXPECT_EQ(page.find("## Z3 proofs"), std::string::npos);
  EXPECT_EQ(page.find("## Time under durations:D"), std::string::npos);
  EXPECT_EQ(page.find("## Section V's linear bound"), std::string::npos);
  const std::string variants =
      findings_page(Reports{committed().verify, test::two_variant_report(), {}, {}, {}}, PageLinks{});
  EXPECT_NE(variants.find("| `lemma1` | holds | **fails** (2) |"), std::string::npos) << variants;
}

TEST(Page, DrawingsAreOnePerRefutedClaim) {
  const std::vector<Drawing> drawings = counterexample_drawings(committed().verify);
  ASSERT_EQ(drawings.size(), 4u);
  EXPECT_EQ(drawings[0].claim, "lemma2");
  EXPECT_EQ(drawings[2].claim, "remark2");
  EXPECT_EQ(drawings[2].dot, test::read_text(test::docs("findings/remark2.dot")));
  EXPECT_EQ(drawings[0].dot, test::read_text(test::docs("findings/lemma2.dot")));
}

TEST(Page, DurationsSectionGivesTheScaledReadingsAndTheWorstRatioPerRow) {
  const std::string page = findings_page(committed(), PageLinks{});
  ASSERT_NE(page.find("## Time under durations:D"), std::string::npos);
  // The cherry (the root with two leaves), k = 2: 2 time units synchronously,
  // 7 under durations:2, more than D (e + r) = 6.
  EXPECT_NE(page.find("| `theorem3-scaled` | **fails** (20) | **fails** (20) | `trees:e=2,index=1`, k = 2, durations:2, "
                      "t = 7: t_c = 7 > 2 * e + r = 6/1 = 6.000 |"),
            std::string::npos);
  EXPECT_NE(page.find("| `theorem1-scaled` | holds | holds | — |"), std::string::npos);
  EXPECT_NE(page.find("| trees | 2 | 2 | 3.500 (7 / 2) `trees:e=2,index=1` | 5.500 (11 / 2) `trees:e=2,index=1` |"),
            std::string::npos);
  EXPECT_NE(page.find("| trees | 5 | 1 | 2.000 (20 / 10) `trees:e=5,index=0` | 3.000 (30 / 10) `trees:e=5,index=0` |"),
            std::string::npos);
  // A report without the sync measure has no ratio table.
  Reports r = committed();
  r.durations->json.erase("tightness");
  const std::string without = findings_page(r, PageLinks{});
  EXPECT_NE(without.find("## Time under durations:D"), std::string::npos);
  EXPECT_EQ(without.find("t_c / sync t_c"), std::string::npos);
}

TEST(Page, LinearBoundSectionGivesTheFitsTheirChecksAndTheComparison) {
  const std::string page = findings_page(committed(), PageLinks{});
  EXPECT_NE(page.find("| 2 | 20298 trees, 1..12 edges | least total slack | t_c ≤ (2) e/k + (1) r + (0) | 17442 | "
                      "optimal | 8078 trees: `trees:e=3,index=3` (e = 3, r = 1, t_c = 4)"),
            std::string::npos);
  EXPECT_NE(page.find("**fails** on `trees:e=13,index=31281` (e = 13, r = 3): t_c = 16 > 46/3 (13..15 edges checked)"),
            std::string::npos);
  EXPECT_NE(page.find("| 3 | 3.000 (e = 3, r = 1) | 8.000 (e = 12, r = 5) |"), std::string::npos);
  EXPECT_NE(page.find("| 2 | 1 | 1 | 2 | 2 | 4 | 3 | 3 |"), std::string::npos) << "fractions in lowest terms";
  Reports r = committed();
  r.linear_bounds[1].json["comparison"][0]["lower_bound"] = "x/2";
  EXPECT_THROW(findings_page(r, PageLinks{}), InputError);
  r = committed();
  r.linear_bounds[0].json.erase("checks");
  EXPECT_THROW(findings_page(r, PageLinks{}), InputError);
}

TEST(Page, AReportOfAnotherVersionIsRefused) {
  Reports r = committed();
  r.verify.json["version"] = 2;
  EXPECT_THROW(findings_page(r, PageLinks{}), InputError);
}

TEST(Page, AConfirmedPredictionIsAWitnessWithItsTraceLines) {
  const std::string page = findings_page(Reports{test::witness_report(), {}, {}, {}, {}}, PageLinks{});
  EXPECT_NE(page.find("| `erasure-nontermination` | **confirmed** | 1 |"), std::string::npos) << page;
  EXPECT_NE(page.find("| witness: `star:n=2`, k = 1, a lasso looping from step 5 |"), std::string::npos) << page;
  const std::size_t witnesses = page.find("## Confirmed predictions");
  ASSERT_NE(witnesses, std::string::npos);
  EXPECT_LT(page.find("## Refuted claims"), witnesses);
  EXPECT_EQ(page.find("### `erasure-nontermination`"), page.find("### ", witnesses)) << "a witness is no refutation";
  EXPECT_NE(page.find("`0:(0) 1:(0) 2:(1) 3:(0) erase port 0 at 0 4:(0) loop: erase port 1 at 0 5:(0) erase port 0 at 1 "
                      "6:(1) erase port 0 at 0 7:(0) erase port 0 at 2 8:(0)`"),
            std::string::npos);
}

}  // namespace
}  // namespace mrdfs::findings
