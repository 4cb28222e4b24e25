// A counterexample of the search (search.hpp) written as a trace that
// `mrdfs replay` accepts (docs/trace-format.md): version 1 step lines for the
// synchronous readings; version 2 for the others, with a crash line before
// the step whose joint move marks the robot kCrashed, an erase line before the
// step the search's erasures name, one line per event under async, and the
// loop marker where a lasso's loop begins.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

// Returns the world the counterexample ends in, its lines replayed by the
// trace evaluator (trace_evaluator.hpp) as they are made. Throws InputError
// naming the line of the trace, the robot and the rule where the model does
// not allow it, or a lasso whose loop does not close (a counterexample read
// from a report may be wrong; one the search found for `model` never is).
World counterexample_world(const Model& model, const checker::Counterexample& counterexample);

// Writes the counterexample as a whole trace (header, lines, and the end line
// if it ends in a final world) and returns the world it ends in. `policy` goes
// into the header (informative). Throws InputError as counterexample_world
// does, having written part of the trace: write into a buffer or an atomic file.
World write_counterexample_trace(std::ostream& out, const Model& model, const checker::Counterexample& counterexample,
                                 const std::string& policy);

// Writes a sweep's counterexample to `claim` as DIR/<claim>.trace.jsonl
// (write_counterexample_trace; `policy` into its header) and its violating
// world (a lasso: the world its loop returns to) drawn as DIR/<claim>.dot,
// each file atomically (`mrdfs verify --counterexamples`, Python's verify).
void write_counterexample_files(const std::string& dir, const std::string& claim,
                                const checker::FoundCounterexample& found, const std::string& policy);

// Writes a sampled run's counterexample (`mrdfs sample --counterexamples`),
// re-drawn from its run seed under the random policy, as a trace with its
// announcements to `path` atomically, up to the violating world; the end
// line only if that world is final.
void write_sampled_counterexample(const std::string& path, const checker::FoundCounterexample& found,
                                  std::uint64_t seed);

}  // namespace mrdfs
