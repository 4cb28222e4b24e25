// `mrdfs findings`: docs/findings.md, generated from JSON reports. The page
// is the library findings/ (mrdfs/findings/page.hpp), the HTML version html/;
// this file reads the reports, calls them, and writes the files.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mrdfs/findings/page.hpp"
#include "mrdfs/html/page.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {
namespace {

struct FindingsOptions {
  std::string report;
  std::string variants_report;
  std::string proofs_report;
  std::string durations_report;
  std::vector<std::string> linear_bound_reports;
  std::string out;
  std::string figures;
  std::string html;
};

// Returns `path` relative to the directory of `page` if it lies under it
// (links on a page are relative to the page's directory).
std::string link_from(const std::string& page, const std::string& path) {
  const std::size_t slash = page.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : page.substr(0, slash + 1);
  return !dir.empty() && path.rfind(dir, 0) == 0 ? path.substr(dir.size()) : path;
}

void run_findings(const FindingsOptions& o) {
  findings::Reports reports{{read_json_file("REPORT", o.report), o.report}, {}, {}, {}, {}};
  findings::check_verify_report(reports.verify);
  if (!o.variants_report.empty())
    reports.variants = findings::Report{read_json_file("--variants", o.variants_report), o.variants_report};
  if (!o.proofs_report.empty())
    reports.proofs = findings::Report{read_json_file("--proofs", o.proofs_report), o.proofs_report};
  if (!o.durations_report.empty()) {
    reports.durations = findings::Report{read_json_file("--durations", o.durations_report), o.durations_report};
    findings::check_verify_report(*reports.durations);
  }
  for (const std::string& file : o.linear_bound_reports)
    reports.linear_bounds.push_back(findings::Report{read_json_file("--linear-bound", file), file});

  findings::PageLinks links;
  links.drawings = !o.figures.empty();
  links.figures = o.out.empty() ? o.figures : link_from(o.out, o.figures);
  if (!o.html.empty()) links.html = o.out.empty() ? o.html : link_from(o.out, o.html);
  // With --durations, the HTML report of that sweep goes beside the HTML page: FILE-durations.html.
  std::string durations_html;
  if (!o.html.empty() && reports.durations) {
    const std::size_t dot = o.html.rfind(".html");
    durations_html = (dot == std::string::npos ? o.html : o.html.substr(0, dot)) + "-durations.html";
    links.durations_html = o.out.empty() ? durations_html : link_from(o.out, durations_html);
  }
  // Everything is computed before anything is written: a report that does
  // not replay leaves no file behind.
  const std::string page = findings::findings_page(reports, links);
  const std::vector<findings::Drawing> drawings =
      links.drawings ? findings::counterexample_drawings(reports.verify) : std::vector<findings::Drawing>{};
  std::string html;
  if (!o.html.empty()) {
    html::PageInput input{reports.verify, reports.variants, "mrdfs findings"};
    html = html::report_page(input);
  }
  std::string durations_page;
  if (!durations_html.empty())
    durations_page = html::report_page(html::PageInput{*reports.durations, std::nullopt, "mrdfs findings --durations"});

  if (!o.figures.empty()) make_directory(o.figures);
  for (const findings::Drawing& d : drawings)
    write_file_atomically(o.figures + "/" + d.claim + ".dot", [&](std::ostream& out) { out << d.dot; });
  if (!o.html.empty()) write_file_atomically(o.html, [&](std::ostream& out) { out << html; });
  if (!durations_html.empty())
    write_file_atomically(durations_html, [&](std::ostream& out) { out << durations_page; });
  if (o.out.empty())
    std::cout << page;
  else
    write_file_atomically(o.out, [&](std::ostream& out) { out << page; });
  throw CommandResult{0};
}

}  // namespace

void register_findings(CLI::App& app) {
  auto o = std::make_shared<FindingsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "findings", "Write the findings page (docs/findings.md) from the JSON reports of verify and prove");
  const std::string what =
      "The page says, claim by claim: where each claim holds (the sizes and k checked), which\n"
      "refuted claim fails on which smallest instance (its execution, a replay command, a\n"
      "drawing), the claims under every rule variant (--variants), the tightness table with\n"
      "Remark 3's comparison, time under durations:D (--durations), Section V's linear bound\n"
      "(--linear-bound), and the Z3 proofs (--proofs). REPORT is the JSON of\n"
      "`mrdfs verify --tightness --json` under the canonical rules. Nothing on the page is typed\n"
      "by hand: scripts/findings runs the sweeps and this command.\n\n";
  cmd->add_option("report", o->report, "The canonical verify report (mrdfs verify --tightness --json)")->required();
  cmd->add_option("--variants", o->variants_report,
                  "A verify report of the same sweep under several --variant values: the variants table");
  cmd->add_option("--proofs", o->proofs_report, "A report of mrdfs prove --json: the proofs table");
  cmd->add_option("--durations", o->durations_report,
                  "A verify --tightness report under durations:D variants: the time claims read literally\n"
                  "and scaled, and the worst ratio of durations:D time to synchronous time per (e, k);\n"
                  "with --html FILE.html, its counterexamples animated in FILE-durations.html");
  cmd->add_option("--linear-bound", o->linear_bound_reports,
                  "Reports of mrdfs prove linear-bound --json (one per k): the fits, their checks further\n"
                  "out, and the comparison with Theorem 2 and the lower bound")
      ->expected(1, -1);
  cmd->add_option("--figures", o->figures,
                  "Draw each refuted claim's counterexample (its last world) as DIR/CLAIM.dot here");
  cmd->add_option("--html", o->html,
                  "Also write the HTML version (mrdfs report --html: counterexamples animated) to this\n"
                  "file, and link it from the page");
  cmd->add_option("--out", o->out, "Write the page to this file (atomically) instead of stdout");
  cmd->footer(what +
      "Exit status: 0 the page was written; 2 a report is unreadable, not JSON, lacks a field\n"
      "(the message names the file and the field), or a counterexample does not replay.\n\n"
      "Example:\n"
      "  mrdfs verify --tightness --json verify.json\n"
      "  mrdfs findings verify.json --figures docs/findings --html docs/findings.html --out docs/findings.md");
  cmd->callback([o] { run_findings(*o); });
}

}  // namespace mrdfs::cli
