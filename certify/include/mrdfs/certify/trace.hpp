// Traces: one execution written down so that it replays to exactly one
// execution (SEMANTICS.md, "trace"). The format is JSON Lines, versioned and
// documented in docs/trace-format.md: a header line (graph with ports, root,
// k, rules) and one line per time step with the joint move and, optionally,
// the announcement order and tie choices behind it. Version 2 adds events:
// under `async` one line per event (choose, arrive, crash, erase); under the
// synchronous readings with faults, crash and erase lines between two step
// lines (the faults made before the later step's move); and a loop marker for
// a lasso (a run that repeats its lines after the marker forever).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

// The version written; versions 1 and 2 are read (version 1 has no events).
inline constexpr int kTraceVersion = 2;

struct TraceHeader {
  Graph graph = Graph::from_edges(1, {});
  std::size_t robots = 1;
  Rules rules;
  std::string policy;  // informative: who made the trace
  bool rules_declared = false;  // read: the header has "rules" (else `rules` are the reader's default)
};

// One time step T: the ports robots take when leaving at T (kNoPort for a
// robot that has terminated or terminates at T), and optionally the
// announcements made at T.
struct TraceStep {
  std::uint32_t time = 0;
  std::vector<Port> moves;  // durations:D: kTravelling for a robot still on its way at T
  std::optional<StepChoices> choices;
  std::size_t line = 0;  // where it was read (0: not read from a file)
  // durations:D: per robot, the duration of the traversal it begins at T
  // (1..D; 0: it begins none, or the traversal does not end within the
  // trace). Empty under the other readings.
  std::vector<std::uint8_t> durations = {};
};

// The closing line: what the trace says the execution ended with. Timed
// readings give the exploration time and finishing times; the untimed ones
// (async, erase-finished), which have no clock, give each robot's work.
struct TraceEnd {
  std::uint32_t exploration_time = 0;
  std::vector<std::uint32_t> finish_times;  // by robot (timed readings)
  std::vector<std::uint64_t> work;          // by robot: edge traversals (untimed readings)
  std::size_t line = 0;
};

// One event line (version 2): under async any event, under the synchronous
// readings a crash or an erasure made before steps[steps_before]'s move (or
// after the last step line if steps_before == steps.size()).
struct TraceEvent {
  Event event;
  std::size_t steps_before = 0;
  std::size_t line = 0;
};

// Where a lasso's loop begins: after `steps` step lines and `events` event
// lines. The lines after it repeat forever; replay checks that they lead back
// to the world reached at the marker.
struct TraceLoop {
  std::size_t steps = 0, events = 0;
  std::size_t line = 0;
};

struct Trace {
  TraceHeader header;
  int version = kTraceVersion;
  std::vector<TraceStep> steps;
  std::vector<TraceEvent> events;
  std::optional<TraceLoop> loop;
  std::optional<TraceEnd> end;
};

// Returns the version a trace of these rules is written in: 2 for the
// readings beyond the synchronous model (their runs need events), else 1.
int trace_version_for(const Rules& rules);

// Writes the header line, with the version trace_version_for(header.rules).
void write_trace_header(std::ostream& out, const TraceHeader& header);
// Writes one step line.
void write_trace_step(std::ostream& out, const TraceStep& step);
// Writes the closing line with the exploration time and finishing times.
void write_trace_end(std::ostream& out, std::uint32_t exploration_time,
                     const std::vector<std::uint32_t>& finish_times);
// Writes one event line (version 2).
void write_trace_event(std::ostream& out, const Event& event);
// Returns the erase event that clears the finished mark of port slot `slot`.
Event erasure_of_slot(const Graph& graph, std::uint32_t slot);
// Writes the loop marker of a lasso (version 2).
void write_trace_loop(std::ostream& out);
// Writes the closing line of an untimed reading: each robot's work.
void write_trace_work_end(std::ostream& out, const std::vector<std::uint64_t>& work);

// Reads a whole trace; throws InputError naming `source`, the line and what
// was expected for anything malformed (an event line with a field its kind
// does not take included). Reads only what the format says: a line that is
// well formed but contradicts the model (a move the rules do not allow,
// choices that give other moves, a wrong end line) is left to replay and
// certification, which report it. A header without "rules" is read with
// `undeclared` (default: Algorithm 1, canonical).
Trace read_trace(std::istream& in, const std::string& source, const Rules& undeclared = {});

// The result of replaying a trace through the model.
struct Replay {
  bool complete = false;    // every robot terminated (or crashed) at the end
  bool lasso = false;       // the trace is a lasso whose loop returns to where it began
  std::uint64_t steps = 0;  // step lines replayed
  std::uint64_t events = 0; // event lines replayed
  World last;               // the world after the last line
};

// Replays a trace through the model with the same evaluator as certification
// (trace_evaluator.hpp), calling `observe` after each step with its record
// and the world after it; stores no world but the current one. Throws
// InputError naming the source, the line, the step, the robot and the rule
// at the first line that does not replay.
// `observe_event` is called after each event line with the event and the
// worlds before and after it.
Replay replay_trace(const Model& model, const Trace& trace, const std::string& source,
                    const StepObserver& observe = {}, const EventObserver& observe_event = {});

}  // namespace mrdfs
