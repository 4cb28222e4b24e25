// `mrdfs prove`: proves the paper's claims with Z3 (proofs/, docs/proofs.md)
// and prints one table row per proof attempt: claim, parameters, result, seconds.
// The claims, their summaries and the help text come from proofs::claims().
#include <fmt/format.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <ctime>

#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <thread>

#include "commands.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/stop_signals.hpp"
#include "mrdfs/checker/long_run.hpp"
#include "mrdfs/proofs/linear_bound.hpp"
#include "mrdfs/properties/worst_cases.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct ProveCommandOptions {
  std::vector<std::string> claims;
  proofs::ProveOptions prove;
  std::string json;
  bool details = false;
  bool progress = false;
};

// Thrown from the result callback once SIGINT or SIGTERM has come: the claim
// in progress stops after the attempt that just ended.
struct Interrupted {};

std::string claims_help() {
  std::string text = "Claims (default: all of them, in this order):\n";
  for (const proofs::Claim& c : proofs::claims())
    text += fmt::format("  {:<21} {}\n  {:<21} (reads {})\n", c.id, c.summary, "", c.parameters);
  return text;
}

void print_row(const proofs::ProofResult& r, bool details) {
  std::cout << fmt::format("{:<21} {:<14} {:<15} {:>9.3f}\n", r.claim, r.parameters, proofs::verdict_name(r.verdict),
                           r.seconds);
  if (details || r.verdict != proofs::Verdict::proved) {
    std::string text = r.detail;
    std::string indented = "    ";
    for (char c : text) {
      indented += c;
      if (c == '\n') indented += "    ";
    }
    std::cout << indented << "\n";
  }
  std::cout.flush();
}

int run_prove(ProveCommandOptions& o) {
  std::vector<const proofs::Claim*> selected;
  if (o.claims.empty()) {
    for (const proofs::Claim& c : proofs::claims()) selected.push_back(&c);
  } else {
    for (const std::string& id : o.claims) {
      const proofs::Claim* c = proofs::find_claim(id);
      if (!c) throw InputError("prove: unknown claim '" + id + "' (mrdfs prove --help lists the claims)");
      selected.push_back(c);
    }
  }
  auto require = [](unsigned value, unsigned low, unsigned high, const char* name) {
    if (value < low || value > high)
      throw InputError(fmt::format("prove: {} {} is out of range (expected {}..{})", name, value, low, high));
  };
  require(o.prove.max_j, 1, 12, "--max-j");
  require(o.prove.max_d, 1, 12, "--max-d");
  require(o.prove.max_k, 1, 19, "--max-k");  // the binomial sum at a = K needs (K+1)! in 64 bits
  require(o.prove.max_edges, 1, 7, "--max-edges");
  require(o.prove.max_robots, 1, 4, "--max-robots");
  require(o.prove.max_vertices, 2, 12, "--max-vertices");

  std::cout << fmt::format("{:<21} {:<14} {:<15} {:>9}\n", "claim", "parameters", "result", "seconds");
  // SIGINT and SIGTERM stop after the attempt in progress (a Z3 query ends
  // within --timeout): the rows so far and the partial report stand (exit 3).
  proofs::WaitedStopSignals signals;
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (o.progress || terminal) progress.emplace("prove", "claims", "attempts", selected.size(), 0, terminal);
  std::vector<proofs::ProofResult> all;
  std::size_t claims_done = 0;
  o.prove.on_result = [&](const proofs::ProofResult& r) {
    print_row(r, o.details);
    all.push_back(r);
    if (progress) progress->update(claims_done, all.size());
    if (signals.raised()) throw Interrupted{};
  };
  bool interrupted = false;
  for (const proofs::Claim* c : selected) {
    if (signals.raised()) {
      interrupted = true;
      break;
    }
    try {
      c->run(o.prove);
    } catch (const Interrupted&) {
      interrupted = true;
      break;
    }
    ++claims_done;
    if (progress) progress->update(claims_done, all.size());
  }
  if (progress) progress->finish();
  std::vector<proofs::Verdict> verdicts;
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const proofs::ProofResult& r : all) {
    verdicts.push_back(r.verdict);
    ++counts[static_cast<int>(r.verdict)];
  }
  const proofs::Verdict overall = proofs::combine(verdicts);
  int exit_code = overall == proofs::Verdict::proved ? 0 : overall == proofs::Verdict::counterexample ? 1 : 3;
  // Interrupted: not every attempt was made, so nothing is proved in all.
  if (interrupted && exit_code == 0) exit_code = 3;
  std::cout << fmt::format("{} proved, {} counterexample, {} unknown, {} timeout\n", counts[0], counts[1], counts[2],
                           counts[3]);
  if (interrupted)
    std::cout << fmt::format("incomplete: interrupted after {} attempts, {} of {} claims finished\n", all.size(),
                             claims_done, selected.size());
  if (!o.json.empty()) {
    nlohmann::json report;
    report["timeout_seconds"] = o.prove.timeout_seconds;
    report["max_j"] = o.prove.max_j;
    report["max_d"] = o.prove.max_d;
    report["max_k"] = o.prove.max_k;
    report["exit_code"] = exit_code;
    report["complete"] = !interrupted;
    if (interrupted) report["stopped_by"] = "interrupted";
    report["results"] = nlohmann::json::array();
    for (const proofs::ProofResult& r : all)
      report["results"].push_back({{"claim", r.claim},
                                   {"parameters", r.parameters},
                                   {"result", std::string(proofs::verdict_name(r.verdict))},
                                   {"seconds", r.seconds},
                                   {"detail", r.detail}});
    write_file_atomically(o.json, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  }
  return exit_code;
}

