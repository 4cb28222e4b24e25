// Shared output helpers of the CLI: files written whole or not at all, the
// step table of simulate and replay, and the run summary.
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
#include "mrdfs/model/simulate.hpp"

namespace mrdfs::cli {

// Writes a file atomically (AtomicFile): `write` fills it, and it is in
// place only if `write` returns normally; `path` "-" writes to stdout
// (--json -). Throws InputError if the file cannot be written.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// An output file, written whole or not at all where the file system allows.
// The path is resolved first: symbolic links are followed (the target gets
// the new content, the link stays), then
// - a regular file, or a path that does not exist yet, is written under a
//   temporary name next to it (TARGET.partial.PID) and renamed into place by
//   commit(); removed if never committed, so an interrupted run leaves nothing
//   half-written. The file replaced keeps its permission bits. Temporary files
//   of processes that no longer run (killed by SIGKILL while writing) are
//   removed when the next one is made for the same target;
// - a character device (/dev/null, a terminal) or a FIFO is written through,
//   without renaming, as is a descriptor of this process (/dev/stdout,
//   /dev/stderr, /dev/fd/N, /proc/self/fd/N: written to the descriptor
//   itself, in order with what the program prints there);
// - anything else (a directory, a socket, a block device) is refused.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return *stream_; }
  void commit();

 private:
  std::string path_, target_, temporary_;
  std::ofstream out_;                     // the temporary file
  std::unique_ptr<std::streambuf> through_buffer_;
  std::unique_ptr<std::ostream> through_;  // a device, a FIFO or a descriptor
  std::ostream* stream_ = nullptr;
  int descriptor_ = -1;  // opened here, for a device or a FIFO
  bool committed_ = false;
};

// Checks, before any work, that `path` can be written as an AtomicFile:
// resolved as above, its directory writable (a temporary file is made and
// removed there), or the device, FIFO or descriptor open for writing. Throws
// InputError naming the option and the path.
void check_output(const std::string& option, const std::string& path);

// Throws InputError if two of the outputs (option, path) name the same file
// (after symbolic links; devices, FIFOs and descriptors may be shared), e.g.
// --json F --checkpoint F. Empty paths are left out.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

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
