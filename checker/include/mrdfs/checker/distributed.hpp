// A sweep distributed over MPI ranks (`mpirun -np N mrdfs verify ...`;
// docs/distributed.md). Built only with MPI (CMake option MRDFS_MPI), as the
// library mrdfs::checker_mpi, so that the checker itself needs no MPI; this
// header includes no MPI header.
//
// Rank 0 runs the sweep as a single process does (its own worker threads
// search too) and, beside it, a coordinator (SweepOptions::coordinate) that
// hands instances of the feed to the other ranks one at a time, as they ask,
// and merges the report each sends back for each instance (read with the
// ReportCodec's reader, merged with merge_reports). Work is dynamic: a rank that
// finishes early asks for more, and none is assigned ahead except a small
// prefetch of twice its threads. Every other rank searches what it is handed
// with --jobs threads and sends back one report per instance. The merge is
// order-free (sweep.hpp), so rank 0's report is the single process's, apart
// from timings and the number of ranks.
//
// With `--distribute states` the ranks instead search every instance
// together, one after another, each layer split between them by state hash
// (layer_exchange below; search.hpp).
//
// Stopping: a signal or the deadline on any rank stops the sweep on rank 0
// (a report cut short by either stops it, sweep.hpp), which tells every rank
// to stop its searches; their cut-short reports still come back, so the
// partial report covers every instance handed out to a rank that answers.
//
// Ranks that stop answering: every serving rank sends rank 0 a heartbeat
// (kHeartbeatInterval) besides its reports. A rank that holds instances and
// has sent nothing for the rank time-out (`--rank-timeout`; after a stop, at
// most kStopPatience) is lost: rank 0 names it on stderr, stops the sweep
// ("rank-lost"), leaves its instances out (the report has not reached them)
// and writes the partial report; the run must then end with Session::end,
// which aborts the job, since MPI_Finalize would wait for the lost rank for
// ever. With --distribute states a layer exchange that waits longer than the
// time-out throws RankLost on every rank that waits.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/exchange.hpp"
#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::checker::mpi {

// Returns true iff an MPI launcher (mpirun, mpiexec, srun) started this
// process, judged from the environment it sets; a process started otherwise
// never initialises MPI (which would cost a singleton start-up).
bool launched();

// MPI, initialised for the lifetime of the object (MPI_THREAD_FUNNELED: only
// the thread that created it calls MPI). At most one at a time.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank with `code` (MPI_Abort): for an error on one rank that
  // the others would otherwise wait for forever.
  [[noreturn]] void abort(int code) const;
  // Records that a rank stopped answering (the coordinator does).
  void mark_lost() const { lost_ = true; }
  bool lost() const { return lost_; }
  // Ends the run with `code` once its output is written: returns if every
  // rank answered (MPI_Finalize then ends them together), else flushes
  // stdout and stderr and aborts the job with `code`.
  void end(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  mutable std::atomic<bool> lost_{false};
};

// How often a serving rank tells rank 0 it is alive, and how long rank 0
// waits for a silent rank once the sweep is stopping.
inline constexpr std::chrono::milliseconds kHeartbeatInterval{250};
inline constexpr std::chrono::seconds kStopPatience{2};

// Thrown when the ranks of a layer exchange (--distribute states) have not
// all answered within the rank time-out.
class RankLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How an instance's report travels between ranks. The checker knows no
// report format: the caller passes report/'s writer and checked reader
// (report_json with the run's labels and specs, read_report).
struct ReportCodec {
  // Returns the report as JSON; called on a serving rank.
  std::function<nlohmann::json(const SweepReport&)> write;
  // Returns the report read back; throws InputError naming `source` for
  // anything wrong; called on rank 0.
  std::function<SweepReport(const nlohmann::json&, const std::string& source)> read;
};

// Returns the coordinator for rank 0's sweep (SweepOptions::coordinate),
// which reads the other ranks' reports with `codec.read`; `memory` is called with the sum of the other ranks' latest
// resident memory, in bytes, whenever one reports it (may be empty). A rank
// silent for `rank_timeout` while it holds instances is lost (above). The
// coordinator rethrows an error another rank reports.
std::function<void(SweepDispatch&)> coordinator(const Session& session, ReportCodec codec,
                                                std::function<void(std::uint64_t)> memory,
                                                std::chrono::duration<double> rank_timeout);

// Serves rank 0 on any other rank: searches each instance it is handed with
// options.jobs threads (search_instance) and sends back its report
// (`codec.write`), until
// rank 0 has no more. `memory` returns this process's resident memory in
// bytes, sent along with each report (may be empty). Requires the options,
// properties and codec to be rank 0's (every rank parses the same command
// line).
void serve(const Session& session, std::span<const Property* const> properties, const ReportCodec& codec,
           const SweepOptions& options, std::function<std::uint64_t()> memory);

// The Exchange of a search split between every rank (exchange.hpp;
// `--distribute states`): point-to-point messages of at most 1 GiB on a
// communicator of its own, and non-blocking gathers, each waited for by
// polling with short sleeps (as above: a rank that waits for a slower one
// leaves the core to it). A wait longer than `rank_timeout` throws RankLost,
// naming the ranks still to answer where it can. Collective: every rank
// creates it, on the thread that created the session, and only that thread
// may use it.
std::unique_ptr<Exchange> layer_exchange(const Session& session, std::chrono::duration<double> rank_timeout);

}  // namespace mrdfs::checker::mpi
