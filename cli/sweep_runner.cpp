// Long runs of `mrdfs verify` (see sweep_runner.hpp).
#include "sweep_runner.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <limits>
#include <map>

#include "mrdfs/checker/long_run.hpp"
#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/checker/estimate.hpp"
#include "mrdfs/report/report_reader.hpp"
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
                     "--checkpoint-interval seconds, and at the end), for --resume; a search cut short\n"
                     "writes its window of layers at the next layer boundary to FILE.layers/, and\n"
                     "--resume continues it from that layer");
  command.add_option("--resume", o.resume,
                     "Continue the sweep recorded in this checkpoint (same specs and options); the final\n"
                     "report is the one an uninterrupted run writes. Keeps checkpointing into the same\n"
                     "file unless --checkpoint names another");
  command.add_option("--checkpoint-interval", o.checkpoint_interval,
                     "Seconds between checkpoints (0: after every instance; inf: at the start and the end only)")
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
  command.add_option("--rank-timeout", o.rank_timeout,
                     "Under mpirun: seconds a rank holding instances may send nothing (it sends a heartbeat\n"
                     "every 0.25 s) before rank 0 gives up on it, stops the sweep and writes the partial\n"
                     "report without its instances (inf: wait for ever)")
      ->capture_default_str();
}

namespace {

using Big = boost::multiprecision::cpp_int;

// Returns how many positions p < end of the feed have p % N == i.
Big in_shard(const Big& end, std::size_t shard_index, std::size_t shard_count) {
  return end > shard_index ? Big((end - shard_index - 1) / shard_count + 1) : Big(0);
}

}  // namespace

