// `mrdfs prove linear-bound`: Section V's conjecture, the tightest linear
// bound on the worst case of every rooted tree, fitted by Z3's optimizer and
// checked further out (experiments/linear_bound_study.hpp). This file parses
// the options, calls the study and prints what it found.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/experiments/linear_bound_study.hpp"
#include "mrdfs/proofs/linear_bound.hpp"
#include "mrdfs/properties/worst_cases.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

// `mrdfs prove linear-bound`: Section V's linear bound, fitted by Z3's
// optimizer to the worst case of every rooted tree up to --max-edges edges and
// checked on the trees up to --check-edges (experiments/linear_bound_study.hpp).
struct LinearBoundOptions {
  experiments::LinearBoundSettings study;
  std::string json;
  bool table = false;
};

void print_fit(const proofs::LinearFit& fit, const std::vector<properties::InstanceWorstCase>& raw) {
  std::cout << fmt::format("{}: ", proofs::objective_name(fit.objective));
  if (!fit.bound) {
    std::cout << fmt::format("{}\n    {}\n", proofs::verdict_name(fit.verdict), fit.certificate);
    return;
  }
  std::cout << fmt::format("t <= {}   [{}]\n    {}\n", fit.bound->text(),
                           fit.verdict == proofs::Verdict::proved ? "optimal" : proofs::verdict_name(fit.verdict),
                           fit.certificate);
  std::cout << fmt::format("    tight on {} of the {} trees", fit.tight.size(), raw.size());
  for (std::size_t n = 0; n < fit.tight.size() && n < 5; ++n) {
    const auto& w = raw[fit.tight[n]];
    std::cout << fmt::format("{} {} (e = {}, r = {}, t = {})", n ? "," : ":", w.instance, w.edges, w.radius, w.time);
  }
  std::cout << (fit.tight.size() > 5 ? ", ...\n" : "\n");
}

// Prints the fits, Z3's answers on them and what dominates the lower bound.
void print_fits(const experiments::LinearBoundStudy& s) {
  std::cout << fmt::format("Section V's linear bound for k = {}: the worst t_c (every execution) of every rooted tree "
                           "with 1..{} edges ({} trees, searched in {:.1f} s)\n",
                           s.settings.robots, s.settings.max_edges, s.fitted.size(), s.search_seconds);
  print_fit(s.result.least_slack, s.raw);
  print_fit(s.result.lexicographic, s.raw);
  std::cout << fmt::format("    ({})\n", s.result.without_necessary_conditions);
  std::size_t n = 0;
  for (const proofs::LinearFit* fit : {&s.result.least_slack, &s.result.lexicographic})
    if (fit->bound) std::cout << fmt::format("    {}: {}\n", proofs::objective_name(fit->objective), s.dominates[n++].detail);
}

// Prints each bound's check on the larger trees.
void print_checks(const experiments::LinearBoundStudy& s) {
  const std::size_t from = s.settings.max_edges + 1;
  for (const experiments::BoundCheck& c : s.checks) {
    if (!c.violation) {
      std::cout << fmt::format("check on every tree with {}..{} edges ({} trees): {} holds\n", from, s.check_to,
                               s.further.size(), proofs::objective_name(c.objective));
      continue;
    }
    const auto& w = s.further_raw[*c.violation];
    std::cout << fmt::format("check on every tree with {}..{} edges ({} trees): {} FAILS on {} (e = {}, r = {}): "
                             "t_c = {} > {}\n",
                             from, s.check_to, s.further.size(), proofs::objective_name(c.objective), w.instance,
                             w.edges, w.radius, w.time, proofs::fraction_text(c.bound_there));
  }
}

