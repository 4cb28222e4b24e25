// `mrdfs prove`: proves the paper's claims with Z3 (proofs/, docs/proofs.md)
// and prints one table row per proof attempt: claim, parameters, result, seconds.
// The claims, their summaries and the help text come from proofs::claims().
#include <fmt/format.h>
#include <unistd.h>


#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>


#include "commands.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/prove_run.hpp"
#include "mrdfs/proofs/stop_signals.hpp"
#include "mrdfs/checker/long_run.hpp"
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
  const std::vector<const proofs::Claim*> selected = proofs::select_claims(o.claims);
  proofs::check_prove_options(o.prove);
  std::cout << fmt::format("{:<21} {:<14} {:<15} {:>9}\n", "claim", "parameters", "result", "seconds");
  // SIGINT and SIGTERM stop after the attempt in progress (a Z3 query ends
  // within --timeout): the rows so far and the partial report stand (exit 3).
  proofs::WaitedStopSignals signals;
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (o.progress || terminal) progress.emplace("prove", "claims", "attempts", selected.size(), 0, terminal);
  std::size_t printed = 0;
  const proofs::ProveRun run = proofs::prove_claims(
      selected, o.prove,
      [&](const proofs::ProveRun& so_far) {
        for (; printed < so_far.results.size(); ++printed) print_row(so_far.results[printed], o.details);
        if (progress) progress->update(so_far.claims_done, so_far.results.size());
      },
      &signals.flag());
  if (progress) progress->finish();
  std::cout << fmt::format("{} proved, {} counterexample, {} unknown, {} timeout\n", run.counts[0], run.counts[1],
                           run.counts[2], run.counts[3]);
  if (run.interrupted)
    std::cout << fmt::format("incomplete: interrupted after {} attempts, {} of {} claims finished\n",
                             run.results.size(), run.claims_done, run.claims);
  if (!o.json.empty()) {
    const nlohmann::json report = proofs::prove_json(run, o.prove);
    write_file_atomically(o.json, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  }
  return run.exit_code;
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
