// What the Python module `mrdfs` does, in C++: each call takes the module's
// arguments, calls the model and the checker, and returns a plain struct that
// module.cpp exposes as a Python class. This is the thin layer to adapt when
// the checker's certification interface changes (live.hpp, certify.hpp,
// trace.hpp); module.cpp only declares names and documentation.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::python {

namespace py = pybind11;

// One execution, simulated or replayed from a trace, under any reading (the
// run of checker/simulation.hpp, as `mrdfs simulate` and `mrdfs replay` see it).
struct Execution {
  std::string instance;  // the spec simulated, or the trace's source
  std::size_t robots = 0;
  std::vector<std::pair<Vertex, Vertex>> edges;  // by edge id; port order follows it
  Vertex root = 0;
  std::string variant, policy;
  int algorithm = 1;
  bool timed = true;      // the reading has a clock (not async, not erase-finished)
  bool complete = false;  // every robot terminated or crashed
  bool lasso = false;     // replayed: a lasso whose loop closes (it never terminates)
  std::optional<std::uint32_t> exploration_time;           // t_c: under a clock, once complete
  std::optional<std::vector<std::uint32_t>> finish_times;  // by robot, under a clock (0: crashed)
  std::vector<std::uint32_t> multiplicity;  // by edge id: distinct robots that used it
  std::uint64_t moves = 0, steps = 0, events = 0;
  std::vector<std::uint64_t> work;    // by robot: edge traversals
  std::vector<std::string> status;    // by robot: "terminated", "crashed" or "live"
  // Synchronous readings: positions[t][i], robot i's vertex after step line t.
  // Async: positions[n][i] after n events (n = 0: the start), None while it travels.
  std::vector<std::vector<std::optional<Vertex>>> positions;
  std::string trace;  // the execution as a JSON Lines trace
};

// The first move that departs from the model.
struct DepartureRecord {
  std::string instance;   // live: the instance spec; from a trace: the trace's source
  std::size_t robots = 0;
  std::uint64_t run = 0;  // live: the run's number (0 for a trace)
  std::uint32_t time = 0;
  RobotId robot = 0;
  Vertex vertex = 0;
  std::string device, allowed, rule, message;
};

// The certificate of one trace: are its moves the model's?
struct TraceVerdict {
  std::string source;
  std::string verdict;  // conforms | departs | incomplete
  bool conforms = false, complete = false;
  std::size_t robots = 0, steps_checked = 0;
  std::size_t events_checked = 0;  // trace format v2: event lines (async events, faults between steps)
  std::optional<DepartureRecord> departure;
  std::map<std::string, std::string> claims;        // on a conforming trace: claim id -> holds | fails | ...
  std::map<std::string, std::string> explanations;  // claim id -> why it fails
};

// The certificate of live, in-process certification (the verdict words and
// the summary are the checker's LiveCertificate's, as the CLI prints them).
struct Certificate {
  std::string implementation;
  std::vector<std::string> instances;
  std::vector<std::size_t> robots;
  std::string variant, orders;
  int algorithm = 1;
  std::uint64_t instance_count = 0, dropped = 0, checks = 0, exhaustive_checks = 0, capped_checks = 0;
  std::uint64_t runs = 0, steps = 0, events = 0, decisions = 0, crashes = 0;
  bool checked = false;      // at least one check ran
  bool exhaustive = false;   // at least one check ran and every one tried every order
  bool interrupted = false;
  std::string verdict;       // conforms | sampled | partial | nothing checked | departs | fails
  std::string summary;       // the line `mrdfs certify --exec` prints
  std::map<std::string, std::uint64_t> coverage;  // rule name -> decisions that exercised it
  std::vector<std::string> never_reached;         // the rules no decision exercised, in words
  std::optional<DepartureRecord> departure;
  std::optional<std::string> failure;
  std::optional<std::string> traceback;  // of a failure that was a Python exception
};

// Runs one execution of `policy` on the one instance `instance` names, as
// `mrdfs simulate` does (the same run, trace and numbers). Throws InputError
// for a bad spec, policy, variant or algorithm.
Execution simulate(const std::string& instance, std::size_t robots, const std::string& policy,
                   std::uint64_t seed, const std::string& variant, int algorithm, std::uint64_t max_steps);

// Replays a JSON Lines trace through the model, verifying every line, as
// `mrdfs replay` does. Throws InputError naming `source`, the line and the
// rule where it does not replay.
Execution replay(const std::string& trace, const std::string& source);

// Certifies a JSON Lines trace; on a conforming trace, evaluates every claim
// in scope on it. Throws InputError only for a trace that cannot be read.
TraceVerdict certify_trace(const std::string& trace, const std::string& source);

// Certifies the Python robots made by `robot_class` live, on every instance
// of `instances` with each k of `robots`, under every order (orders = "all":
// every announcement order, or under async one run per equivalence class of
// event orders; up to max_runs runs per instance and k) or sampled ones
// ("sample", "pct:D"). Stops at the first instance and k that do not
// conform. Throws InputError for bad arguments, with the CLI's words, and
// TypeError for a robot_class that is not a class with decide(); a
// misbehaving robot is the certificate.
Certificate certify(py::object robot_class, const std::vector<std::string>& instances,
                    const std::vector<std::size_t>& robots, const std::string& variant, int algorithm,
                    const std::string& orders, std::uint64_t max_runs, std::uint64_t seed, std::string name);

// Returns the names of the instances the specs describe, in stream order.
std::vector<std::string> instance_names(const std::vector<std::string>& specs);

}  // namespace mrdfs::python
