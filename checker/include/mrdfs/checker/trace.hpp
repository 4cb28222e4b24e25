// Traces: one execution written down so that it replays to exactly one
// execution (SEMANTICS.md, "trace"). The format is JSON Lines, versioned and
// documented in docs/trace-format.md: a header line (graph with ports, root,
// k, rules) and one line per time step with the joint move and, optionally,
// the announcement order and tie choices behind it.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

inline constexpr int kTraceVersion = 1;

struct TraceHeader {
  Graph graph = Graph::from_edges(1, {});
  std::size_t robots = 1;
  Rules rules;
  std::string policy;  // informative: who made the trace
};

// One time step T: the ports robots take when leaving at T (kNoPort for a
// robot that has terminated or terminates at T), and optionally the
// announcements made at T.
struct TraceStep {
  std::uint32_t time = 0;
  std::vector<Port> moves;
  std::optional<StepChoices> choices;
};

struct Trace {
  TraceHeader header;
  std::vector<TraceStep> steps;
};

// Writes the header line.
void write_trace_header(std::ostream& out, const TraceHeader& header);
// Writes one step line.
void write_trace_step(std::ostream& out, const TraceStep& step);
// Writes the closing line with the exploration time and finishing times.
void write_trace_end(std::ostream& out, std::uint32_t exploration_time,
                     const std::vector<std::uint32_t>& finish_times);

// Reads a whole trace; throws InputError naming `source`, the line and what
// was expected for anything malformed.
Trace read_trace(std::istream& in, const std::string& source);

// The result of replaying a trace through the model.
struct Replay {
  std::vector<World> worlds;           // worlds[T] = the world after the choices at time T
  std::vector<StepRecord> records;     // what happened in each step, for tables
  bool complete = false;               // every robot terminated at the end
};

// Replays a trace through the model, verifying every step: with choices, each
// announcement must be allowed (perform_step); without, the joint move must be
// one the enumerator lists. Throws InputError naming the step and the rule on
// the first step that does not replay.
Replay replay_trace(const Model& model, const Trace& trace, const std::string& source);

}  // namespace mrdfs
