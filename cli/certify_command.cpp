// `mrdfs certify TRACE...`: checks traces written by another implementation
// against the reference model, move by move, and writes a certificate.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/checker/certify.hpp"
#include "mrdfs/model/errors.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct CertifyOptions {
  std::vector<std::string> traces;
  std::string implementation = "unnamed implementation";
  std::string json_out, junit_out;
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

int run_certify(const CertifyOptions& o) {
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
    junit_cases += fmt::format("    <testcase classname=\"mrdfs.certify\" name=\"{}\">{}</testcase>\n",
                               xml_escape(path),
                               failure.empty() ? ""
                                               : fmt::format("<failure message=\"{}\"/>", xml_escape(failure)));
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
  if (!o.junit_out.empty())
    write_file_atomically(o.junit_out, [&](std::ostream& out) {
      out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          << fmt::format("<testsuites><testsuite name=\"mrdfs certify: {}\" tests=\"{}\" failures=\"{}\">\n",
                         xml_escape(o.implementation), traces.size(), departing + incomplete)
          << junit_cases << "</testsuite></testsuites>\n";
    });
  std::cout << fmt::format("certify: {} of {} traces conform, {} depart, {} incomplete; {} steps checked\n",
                           conforming, traces.size(), departing, incomplete, steps);
  return departing ? 1 : incomplete ? 3 : 0;
}

}  // namespace

void register_certify(CLI::App& app) {
  auto o = std::make_shared<CertifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "certify",
      "Certify traces written by another MR-DFS implementation against the reference model.\n"
      "Each trace (docs/trace-format.md; required: the header's graph, root and robots, and per\n"
      "step t and moves) is replayed step by step: every joint move must be one the model allows\n"
      "from the current world (and recorded announcements, if any, must follow the rules). At the\n"
      "first departure the step, robot, vertex, device contents, what the model allowed and the\n"
      "rule broken are printed. Exit status: 0 every trace conforms and ends with every robot\n"
      "terminated, 1 a trace departs from the model, 2 a trace cannot be read, 3 a trace conforms\n"
      "but ends early (incomplete).");
  cmd->add_option("traces", o->traces, "Trace files")->required()->type_name("TRACE...");
  cmd->add_option("--implementation", o->implementation, "Name of the implementation, for the certificate")
      ->type_name("NAME");
  cmd->add_option("--json", o->json_out, "Write the certificate as JSON")->type_name("OUT");
  cmd->add_option("--junit", o->junit_out, "Write the result as JUnit XML")->type_name("OUT");
  cmd->callback([o] { throw CommandResult{run_certify(*o)}; });
}

}  // namespace mrdfs::cli
