// `mrdfs certify TRACE...` and `mrdfs certify --exec CMD SPEC...`: checks
// another implementation against the reference model, from the traces it
// wrote or live, decision by decision, and writes a certificate.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/checker/certify.hpp"
#include "mrdfs/checker/live.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/model/errors.hpp"
#include "options.hpp"
#include "output.hpp"
#include "subprocess_implementation.hpp"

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
  std::uint64_t max_runs = 1000;
  double timeout = 10;
  std::string timeout_text = "10";
  std::string orders = "all";
  std::uint64_t seed = 1;
  std::string claims = "all";  // the claims of the paper evaluated on each conforming execution
};

// Returns "1 step", "2 steps", ...
std::string counted(std::uint64_t n, std::string_view noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_junit(const std::string& path, const std::string& suite, std::size_t tests, std::size_t failures,
                 const std::string& cases) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << fmt::format("<testsuites><testsuite name=\"mrdfs certify: {}\" tests=\"{}\" failures=\"{}\">\n",
                       xml_escape(suite), tests, failures)
        << cases << "</testsuite></testsuites>\n";
  });
}

std::string junit_case(const std::string& name, const std::string& failure) {
  return fmt::format("    <testcase classname=\"mrdfs.certify\" name=\"{}\">{}</testcase>\n", xml_escape(name),
                     failure.empty() ? "" : fmt::format("<failure message=\"{}\"/>", xml_escape(failure)));
}

nlohmann::json departure_json(const Departure& d) {
  return {{"time", d.time},       {"robot", d.robot}, {"vertex", d.vertex},  {"device", d.device},
          {"allowed", d.allowed}, {"rule", d.rule},   {"message", d.message}};
}

void print_departure(const Departure& d) {
  if (!d.device.empty()) std::cout << "  " << d.device << "\n";
  if (!d.allowed.empty()) std::cout << "  the model allowed: " << d.allowed << "\n";
  std::cout << "  rule: " << d.rule << "\n";
}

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

// The claims over all checks of a live certification, by claim.
struct ClaimTotal {
  std::uint64_t runs = 0, fails = 0;
  std::string first_failure;
};

