// The Python module `mrdfs` (docs/python.md): mrdfs-verify's reference model
// and certification for a user's pytest, in process. It declares the names,
// arguments and documentation; calls.cpp does the work.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <sstream>

#include "calls.hpp"
#include "sweeps.hpp"
#include "mrdfs/model/errors.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mrdfs::python {

namespace {

// A trace argument is the JSON Lines text itself (it starts with '{') or a
// path to a file holding it (str or os.PathLike). Returns (text, source).
std::pair<std::string, std::string> trace_text(const py::object& trace) {
  std::string path;
  if (py::isinstance<py::str>(trace)) {
    std::string text = trace.cast<std::string>();
    std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') return {text, "<trace>"};
    path = text;
  } else if (py::hasattr(trace, "__fspath__")) {
    path = py::str(py::module_::import("os").attr("fspath")(trace)).cast<std::string>();
  } else {
    throw py::type_error("trace: expected the JSON Lines text of a trace, or a path to a trace file");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read this file");
  std::ostringstream text;
  text << in.rdbuf();
  return {text.str(), path};
}

std::vector<std::string> specs_of(const py::object& instances) {
  if (py::isinstance<py::str>(instances)) return {instances.cast<std::string>()};
  std::vector<std::string> specs;
  for (const py::handle& spec : instances) {
    if (!py::isinstance<py::str>(spec)) throw py::type_error("instances: expected a spec or a list of specs (str)");
    specs.push_back(spec.cast<std::string>());
  }
  return specs;
}

std::vector<std::size_t> robots_of(const py::object& robots) {
  std::vector<long long> ks;
  if (py::isinstance<py::int_>(robots))
    ks.push_back(robots.cast<long long>());
  else
    for (const py::handle& k : robots) {
      if (!py::isinstance<py::int_>(k)) throw py::type_error("robots: expected a number of robots or a list of them");
      ks.push_back(k.cast<long long>());
    }
  std::vector<std::size_t> out;
  for (long long k : ks) {
    if (k < 1) throw InputError(fmt::format("robots: {} robots: expected 1 to 254", k));
    out.push_back(static_cast<std::size_t>(k));
  }
  return out;
}

// A setting given as the command spells it (str), or as a number or a list
// of numbers or names (robots=[1, 2], variant=["canonical", "async"]):
// returns the command's text for it, the items joined by commas.
std::string setting_text(const py::object& value) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))
    return py::str(value).cast<std::string>();
  std::string text;
  for (const py::handle& item : value) text += (text.empty() ? "" : ",") + py::str(item).cast<std::string>();
  return text;
}

std::string name_of(const py::object& robot_class) {
  if (py::hasattr(robot_class, "__qualname__")) {
    std::string name = py::str(robot_class.attr("__qualname__")).cast<std::string>();
    if (py::hasattr(robot_class, "__module__") && !robot_class.attr("__module__").is_none())
      name = py::str(robot_class.attr("__module__")).cast<std::string>() + "." + name;
    return name;
  }
  return py::repr(robot_class).cast<std::string>();
}

}  // namespace

