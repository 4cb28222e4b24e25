// Long runs of `mrdfs verify`: the sweep with everything a run of hours needs
// (issue 13, item 5) and its distribution over MPI ranks (item 4), kept out of
// verify_command.cpp, which calls run_long_sweep in place of checker::sweep.
//
// - SIGINT and SIGTERM stop the run cleanly: the searches in progress stop,
//   the partial report is written and marked incomplete ("interrupted"), and
//   verify exits with 3 (StopSignals, long_run.hpp).
// - --checkpoint FILE writes the finished instances as the run goes (at most
//   every --checkpoint-interval seconds, and at the end); --resume FILE
//   continues from one, and the final report is the one an uninterrupted run
//   writes (checkpoint.hpp).
// - Progress goes to stderr when it is a terminal, or with --progress.
// - --write-baseline FILE writes the report as a baseline for --baseline.
// - Under mpirun, rank 0 runs the sweep and hands instances to the other
//   ranks, which only search (distributed.hpp); or, with --distribute states,
//   all ranks search each instance together, its layers split between them.
//   Built with MRDFS_MPI only.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/estimate.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/generators/instances.hpp"

namespace mrdfs::cli {

struct LongRunOptions {
  std::string checkpoint;
  std::string resume;
  std::string checkpoint_interval = "30";  // seconds (parse_seconds); inf: at the start and the end only
  bool progress = false;
  std::string write_baseline;
  std::string distribute = "instances";  // under mpirun: "instances" or "states"
  // Under mpirun: seconds a rank holding instances may stay silent before
  // rank 0 gives up on it (parse_seconds; inf: never).
  std::string rank_timeout = "60";
  // The command's other output files (option, path; empty paths left out),
  // checked with --checkpoint and --write-baseline before any search, by
  // the process that writes them: each must be writable, and no two may be
  // the same file.
  std::vector<std::pair<std::string, std::string>> outputs;
};

// Adds --checkpoint, --resume, --checkpoint-interval, --progress,
// --write-baseline and --distribute to verify.
void add_long_run_options(CLI::App& command, LongRunOptions& options);

// Runs the sweep of the specs as checker::sweep does, with the long-run
// options above. Returns the report on the process that writes it (the only
// one, or rank 0 under mpirun) and nullopt on the other ranks, which have
// nothing to write. Throws InputError for a bad --resume, an unwritable
// output or two outputs naming one file, before any instance is searched
// (under mpirun rank 0 then ends every rank with exit code 2).
std::optional<checker::SweepReport> run_long_sweep(const std::vector<std::string>& specs,
                                                   std::span<const checker::Property* const> properties,
                                                   const std::vector<checker::ClaimLabel>& labels,
                                                   checker::SweepOptions options, const LongRunOptions& long_run);

// Ends a run of run_long_sweep with `exit_code` once every output is written:
// returns, unless under mpirun a rank stopped answering, when it aborts the
// job with that code (MPI_Finalize would wait for the lost rank for ever).
void end_long_sweep(int exit_code);

// Returns how many instances of the specs fall into shard i/N, or nullopt if
// more than 2^64-1.
std::optional<std::uint64_t> shard_instance_count(const std::vector<std::string>& specs, std::size_t shard_index,
                                                  std::size_t shard_count);

// Returns the instances of a source in shard i/N by family and size, in
// feed order, or nullopt if a class has more than 2^64-1.
std::optional<std::vector<checker::InstanceClass>> shard_instance_classes(const generators::InstanceSource& source,
                                                                          std::size_t shard_index,
                                                                          std::size_t shard_count);

}  // namespace mrdfs::cli