// Live certification: drive the implementation over every instance and k.
int run_live(const CertifyOptions& o) {
  if (o.exec.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError("--exec: the command is empty (expected the command that runs the implementation)");
  auto [k_min, k_max] = parse_robot_range(o.robots);
  if (o.orders != "all" && o.orders != "sample")
    throw InputError("--orders " + o.orders + ": expected all or sample");
  if (o.max_runs == 0) throw InputError("--max-runs 0: expected at least 1 run per instance and k");
  const OrderSearch search = o.orders == "all" ? OrderSearch::all : OrderSearch::sample;
  Rules rules = parse_rules(o.variant, o.algorithm);
  if (rules.erase_finished > 0)
    throw InputError("--variant " + o.variant + ": live certification does not take erase-finished (its runs need "
                     "not end, so a run could not be told from an implementation that never stops); certify its "
                     "traces instead");
  if (rules.durations > 0)
    throw InputError("--variant " + o.variant + ": live certification does not take durations:D (the protocol "
                     "asks robots for decisions, and a traversal's duration is no robot's decision); certify its "
                     "traces instead (trace format v2 records each traversal's duration)");
  generators::InstanceSource source = generators::InstanceSource::parse(o.traces);
  const std::vector<const checker::Property*> claims = properties::properties_of(properties::parse_claims(o.claims));
  std::unique_ptr<SubprocessImplementation> started;
  std::optional<LiveResult> bad;
  try {
    started = std::make_unique<SubprocessImplementation>(o.exec, o.timeout);
  } catch (const ImplementationFailure& failure) {
    bad = LiveResult{};
    bad->failure = failure.what();
  }
  const std::string name = o.implementation != "unnamed implementation" ? o.implementation
                           : started                                    ? started->name()
                                                                        : o.exec;
  std::uint64_t runs = 0, steps = 0, events = 0, decisions = 0, instances = 0, checked = 0, capped = 0,
                conforming = 0;
  std::map<std::string, ClaimTotal> totals;
  std::string cases;
  generators::Instance instance;
  while (!bad && source.next(instance)) {
    ++instances;
    if (rules.algorithm == Algorithm::tree && !instance.graph.is_tree()) continue;
    for (std::size_t k = k_min; k <= k_max && !bad; ++k) {
      Model model(instance.graph, k, rules);
      LiveResult r = certify_live(model, instance.name, *started, o.max_runs, runs + 1, search, o.seed, claims);
      ++checked;
      runs += r.runs;
      steps += r.steps;
      events += r.events;
      decisions += r.decisions;
      if (r.capped) ++capped;
      std::string failure =
          r.departure ? fmt::format("run {} on {} (k = {}): {}", r.run, r.instance, r.robots, r.departure->message)
                      : r.failure;
      cases += junit_case(fmt::format("{} k={}", instance.name, k), failure);
      for (const ClaimTally& c : r.claims) {
        ClaimTotal& total = totals[c.id];
        total.runs += c.runs;
        if (c.fails > 0 && total.fails == 0)
          total.first_failure = fmt::format("{} (k = {}) {}", instance.name, k, c.first_failure);
        total.fails += c.fails;
      }
      if (r.conforms)
        ++conforming;
      else
        bad = std::move(r);
    }
  }
  if (!bad && started) {
    // A last answer nobody asked for, written after the last request.
    try {
      started->check_unasked(true);
    } catch (const ImplementationFailure& failure) {
      bad = LiveResult{};
      bad->failure = failure.what();
    }
  }
  nlohmann::json claims_json = nlohmann::json::object();
  for (const auto& [id, total] : totals) {
    nlohmann::json c = {{"runs", total.runs}, {"fails", total.fails}};
    c["verdict"] = total.runs == 0 ? "not applicable" : total.fails ? "fails" : "holds";
    if (total.fails) c["first_failure"] = total.first_failure;
    claims_json[id] = c;
  }
  nlohmann::json certificate = {{"format", "mrdfs-certificate"},
                                {"version", 1},
                                {"suite", std::string("mrdfs-verify ") + MRDFS_VERSION},
                                {"implementation", name},
                                {"mode", "live"},
                                {"command", o.exec},
                                {"instances", o.traces},
                                {"robots", o.robots},
                                {"variant", rules.variant_name()},
                                {"algorithm", static_cast<int>(rules.algorithm)},
                                {"instance_count", instances},
                                {"checks", checked},
                                {"checks_conforming", conforming},
                                {"checks_capped", capped},
                                {"runs", runs},
                                {"steps_checked", steps},
                                {"events_checked", events},
                                {"decisions_checked", decisions},
                                {"orders", o.orders},
                                {"max_runs", o.max_runs},
                                {"all_announcement_orders",
                                 !bad && search == OrderSearch::all && capped == 0 && checked > 0},
                                {"claims", claims_json},
                                {"verdict", !bad ? "conforms" : bad->departure ? "departs" : "fails"}};
  if (bad) {
    if (bad->departure) {
      const Departure& d = *bad->departure;
      nlohmann::json j = departure_json(d);
      j["instance"] = bad->instance;
      j["robots"] = bad->robots;
      j["run"] = bad->run;
      certificate["departure"] = j;
      std::cout << fmt::format("DEPARTS from the model: run {} on {} (k = {}): {}\n", bad->run, bad->instance,
                               bad->robots, d.message);
      print_departure(d);
    } else {
      certificate["failure"] = bad->failure;
      std::cout << "FAILED: " << bad->failure << "\n";
    }
  }
  for (const auto& [id, total] : totals)
    if (total.fails)
      std::cout << fmt::format("  claim {} fails on {} of {} conforming runs (a finding about the paper, not a "
                               "departure); first on {}\n",
                               id, total.fails, total.runs, total.first_failure);
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << certificate.dump(2) << '\n'; });
  if (!o.junit_out.empty()) write_junit(o.junit_out, name, checked, bad ? 1 : 0, cases);
  // The summary says exactly what happened.
  const std::string done = fmt::format("{}, {}, {}", counted(runs, "run"),
                                       rules.async ? counted(events, "event") : counted(steps, "step"),
                                       counted(decisions, "decision"));
  const std::string orders_word = rules.async ? "event order" : "announcement order";
  std::string summary;
  if (!started) {
    summary = "FAILS before the first run (no instance was checked)";
  } else if (bad) {
    summary = fmt::format("{} in run {} on {} (k = {}), after {} ({})", bad->departure ? "DEPARTS" : "FAILS",
                          bad->run, bad->instance, bad->robots, counted(conforming, "conforming instance x k check"),
                          done);
    if (!bad->departure && bad->run == 0) summary = fmt::format("FAILS after the last run ({})", done);
  } else {
    std::string how;
    if (checked == 0)
      how = "no instance x k check: no instance in scope";
    else if (search == OrderSearch::sample)
      how = fmt::format("{}s sampled ({} per instance and k)", orders_word, counted(o.max_runs, "run"));
    else if (capped == 0)
      how = "every " + orders_word + " tried";
    else if (capped == checked)
      how = fmt::format("not every {} tried: every check stopped at --max-runs {} with orders left", orders_word,
                        o.max_runs);
    else
      how = fmt::format("every {} tried on {} of {}; the other {} stopped at --max-runs {} with orders left",
                        orders_word, checked - capped, counted(checked, "check"), capped, o.max_runs);
    summary = fmt::format("conforms on {} ({}); {}", counted(checked, "instance x k check"), done, how);
  }
  std::cout << fmt::format("certify: {}: {}\n", name, summary);
  return bad ? 1 : 0;
}

