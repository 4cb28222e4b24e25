// `mrdfs verify`: the exhaustive checker over many instances (issue 4).
//
// Every instance of the specs is searched exhaustively (every announcement
// order and tie, SEMANTICS.md) for every robot count and rule variant given,
// and every chosen claim of the paper is evaluated on every execution. The
// claims table goes to stdout, the JSON report (docs/report-format.md) to
// --json, the smallest counterexample of each failing claim as a trace
// (docs/trace-format.md) to --counterexamples, JUnit XML to --junit; with
// --baseline the rows are compared with an earlier report, whose findings are
// then known and do not fail the run. Exit status: 0 every claim holds (with
// a baseline: every row agrees with it), 1 a counterexample (with a baseline:
// a difference from it, i.e. a new failure or a finding that went away),
// 2 bad usage or input, 3 incomplete (a limit was hit; the partial report is
// still written).
#include <fmt/format.h>

#include <charconv>
#include <chrono>
#include <fstream>
#include <map>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/report/baseline.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/report/report_reader.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/checker/sweep_settings.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/html/page.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/properties/tightness.hpp"
#include "options.hpp"
#include "output.hpp"
#include "sweep_runner.hpp"

namespace mrdfs::cli {
namespace {

struct VerifyOptions {
  std::vector<std::string> specs;
  checker::SweepSettings sweep;  // robots, variants, reductions, limits, jobs, shard
  std::string claims = "all";
  std::string json_out;
  std::string counterexamples_dir;
  std::string junit_out;
  std::string baseline;
  bool tightness = false;
  std::string html_out;
  LongRunOptions long_run;
};

// Reads the rows of a JSON report written by --json, or throws InputError
// naming the file, where in it and what was wrong.
std::map<checker::RowKey, checker::Row> read_baseline(const std::string& path) {
  return checker::read_report_text(read_json_text("--baseline", path), "--baseline " + path,
                                   checker::ReportParts::rows)
      .report.rows;
}

void run_verify(const VerifyOptions& o) {
  std::vector<std::string> specs = o.specs;
  if (specs.empty()) specs = {"trees:e=1..8", "graphs:n=2..5"};
  std::vector<const properties::Claim*> claims = properties::parse_claims(o.claims);
  std::vector<const checker::Property*> props = properties::properties_of(claims);
  std::vector<checker::ClaimLabel> labels = properties::labels_of(claims);

  checker::SweepOptions options = checker::sweep_options(o.sweep);
  if (o.tightness) options.tightness = properties::tightness_measures(options.variants);
  if (!o.counterexamples_dir.empty()) make_directory(o.counterexamples_dir);
  std::optional<std::map<checker::RowKey, checker::Row>> baseline;
  if (!o.baseline.empty()) baseline = read_baseline(o.baseline);

  // Signals, checkpoints, progress and MPI ranks (sweep_runner.hpp); only one
  // process goes on to write the report.
  LongRunOptions long_run = o.long_run;
  long_run.outputs = {{"--json", o.json_out}, {"--junit", o.junit_out}, {"--html", o.html_out}};
  std::optional<checker::SweepReport> ran = run_long_sweep(specs, props, labels, options, long_run);
  if (!ran) throw CommandResult{0};
  const checker::SweepReport& report = *ran;

  checker::print_claims_table(std::cout, report, labels);
  if (o.tightness) {
    std::cout << '\n';
    checker::print_tightness_table(std::cout, report);
    checker::print_remark3_summary(std::cout, report);
  }
  nlohmann::json j = checker::report_json(report, labels, specs);
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  if (!o.junit_out.empty())
    write_file_atomically(o.junit_out, [&](std::ostream& out) { checker::write_junit(out, report, labels); });
  if (!o.long_run.write_baseline.empty() && !checker::write_baseline(o.long_run.write_baseline, report, j))
    std::cerr << fmt::format("--write-baseline {}: not written, the run is incomplete ({})\n",
                             o.long_run.write_baseline, report.stopped_by);
  std::optional<std::size_t> baseline_differences;
  if (baseline) {
    std::vector<std::string> differences = checker::compare_rows(*baseline, report.rows);
    baseline_differences = differences.size();
    std::cout << fmt::format("baseline {}: {}\n", o.baseline,
                             differences.empty() ? "every row agrees"
                                                 : std::to_string(differences.size()) + " differences");
    for (std::size_t i = 0; i < differences.size() && i < 20; ++i) std::cout << "  " << differences[i] << '\n';
  }
  // Counterexamples, and the witnesses of existential claims.
  for (const checker::ClaimTotals& t : report.claims)
    if (t.smallest && !o.counterexamples_dir.empty())
      write_counterexample_files(o.counterexamples_dir, t.id, *t.smallest,
                                 "mrdfs verify: counterexample to " + t.smallest->instance);
  // After the traces, and never failing for a counterexample it cannot draw
  // (keep_going: the page names it instead).
  if (!o.html_out.empty())
    write_file_atomically(o.html_out, [&](std::ostream& out) {
      out << html::report_page({{j, "mrdfs verify"}, {}, "mrdfs verify", true});
    });
  if (!report.complete)
    std::cout << "incomplete: stopped by " << report.stopped_by << "; the verdicts above cover what was searched\n";
  const int code = checker::sweep_exit_code(report, baseline_differences);
  end_long_sweep(code);
  throw CommandResult{code};
}

}  // namespace

void register_verify(CLI::App& app) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Check the paper's claims exhaustively over every execution of every instance");
  std::string claim_help = "Claims to check: 'all', 'none' (the bare search) or a comma-separated list of:";
  for (const properties::Claim& c : properties::claims())
    claim_help += fmt::format("\n  {:<17} [{}] {}", c.id, checker::scope_name(c.scope), c.statement);
  std::string variant_help_text = "Rule variants, comma-separated ('+' joins flags):";
  for (const RuleVariant& v : rule_variants()) variant_help_text += fmt::format("\n  {:<15} {}", v.name, v.summary);
  cmd->add_option("spec", o->specs,
                  "Instance specs (mrdfs help instances); default: trees:e=1..8 graphs:n=2..5");
  add_robots_option(*cmd, o->sweep.robots, "Robot counts: K, A..B or a comma-separated list")->capture_default_str();
  cmd->add_option("--variant", o->sweep.variants, variant_help_text)->capture_default_str();
  cmd->add_option("--claims", o->claims, claim_help)->capture_default_str();
  cmd->add_option("--jobs", o->sweep.jobs, fmt::format("Worker threads, 1 to {} (default 0: one per core)", checker::kMaxJobs));
  add_json_option(*cmd, o->json_out, "the report (docs/report-format.md)");
  cmd->footer(exit_status({{0, "every claim checked holds, or an existential claim is confirmed by a witness (with --baseline: every row agrees with it)"},
                           {1, "a counterexample (with --baseline: a difference from it)"},
                           {2, "bad usage or input (the message names what and where)"},
                           {3, "incomplete: a limit, a signal or a lost MPI rank stopped the sweep; the partial report is written"}}));
  cmd->add_option("--reductions", o->sweep.reductions, "Reductions: 'none' or a comma-separated list of robot-symmetry, automorphisms, partial-order (async only; "
                  "execution counts are then not counted)")->capture_default_str();
  cmd->add_option("--max-states", o->sweep.max_states, "Stop a search after this many states (0: no limit)");
  cmd->add_option("--max-memory", o->sweep.max_memory, "Stop a search once the resident memory passes this size (e.g. 2G)");
  cmd->add_option("--time-limit", o->sweep.time_limit, "Stop the sweep after this many seconds (0 or inf: no limit)");
  cmd->add_option("--counterexamples", o->counterexamples_dir,
                  "Write each failing claim's smallest counterexample into this directory: CLAIM.trace.jsonl\n"
                  "(replay it with mrdfs replay) and CLAIM.dot, the violating world drawn (dot -Tsvg)");
  cmd->add_option("--shard", o->sweep.shard, "Check only instances i, i+N, i+2N, ... of the feed (i/N)")
      ->capture_default_str();
  cmd->add_option("--html", o->html_out,
                  "Write the HTML report (docs/html-report.md: tables, counterexamples animated) to this file");
  cmd->add_option("--junit", o->junit_out, "Write a JUnit XML report (one test case per claim) to this file");
  cmd->add_option("--baseline", o->baseline,
                  "Compare the rows with an earlier --json report (known findings): they do not fail the\nrun; any difference (a new failure, a finding that no longer reproduces) exits with 1");
  add_long_run_options(*cmd, o->long_run);
  cmd->add_flag("--tightness", o->tightness,
               "Also print the tightness table: per (family, size, k, variant), the largest t_c/OPT_k,\n"
               "t_c/lower bound, t_c/Theorem 2's bound and (k = 2) t_c/(e+r) over every execution of\n"
               "every tree, with the instance reaching it; then, per k, the worst t_c/OPT_k against\n"
               "Remark 3's 2 - 1/k. It is also written into the JSON report (\"tightness\").");
  cmd->callback([o] { run_verify(*o); });
}

}  // namespace mrdfs::cli
