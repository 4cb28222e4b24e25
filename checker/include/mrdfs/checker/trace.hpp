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
#include "mrdfs/model/simulate.hpp"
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
  std::size_t line = 0;  // where it was read (0: not read from a file)
};

// The closing line: what the trace says the execution ended with.
struct TraceEnd {
  std::uint32_t exploration_time = 0;
  std::vector<std::uint32_t> finish_times;  // by robot
  std::size_t line = 0;
};

struct Trace {
  TraceHeader header;
  std::vector<TraceStep> steps;
  std::optional<TraceEnd> end;
};

// Writes the header line.
void write_trace_header(std::ostream& out, const TraceHeader& header);
// Writes one step line.
void write_trace_step(std::ostream& out, const TraceStep& step);
// Writes the closing line with the exploration time and finishing times.
void write_trace_end(std::ostream& out, std::uint32_t exploration_time,
                     const std::vector<std::uint32_t>& finish_times);

// Reads a whole trace; throws InputError naming `source`, the line and what
// was expected for anything malformed. Reads only what the format says: a
// line that is well formed but contradicts the model (a move the rules do
// not allow, choices that give other moves, a wrong end line) is left to
// replay and certification, which report it.
Trace read_trace(std::istream& in, const std::string& source);

// The result of replaying a trace through the model.
struct Replay {
  bool complete = false;   // every robot terminated at the end
  std::uint64_t steps = 0; // step lines replayed
  World last;              // the world after the last step
};

// Replays a trace through the model with the same evaluator as certification
// (trace_evaluator.hpp), calling `observe` after each step with its record
// and the world after it; stores no world but the current one. Throws
// InputError naming the source, the line, the step, the robot and the rule
// at the first line that does not replay.
Replay replay_trace(const Model& model, const Trace& trace, const std::string& source,
                    const StepObserver& observe = {});

}  // namespace mrdfs