// One trace's verdict in a batch.
struct TraceVerdict {
  std::string verdict;  // conforms, departs, incomplete, unreadable
  std::string failure;  // for JUnit
  nlohmann::json json;
  std::size_t steps = 0;
};

TraceVerdict certify_one(const std::string& path, std::span<const checker::Property* const> claims) {
  TraceVerdict v;
  try {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
      throw InputError(path + ": is a directory, not a trace file");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot read this file");
    Trace trace = read_trace(in, path);
    Model model(std::move(trace.header.graph), trace.header.robots, trace.header.rules);  // the trace keeps its steps
    TraceCertificate c = certify_trace(model, trace, claims);
    v.steps = c.steps_checked + c.events_checked;
    // A lasso whose loop closes is a whole (infinite) run: it conforms.
    v.verdict = !c.conforms ? "departs" : c.complete || c.lasso ? "conforms" : "incomplete";
    v.json = {{"trace", path},
              {"robots", model.robots()},
              {"edges", model.graph().edge_count()},
              {"variant", model.rules().variant_name()},
              {"algorithm", static_cast<int>(model.rules().algorithm)},
              {"trace_version", trace.version},
              {"steps_checked", c.steps_checked},
              {"events_checked", c.events_checked},
              {"lasso", c.lasso},
              {"verdict", v.verdict}};
    if (c.departure) {
      const Departure& d = *c.departure;
      v.json["departure"] = departure_json(d);
      v.json["departure"]["line"] = c.departure_line;
      std::cout << fmt::format("{}:{}: DEPARTS from the model at {} {}: {}\n", path, c.departure_line,
                               model.rules().async ? "event" : "t =", d.time, d.message);
      print_departure(d);
      v.failure = d.message;
      return v;
    }
    if (!c.complete && !c.lasso) {
      std::cout << fmt::format("{}: incomplete: {} conform, but the trace ends before every robot has "
                               "terminated\n",
                               path, counted(c.steps_checked + c.events_checked, "line"));
      v.failure = "incomplete trace";
    } else {
      std::cout << fmt::format("{}: conforms ({}{}, k = {}, {}){}\n", path,
                               model.rules().async ? counted(c.events_checked, "event") : counted(c.steps_checked, "step"),
                               !model.rules().async && c.events_checked ? ", " + counted(c.events_checked, "fault") : "",
                               model.robots(), model.rules().variant_name(),
                               c.lasso ? fmt::format("; a lasso: the loop from line {} returns to where it began, so the "
                                                     "run never terminates", trace.loop->line)
                                       : "");
    }
    // The paper's claims on this execution: findings about the paper, not
    // about the implementation, so they do not change the verdict.
    nlohmann::json results = nlohmann::json::object();
    for (const checker::ExecutionVerdict& r : c.claims) {
      results[r.id] = std::string(checker::verdict_name(r.verdict));
      if (r.verdict == checker::Verdict::fails)
        std::cout << fmt::format("  claim {} fails on this execution: {}\n", r.id, r.explanation);
    }
    v.json["claims"] = results;
  } catch (const InputError& e) {
    // Bad input in one file: that file gets its verdict, the others theirs.
    std::cerr << "mrdfs: error: " << e.what() << "\n";
    std::cout << fmt::format("{}: unreadable: {}\n", path, e.what());
    v.verdict = "unreadable";
    v.failure = e.what();
    v.json = {{"trace", path}, {"verdict", v.verdict}, {"error", e.what()}};
  }
  return v;
}

