// The HTML page (html/page.hpp): self-contained, the tables of the report,
// one player per refuted claim, and data that no text of a report can break
// out of.
#include <gtest/gtest.h>

#include "mrdfs/html/page.hpp"
#include "mrdfs/model/errors.hpp"
#include "reports.hpp"

namespace mrdfs::html {
namespace {

std::string committed_page() {
  return report_page(PageInput{findings::test::read_report(findings::test::docs("findings/verify.json")),
                               findings::test::read_report(findings::test::docs("findings/variants.json")), "test"});
}

// Returns the JSON between <script type="application/json" id="mrdfs-data"> and </script>.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"mrdfs-data\">";
  const std::size_t from = page.find(open) + open.size();
  return nlohmann::json::parse(page.substr(from, page.find("</script>", from) - from));
}

TEST(Page, IsOneFileThatLoadsNothing) {
  const std::string page = committed_page();
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* outside : {"https://", "src=", "<link", "@import", "url("})
    EXPECT_EQ(page.find(outside), std::string::npos) << outside;
  // The only URL is the SVG namespace, which is a name, not a load: once per
  // drawing and once in the script, which makes the robots.
  std::size_t http = 0;
  for (std::size_t at = page.find("http://"); at != std::string::npos; at = page.find("http://", at + 1)) {
    EXPECT_EQ(page.compare(at, 26, "http://www.w3.org/2000/svg"), 0) << page.substr(at, 40);
    ++http;
  }
  EXPECT_EQ(http, 5u + 1u) << "one svg per refuted claim (nary-symmetry: two; remark2, issue 25), and the script";
  EXPECT_NE(page.find("<style>\n/* The style of mrdfs's HTML report"), std::string::npos);
  EXPECT_NE(page.find("<script>\n// The player of mrdfs's HTML report"), std::string::npos);
}

