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
                 test::read_report(test::docs("findings/prove.json"))};
}

TEST(Page, DocsFindingsIsWhatTheCommittedReportsGive) {
  // As scripts/findings writes it: drawings in findings/, the HTML version beside the page.
  const std::string page = findings_page(committed(), PageLinks{true, "findings", "findings.html"});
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
  Reports only_verify{committed().verify, {}, {}};
  const std::string page = findings_page(only_verify, PageLinks{});
  EXPECT_NE(page.find("## Verdicts, claim by claim"), std::string::npos);
  EXPECT_NE(page.find("### `lemma2`"), std::string::npos);
  EXPECT_NE(page.find("## Tightness"), std::string::npos);
  EXPECT_EQ(page.find("## Under the rule variants"), std::string::npos);
  EXPECT_EQ(page.find("## Z3 proofs"), std::string::npos);
  const std::string variants = findings_page(Reports{committed().verify, test::two_variant_report(), {}}, PageLinks{});
  EXPECT_NE(variants.find("| `lemma1` | holds | **fails** (2) |"), std::string::npos) << variants;
}

TEST(Page, DrawingsAreOnePerRefutedClaim) {
  const std::vector<Drawing> drawings = counterexample_drawings(committed().verify);
  ASSERT_EQ(drawings.size(), 3u);
  EXPECT_EQ(drawings[0].claim, "lemma2");
  EXPECT_EQ(drawings[0].dot, test::read_text(test::docs("findings/lemma2.dot")));
}

TEST(Page, AReportOfAnotherVersionIsRefused) {
  Reports r = committed();
  r.verify.json["version"] = 2;
  EXPECT_THROW(findings_page(r, PageLinks{}), InputError);
}

TEST(Page, AConfirmedPredictionIsAWitnessWithItsTraceLines) {
  const std::string page = findings_page(Reports{test::witness_report(), {}, {}}, PageLinks{});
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
