// `mrdfs certify TRACE...`: checks traces written by another implementation
// against the reference model, move by move, and writes a certificate.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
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
  std::string exec;
  std::string robots = "1..3";
  std::string variant = "canonical";
  int algorithm = 1;
  std::uint64_t max_runs = 1000;
  double timeout = 10;
  std::string orders = "all";
  std::uint64_t seed = 1;
};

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

// Live certification: drive the implementation over every instance and k.
int run_live(const CertifyOptions& o) {
  auto [k_min, k_max] = parse_robot_range(o.robots);
  if (o.orders != "all" && o.orders != "sample")
    throw InputError("--orders " + o.orders + ": expected all or sample");
  const OrderSearch search = o.orders == "all" ? OrderSearch::all : OrderSearch::sample;
  Rules rules = parse_rules(o.variant, o.algorithm);
  generators::InstanceSource source = generators::InstanceSource::parse(o.traces);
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
  std::uint64_t runs = 0, steps = 0, decisions = 0, instances = 0, checked = 0;
  bool exhaustive = true;
  std::string cases;
  generators::Instance instance;
  while (!bad && source.next(instance)) {
    ++instances;
    if (rules.algorithm == Algorithm::tree && !instance.graph.is_tree()) continue;
    for (std::size_t k = k_min; k <= k_max && !bad; ++k) {
      Model model(instance.graph, k, rules);
      LiveResult r = certify_live(model, instance.name, *started, o.max_runs, runs + 1, search, o.seed);
      ++checked;
      runs += r.runs;
      steps += r.steps;
      decisions += r.decisions;
      exhaustive = exhaustive && r.exhaustive && search == OrderSearch::all;
      std::string failure = r.departure ? r.departure->message : r.failure;
      cases += junit_case(fmt::format("{} k={}", instance.name, k), failure);
      if (!r.conforms) bad = std::move(r);
    }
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
                                {"runs", runs},
                                {"steps_checked", steps},
                                {"decisions_checked", decisions},
                                {"orders", o.orders},
                                {"all_announcement_orders", exhaustive},
                                {"verdict", !bad ? "conforms" : bad->departure ? "departs" : "fails"}};
  if (bad) {
    if (bad->departure) {
      const Departure& d = *bad->departure;
      certificate["departure"] = {{"instance", bad->instance}, {"robots", bad->robots}, {"time", d.time},
                                  {"robot", d.robot},         {"vertex", d.vertex},    {"device", d.device},
                                  {"allowed", d.allowed},     {"rule", d.rule},        {"message", d.message}};
      std::cout << "DEPARTS from the model: " << d.message << "\n  " << d.device << "\n  the model allowed: "
                << d.allowed << "\n";
    } else {
      certificate["failure"] = bad->failure;
      std::cout << "FAILED: " << bad->failure << "\n";
    }
  }
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << certificate.dump(2) << '\n'; });
  if (!o.junit_out.empty()) write_junit(o.junit_out, name, checked, bad ? 1 : 0, cases);
  std::cout << fmt::format("certify: {}: {} on {} instance x k checks ({} runs, {} steps, {} decisions){}\n", name,
                           !bad ? "conforms" : bad->departure ? "DEPARTS" : "FAILS", checked, runs, steps, decisions,
                           exhaustive ? ", every announcement order tried"
                                      : search == OrderSearch::all ? ", runs capped by --max-runs"
                                                                   : ", announcement orders sampled");
  return bad ? 1 : 0;
}