PYBIND11_MODULE(_mrdfs, m) {
  m.doc() =
      "mrdfs-verify's reference model of Multi-Robot Depth-First Search (Brass et al.) in Python:\n"
      "simulate and replay executions, certify traces, certify your own robots in process\n"
      "under every announcement order, and run the exhaustive sweeps of `mrdfs verify` and the\n"
      "mutation analysis of `mrdfs mutants` (docs/python.md).";
  m.attr("__version__") = MRDFS_VERSION;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Execution>(m, "Execution",
                        "One execution of MR-DFS, simulated or replayed, under any reading (the run `mrdfs simulate`\n"
                        "and `mrdfs replay` give).")
      .def_readonly("instance", &Execution::instance, "The spec simulated, or the trace's source")
      .def_readonly("robots", &Execution::robots, "k")
      .def_readonly("edges", &Execution::edges, "The graph's edges (u, v) by edge id; ports follow this order")
      .def_readonly("root", &Execution::root)
      .def_readonly("variant", &Execution::variant, "The reading, e.g. 'canonical', 'async+crash:1'")
      .def_readonly("algorithm", &Execution::algorithm, "1 (graphs) or 2 (trees)")
      .def_readonly("policy", &Execution::policy, "Who resolved the choices (a trace's header says)")
      .def_readonly("timed", &Execution::timed, "The reading has a clock (not async, not erase-finished)")
      .def_readonly("complete", &Execution::complete, "True iff every robot terminated or crashed")
      .def_readonly("lasso", &Execution::lasso, "Replayed: a lasso whose loop closes (the run never terminates)")
      .def_readonly("exploration_time", &Execution::exploration_time,
                    "t_c, the last finishing time: under a clock once complete, else None")
      .def_readonly("finish_times", &Execution::finish_times, "By robot, under a clock (0: crashed), else None")
      .def_readonly("multiplicity", &Execution::multiplicity, "By edge id: how many distinct robots used it")
      .def_readonly("moves", &Execution::moves, "Edge traversals by all robots together")
      .def_readonly("steps", &Execution::steps, "Steps of time taken (synchronous readings; 0 under async)")
      .def_readonly("events", &Execution::events,
                    "Async: events; synchronous readings: crashes and erasures between steps")
      .def_readonly("work", &Execution::work, "By robot: its edge traversals (a bounce's way back is one)")
      .def_readonly("status", &Execution::status, "By robot at the end: 'terminated', 'crashed' or 'live'")
      .def_readonly("positions", &Execution::positions,
                    "positions[t][i]: robot i's vertex after step line t; async: after n events (n = 0: the\n"
                    "start), None while it travels")
      .def_readonly("trace", &Execution::trace, "The execution as a JSON Lines trace (docs/trace-format.md)")
      .def("__repr__", [](const Execution& x) {
        std::string what;
        if (x.lasso)
          what = "a lasso, it never terminates";
        else if (!x.complete)
          what = x.timed || x.steps > 0 ? fmt::format("incomplete after {} steps", x.steps)
                                        : fmt::format("incomplete after {} events", x.events);
        else if (x.exploration_time)
          what = fmt::format("t_c = {}", *x.exploration_time);
        else
          what = fmt::format("complete, work {}", fmt::join(x.work, " "));
        return fmt::format("<mrdfs.Execution {} k={} {}: {}>", x.instance, x.robots, x.variant, what);
      });

  py::class_<DepartureRecord>(m, "Departure", "The first move that departs from the model.")
      .def_readonly("instance", &DepartureRecord::instance, "The instance spec (live) or the trace's source")
      .def_readonly("robots", &DepartureRecord::robots, "k")
      .def_readonly("run", &DepartureRecord::run, "The run's number (live; 0 for a trace)")
      .def_readonly("time", &DepartureRecord::time, "The time of the announcements that departed")
      .def_readonly("robot", &DepartureRecord::robot)
      .def_readonly("vertex", &DepartureRecord::vertex)
      .def_readonly("device", &DepartureRecord::device, "The device at the vertex before the move, in words")
      .def_readonly("allowed", &DepartureRecord::allowed, "What the model allowed the robot there")
      .def_readonly("rule", &DepartureRecord::rule, "The rule broken, with the paper's line")
      .def_readonly("message", &DepartureRecord::message, "One sentence a user can act on")
      .def("__repr__", [](const DepartureRecord& d) { return "<mrdfs.Departure " + d.message + ">"; });

  py::class_<TraceVerdict>(m, "TraceCertificate", "The certificate of one trace.")
      .def_readonly("source", &TraceVerdict::source)
      .def_readonly("verdict", &TraceVerdict::verdict, "'conforms', 'departs' or 'incomplete'")
      .def_readonly("conforms", &TraceVerdict::conforms, "Every step is the model's and every robot terminated")
      .def_readonly("complete", &TraceVerdict::complete, "The trace ends with every robot terminated")
      .def_readonly("robots", &TraceVerdict::robots)
      .def_readonly("steps_checked", &TraceVerdict::steps_checked)
      .def_readonly("events_checked", &TraceVerdict::events_checked)
      .def_readonly("departure", &TraceVerdict::departure, "The first departing move, or None")
      .def_readonly("claims", &TraceVerdict::claims,
                    "On a trace whose steps conform: claim id -> 'holds', 'fails', 'not applicable' or 'unknown'")
      .def_readonly("explanations", &TraceVerdict::explanations, "Claim id -> why it fails on this execution")
      .def("__repr__", [](const TraceVerdict& v) {
        return fmt::format("<mrdfs.TraceCertificate {} {}: {}{}>", v.source, v.verdict,
                           v.events_checked && !v.steps_checked ? fmt::format("{} events checked", v.events_checked)
                                                                : fmt::format("{} steps checked", v.steps_checked),
                           v.departure ? ": " + v.departure->message : "");
      });

  py::class_<Certificate>(m, "Certificate",
                          "The certificate of live, in-process certification. Its truth value is True only for\n"
                          "the verdicts 'conforms' and 'sampled': at least one check ran, no run departed, and\n"
                          "no check was cut short (docs/python.md, \"The certificate\").")
      .def_readonly("implementation", &Certificate::implementation)
      .def_readonly("instances", &Certificate::instances, "The specs certified on")
      .def_readonly("robots", &Certificate::robots, "The numbers of robots certified with")
      .def_readonly("variant", &Certificate::variant)
      .def_readonly("algorithm", &Certificate::algorithm)
      .def_readonly("orders", &Certificate::orders, "'all', 'interleavings', 'sample' or 'pct:D'")
      .def_readonly("verdict", &Certificate::verdict,
                    "'conforms' (every order of at least one check), 'sampled' (orders sampled as asked),\n"
                    "'partial' (a check stopped at max_runs), 'nothing checked', 'departs' or 'fails'")
      .def_property_readonly("conforms", [](const Certificate& c) { return c.verdict == "conforms"; },
                             "verdict == 'conforms': checked, exhaustive, and no departure")
      .def_readonly("checked", &Certificate::checked, "At least one instance x k check ran")
      .def_readonly("exhaustive", &Certificate::exhaustive,
                    "At least one check ran and every check tried every order (async: every equivalence class)")
      .def_readonly("interrupted", &Certificate::interrupted)
      .def_readonly("summary", &Certificate::summary, "The line `mrdfs certify --exec` prints")
      .def_readonly("instance_count", &Certificate::instance_count, "Instances streamed")
      .def_readonly("dropped", &Certificate::dropped, "Instances not checked: not trees, under algorithm=2")
      .def_readonly("checks", &Certificate::checks, "Instance x k pairs certified")
      .def_readonly("capped_checks", &Certificate::capped_checks, "Checks stopped at max_runs with orders left")
      .def_readonly("runs", &Certificate::runs)
      .def_readonly("steps", &Certificate::steps, "Steps checked (synchronous readings)")
      .def_readonly("events", &Certificate::events, "Events checked (async)")
      .def_readonly("decisions", &Certificate::decisions, "Decisions checked")
      .def_readonly("crashes", &Certificate::crashes, "Crashes the world made (crash:f)")
      .def_property_readonly("all_announcement_orders", [](const Certificate& c) { return c.exhaustive; },
                             "The same as exhaustive")
      .def_readonly("coverage", &Certificate::coverage, "Rule name -> the decisions that exercised it")
      .def_readonly("never_reached", &Certificate::never_reached, "The rules no decision exercised, in words")
      .def_readonly("departure", &Certificate::departure, "The first wrong move, or None")
      .def_readonly("failure", &Certificate::failure,
                    "A raised exception, a malformed answer or a run that does not terminate, or None")
      .def_readonly("traceback", &Certificate::traceback, "The Python traceback of a raised exception, or None")
      .def("__bool__", [](const Certificate& c) { return c.verdict == "conforms" || c.verdict == "sampled"; })
      .def("__repr__", [](const Certificate& c) {
        const std::string what = c.departure ? ": " + c.departure->message : c.failure ? ": " + *c.failure : "";
        return fmt::format("<mrdfs.Certificate {} {} (checked={}, exhaustive={}): {}{}>", c.implementation,
                           c.verdict, c.checked ? "True" : "False", c.exhaustive ? "True" : "False", c.summary, what);
      });

  m.def(
      "simulate",
      [](const std::string& instance, std::size_t robots, const std::string& policy, std::uint64_t seed,
         const std::string& variant, int algorithm, std::uint64_t max_steps) {
        return simulate(instance, robots, policy, seed, variant, algorithm, max_steps);
      },
      "instance"_a, "robots"_a, py::kw_only(), "policy"_a = "first", "seed"_a = 1, "variant"_a = "canonical",
      "algorithm"_a = 1, "max_steps"_a = 0,
      "Runs MR-DFS once on the instance the spec names (mrdfs help instances) with `robots` robots\n"
      "under the reading `variant` (any of mrdfs help variants: async, crash:f, erase-finished:m ...),\n"
      "every choice resolved by `policy`: 'first', 'random' (seeded) or 'homogeneous'; under async\n"
      "'first' (the lowest robot acts first, no faults) or 'random' (any possible event, faults\n"
      "included). The same run, trace and numbers as `mrdfs simulate`. Stops after max_steps steps\n"
      "or events (0: 8e + 16 steps, 16ek + 64 events). Returns an Execution; raises InputError for\n"
      "bad arguments.");
  m.def(
      "replay", [](const py::object& trace) { auto [text, source] = trace_text(trace); return replay(text, source); },
      "trace"_a,
      "Replays a trace (its JSON Lines text, or a path to it; format v1 or v2: async events, faults,\n"
      "lassos) through the model, verifying every line, as `mrdfs replay` does. Returns an Execution;\n"
      "raises InputError naming the line and the rule where it does not replay.");
  m.def(
      "certify_trace",
      [](const py::object& trace) { auto [text, source] = trace_text(trace); return certify_trace(text, source); },
      "trace"_a,
      "Certifies a trace written by another implementation (its JSON Lines text, or a path to it):\n"
      "is every joint move one the model allows? On a conforming trace, also evaluates the paper's\n"
      "claims on that execution. Returns a TraceCertificate; raises InputError if it cannot be read.");
  m.def(
      "certify",
      [](py::object robot_class, const py::object& instances, const py::object& robots, const std::string& variant,
         int algorithm, const std::string& orders, std::uint64_t max_runs, std::uint64_t seed,
         const py::object& name) {
        std::string implementation = name.is_none() ? name_of(robot_class) : py::str(name).cast<std::string>();
        return certify(std::move(robot_class), specs_of(instances), robots_of(robots), variant, algorithm, orders,
                       max_runs, seed, std::move(implementation));
      },
      "robot_class"_a, "instances"_a, "robots"_a = std::vector<int>{1, 2, 3}, py::kw_only(),
      "variant"_a = "canonical", "algorithm"_a = 1, "orders"_a = "all", "max_runs"_a = 1000, "seed"_a = 1,
      "name"_a = py::none(),
      "Certifies your robots in process against the model. robot_class() makes one robot (called k\n"
      "times at the start of every run, so memories start empty); robot.decide(observation) returns\n"
      "the port it takes, or None to terminate. The observation is the live protocol's 'decide'\n"
      "message as a dict (docs/certify-protocol.md); under crash:f a crashed robot's crashed(message)\n"
      "is called if it has one. Every instance of `instances` (specs) is played with each number of\n"
      "robots, under every order (orders='all': every announcement order, under variant='async' one\n"
      "run per equivalence class of event orders; at most max_runs runs per instance and k), or\n"
      "sampled ones (orders='sample' or 'pct:D', seeded). Stops at the first wrong move or failure;\n"
      "an exception raised by decide is a failure of the robots. Returns a Certificate, true only if\n"
      "its verdict is 'conforms' or 'sampled'. Raises InputError for what `mrdfs certify` refuses\n"
      "(its words), TypeError for a robot_class that is not a class with decide().");
  py::class_<SweepVerdicts>(m, "SweepReport",
                            "What a verify sweep found (the JSON report of `mrdfs verify --json`). Its truth value\n"
                            "is True only for exit_code 0: the sweep ran to the end and every claim checked holds\n"
                            "(docs/python.md, \"Sweeps\").")
      .def_readonly("specs", &SweepVerdicts::specs)
      .def_readonly("complete", &SweepVerdicts::complete, "Every instance was searched to the end")
      .def_readonly("stopped_by", &SweepVerdicts::stopped_by, "Why not ('max-states', 'time-limit', ...), or ''")
      .def_readonly("exit_code", &SweepVerdicts::exit_code,
                    "`mrdfs verify`'s: 0 every claim holds, 1 a counterexample, 3 incomplete")
      .def_readonly("claims", &SweepVerdicts::claims,
                    "Claim id -> the sweep's verdict: 'holds', 'fails', 'unknown' or 'not applicable' (as the\n"
                    "report says: 'holds' only where every search it needs ran to the end)")
      .def_readonly("instances", &SweepVerdicts::instances, "Instances searched")
      .def_readonly("table", &SweepVerdicts::table, "The claims table `mrdfs verify` prints")
      .def_readonly("json", &SweepVerdicts::json, "The JSON report (docs/report-format.md)")
      .def("__bool__", [](const SweepVerdicts& v) { return v.exit_code == 0; })
      .def("__repr__", [](const SweepVerdicts& v) {
        return fmt::format("<mrdfs.SweepReport {} instances, {}, exit code {}>", v.instances,
                           v.complete ? "complete" : "incomplete (" + v.stopped_by + ")", v.exit_code);
      });
  py::class_<MutantVerdict>(m, "Mutant", "One seeded fault of the model in the kill matrix.")
      .def_readonly("name", &MutantVerdict::name)
      .def_readonly("summary", &MutantVerdict::summary)
      .def_readonly("meant_for", &MutantVerdict::meant_for, "The reading where the fault is meant to show")
      .def_readonly("killed_under", &MutantVerdict::killed_under, "The readings that killed it")
      .def_readonly("killed_by", &MutantVerdict::killed_by,
                    "Column (claim id, 'no-termination', 'certify') -> instances it was killed on")
      .def_readonly("examples", &MutantVerdict::examples, "Reading -> the first instance and what killed it there")
      .def_readonly("survives", &MutantVerdict::survives, "No reading killed it (on the instances finished)")
      .def("__repr__", [](const MutantVerdict& x) {
        return fmt::format("<mrdfs.Mutant {} {}>", x.name, x.survives ? "survives" : "killed");
      });
  py::class_<MutationVerdicts>(m, "KillMatrix", "The kill matrix of `mrdfs mutants`.")
      .def_readonly("specs", &MutationVerdicts::specs)
      .def_readonly("variants", &MutationVerdicts::variants, "The readings each mutant was checked under")
      .def_readonly("mutants", &MutationVerdicts::mutants)
      .def_readonly("killed", &MutationVerdicts::killed)
      .def_readonly("survivors", &MutationVerdicts::survivors)
      .def_readonly("complete", &MutationVerdicts::complete,
                    "False if stopped: a mutant not killed so far may be killed by the rest")
      .def_readonly("exit_code", &MutationVerdicts::exit_code,
                    "`mrdfs mutants`'s: 0 every mutant killed, 1 a survivor, 3 incomplete")
      .def_readonly("json", &MutationVerdicts::json, "`mrdfs mutants --json`")
      .def("__repr__", [](const MutationVerdicts& v) {
        return fmt::format("<mrdfs.KillMatrix {} of {} killed>", v.killed, v.mutants.size());
      });
  py::class_<ClaimInfo>(m, "Claim", "A claim of the paper that verify checks (`mrdfs claims`).")
      .def_readonly("id", &ClaimInfo::id)
      .def_readonly("scope", &ClaimInfo::scope, "'trees' or 'graphs'")
      .def_readonly("when", &ClaimInfo::when, "When it is checked: per step, at the end of each execution, ...")
      .def_readonly("statement", &ClaimInfo::statement, "The paper's words, or the reading encoded")
      .def("__repr__", [](const ClaimInfo& c) { return "<mrdfs.Claim " + c.id + ">"; });

  m.def(
      "verify",
      [](const py::object& instances, const py::object& robots, const py::object& variant, const std::string& claims,
         const std::string& reductions, std::uint64_t max_states, const std::optional<std::string>& max_memory,
         const py::object& time_limit, std::size_t jobs, const std::string& shard, bool tightness,
         const py::object& counterexamples) {
        checker::SweepSettings settings{setting_text(robots), setting_text(variant),  reductions,
                                        std::to_string(max_states), max_memory, setting_text(time_limit),
                                        std::to_string(jobs), shard};
        const std::vector<std::string> specs = specs_of(instances);
        const std::string directory = counterexamples.is_none() ? "" : setting_text(py::module_::import("os").attr("fspath")(counterexamples));
        py::gil_scoped_release release;  // the sweep calls no Python
        return verify(specs, claims, settings, tightness, directory);
      },
      "instances"_a, "robots"_a = "1..3", py::kw_only(), "variant"_a = "canonical", "claims"_a = "all",
      "reductions"_a = "robot-symmetry,automorphisms,partial-order", "max_states"_a = 0, "max_memory"_a = py::none(),
      "time_limit"_a = 0, "jobs"_a = 0, "shard"_a = "0/1", "tightness"_a = false, "counterexamples"_a = py::none(),
      "Checks the paper's claims exhaustively over every execution of every instance of `instances`\n"
      "(specs), as `mrdfs verify` does: the same sweep, report and verdicts. robots: K, 'A..B', a\n"
      "comma-separated list or a list of ints; variant: a reading (mrdfs help variants) or several,\n"
      "comma-separated or as a list; claims: 'all', 'none' or ids; max_states, max_memory ('2G'),\n"
      "time_limit (seconds) stop searches as the command's options do, and a sweep so stopped is\n"
      "incomplete: its unfinished claims are 'unknown', never 'holds'. jobs: worker threads (0: one\n"
      "per core). counterexamples: a directory for each failing claim's smallest counterexample\n"
      "(CLAIM.trace.jsonl, CLAIM.dot). Returns a SweepReport, true only if exit_code is 0. Raises\n"
      "InputError with the command's words (naming its options) for what it refuses.");
  m.def(
      "mutants",
      [](const py::object& instances, const py::object& robots, const py::object& variants, std::uint64_t max_states) {
        const std::vector<std::string> specs = specs_of(instances);
        const std::string robots_text = setting_text(robots), variants_text = setting_text(variants);
        py::gil_scoped_release release;  // the analysis calls no Python
        return mutants(specs, robots_text, variants_text, max_states);
      },
      "instances"_a = std::vector<std::string>{"trees:e=1..4", "graphs:n=2..3"}, "robots"_a = "1..3", py::kw_only(),
      "variants"_a = "canonical,async,crash:1,async+crash:1,erase-finished:1,async+erase-finished:inf,durations:1,durations:2",
      "max_states"_a = 200000,
      "Mutation analysis, as `mrdfs mutants` does: every seeded fault of the model under every reading\n"
      "of `variants`, over the instances, killed when a claim fails on it where the reading's canonical\n"
      "rules pass, when a search does not end within max_states states, or when one of its executions\n"
      "fails certification (timed readings). robots: K or 'A..B'. Returns the KillMatrix. Raises\n"
      "InputError with the command's words.");
  m.def("claims", &claim_catalogue, "Returns the claims verify checks (`mrdfs claims`), in the paper's order.");
  m.def("instances", [](const py::object& specs) { return instance_names(specs_of(specs)); }, "specs"_a,
        "Returns the name of every instance the specs describe (a spec naming exactly it), in order.");
}

}  // namespace mrdfs::python