// `mrdfs prove linear-bound`: Section V's linear bound, fitted by Z3's
// optimizer to the worst case of every rooted tree up to --max-edges edges and
// checked on the trees up to --check-edges (proofs/linear_bound.hpp).
struct LinearBoundOptions {
  std::size_t robots = 0;
  std::size_t max_edges = 12;
  std::size_t check_edges = 0;  // 0: max_edges + 3
  std::size_t jobs = 0;
  unsigned timeout_seconds = 60;
  std::string json;
  bool table = false;
};

std::vector<proofs::WorstCase> searched_worst_cases(const LinearBoundOptions& o, std::size_t from, std::size_t to,
                                                    std::vector<properties::InstanceWorstCase>& raw) {
  const std::size_t jobs = o.jobs != 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  raw = properties::worst_cases(instance_feed({fmt::format("trees:e={}..{}", from, to)}), o.robots, Rules{}, jobs);
  std::vector<proofs::WorstCase> out;
  for (const properties::InstanceWorstCase& w : raw) {
    if (!w.complete) {
      std::cout << fmt::format("incomplete: the search of {} stopped ({}); no bound is fitted\n", w.instance,
                               w.stopped_by);
      throw CommandResult{3};
    }
    out.push_back({w.instance, w.edges, w.radius, w.time});
  }
  return out;
}

nlohmann::json fit_json(const proofs::LinearFit& fit, const std::vector<properties::InstanceWorstCase>& raw) {
  nlohmann::json j = {{"objective", std::string(proofs::objective_name(fit.objective))},
                      {"result", std::string(proofs::verdict_name(fit.verdict))},
                      {"certificate", fit.certificate},
                      {"seconds", fit.seconds}};
  if (fit.bound) {
    j["a"] = proofs::fraction_text(fit.bound->a);
    j["b"] = proofs::fraction_text(fit.bound->b);
    j["c"] = proofs::fraction_text(fit.bound->c);
    j["total_slack"] = proofs::fraction_text(fit.total_slack);
    // The first kTightListed tight trees with their executions, and how many there are.
    constexpr std::size_t kTightListed = 20;
    j["tight_count"] = fit.tight.size();
    nlohmann::json tight = nlohmann::json::array();
    for (std::size_t n = 0; n < fit.tight.size() && n < kTightListed; ++n) {
      const std::size_t i = fit.tight[n];
      tight.push_back({{"instance", raw[i].instance},
                       {"edges", raw[i].edges},
                       {"radius", raw[i].radius},
                       {"time", raw[i].time},
                       {"joint_moves", checker::joint_moves_json(raw[i].execution)}});
    }
    j["tight"] = tight;
  }
  return j;
}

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