int run_certify(const CertifyOptions& o) {
  if (!o.exec.empty()) return run_live(o);
  nlohmann::json runs = nlohmann::json::array();
  std::size_t conforming = 0, departing = 0, incomplete = 0, steps = 0;
  std::string junit_cases;
  // Read every trace first: an unreadable or malformed one is bad input (exit 2)
  // and nothing is written.
  std::vector<Trace> traces;
  for (const std::string& path : o.traces) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot read this file");
    traces.push_back(read_trace(in, path));
  }
  for (std::size_t t = 0; t < traces.size(); ++t) {
    const std::string& path = o.traces[t];
    const Trace& trace = traces[t];
    Model model(trace.header.graph, trace.header.robots, trace.header.rules);
    TraceCertificate c = certify_trace(model, trace);
    steps += c.steps_checked;
    std::string verdict = !c.conforms ? "departs" : c.complete ? "conforms" : "incomplete";
    nlohmann::json run = {{"trace", path},
                          {"robots", model.robots()},
                          {"edges", model.graph().edge_count()},
                          {"variant", model.rules().variant_name()},
                          {"algorithm", static_cast<int>(model.rules().algorithm)},
                          {"steps_checked", c.steps_checked},
                          {"verdict", verdict}};
    std::string failure;
    if (c.departure) {
      const Departure& d = *c.departure;
      run["departure"] = {{"time", d.time}, {"robot", d.robot},   {"vertex", d.vertex},
                          {"device", d.device}, {"allowed", d.allowed}, {"rule", d.rule},
                          {"message", d.message}};
      std::cout << fmt::format("{}: DEPARTS from the model at {}\n", path, d.message);
      if (!d.device.empty()) std::cout << "  " << d.device << "\n";
      if (!d.allowed.empty()) std::cout << "  the model allowed: " << d.allowed << "\n";
      failure = d.message;
      ++departing;
    } else if (!c.complete) {
      std::cout << fmt::format("{}: incomplete: {} steps conform, but the trace ends before every "
                               "robot has terminated\n",
                               path, c.steps_checked);
      failure = "incomplete trace";
      ++incomplete;
    } else {
      std::cout << fmt::format("{}: conforms ({} steps, k = {}, {})\n", path, c.steps_checked,
                               model.robots(), model.rules().variant_name());
      ++conforming;
    }
    if (c.conforms) {
      // The paper's claims on this execution: findings about the paper, not
      // about the implementation, so they do not change the verdict.
      auto chosen = properties::parse_claims("all");
      auto results = check_claims_on_execution(model, trace, c, properties::properties_of(chosen));
      nlohmann::json claims = nlohmann::json::object();
      for (const ClaimOnExecution& r : results) {
        claims[r.id] = std::string(checker::verdict_name(r.verdict));
        if (r.verdict == checker::Verdict::fails)
          std::cout << fmt::format("  claim {} fails on this execution: {}\n", r.id, r.explanation);
      }
      run["claims"] = claims;
    }
    junit_cases += junit_case(path, failure);
    runs.push_back(std::move(run));
  }
  std::string verdict = departing ? "departs" : incomplete ? "incomplete" : "conforms";
  nlohmann::json certificate = {{"format", "mrdfs-certificate"},
                                {"version", 1},
                                {"suite", std::string("mrdfs-verify ") + MRDFS_VERSION},
                                {"implementation", o.implementation},
                                {"mode", "trace"},
                                {"runs", traces.size()},
                                {"steps_checked", steps},
                                {"verdict", verdict},
                                {"traces", runs}};
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << certificate.dump(2) << '\n'; });
  if (!o.junit_out.empty()) write_junit(o.junit_out, o.implementation, traces.size(), departing + incomplete, junit_cases);
  std::cout << fmt::format("certify: {} of {} traces conform, {} depart, {} incomplete; {} steps checked\n",
                           conforming, traces.size(), departing, incomplete, steps);
  return departing ? 1 : incomplete ? 3 : 0;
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
      "rule broken are printed. Exit status: 0 every trace conforms and ends with every robot\n"
      "terminated, 1 a trace departs from the model, 2 a trace cannot be read, 3 a trace conforms\n"
      "but ends early (incomplete).\n"
      "\n"
      "mrdfs certify --exec CMD SPEC... [--robots A..B]: the implementation runs as a subprocess\n"
      "speaking JSON Lines on stdin/stdout (docs/certify-protocol.md). The suite plays the world and\n"
      "asks for each robot's decision given only what a robot observes; it tries every announcement\n"
      "order the world can choose (up to --max-runs runs per instance and k). Time-outs, malformed\n"
      "answers and crashes are reported. Exit status: 0 conforms, 1 departs or fails, 2 bad input.");
  cmd->add_option("inputs", o->traces, "Trace files, or instance SPECs with --exec")
      ->required()
      ->type_name("TRACE...|SPEC...");
  cmd->add_option("--exec", o->exec, "Certify live: the command that runs the implementation")->type_name("CMD");
  cmd->add_option("--robots,-k", o->robots, "With --exec: numbers of robots, K or A..B")->capture_default_str();
  cmd->add_option("--variant", o->variant, "With --exec: the rules to certify against")->capture_default_str();
  cmd->add_option("--algorithm", o->algorithm, "With --exec: 1 (graphs) or 2 (trees only)")->capture_default_str();
  cmd->add_option("--max-runs", o->max_runs, "With --exec: at most this many runs per instance and k")
      ->capture_default_str();
  cmd->add_option("--orders", o->orders,
                  "With --exec: all = every announcement order, depth first (up to --max-runs);\n"
                  "sample = increasing robot id first, then seeded random orders")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "With --exec --orders sample: the seed")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "With --exec: seconds to wait for each answer")->capture_default_str();
  cmd->add_option("--implementation", o->implementation, "Name of the implementation, for the certificate")
      ->type_name("NAME");
  cmd->add_option("--json", o->json_out, "Write the certificate as JSON")->type_name("OUT");
  cmd->add_option("--junit", o->junit_out, "Write the result as JUnit XML")->type_name("OUT");
  cmd->callback([o] { throw CommandResult{run_certify(*o)}; });
}

}  // namespace mrdfs::cli
