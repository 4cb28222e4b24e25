// `mrdfs certify TRACE...` and `mrdfs certify --exec CMD SPEC...`: checks
// another implementation against the reference model, from the traces it
// wrote or live, decision by decision, and writes a certificate.
//
// The verdicts, their words, the summary lines, the certificate's JSON and
// its JUnit are certify/'s (live.hpp, certification.hpp), the same as the C++
// API's and the Python module's; this file parses, starts the implementation,
// handles signals and writes the files. SIGINT and SIGTERM are caught by StopSignals
// (long_run.hpp) as verify catches them, SIGHUP by HangupSignal: each stops the check in
// progress, kills and reaps the implementation's process group, and writes
// the partial certificate (exit 3).
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/checker/long_run.hpp"
#include "mrdfs/certify/certification.hpp"
#include "mrdfs/certify/live.hpp"
#include "mrdfs/generators/feeds.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/properties/registry.hpp"
#include "options.hpp"
#include "output.hpp"
#include "mrdfs/certify/subprocess_implementation.hpp"

namespace mrdfs::cli {

namespace {

struct CertifyOptions {
  std::vector<std::string> traces;  // trace files, or instance SPECs with --exec
  std::string implementation = "unnamed implementation";
  std::string json_out, junit_out;
  bool live = false;  // --exec was given (even as "")
  std::string exec;
  std::string robots = "1..3";
  std::string variant = "canonical";
  int algorithm = 1;
  bool variant_given = false, algorithm_given = false;
  std::vector<std::string> live_options_given;  // options that mean something only with --exec
  std::uint64_t max_runs = 1000;
  double timeout = 10;
  std::string timeout_text = "10";
  std::string orders = "all";
  std::uint64_t seed = 1;
  std::string claims = "all";  // the claims of the paper evaluated on each conforming execution
  bool progress = false;
};

// --timeout: seconds, a positive finite number (CLI11 reads "nan" and "inf" as numbers too).
double parse_timeout(const std::string& text) {
  double value = 0;
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    if (used != text.size()) value = 0;
  } catch (const std::exception&) {
    value = 0;
  }
  if (!std::isfinite(value) || !(value > 0))
    throw InputError("--timeout " + text + ": expected a positive number of seconds (such as 10 or 0.5)");
  return value;
}

// Live certification: drive the implementation over every instance and k.
int run_live(const CertifyOptions& o) {
  if (o.exec.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError("--exec: the command is empty (expected the command that runs the implementation)");
  const auto [k_min, k_max] = parse_robot_range(o.robots);  // k = A, A+1, ..., B: a loop
  std::vector<std::size_t> robots;
  for (std::size_t k = k_min; k <= k_max; ++k) robots.push_back(k);
  const auto orders = parse_orders(o.orders);
  if (!orders)
    throw InputError("--orders " + o.orders +
                     ": expected all, interleavings, sample or pct:D (PCT with a bug depth D from 1 to 1000)");
  if (o.max_runs == 0) throw InputError("--max-runs 0: expected at least 1 run per instance and k");
  Rules rules = parse_rules(o.variant, o.algorithm);
  if (std::optional<std::string> refusal = live_refusal(rules)) throw InputError("--variant " + o.variant + ": " + *refusal);
  generators::InstanceSource source = generators::InstanceSource::parse(o.traces);
  const std::vector<const checker::Property*> claims = properties::properties_of(properties::parse_claims(o.claims));

  StopSignals signals;  // SIGINT, SIGTERM
  HangupSignal hangup;
  auto stop = [&] { return signals.raised() || hangup.raised(); };
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (o.progress || terminal) {
    std::optional<std::uint64_t> total;
    if (std::optional<std::uint64_t> count = source.count()) total = *count * robots.size();
    progress.emplace("certify", "checks", "runs", total, 0, terminal);
  }

  LiveCertificate certificate;
  certificate.rules = rules;
  std::unique_ptr<SubprocessImplementation> started;
  std::string hello_failure;
  try {
    started = std::make_unique<SubprocessImplementation>(o.exec, o.timeout, stop);
  } catch (const ImplementationFailure& failure) {
    hello_failure = failure.what();
  } catch (const CertificationStopped&) {
    certificate.interrupted = true;
  }
  const std::string name = o.implementation != "unnamed implementation" ? o.implementation
                           : started                                    ? started->name()
                                                                        : o.exec;
  LiveJUnit junit;
  if (started) {
    LiveOptions options;
    options.orders = orders->first;
    options.pct_depth = orders->second;
    options.max_runs = o.max_runs;
    options.seed = o.seed;
    options.properties = claims;
    options.stop = stop;
    std::uint64_t runs_before = 0, checks_before = 0;
    if (progress)
      options.progress = [&](std::uint64_t runs) { progress->update(checks_before, runs_before + runs); };
    auto after_check = [&](const LiveCertificate& c, const LiveResult& r) {
      runs_before = c.runs;
      checks_before = c.checks;
      if (progress) progress->update(checks_before, runs_before);
      junit.add(r, o.max_runs);
    };
    certificate = certify_live_instances(generators::named_graphs(source), robots, rules, *started, options, after_check);
    if (!certificate.bad && !certificate.interrupted) {
      // A last answer nobody asked for, written after the last request.
      try {
        started->check_unasked(true);
      } catch (const ImplementationFailure& failure) {
        LiveResult late;
        late.failure = failure.what();
        certificate.bad = late;
      }
    }
  }
  if (progress) progress->finish();
  if (!hello_failure.empty()) {
    LiveResult failed;
    failed.failure = hello_failure;
    certificate.bad = failed;
  }
  const LiveVerdict verdict = certificate.verdict();
  print_live_findings(std::cout, certificate);
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) {
      out << live_certificate_json({name, o.exec, o.traces, o.robots, hello_failure.empty()}, certificate).dump(2) << '\n';
    });
  if (!o.junit_out.empty())
    write_file_atomically(o.junit_out, [&](std::ostream& out) { out << junit.xml(name, certificate); });
  std::string summary;
  if (!hello_failure.empty())
    summary = "FAILS before the first run (no instance was checked)";
  else
    summary = certificate.summary("--max-runs");
  if (certificate.bad && !certificate.bad->departure && certificate.bad->run == 0 && started)
    summary = fmt::format("FAILS after the last run ({}, {})", counted(certificate.runs, "run"),
                          counted(certificate.decisions, "decision"));
  std::cout << fmt::format("certify: {}: {}\n", name, summary);
  return exit_status(verdict);
}