TEST(Page, HoldsTheTablesOfTheReport) {
  const std::string page = committed_page();
  EXPECT_NE(page.find("<tr data-claim=\"lemma2\">"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"verdict fails\">refuted</td>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"#cx-lemma2\">animated</a>"), std::string::npos);
  EXPECT_NE(page.find("<th>literal-bounce</th>"), std::string::npos) << "the matrix of the variants report";
  EXPECT_NE(page.find("<section id=\"tightness\">"), std::string::npos);
  EXPECT_NE(page.find("<table class=\"remark3\">"), std::string::npos);
}

TEST(Page, HasOnePlayerPerRefutedClaimWithItsFrames) {
  const std::string page = committed_page();
  const nlohmann::json data = page_data(page);
  ASSERT_EQ(data["animations"].size(), 4u);
  EXPECT_EQ(data["animations"][0]["claim"], "lemma2");
  EXPECT_EQ(data["animations"][0]["frames"].size(), 13u);
  EXPECT_EQ(data["animations"][2]["claim"], "remark2");
  EXPECT_EQ(data["animations"][2]["frames"].size(), 7u) << "trees:e=4,index=5, t = 6";
  for (const char* id : {"cx-lemma2", "cx-lemma3-statement", "cx-remark2", "cx-nary-symmetry"})
    EXPECT_NE(page.find(std::string("<article class=\"counterexample\" id=\"") + id), std::string::npos) << id;
  EXPECT_NE(page.find("<code>mrdfs verify graphs:n=5,index=46 --robots 2 --variant canonical --claims lemma2 "
                      "--counterexamples DIR</code>"),
            std::string::npos);
  // lemma2's instance has 5 vertices and 7 edges.
  const std::size_t start = page.find("id=\"cx-lemma2\""), end = page.find("</article>", start);
  const std::string article = page.substr(start, end - start);
  std::size_t vertices = 0, edges = 0;
  for (std::size_t at = article.find("<g class=\"vertex"); at != std::string::npos; at = article.find("<g class=\"vertex", at + 1)) ++vertices;
  for (std::size_t at = article.find("<path class=\"edge\""); at != std::string::npos; at = article.find("<path class=\"edge\"", at + 1)) ++edges;
  EXPECT_EQ(vertices, 5u);
  EXPECT_EQ(edges, 7u);
  EXPECT_NE(article.find("<g class=\"vertex root\" data-vertex=\"4\""), std::string::npos);
}

TEST(Page, DurationsCounterexamplesAreAnimated) {
  // docs/findings-durations.html: the durations:D sweep's counterexamples,
  // robots on their way included.
  const std::string page = report_page(
      PageInput{findings::test::read_report(findings::test::docs("findings/durations.json")), std::nullopt, "test"});
  const nlohmann::json data = page_data(page);
  EXPECT_EQ(data["animations"].size(), 23u);
  bool found = false;
  for (const nlohmann::json& a : data["animations"])
    if (a["claim"] == "theorem3-scaled") {
      found = true;
      EXPECT_EQ(a["frames"].size(), 8u) << "the root with two leaves, t = 0..7";
    }
  EXPECT_TRUE(found);
  EXPECT_NE(page.find("<article class=\"counterexample\" id=\"cx-theorem3-scaled\""), std::string::npos);
}

TEST(Page, TextFromTheReportIsEscaped) {
  findings::Report r = findings::test::read_report(findings::test::docs("findings/verify.json"));
  for (nlohmann::json& c : r.json["claims"])
    if (c["id"] == "lemma2") c["statement"] = "a </script><script>alert(1)</script> & more";
  const std::string page = report_page(PageInput{r, {}, "test"});
  EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(page.find("a &lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(page_data(page)["animations"][0]["statement"], "a </script><script>alert(1)</script> & more");
}

TEST(Page, AReportWithoutCounterexamplesSaysSo) {
  findings::Report r = findings::test::two_variant_report();
  const std::string page = report_page(PageInput{r, {}, "test"});
  EXPECT_NE(page.find("None: every claim holds on every execution checked, and no prediction has a witness."),
            std::string::npos);
  EXPECT_EQ(page_data(page)["animations"].size(), 0u);
  r.json.erase("rows");
  EXPECT_THROW(report_page(PageInput{r, {}, "test"}), InputError);
}

TEST(Page, CounterexamplesComeFirstAndTheTablesAfter) {
  const std::string page = committed_page();
  const std::size_t counterexamples = page.find("<section id=\"counterexamples\">");
  ASSERT_NE(counterexamples, std::string::npos);
  EXPECT_LT(counterexamples, page.find("<section id=\"claims\">"));
  EXPECT_LT(counterexamples, page.find("<section id=\"variants\">"));
  // Each player has the speed control, the export button and a legend; the drawing scales (a view box, no size).
  EXPECT_NE(page.find("<label class=\"speed\">speed <select"), std::string::npos);
  EXPECT_NE(page.find("data-action=\"export\""), std::string::npos);
  EXPECT_NE(page.find("<ul class=\"legend\">"), std::string::npos);
  const std::size_t svg = page.find("<svg class=\"instance\"");
  const std::string tag = page.substr(svg, page.find('>', svg) - svg);
  EXPECT_NE(tag.find("viewBox=\""), std::string::npos) << tag;
  EXPECT_EQ(tag.find("width="), std::string::npos) << tag;
}

TEST(Page, AConfirmedPredictionIsAWitnessWithItsLoopNotABreak) {
  const std::string page = report_page(PageInput{findings::test::witness_report(), {}, "test"});
  EXPECT_NE(page.find("<article class=\"counterexample witness\" id=\"cx-erasure-nontermination\""), std::string::npos);
  EXPECT_NE(page.find("<span class=\"badge\">confirmed prediction</span>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"verdict holds\">confirmed</td>"), std::string::npos);
  EXPECT_NE(page.find("witness: <code>star:n=2</code>, k = 1, a lasso looping from step 5"), std::string::npos);
  EXPECT_NE(page.find("<strong>\u21bb repeats for ever from here</strong>"), std::string::npos);
  EXPECT_NE(page.find("This lasso confirms the prediction"), std::string::npos);
  const nlohmann::json a = page_data(page)["animations"][0];
  EXPECT_EQ(a["loop_from"], 6);
  EXPECT_TRUE(a["break_frame"].is_null());
}

TEST(Page, ACounterexampleThatCannotBeDrawnIsNamedOrRefused) {
  findings::Report r = findings::test::witness_report();
  r.json["claims"].back()["smallest_counterexample"]["erasures"][8] = nullptr;  // the loop no longer closes
  EXPECT_THROW(report_page(PageInput{r, {}, "test"}), InputError) << "mrdfs report: bad input, nothing written";
  const std::string page = report_page(PageInput{r, {}, "test", true});
  EXPECT_NE(page.find("<code>erasure-nontermination</code>: it could not be animated (counterexample of "
                      "erasure-nontermination on star:n=2: line 15 of its trace: the loop that begins at line 8 "
                      "does not return to the world where it began"),
            std::string::npos)
      << page.substr(page.find("Not animated"), 600);
  EXPECT_EQ(page_data(page)["animations"].size(), 0u);
}

}  // namespace
}  // namespace mrdfs::html
