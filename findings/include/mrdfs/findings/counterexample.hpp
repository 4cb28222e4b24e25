// A counterexample of a report (or an existential claim's witness) made into
// the trace `mrdfs verify --counterexamples` writes for it, and replayed
// through the model as `mrdfs replay` replays that trace: the instance it
// runs on (the graph the report records, or the one its spec names in reports
// written before graphs were recorded), its joint moves with their faults, or
// its events under async, and a lasso's loop. The pages (findings/, html/)
// show what this replay observes, so a page and `mrdfs replay` can never
// disagree about a counterexample.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::findings {

// Returns the graph of a report's counterexample: its "graph" field if
// present, else the instance its "instance" spec names. Throws InputError
// naming `source` if neither gives a graph.
Graph counterexample_graph(const nlohmann::json& counterexample, const std::string& source);

// Returns "5 vertices, root 4, edges 0-2, 0-3, ..." for the pages.
std::string edges_text(const Graph& graph);

// Returns the counterexample of a report (docs/report-format.md) as the
// search wrote it: `joint_moves` ("crash": the robot crashes before that
// step), `erasures`, `events` (async), `loop_start`, `time` and
// `explanation`. Throws InputError naming `source` and the field for anything
// malformed or out of range for `model`.
checker::Counterexample parse_counterexample(const nlohmann::json& counterexample, const Model& model,
                                             const std::string& source);

// A counterexample as a trace.
struct CounterexampleTrace {
  Model model;
  std::string source;  // "counterexample of CLAIM on INSTANCE", for messages
  std::string text;    // the JSON Lines `mrdfs verify --counterexamples` writes
  Trace trace;         // the text, read back by read_trace
};

// Returns the trace of a report's counterexample of `claim`, written by the
// checker's write_counterexample_trace and read back by read_trace. Throws
// InputError naming the claim, the instance and what is wrong (a bad variant,
// a malformed field, a joint move or event the model does not allow).
CounterexampleTrace counterexample_trace(const nlohmann::json& counterexample, const std::string& claim);

// Returns the trace of a counterexample the search found for `model` (or one
// parsed from a report), the same way; `instance` names it in the header.
CounterexampleTrace counterexample_trace(Model model, const checker::Counterexample& counterexample,
                                         const std::string& instance, std::string source);

// Replays the trace with replay_trace (trace_evaluator.hpp), the evaluator
// `mrdfs replay` uses, calling the observers after each step and event line.
// Throws InputError naming the source and the line that does not replay.
Replay replay_counterexample(const CounterexampleTrace& trace, const StepObserver& observe = {},
                             const EventObserver& observe_event = {});

// Returns the trace's lines in a few words each, in order: "3:(0,-)" for a
// step line (each robot's port, `-` for none), "r1 crashes", "erase port 0 at
// 1", under async "r0 takes 1", "r0 terminates", "r0 arrives"; "loop:" where
// a lasso's loop begins.
std::string execution_text(const Trace& trace);

// Returns the violating (last) world of the counterexample of `claim` (a
// lasso: the world its loop returns to) as a DOT drawing titled with the
// claim, the instance, k, the variant and where it breaks.
std::string counterexample_dot(const nlohmann::json& counterexample, const std::string& claim);

}  // namespace mrdfs::findings
