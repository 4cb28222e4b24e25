// Shared output helpers of the CLI: files written whole or not at all, the
// step table of simulate and replay, and the run summary.
#pragma once

#include <fstream>
#include <functional>
#include <iosfwd>
#include <string>

#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"

namespace mrdfs::cli {

// Writes a file atomically: `write` fills a temporary file next to `path`,
// which is renamed to `path` only if `write` returns normally; `path` "-"
// writes to stdout (--json -). Throws InputError if the file cannot be written.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// A file written under a temporary name and renamed into place by commit();
// removed if never committed, so an interrupted run leaves nothing half-written.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  std::ostream& stream() { return out_; }
  void commit();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// Creates the directory (and parents) or throws InputError.
void make_directory(const std::string& path);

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
