// Long runs of `mrdfs verify` (see sweep_runner.hpp).
#include "sweep_runner.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "long_run.hpp"
#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/checker/report_reader.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "options.hpp"
#include "output.hpp"
#ifdef MRDFS_HAVE_MPI
#include "mrdfs/checker/distributed.hpp"
#endif

namespace mrdfs::cli {

void add_long_run_options(CLI::App& command, LongRunOptions& o) {
  command.add_option("--checkpoint", o.checkpoint,
                     "Record the finished instances in this file as the run goes (at most every\n"
                     "--checkpoint-interval seconds, and at the end), for --resume");
  command.add_option("--resume", o.resume,
                     "Continue the sweep recorded in this checkpoint (same specs and options); the final\n"
                     "report is the one an uninterrupted run writes. Keeps checkpointing into the same\n"
                     "file unless --checkpoint names another");
  command.add_option("--checkpoint-interval", o.checkpoint_interval,
                     "Seconds between checkpoints (0: after every instance)")
      ->capture_default_str();
  command.add_flag("--progress", o.progress,
                   "Report progress on stderr (instances done and in all, states/s, memory, ETA) as plain\n"
                   "lines every 10 s; on by default, rewritten in place, when stderr is a terminal");
  command.add_option("--write-baseline", o.write_baseline,
                     "Write the report, without timings, as a baseline for --baseline (only if complete)");
  command.add_option("--distribute", o.distribute,
                     "Under mpirun: 'instances' hands whole instances to the ranks as they ask (many\n"
                     "instances); 'states' searches each instance on all ranks together, every layer (time,\n"
                     "or progress without a clock) split between them by state hash and exchanged once per\n"
                     "layer (one instance too large for one machine; not erase-finished:inf). Without mpirun\n"
                     "both are the same")
      ->capture_default_str();
}

std::optional<std::uint64_t> shard_instance_count(const std::vector<std::string>& specs, std::size_t shard_index,
                                                  std::size_t shard_count) {
  std::optional<std::uint64_t> all = generators::InstanceSource::parse(specs).count();
  if (!all) return std::nullopt;
  // Positions p < all with p % N == i.
  return *all > shard_index ? (*all - shard_index - 1) / shard_count + 1 : 0;
}

namespace {

#ifdef MRDFS_HAVE_MPI
using Session = checker::mpi::Session;
#else
struct Session {};
#endif

// Reads --resume FILE and checks that it belongs to this sweep.
checker::SweepCheckpoint read_resume(const std::string& path, std::span<const checker::Property* const> properties,
                                     const checker::SweepOptions& options, const std::vector<std::string>& specs) {
  const std::string source = "--resume " + path;
  std::ifstream in(path);
  if (!in) throw InputError(source + ": cannot read the file");
  checker::ReadReport read = checker::read_report(in, source);
  std::vector<std::string> differences =
      checker::settings_differences(read.report, checker::empty_report(properties, options), read.specs, specs,
                                    "the checkpoint", "this run");
  if (!differences.empty()) {
    std::string text;
    for (const std::string& d : differences) text += (text.empty() ? "" : "; ") + d;
    throw InputError(fmt::format("{}: the checkpoint is of another sweep ({})", source, text));
  }
  return checker::read_checkpoint(read, source);
}

// Runs the sweep in this process (rank 0 under mpirun, with `session` when
// it hands out instances). Only the `writer` writes checkpoints and shows
// progress (the other ranks of --distribute states run the same sweep).
checker::SweepReport run_here(const std::vector<std::string>& specs, std::span<const checker::Property* const> properties,
                              const std::vector<checker::ClaimLabel>& labels, checker::SweepOptions options,
                              const LongRunOptions& o, [[maybe_unused]] const Session* session, bool writer = true) {
  std::optional<checker::SweepCheckpoint> resumed;
  if (!o.resume.empty()) {
    resumed = read_resume(o.resume, properties, options, specs);
    options.resume = &*resumed;
    if (writer)
      std::cerr << fmt::format("verify: resuming {}: {} instances done\n", o.resume, resumed->finished.instances);
  }
  const std::string checkpoint = writer ? (o.checkpoint.empty() ? o.resume : o.checkpoint) : std::string();
  if (!checkpoint.empty()) {
    auto write = [checkpoint, labels, specs](const checker::SweepCheckpoint& c) {
      const nlohmann::json j = checker::checkpoint_json(c, labels, specs);
      write_file_atomically(checkpoint, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
    };
    // Written at once, so that an unwritable file is an error before any
    // search, and a run killed at any time leaves a checkpoint to resume.
    write(resumed ? *resumed : checker::SweepCheckpoint{checker::empty_report(properties, options), {}});
    options.checkpoint = write;
    options.checkpoint_interval = std::chrono::duration<double>(o.checkpoint_interval);
  }

  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (writer && (o.progress || terminal)) {
    progress.emplace("verify", "instances", "states",
                     shard_instance_count(specs, options.shard_index, options.shard_count),
                     resumed ? resumed->finished.instances : 0, terminal);
    options.progress = [&progress](std::uint64_t instances, std::uint64_t states) {
      progress->update(instances, states);
    };
  }
#ifdef MRDFS_HAVE_MPI
  if (session != nullptr)
    options.coordinate = checker::mpi::coordinator(*session, labels, specs, [&progress](std::uint64_t bytes) {
      if (progress) progress->set_other_memory(bytes);
    });
#endif

  checker::InstanceFeed feed = instance_feed(specs);
  checker::SweepReport report = checker::sweep(feed, properties, options);
  if (progress) progress->finish();
  if (!checkpoint.empty() && !report.complete)
    std::cerr << fmt::format("verify: the finished instances are in {}; continue with the same command and "
                             "--resume {}\n",
                             checkpoint, checkpoint);
  return report;
}

}  // namespace

std::optional<checker::SweepReport> run_long_sweep(const std::vector<std::string>& specs,
                                                   std::span<const checker::Property* const> properties,
                                                   const std::vector<checker::ClaimLabel>& labels,
                                                   checker::SweepOptions options, const LongRunOptions& o) {
  if (o.checkpoint_interval < 0)
    throw InputError(fmt::format("--checkpoint-interval {}: expected seconds >= 0", o.checkpoint_interval));
  if (o.distribute != "instances" && o.distribute != "states")
    throw InputError(fmt::format("--distribute {}: expected 'instances' or 'states'", o.distribute));
  if (o.distribute == "states")
    for (const Rules& rules : options.variants)
      if (rules.erase_finished == Rules::kUnboundedErasures)
        throw InputError(fmt::format("--distribute states: the reading '{}' has no layers to split (its space "
                                     "has cycles: the stored search takes it whole); use --distribute instances",
                                     rules.variant_name()));
  StopSignals signals;
  options.stop = &signals.flag();
#ifdef MRDFS_HAVE_MPI
  // MPI is finalised when the program ends, after rank 0 has written its
  // report: under mpirun a signal is followed by SIGKILL a second later, and
  // MPI_Finalize waits for every rank.
  static std::optional<Session> session;
  if (checker::mpi::launched() && !session) session.emplace();
  if (session && session->size() > 1) {
    options.ranks = static_cast<std::size_t>(session->size());
    try {
      if (o.distribute == "states") {
        const std::unique_ptr<checker::Exchange> exchange = checker::mpi::layer_exchange(*session);
        options.exchange = exchange.get();
        if (session->rank() != 0) {
          run_here(specs, properties, labels, options, o, nullptr, false);
          return std::nullopt;
        }
        return run_here(specs, properties, labels, options, o, nullptr);
      }
      if (session->rank() != 0) {
        checker::mpi::serve(*session, properties, labels, specs, options, resident_memory);
        return std::nullopt;
      }
      return run_here(specs, properties, labels, options, o, &*session);
    } catch (const InputError& e) {
      // The other ranks would wait for this one forever: end them all.
      std::cerr << "mrdfs: error: " << e.what() << '\n' << std::flush;
      session->abort(2);
    } catch (const std::exception& e) {
      std::cerr << "mrdfs: internal error (please report it): " << e.what() << '\n' << std::flush;
      session->abort(4);
    }
  }
#endif
  return run_here(specs, properties, labels, options, o, nullptr);
}

void write_baseline(const std::string& path, const checker::SweepReport& report, nlohmann::json j) {
  if (!report.complete) {
    std::cerr << fmt::format("--write-baseline {}: not written, the run is incomplete ({})\n", path, report.stopped_by);
    return;
  }
  for (const char* key : {"seconds", "jobs", "ranks"}) j.erase(key);
  write_file_atomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
}

}  // namespace mrdfs::cli
