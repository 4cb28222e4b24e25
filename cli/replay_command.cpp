// `mrdfs replay`: replays a trace through the model, verifying every step,
// and prints the same table and summary as `mrdfs simulate`.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/checker/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct ReplayOptions {
  std::string trace;
  std::string dot_dir;
  bool json = false, no_table = false;
};

int run_replay(const ReplayOptions& o) {
  std::error_code error;
  if (std::filesystem::is_directory(o.trace, error)) throw InputError(o.trace + ": is a directory, not a trace file");
  std::ifstream in(o.trace);
  if (!in) throw InputError(o.trace + ": cannot read this file");
  Trace trace = read_trace(in, o.trace);
  Model model(std::move(trace.header.graph), trace.header.robots, trace.header.rules);  // the trace keeps its steps
  if (!o.dot_dir.empty()) make_directory(o.dot_dir);

  // A first pass verifies the whole trace, so that a trace that does not
  // replay prints no table and leaves no drawing; the second prints and draws
  // each step as it is replayed. Neither keeps a world but the current one.
  replay_trace(model, trace, o.trace);
  const bool table = !o.json && !o.no_table;
  if (table) print_step_table_header(std::cout, model);
  EdgeUsage usage(model);
  std::uint64_t moves = 0, steps = 0;
  std::uint32_t last_time = 0;
  Replay replay = replay_trace(model, trace, o.trace, [&](const StepRecord& record, const std::uint8_t* world) {
    moves += usage.add(record);
    ++steps;
    last_time = record.time;
    if (table) print_step_table_row(std::cout, model, record, world);
    if (!o.dot_dir.empty())
      write_file_atomically(fmt::format("{}/step-{:05}.dot", o.dot_dir, record.time), [&](std::ostream& out) {
        write_world_dot(out, model, world, fmt::format("t = {}", record.time));
      });
  });
  RunSummary summary = summarize(model, replay.last.data(), usage, moves, steps > 0 ? steps - 1 : 0);
  if (o.json)
    std::cout << summary_json(model, summary, trace.header.policy) << '\n';
  else {
    print_summary(std::cout, model, summary);
    if (replay.complete) std::cout << "replay: every step conforms to the model\n";
  }
  if (!replay.complete) {
    std::cerr << fmt::format("mrdfs replay: incomplete: {} ends at t = {} before every robot has "
                             "terminated\n",
                             o.trace, last_time);
    return 3;
  }
  return 0;
}

}  // namespace

void register_replay(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Replay a JSON Lines trace (docs/trace-format.md) through the reference model, verifying\n"
      "every line with the same evaluator as certify: with recorded announcements, each must follow\n"
      "the rules and give the recorded moves; without, each joint move must be one the model allows;\n"
      "an end line must give the execution's exploration and finishing times. Prints the same table\n"
      "and summary as simulate.\n"
      "Exit status: 0 the trace replays to termination, 2 it does not replay (the step and the\n"
      "rule are named), 3 it ends before every robot has terminated.");
  cmd->add_option("trace", o->trace, "The trace file")->required()->type_name("TRACE");
  cmd->add_option("--dot-dir", o->dot_dir, "Write one Graphviz DOT drawing per time step into DIR")
      ->type_name("DIR");
  cmd->add_flag("--json", o->json, "Print only the summary, as one JSON object");
  cmd->add_flag("--no-table", o->no_table, "Do not print the step table");
  cmd->callback([o] { throw CommandResult{run_replay(*o)}; });
}

}  // namespace mrdfs::cli
