// Shared output helpers of the CLI: the step table of simulate and replay,
// and the run summary; files written whole or not at all are report/'s
// (atomic_file.hpp), included here for every command.
#pragma once

#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/model/policy.hpp"
#include "mrdfs/report/atomic_file.hpp"
#include "mrdfs/model/simulate.hpp"

namespace mrdfs::cli {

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

// Prints the summary: e, r, k, t_c, finishing times, multiplicities, bounds.
void print_summary(std::ostream& out, const Model& model, const RunSummary& summary);
// The same summary as one JSON object (keys documented in docs/cli.md).
std::string summary_json(const Model& model, const RunSummary& summary, const std::string& policy);

}  // namespace mrdfs::cli
