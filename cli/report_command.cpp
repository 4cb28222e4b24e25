// `mrdfs report REPORT.json --html OUT.html`: the HTML report (html/,
// mrdfs/html/page.hpp) of a saved JSON report of verify or sample; this file
// reads the report, calls the library and writes the page.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mrdfs/html/page.hpp"
#include "mrdfs/model/errors.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {
namespace {

struct ReportOptions {
  std::string report;
  std::string variants;
  std::string html;
};

void run_report(const ReportOptions& o) {
  if (o.html.empty()) throw InputError("report " + o.report + ": nothing to write (expected --html OUT.html)");
  html::PageInput input{{read_json_file("REPORT", o.report), o.report}, {}, "mrdfs report"};
  if (!o.variants.empty()) input.variants = findings::Report{read_json_file("--variants", o.variants), o.variants};
  const std::string page = html::report_page(input);
  write_file_atomically(o.html, [&](std::ostream& out) { out << page; });
  std::cout << fmt::format("wrote {} ({} bytes)\n", o.html, page.size());
  throw CommandResult{0};
}

}  // namespace

void register_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Write the HTML report of a saved JSON report (counterexamples animated)");
  cmd->add_option("report", o->report, "A report of mrdfs verify --json or mrdfs sample --json")->required();
  cmd->add_option("--html", o->html, "Write the HTML page to this file (atomically)")->type_name("OUT.html");
  cmd->add_option("--variants", o->variants,
                  "A verify report of the same sweep under several --variant values: the variant x claim matrix\n"
                  "(default: the matrix of REPORT's own rows)");
  cmd->footer(
      "The page is one self-contained file (no network; its script, style sheet and drawings\n"
      "inline): the claims table, the variant x claim matrix, the tightness table (reports of\n"
      "verify --tightness), and every refuted claim's smallest counterexample animated step by\n"
      "step (play, pause, step, a slider; a vertex's device on hover or click; the step where the\n"
      "claim breaks marked, with its explanation and the replay command). docs/html-report.md.\n\n"
      "Exit status: 0 the page was written; 2 the report is unreadable, not JSON, lacks a field\n"
      "(the message names the file and the field), or a counterexample does not replay (nothing\n"
      "is written).\n\n"
      "Example:\n"
      "  mrdfs verify --json report.json\n"
      "  mrdfs report report.json --html report.html");
  cmd->callback([o] { run_report(*o); });
}

}  // namespace mrdfs::cli