int run_certify(const CertifyOptions& o) {
  if (o.live) return run_live(o);
  const std::vector<const checker::Property*> claims = properties::properties_of(properties::parse_claims(o.claims));
  nlohmann::json runs = nlohmann::json::array();
  std::map<std::string, std::size_t> count;
  std::size_t steps = 0;
  std::string junit_cases;
  for (const std::string& path : o.traces) {
    TraceVerdict v = certify_one(path, claims);
    ++count[v.verdict];
    steps += v.steps;
    junit_cases += junit_case(path, v.failure);
    runs.push_back(std::move(v.json));
  }
  // Precedence (docs/certify.md): a departure, then an unreadable trace, then an incomplete one.
  const char* verdict = count["departs"]      ? "departs"
                        : count["unreadable"] ? "unreadable"
                        : count["incomplete"] ? "incomplete"
                                              : "conforms";
  nlohmann::json certificate = {{"format", "mrdfs-certificate"},
                                {"version", 1},
                                {"suite", std::string("mrdfs-verify ") + MRDFS_VERSION},
                                {"implementation", o.implementation},
                                {"mode", "trace"},
                                {"runs", o.traces.size()},
                                {"steps_checked", steps},
                                {"verdict", verdict},
                                {"traces", runs}};
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << certificate.dump(2) << '\n'; });
  if (!o.junit_out.empty())
    write_junit(o.junit_out, o.implementation, o.traces.size(), o.traces.size() - count["conforms"], junit_cases);
  std::cout << fmt::format("certify: {}: {} conform{}, {} depart{}, {} incomplete, {} unreadable; {} checked\n",
                           counted(o.traces.size(), "trace"), count["conforms"], count["conforms"] == 1 ? "s" : "",
                           count["departs"], count["departs"] == 1 ? "s" : "", count["incomplete"],
                           count["unreadable"], counted(steps, "step"));
  return count["departs"] ? 1 : count["unreadable"] ? 2 : count["incomplete"] ? 3 : 0;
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
      "rule broken are printed; so is a wrong end line. Every trace gets its verdict. Exit status\n"
      "(the first that applies): 1 a trace departs from the model, 2 a trace cannot be read, 3 a\n"
      "trace conforms but ends early (incomplete), 0 every trace conforms and ends with every\n"
      "robot terminated. Trace format v2 (the header's rules async, crash:f, erase-finished:m): one\n"
      "event per line (choose, arrive, crash, erase), each checked against the rules; crash and erase\n"
      "lines between the steps of the synchronous readings; a lasso ({\"loop\": true}) conforms if its\n"
      "loop returns to the world where it began.\n"
      "\n"
      "mrdfs certify --exec CMD SPEC... [--robots A..B]: the implementation runs as a subprocess\n"
      "speaking JSON Lines on stdin/stdout (docs/certify-protocol.md). The suite plays the world and\n"
      "asks for each robot's decision given only what a robot observes; it tries every announcement\n"
      "order the world can choose (up to --max-runs runs per instance and k). Time-outs, malformed\n"
      "answers, lines nobody asked for and crashes are reported; the implementation's whole process\n"
      "group is killed at the end. Every claim of the paper in scope is evaluated on each run that\n"
      "conforms. Under --variant async the suite chooses the interleaving (which robot's event comes\n"
      "next, and under async+crash:f which robot crashes) and asks a robot only when its choose event\n"
      "is scheduled (or it bounces in); --orders all tries every event order, sample seeded ones.\n"
      "Exit status: 0 conforms, 1 departs or fails, 2 bad usage or input.");
  cmd->add_option("inputs", o->traces, "Trace files, or instance SPECs with --exec")
      ->required()
      ->type_name("TRACE...|SPEC...");
  CLI::Option* exec =
      cmd->add_option("--exec", o->exec, "Certify live: the command that runs the implementation")->type_name("CMD");
  cmd->add_option("--robots,-k", o->robots, "With --exec: numbers of robots, K or A..B")->capture_default_str();
  cmd->add_option("--variant", o->variant, "With --exec: the rules to certify against")->capture_default_str();
  cmd->add_option("--algorithm", o->algorithm, "With --exec: 1 (graphs) or 2 (trees only)")->capture_default_str();
  cmd->add_option("--max-runs", o->max_runs, "With --exec: at most this many runs per instance and k")
      ->capture_default_str();
  cmd->add_option("--orders", o->orders,
                  "With --exec: all = every announcement order (async: event order), depth first (up to\n"
                  "--max-runs); sample = increasing robot id first, then seeded random orders")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "With --exec --orders sample: the seed")->capture_default_str();
  cmd->add_option("--timeout", o->timeout_text, "With --exec: seconds to wait for each answer (a positive number)")
      ->capture_default_str();
  cmd->add_option("--claims", o->claims,
                  "The claims of the paper evaluated on each conforming trace or run (a list, or all; see\n"
                  "mrdfs claims). Each costs what it costs: certification itself is linear in the trace")
      ->capture_default_str();
  cmd->add_option("--implementation", o->implementation, "Name of the implementation, for the certificate")
      ->type_name("NAME");
  cmd->add_option("--json", o->json_out, "Write the certificate as JSON")->type_name("OUT");
  cmd->add_option("--junit", o->junit_out, "Write the result as JUnit XML")->type_name("OUT");
  cmd->callback([o, exec] {
    o->live = exec->count() > 0;
    o->timeout = parse_timeout(o->timeout_text);
    throw CommandResult{run_certify(*o)};
  });
}

}  // namespace mrdfs::cli