int run_traces(const CertifyOptions& o) {
  // Options of live certification mean nothing here: refuse them, as they would be ignored.
  if (!o.live_options_given.empty()) {
    std::string names;
    for (const std::string& n : o.live_options_given) names += (names.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("{}: {} only with --exec (live certification); a trace's header gives its graph, k "
                                 "and rules, and its lines the orders",
                                 names, o.live_options_given.size() == 1 ? "means something" : "mean something"));
  }
  AskedRules asked;
  asked.variant = o.variant_given;
  asked.algorithm = o.algorithm_given;
  if (asked.variant || asked.algorithm) asked.rules = parse_rules(o.variant, o.algorithm);
  const std::vector<const checker::Property*> claims = properties::properties_of(properties::parse_claims(o.claims));
  const TraceBatch batch = certify_trace_files(o.traces, claims, asked, std::cout, std::cerr);
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) {
      out << trace_certificate_json(batch, o.implementation, asked).dump(2) << '\n';
    });
  if (!o.junit_out.empty())
    write_file_atomically(o.junit_out, [&](std::ostream& out) { out << batch.junit_xml(o.implementation); });
  std::cout << "certify: " << batch.summary() << "\n";
  return batch.exit_code();
}

}  // namespace

void register_certify(CLI::App& app) {
  auto o = std::make_shared<CertifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "certify",
      "Certify another MR-DFS implementation against the reference model, from its traces or live.\n"
      "\n"
      "mrdfs certify TRACE...: traces written by the implementation.\n"
      "Each trace (docs/trace-format.md; required: the header's graph, root and robots, and per\n"
      "step t and moves) is replayed step by step: every joint move must be one the model allows\n"
      "from the current world (and recorded announcements, if any, must follow the rules). At the\n"
      "first departure the step, robot, vertex, device contents, what the model allowed and the\n"
      "rule broken are printed; so is a wrong end line. Every trace gets its verdict. Trace format v2\n"
      "(the header's rules async, crash:f, erase-finished:m): one event per line (choose, arrive,\n"
      "crash, erase), each checked against the rules; crash and erase lines between the steps of the\n"
      "synchronous readings; a lasso ({\"loop\": true}) conforms if its loop returns to the world where\n"
      "it began. A trace is checked against the rules its header declares; with --variant or\n"
      "--algorithm, against those, and a header that declares others departs. The options of live\n"
      "certification are refused here. Exit status (the first that applies): 1 a trace departs,\n"
      "2 a trace cannot be read or bad usage, 3 a trace conforms but ends early (incomplete), 0 every\n"
      "trace conforms and ends with every robot terminated.\n"
      "\n"
      "mrdfs certify --exec CMD SPEC... [--robots K|A..B]: the implementation runs as a subprocess\n"
      "speaking JSON Lines on stdin/stdout (docs/certify-protocol.md). The suite plays the world and\n"
      "asks for each robot's decision given only what a robot observes. --orders all (default) tries\n"
      "every announcement order and, under crash:f, every set of robots crashing before every step;\n"
      "under --variant async, one run per equivalence class of event orders (optimal dynamic partial-\n"
      "order reduction) and every crash point. sample and pct:D sample orders (seeded). An answer\n"
      "that differs from the one given to the same history departs (nondeterminism, both runs\n"
      "named). Time-outs, malformed answers, lines nobody asked for and crashes are reported; the\n"
      "implementation's whole process group is killed at the end, and on SIGINT, SIGTERM or SIGHUP\n"
      "(the partial certificate is written). Every claim of the paper in scope is evaluated on each\n"
      "run that conforms; the certificate lists the rules of Algorithm 1 the runs exercised.\n"
      "Exit status: 0 conforms (every order tried) or sampled (as asked), 1 departs or fails, 2 bad\n"
      "usage or input, 3 partial (a check stopped at --max-runs or by a signal) or nothing checked.");
  cmd->add_option("inputs", o->traces, "Trace files, or instance SPECs with --exec")
      ->required()
      ->type_name("TRACE...|SPEC...");
  CLI::Option* exec =
      cmd->add_option("--exec", o->exec, "Certify live: the command that runs the implementation")->type_name("CMD");
  CLI::Option* robots =
      cmd->add_option("--robots,-k", o->robots, "With --exec: numbers of robots, K or A..B")->capture_default_str();
  CLI::Option* variant =
      cmd->add_option("--variant", o->variant, "The rules to certify against (traces: the header's by default)")
          ->capture_default_str();
  CLI::Option* algorithm =
      cmd->add_option("--algorithm", o->algorithm, "1 (graphs) or 2 (trees only; other instances are dropped)")
          ->capture_default_str();
  CLI::Option* max_runs =
      cmd->add_option("--max-runs", o->max_runs, "With --exec: at most this many runs per instance and k")
          ->capture_default_str();
  CLI::Option* orders =
      cmd->add_option("--orders", o->orders,
                      "With --exec: all = every order (async: one run per equivalence class, DPOR),\n"
                      "depth first up to --max-runs; interleavings = every async interleaving without\n"
                      "reduction; sample = increasing robot id first, then seeded random orders;\n"
                      "pct:D = PCT with bug depth D (seeded)")
          ->capture_default_str();
  CLI::Option* seed = cmd->add_option("--seed", o->seed, "With --exec --orders sample or pct:D: the seed")
                          ->capture_default_str();
  CLI::Option* timeout =
      cmd->add_option("--timeout", o->timeout_text, "With --exec: seconds to wait for each answer (a positive number)")
          ->capture_default_str();
  CLI::Option* progress = cmd->add_flag("--progress", o->progress,
                                        "With --exec: a progress line on stderr (always on a terminal)");
  cmd->add_option("--claims", o->claims,
                  "The claims of the paper evaluated on each conforming trace or run (a list, or all; see\n"
                  "mrdfs claims). Each costs what it costs: certification itself is linear in the trace")
      ->capture_default_str();
  cmd->add_option("--implementation", o->implementation, "Name of the implementation, for the certificate")
      ->type_name("NAME");
  cmd->add_option("--json", o->json_out, "Write the certificate as JSON")->type_name("OUT");
  cmd->add_option("--junit", o->junit_out, "Write the result as JUnit XML")->type_name("OUT");
  cmd->callback([o, exec, robots, variant, algorithm, max_runs, orders, seed, timeout, progress] {
    o->live = exec->count() > 0;
    o->variant_given = variant->count() > 0;
    o->algorithm_given = algorithm->count() > 0;
    o->live_options_given.clear();
    for (const CLI::Option* option : {robots, max_runs, orders, seed, timeout, progress})
      if (option->count() > 0) o->live_options_given.push_back(option->get_name());
    if (o->live) o->timeout = parse_timeout(o->timeout_text);
    throw CommandResult{o->live ? run_live(*o) : run_traces(*o)};
  });
}

}  // namespace mrdfs::cli
