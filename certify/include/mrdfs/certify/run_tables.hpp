// The tables and the summary of one run of the model as `mrdfs simulate`
// and `mrdfs replay` print them (simulation.hpp makes and replays the run):
// the step table of the synchronous readings, the event table of async runs,
// the faults between steps, and the summary as text and as JSON.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "mrdfs/certify/simulation.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"

namespace mrdfs {

// Prints the header of the step table for k robots.
void print_step_table_header(std::ostream& out, const Model& model);
// Prints the row for time record.time: each robot's vertex and move, and the
// finished marks made at that time.
void print_step_table_row(std::ostream& out, const Model& model, const StepRecord& record,
                          const std::uint8_t* world);

// Prints the header of the event table (async runs: one row per event).
void print_event_table_header(std::ostream& out);
// Prints the row of event number n (from 1): the robot, the kind, and what
// it did, read from the worlds before and after it.
void print_event_table_row(std::ostream& out, const Model& model, std::uint64_t n, const Event& event,
                           const std::uint8_t* before, const std::uint8_t* after);
// Prints a fault made between two synchronous steps, before step t's move.
void print_fault_row(std::ostream& out, std::uint32_t t, const Event& fault);
// Prints the faults the record made before its step (crashes, then the
// erasure) and then its step row, at time record.time.
void print_step_with_faults(std::ostream& out, const Model& model, const StepRecord& record,
                            const std::uint8_t* world);

// Prints the summary: e, r, k, t_c, finishing times, multiplicities, bounds.
void print_summary(std::ostream& out, const Model& model, const RunSummary& summary);
// The same summary as one JSON object (keys documented in docs/cli.md).
std::string summary_json(const Model& model, const RunSummary& summary, const std::string& policy);

// Prints a simulated run's summary: print_summary under a clock's readings;
// under async the events, each robot's work (its crash named) and 2e.
// `policy` names who broke the ties.
void print_run_summary(std::ostream& out, const Model& model, const RunRecord& run, const std::string& policy);
// Returns a simulated run's summary as one JSON object: summary_json under
// the synchronous readings; under async the reading, events, work per robot
// and in all, multiplicities and each robot's status (docs/cli.md).
std::string run_json(const Model& model, const RunRecord& run);

}  // namespace mrdfs