int run_linear_bound(LinearBoundOptions& o) {
  if (o.robots < 1 || o.robots > 8) throw InputError(fmt::format("prove linear-bound: --robots {} is out of range (expected 1..8)", o.robots));
  if (o.max_edges < 1 || o.max_edges > 16)
    throw InputError(fmt::format("prove linear-bound: --max-edges {} is out of range (expected 1..16)", o.max_edges));
  const std::size_t check_to = o.check_edges != 0 ? o.check_edges : o.max_edges + 3;
  if (check_to < o.max_edges || check_to > 18)
    throw InputError(fmt::format("prove linear-bound: --check-edges {} is out of range (expected {}..18)", check_to,
                                 o.max_edges));
  const unsigned timeout_ms = o.timeout_seconds * 1000;
  const std::uint64_t k = o.robots;
  std::vector<properties::InstanceWorstCase> raw;
  proofs::Stopwatch watch;
  const std::vector<proofs::WorstCase> fitted = searched_worst_cases(o, 1, o.max_edges, raw);
  const double search_seconds = watch.seconds();
  std::cout << fmt::format("Section V's linear bound for k = {}: the worst t_c (every execution) of every rooted tree "
                           "with 1..{} edges ({} trees, searched in {:.1f} s)\n",
                           k, o.max_edges, fitted.size(), search_seconds);
  const proofs::LinearBoundResult result = proofs::fit_linear_bound(fitted, k, timeout_ms);
  print_fit(result.least_slack, raw);
  print_fit(result.lexicographic, raw);
  std::cout << fmt::format("    ({})\n", result.without_necessary_conditions);
  std::vector<proofs::Verdict> verdicts{result.least_slack.verdict, result.lexicographic.verdict};
  nlohmann::json checks = nlohmann::json::array();
  std::vector<proofs::ProofResult> valid;
  for (const proofs::LinearFit* fit : {&result.least_slack, &result.lexicographic})
    if (fit->bound) {
      valid.push_back(proofs::check_dominates_lower_bound(*fit->bound, k, timeout_ms));
      verdicts.push_back(valid.back().verdict);
      std::cout << fmt::format("    {}: {}\n", proofs::objective_name(fit->objective), valid.back().detail);
    }
  bool violated = false;
  if (check_to > o.max_edges) {
    std::vector<properties::InstanceWorstCase> further_raw;
    const std::vector<proofs::WorstCase> further = searched_worst_cases(o, o.max_edges + 1, check_to, further_raw);
    for (const proofs::LinearFit* fit : {&result.least_slack, &result.lexicographic}) {
      if (!fit->bound) continue;
      nlohmann::json c = {{"objective", std::string(proofs::objective_name(fit->objective))},
                          {"edges", {o.max_edges + 1, check_to}},
                          {"trees", further.size()}};
      if (std::optional<std::size_t> i = proofs::first_violation(*fit->bound, further, k)) {
        violated = true;
        const auto& w = further_raw[*i];
        const proofs::Fraction b = fit->bound->at(w.edges, w.radius, k);
        std::cout << fmt::format("check on every tree with {}..{} edges ({} trees): {} FAILS on {} (e = {}, r = {}): "
                                 "t_c = {} > {}\n",
                                 o.max_edges + 1, check_to, further.size(), proofs::objective_name(fit->objective),
                                 w.instance, w.edges, w.radius, w.time, proofs::fraction_text(b));
        c["holds"] = false;
        c["counterexample"] = {{"instance", w.instance}, {"edges", w.edges},      {"radius", w.radius},
                               {"time", w.time},         {"bound", proofs::fraction_text(b)},
                               {"joint_moves", checker::joint_moves_json(w.execution)}};
      } else {
        std::cout << fmt::format("check on every tree with {}..{} edges ({} trees): {} holds\n", o.max_edges + 1,
                                 check_to, further.size(), proofs::objective_name(fit->objective));
        c["holds"] = true;
      }
      checks.push_back(c);
    }
  }
  // Per (e, r): the worst case against the lower bound, Theorem 2 and the fits.
  const auto cells = proofs::worst_by_class(fitted);
  nlohmann::json comparison = nlohmann::json::array();
  double widest_gap = 0, worst_ratio = 0;
  std::string ratio_at, gap_at;
  if (o.table)
    std::cout << fmt::format("{:>3} {:>3} {:>6} {:>6} {:>9} {:>9} {:>10} {:>10}\n", "e", "r", "trees", "worst",
                             "max(2e/k,2r)", "theorem2", "least-slack", "lex");
  for (const auto& [er, c] : cells) {
    const auto [e, r] = er;
    const Rational lower = lower_bound(e, r, k, true);
    const std::optional<Rational> t2 = theorem2_bound(e, r, k);
    auto fit_value = [&](const proofs::LinearFit& f) {
      return f.bound ? proofs::fraction_text(f.bound->at(e, r, k)) : std::string("-");
    };
    if (t2) {
      const double gap = t2->value() - static_cast<double>(c.worst);
      const double ratio = t2->value() / static_cast<double>(c.worst);
      if (ratio > worst_ratio) worst_ratio = ratio, ratio_at = fmt::format("e = {}, r = {}", e, r);
      if (gap > widest_gap) widest_gap = gap, gap_at = fmt::format("e = {}, r = {}", e, r);
    }
    comparison.push_back({{"edges", e},
                          {"radius", r},
                          {"trees", c.trees},
                          {"worst", c.worst},
                          {"lower_bound", fmt::format("{}/{}", lower.p, lower.q)},
                          {"theorem2", t2 ? fmt::format("{}/{}", t2->p, t2->q) : std::string()},
                          {"least_slack", fit_value(result.least_slack)},
                          {"lexicographic", fit_value(result.lexicographic)}});
    if (o.table)
      std::cout << fmt::format("{:>3} {:>3} {:>6} {:>6} {:>12.3f} {:>9.3f} {:>11} {:>10}\n", e, r, c.trees, c.worst,
                               lower.value(), t2 ? t2->value() : 0.0, fit_value(result.least_slack),
                               fit_value(result.lexicographic));
  }
  if (!ratio_at.empty())
    std::cout << fmt::format("Theorem 2's bound against the worst t_c: up to {:.3f} times it (at {}), up to {:.3f} "
                             "above it (at {})\n",
                             worst_ratio, ratio_at, widest_gap, gap_at);
  const proofs::Verdict overall = proofs::combine(verdicts);
  const int exit_code = overall == proofs::Verdict::counterexample || violated ? 1
                        : overall == proofs::Verdict::proved                 ? 0
                                                                             : 3;
  if (!o.json.empty()) {
    nlohmann::json j = {{"robots", k},
                        {"max_edges", o.max_edges},
                        {"check_edges", check_to},
                        {"trees", fitted.size()},
                        {"search_seconds", search_seconds},
                        {"least_slack", fit_json(result.least_slack, raw)},
                        {"lexicographic", fit_json(result.lexicographic, raw)},
                        {"without_necessary_conditions", result.without_necessary_conditions},
                        {"checks", checks},
                        {"comparison", comparison},
                        {"exit_code", exit_code}};
    nlohmann::json v = nlohmann::json::array();
    for (const proofs::ProofResult& p : valid)
      v.push_back({{"result", std::string(proofs::verdict_name(p.verdict))}, {"detail", p.detail}});
    j["dominates_lower_bound"] = v;
    write_file_atomically(o.json, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  }
  return exit_code;
}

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
  cmd->add_option("--robots,-k", o->robots, "Number of robots k")->required()->type_name("K");
  cmd->add_option("--max-edges", o->max_edges, "Fit on every rooted tree with 1..N edges (1..16)")
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--check-edges", o->check_edges,
                  "Check the bounds on every tree with N+1..M edges (default N+3; M = N: no check)")
      ->type_name("M");
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores)");
  cmd->add_option("--timeout", o->timeout_seconds, "Z3 timeout per query, in seconds (0 = none)")
      ->capture_default_str()
      ->type_name("S");
  cmd->add_option("--json", o->json, "Also write the bounds, certificates, tight trees and checks as JSON")
      ->type_name("OUT");
  cmd->add_flag("--table", o->table,
                "Print, per (e, r), the worst t_c against max(2e/k, 2r), Theorem 2's bound and the two fits");
  cmd->callback([o] { throw CommandResult{run_linear_bound(*o)}; });
}

}  // namespace

