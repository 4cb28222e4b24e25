// What a long run of the CLI needs besides its work: stopping cleanly on
// SIGINT and SIGTERM, and a progress line on stderr (never on stdout, which
// carries the results).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "mrdfs/checker/estimate.hpp"
#include "mrdfs/checker/search.hpp"

namespace mrdfs {

// Catches SIGINT and SIGTERM while it lives. The first one sets flag() (the
// run stops its searches and writes its partial report, marked incomplete,
// exit 3) and says on stderr that the searches stop (promising no report:
// under mpirun SIGKILL may follow before it is written); the handler is then
// reset, so a second one ends the process at once, as it would have without us.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  const std::atomic<bool>& flag() const;
  bool raised() const { return flag().load(); }
};

using checker::resident_memory;

// A progress report on stderr, printed by its own thread: items done and in
// all, work per second, memory, and the time left. That is, for a sweep
// given an estimate (set_estimate), its lower bound by states
// (checker/estimate.hpp: "ETA > 1:23", or "ETA unknown (why)"); otherwise
// the items left at the rate so far ("ETA 1:23", for items alike, such as
// the runs of `mrdfs sample`). On a terminal one line is rewritten in place
// every half second and erased at the end; otherwise a plain line is printed
// every `plain_interval` and once at the end.
class ProgressLine {
 public:
  // `command` prefixes the line ("verify"); `items` and `work` name what is
  // counted ("instances", "states"). `initial_items` were done before this
  // run (a resumed checkpoint) and do not count towards the rate.
  ProgressLine(std::string command, std::string items, std::string work, std::optional<std::uint64_t> total,
               std::uint64_t initial_items, bool terminal,
               std::chrono::duration<double> plain_interval = std::chrono::seconds(10));
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Records the items done in all and the work done in this run. Thread-safe.
  void update(std::uint64_t items, std::uint64_t work);
  // Estimates the time left from `estimate` (the sweep's instances, with
  // those of a resumed checkpoint counted) instead of the items' rate.
  void set_estimate(checker::SweepEstimate estimate);
  // Counts a finished instance into the estimate. Thread-safe.
  void finished(const std::string& family, std::size_t size, std::uint64_t states);
  // Records the resident memory of other processes of the run (MPI ranks).
  void set_other_memory(std::uint64_t bytes) { other_memory_ = bytes; }
  // Stops the thread; prints the last plain line, or erases the terminal's.
  void finish();

  // Returns the line for the given state; `eta` is the time left as text
  // ("" for none).
  static std::string format(const std::string& command, const std::string& items_name, const std::string& work_name,
                            std::uint64_t items, std::optional<std::uint64_t> total, double work_per_second,
                            std::uint64_t memory, double elapsed, const std::string& eta);
  // Returns "ETA 1:23" for the items left at `items_per_second`, "ETA ?"
  // without a rate, "" when none are left or the total is unknown.
  static std::string eta_by_items(std::uint64_t items, std::optional<std::uint64_t> total, double items_per_second);

 private:
  void print();
  void run();

  std::string command_, items_name_, work_name_;
  std::optional<std::uint64_t> total_;
  std::uint64_t initial_items_;
  bool terminal_;
  std::chrono::duration<double> plain_interval_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::uint64_t> items_{0}, work_{0}, other_memory_{0};
  std::mutex estimate_mutex_;
  std::optional<checker::SweepEstimate> estimate_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace mrdfs