// Prints, with --table, the worst case per (e, r) against the bounds; then
// how far Theorem 2's bound is above the worst cases.
void print_comparison(const experiments::LinearBoundStudy& s, bool table) {
  double widest_gap = 0, worst_ratio = 0;
  std::string ratio_at, gap_at;
  if (table)
    std::cout << fmt::format("{:>3} {:>3} {:>6} {:>6} {:>9} {:>9} {:>10} {:>10}\n", "e", "r", "trees", "worst",
                             "max(2e/k,2r)", "theorem2", "least-slack", "lex");
  for (const experiments::ClassComparison& c : s.comparison) {
    if (c.theorem2) {
      const double gap = c.theorem2->value() - static_cast<double>(c.worst);
      const double ratio = c.theorem2->value() / static_cast<double>(c.worst);
      if (ratio > worst_ratio) worst_ratio = ratio, ratio_at = fmt::format("e = {}, r = {}", c.edges, c.radius);
      if (gap > widest_gap) widest_gap = gap, gap_at = fmt::format("e = {}, r = {}", c.edges, c.radius);
    }
    if (table)
      std::cout << fmt::format("{:>3} {:>3} {:>6} {:>6} {:>12.3f} {:>9.3f} {:>11} {:>10}\n", c.edges, c.radius,
                               c.trees, c.worst, c.lower.value(), c.theorem2 ? c.theorem2->value() : 0.0,
                               c.least_slack, c.lexicographic);
  }
  if (!ratio_at.empty())
    std::cout << fmt::format("Theorem 2's bound against the worst t_c: up to {:.3f} times it (at {}), up to {:.3f} "
                             "above it (at {})\n",
                             worst_ratio, ratio_at, widest_gap, gap_at);
}

int run_linear_bound(LinearBoundOptions& o) {
  const experiments::LinearBoundStudy study = experiments::linear_bound_study(o.study);
  if (study.fitted_done) print_fits(study);
  if (study.stopped) {
    std::cout << fmt::format("incomplete: {}; no bound is fitted\n", *study.stopped);
    return 3;
  }
  print_checks(study);
  print_comparison(study, o.table);
  if (!o.json.empty()) {
    const nlohmann::json j = experiments::linear_bound_json(study);
    write_file_atomically(o.json, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  }
  return study.exit_code;
}

}  // namespace

void register_linear_bound(CLI::App& prove) {
  auto o = std::make_shared<LinearBoundOptions>();
  CLI::App* cmd = prove.add_subcommand(
      "linear-bound",
      "Section V's conjecture: the tightest linear bound t_c <= a e/k + b r + c on the worst case\n"
      "(every execution) of every rooted tree with 1..--max-edges edges, for one k. Z3's optimizer\n"
      "(nuZ) fits two: the least total slack over the trees, and the lexicographically least\n"
      "(a, then b, then c), each certified optimal by the solver (\"a better bound exists\" is\n"
      "unsat). Both must also dominate max(2e/k, 2r), as every bound valid on all trees must.\n"
      "Prints the bounds, their tight trees and Z3's answers, then checks the bounds on every tree\n"
      "with --max-edges+1..--check-edges edges. docs/proofs.md, \"Section V's linear bound\".\n"
      "Exit status: 0 both optimal and holding further out, 1 a bound fails on a larger tree,\n"
      "2 bad input, 3 Z3 gave up or a search was stopped.");
  cmd->add_option("--robots,-k", o->study.robots, "Number of robots k")->required()->type_name("K");
  cmd->add_option("--max-edges", o->study.max_edges, "Fit on every rooted tree with 1..N edges (1..16)")
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--check-edges", o->study.check_edges,
                  "Check the bounds on every tree with N+1..M edges (default N+3; M = N: no check)")
      ->type_name("M");
  cmd->add_option("--jobs", o->study.jobs, "Worker threads (default: the number of cores)");
  cmd->add_option("--timeout", o->study.timeout_seconds, "Z3 timeout per query, in seconds (0 = none)")
      ->capture_default_str()
      ->type_name("S");
  cmd->add_option("--json", o->json, "Also write the bounds, certificates, tight trees and checks as JSON")
      ->type_name("OUT");
  cmd->add_flag("--table", o->table,
                "Print, per (e, r), the worst t_c against max(2e/k, 2r), Theorem 2's bound and the two fits");
  cmd->callback([o] { throw CommandResult{run_linear_bound(*o)}; });
}


}  // namespace mrdfs::cli
