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

#include "commands.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/claims.hpp"
#include "long_run.hpp"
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

// SIGINT and SIGTERM for `prove`, taken by a thread of their own while every
// other thread blocks them. Z3 installs a SIGINT handler of its own around
// each check, and proofs/ runs two checks at once in two threads: a SIGINT
// delivered there would only cancel one query (and can reach a handler of a
// check already over). Blocked, the signals never reach a handler; the first
// sets raised(), the second ends the process at once (128 + the signal).
class WaitedStopSignals {
 public:
  WaitedStopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &previous_);
    thread_ = std::thread([this] {
      const timespec tick{0, 100'000'000};
      while (!done_) {
        const int signal = sigtimedwait(&set_, nullptr, &tick);
        if (signal < 0) continue;
        if (raised_) _exit(128 + signal);
        raised_ = true;
        std::cerr << fmt::format("\nmrdfs: {}: stopping after the proof attempt in progress; the partial report "
                                 "follows (again to quit at once)\n",
                                 signal == SIGINT ? "SIGINT" : "SIGTERM");
      }
    });
  }
  ~WaitedStopSignals() {
    done_ = true;
    thread_.join();
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  WaitedStopSignals(const WaitedStopSignals&) = delete;
  WaitedStopSignals& operator=(const WaitedStopSignals&) = delete;
  bool raised() const { return raised_; }

 private:
  sigset_t set_{}, previous_{};
  std::atomic<bool> done_{false}, raised_{false};
  std::thread thread_;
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
  WaitedStopSignals signals;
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
  cmd->callback([o] { throw CommandResult{run_prove(*o)}; });
}

}  // namespace mrdfs::cli