void register_prove(CLI::App& app) {
  auto o = std::make_shared<ProveCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "prove",
      "Prove claims of the paper with Z3 and print one row per proof attempt.\n"
      "Each claim is proved by asserting its negation: unsat = proved (for every instance\n"
      "the parameters describe); sat = counterexample, printed (for Lemma 3 a schedule of\n"
      "announcements at one vertex, replayed on a spider through the model before it is\n"
      "called a counterexample); unknown or timeout = Z3 gave up, never counted as proved.\n"
      "Columns: claim, parameters (j robots at a vertex with d outgoing edges; k robots;\n"
      "a of the binomial sum), result, seconds. Details follow every row that is not\n"
      "proved. Encodings, assumptions and measured ranges: docs/proofs.md.\n\n" +
          claims_help() +
          "\nSIGINT or SIGTERM stops after the attempt in progress (at most --timeout seconds; a second one ends\n"
          "at once): the rows so far are printed, the summary says \"incomplete\", and --json is written\n"
          "with \"complete\": false. Progress goes to stderr on a terminal, or with --progress.");
  cmd->footer(exit_status({{0, "every attempt proved"},
                           {1, "a counterexample"},
                           {2, "bad usage or input"},
                           {3, "some attempt unknown or timed out and none a counterexample, or interrupted"}}));
  cmd->add_option("claims", o->claims, "Claim ids to prove (default: all)")->type_name("CLAIM...");
  cmd->add_option("--max-j", o->prove.max_j, "Lemma 3: prove for j = 1..J robots reaching the vertex")
      ->capture_default_str()
      ->type_name("J");
  cmd->add_option("--max-d", o->prove.max_d, "Lemma 3: prove for d = 1..D outgoing edges")
      ->capture_default_str()
      ->type_name("D");
  cmd->add_option("--max-k", o->prove.max_k,
                  "Lemma 5, Theorem 2: prove for k = 1..K robots (binomial sum: a = 0..K)")
      ->capture_default_str()
      ->type_name("K");
  cmd->add_option("--max-edges", o->prove.max_edges, "offline-optimum: all trees with 1..E edges")
      ->capture_default_str()
      ->type_name("E");
  cmd->add_option("--max-robots", o->prove.max_robots, "offline-optimum: k = 1..R robots")
      ->capture_default_str()
      ->type_name("R");
  cmd->add_option("--max-vertices", o->prove.max_vertices,
                  "bmc-theorem1, bmc-theorem3: all trees with 2..N vertices, every execution")
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--timeout", o->prove.timeout_seconds, "Z3 timeout per query, in seconds (0 = none)")
      ->capture_default_str()
      ->type_name("S");
  add_json_option(*cmd, o->json, "every result, with its detail,");
  cmd->add_flag("--progress", o->progress,
                "Report progress on stderr (claims done, attempts, rate) as plain lines every 10 s; on by\n"
                "default, rewritten in place, when stderr is a terminal");
  cmd->add_flag("--details", o->details, "Print the detail of proved rows too (the abstraction that proved it)");
  register_linear_bound(*cmd);
  cmd->callback([o] { throw CommandResult{run_prove(*o)}; });
}

}  // namespace mrdfs::cli
