// `mrdfs replay`: replays a trace through the model, verifying every step,
// and prints the same table and summary as `mrdfs simulate`.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/certify/simulation.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct ReplayOptions {
  std::string trace;
  std::string dot_dir;
  std::string json;  // --json FILE ("-": stdout, and only the JSON there)
  bool no_table = false;
};

// The verdict line and the exit status: 0 the trace replays to termination
// (or is a lasso whose loop closes), 3 it stops before.
int finish(const ReplayOptions& o, const Trace& trace, const RunRecord& replay) {
  if (replay.lasso) {
    if (o.json != "-")
      std::cout << fmt::format("replay: every line conforms to the model, and the loop from line {} returns to the "
                               "world where it began: this run never terminates\n",
                               trace.loop->line);
    return 0;
  }
  if (!replay.complete) {
    std::cerr << fmt::format("mrdfs replay: incomplete: {} ends after {} step line{} and {} event line{} before every "
                             "robot has terminated\n",
                             o.trace, trace.steps.size(), trace.steps.size() == 1 ? "" : "s", trace.events.size(),
                             trace.events.size() == 1 ? "" : "s");
    return 3;
  }
  if (o.json != "-") std::cout << "replay: every step conforms to the model\n";
  return 0;
}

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
  // each line as it is replayed. Neither keeps a world but the current one.
  replay_trace(model, trace, o.trace);
  const bool async = model.rules().async;
  const bool table = o.json != "-" && !o.no_table;
  if (table) async ? print_event_table_header(std::cout) : print_step_table_header(std::cout, model);
  auto draw = [&](const std::string& name, const std::uint8_t* world, const std::string& title) {
    write_file_atomically(fmt::format("{}/{}.dot", o.dot_dir, name),
                          [&](std::ostream& out) { write_world_dot(out, model, world, title); });
  };
  std::uint64_t steps = 0, events = 0;
  const RunRecord run = replay_run(
      model, trace, o.trace,
      [&](const StepRecord& record, const std::uint8_t* world) {
        // No clock (erase-finished): the rows are numbered by their step lines.
        StepRecord numbered = record;
        if (!model.rules().timed()) numbered.time = static_cast<std::uint32_t>(steps);
        if (table) print_step_table_row(std::cout, model, numbered, world);
        if (!o.dot_dir.empty()) draw(fmt::format("step-{:05}", steps), world, fmt::format("t = {}", steps));
        ++steps;
      },
      [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
        ++events;
        if (!async) {
          if (table) print_fault_row(std::cout, static_cast<std::uint32_t>(steps), e);
          return;
        }
        if (table) print_event_table_row(std::cout, model, events, e, before, after);
        if (!o.dot_dir.empty()) draw(fmt::format("event-{:05}", events), after, fmt::format("event {}", events));
      });
  std::uint64_t total = 0;
  for (std::uint64_t w : run.work) total += w;
  if (!o.json.empty())
    write_file_atomically(o.json, [&](std::ostream& out) {
      if (!async) {
        out << summary_json(model, run.summary, trace.header.policy) << '\n';
        return;
      }
      out << nlohmann::json{{"reading", model.rules().variant_name()}, {"complete", run.complete},
                            {"lasso", run.lasso},      {"events", run.events},
                            {"work", run.work},        {"total_work", total}}
                 .dump()
          << '\n';
    });
  if (o.json != "-") {
    if (async)
      std::cout << fmt::format("{}: {} after {} events; work (edge traversals) per robot: {}, total {}; 2e = {}\n",
                               model.rules().variant_name(),
                               run.lasso      ? "a lasso"
                               : run.complete ? "every robot has terminated or crashed"
                                              : "not finished",
                               run.events, fmt::join(run.work, " "), total, 2 * model.graph().edge_count());
    else
      print_summary(std::cout, model, run.summary);
  }
  return finish(o, trace, run);
}
}  // namespace

void register_replay(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Replay a JSON Lines trace (docs/trace-format.md, versions 1 and 2) through the reference model,\n"
      "verifying every line with the same evaluator as certify: with recorded announcements, each must follow\n"
      "the rules and give the recorded moves; without, each joint move must be one the model allows;\n"
      "an end line must give the execution's exploration and finishing times. Prints the same table\n"
      "and summary as simulate. Version 2: under async one event per line (choose, arrive, crash,\n"
      "erase), each checked against the rules; under the synchronous readings with faults, crash and\n"
      "erase lines between steps; a lasso's loop ({\"loop\": true} where it begins) must return to\n"
      "the world where it began.");
  cmd->footer(exit_status({{0, "the trace replays to termination, or is a lasso whose loop closes"},
                           {2, "it does not replay (the line, robot and rule are named), or bad usage"},
                           {3, "it ends before every robot has terminated (or crashed)"}}));
  cmd->add_option("trace", o->trace, "The trace file")->required()->type_name("TRACE");
  cmd->add_option("--dot-dir", o->dot_dir, "Write one Graphviz DOT drawing per time step into DIR")
      ->type_name("DIR");
  add_json_option(*cmd, o->json, "the summary (with '-' it is all that is printed)");
  cmd->add_flag("--no-table", o->no_table, "Do not print the step table");
  cmd->callback([o] { throw CommandResult{run_replay(*o)}; });
}

}  // namespace mrdfs::cli