std::optional<std::uint64_t> shard_instance_count(const std::vector<std::string>& specs, std::size_t shard_index,
                                                  std::size_t shard_count) {
  const Big count = in_shard(generators::InstanceSource::parse(specs).exact_count(), shard_index, shard_count);
  if (count > std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return static_cast<std::uint64_t>(count);
}

std::optional<std::vector<checker::InstanceClass>> shard_instance_classes(const generators::InstanceSource& source,
                                                                          std::size_t shard_index,
                                                                          std::size_t shard_count) {
  std::vector<checker::InstanceClass> out;
  Big start = 0;  // the feed position of the class's first instance
  for (const generators::InstanceClassCount& c : source.classes()) {
    const Big count = in_shard(start + c.count, shard_index, shard_count) - in_shard(start, shard_index, shard_count);
    start += c.count;
    if (count > std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
    out.push_back({c.family, c.size, static_cast<std::uint64_t>(count)});
  }
  return out;
}

namespace {

#ifdef MRDFS_HAVE_MPI
using Session = checker::mpi::Session;

// The MPI session of the run, created by the first sweep under mpirun and
// finalised when the program ends.
std::optional<Session>& mpi_session() {
  static std::optional<Session> session;
  return session;
}

// The reports between ranks: report/'s JSON, read back checked.
checker::mpi::ReportCodec report_codec(const std::vector<checker::ClaimLabel>& labels,
                                       const std::vector<std::string>& specs) {
  return {[labels, specs](const checker::SweepReport& report) { return checker::report_json(report, labels, specs); },
          [](const nlohmann::json& report, const std::string& source) {
            return checker::read_report(report, source).report;
          }};
}
#else
struct Session {};
#endif

// Reads --resume FILE and checks that it belongs to this sweep.
checker::SweepCheckpoint read_resume(const std::string& path, std::span<const checker::Property* const> properties,
                                     const checker::SweepOptions& options, const std::vector<std::string>& specs) {
  const std::string source = "--resume " + path;
  checker::ReadReport read = checker::read_report_text(read_json_text("--resume", path), source);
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
  const std::string checkpoint = writer ? (o.checkpoint.empty() ? o.resume : o.checkpoint) : std::string();
  if (writer) {
    // Every output is checked before the work whose results it would hold.
    std::vector<std::pair<std::string, std::string>> outputs = o.outputs;
    outputs.emplace_back(o.checkpoint.empty() ? "--resume" : "--checkpoint", checkpoint);
    outputs.emplace_back("--write-baseline", o.write_baseline);
    for (const auto& [option, path] : outputs)
      if (!path.empty()) check_output(option, path);
    check_distinct_outputs(outputs);
  }
  std::optional<checker::SweepCheckpoint> resumed;
  if (!o.resume.empty()) {
    resumed = read_resume(o.resume, properties, options, specs);
    options.resume = &*resumed;
    if (writer)
      std::cerr << fmt::format("verify: resuming {}: {} instances done\n", o.resume, resumed->finished.instances);
  }
  if (!checkpoint.empty()) {
    auto write = [checkpoint, labels, specs](const checker::SweepCheckpoint& c) {
      const nlohmann::json j = checker::checkpoint_json(c, labels, specs);
      write_file_atomically(checkpoint, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
    };
    // Written at once, so that an unwritable file is an error before any
    // search, and a run killed at any time leaves a checkpoint to resume.
    write(resumed ? *resumed : checker::SweepCheckpoint{checker::empty_report(properties, options), {}});
    options.checkpoint = write;
    options.checkpoint_interval = std::chrono::duration<double>(parse_seconds("--checkpoint-interval", o.checkpoint_interval));
  }
  // The window of layers of a search cut short, beside the checkpoint
  // (FILE.layers/; not under --distribute states).
  std::optional<checker::LayerCheckpoints> layers;
  if (!checkpoint.empty() && !options.exchange) {
    layers.emplace(o.resume.empty() ? std::string() : o.resume + ".layers", checkpoint + ".layers",
                   options.checkpoint_interval);
    options.layer_checkpoints = &*layers;
    if (const std::size_t n = layers->readable(); n > 0 && writer)
      std::cerr << fmt::format("verify: {} search{} cut short continue{} from {}.layers\n", n, n == 1 ? "" : "es",
                               n == 1 ? "s" : "", o.resume);
  }

  // The sweep's instances, counted before it starts: for the progress line,
  // and for a report cut short to say how much it reached, at once (under
  // mpirun a SIGKILL follows a SIGTERM soon). Counting costs far less than
  // searching what is counted (geng enumerates the graphs of 10 vertices in
  // about a minute; their sweep takes days).
  auto source = std::make_shared<generators::InstanceSource>(generators::InstanceSource::parse(specs));
  std::optional<std::vector<checker::InstanceClass>> classes;
  std::optional<std::uint64_t> total;
  if (writer) {
    classes = shard_instance_classes(*source, options.shard_index, options.shard_count);
    if (classes) {
      total = 0;
      for (const checker::InstanceClass& c : *classes) *total += c.count;
    }
  }
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (writer && (o.progress || terminal)) {
    // The time left by states, class by class (checker/estimate.hpp).
    progress.emplace("verify", "instances", "states", total, resumed ? resumed->finished.instances : 0, terminal);
    if (classes) {
      checker::SweepEstimate estimate(*classes);
      if (resumed) {
        // Each instance of a class has a search in every row of the class
        // that applies to all (the most instances); their states add up.
        std::map<std::pair<std::string, std::size_t>, std::pair<std::uint64_t, std::uint64_t>> done;
        for (const auto& [key, row] : resumed->finished.rows) {
          auto& [instances, states] = done[{key.family, key.size}];
          instances = std::max(instances, row.instances);
          states += row.states;
        }
        for (const auto& [key, counts] : done) estimate.add(key.first, key.second, counts.first, counts.second);
      }
      progress->set_estimate(std::move(estimate));
    }
    options.progress = [&progress](const checker::SweepProgress& p) {
      progress->update(p.instances, p.states);
      progress->finished(p.family, p.size, p.instance_states);
    };
  }
#ifdef MRDFS_HAVE_MPI
  if (session != nullptr)
    options.coordinate = checker::mpi::coordinator(
        *session, report_codec(labels, specs), [&progress](std::uint64_t bytes) { if (progress) progress->set_other_memory(bytes); },
        std::chrono::duration<double>(parse_seconds("--rank-timeout", o.rank_timeout)));
#endif

  checker::InstanceFeed feed = instance_feed(source);
  checker::SweepReport report = checker::sweep(feed, properties, options);
  if (progress) progress->finish();
  // A sweep cut short says how much of it was reached.
  if (!report.all_instances_reached) report.sweep_instances = total;
  // Every search ended on its own or at a state limit: no snapshot is left to continue.
  if (layers && report.all_instances_reached && checker::repeatable(report)) layers->remove_all();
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
  // Refused before anything starts.
  parse_seconds("--checkpoint-interval", o.checkpoint_interval);
  const double rank_timeout = parse_seconds("--rank-timeout", o.rank_timeout);
  if (rank_timeout == 0) throw InputError("--rank-timeout 0: expected seconds > 0, or inf");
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
  std::optional<Session>& session = mpi_session();
  if (checker::mpi::launched() && !session) session.emplace();
  if (session && session->size() > 1) {
    options.ranks = static_cast<std::size_t>(session->size());
    try {
      if (o.distribute == "states") {
        const std::unique_ptr<checker::Exchange> exchange =
            checker::mpi::layer_exchange(*session, std::chrono::duration<double>(rank_timeout));
        options.exchange = exchange.get();
        if (session->rank() != 0) {
          run_here(specs, properties, labels, options, o, nullptr, false);
          return std::nullopt;
        }
        return run_here(specs, properties, labels, options, o, nullptr);
      }
      if (session->rank() != 0) {
        checker::mpi::serve(*session, properties, report_codec(labels, specs), options, resident_memory);
        return std::nullopt;
      }
      return run_here(specs, properties, labels, options, o, &*session);
    } catch (const InputError& e) {
      // The other ranks would wait for this one forever: end them all.
      std::cerr << "mrdfs: error: " << e.what() << '\n' << std::flush;
      session->abort(2);
    } catch (const checker::mpi::RankLost& e) {
      // The searches split between the ranks cannot go on without one:
      // incomplete, with the last checkpoint to resume from.
      std::cerr << "mrdfs: " << e.what() << "; no report is written (resume from the last --checkpoint)\n"
                << std::flush;
      session->abort(3);
    } catch (const std::exception& e) {
      std::cerr << "mrdfs: internal error (please report it): " << e.what() << '\n' << std::flush;
      session->abort(4);
    }
  }
#endif
  return run_here(specs, properties, labels, options, o, nullptr);
}

void end_long_sweep([[maybe_unused]] int exit_code) {
#ifdef MRDFS_HAVE_MPI
  if (const std::optional<Session>& session = mpi_session()) session->end(exit_code);
#endif
}

}  // namespace mrdfs::cli
