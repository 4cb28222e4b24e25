// `mrdfs simulate`: one execution under a deterministic policy, printed as a
// step table and a summary, optionally written as a trace and drawn per step.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/certify/simulation.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct SimulateOptions {
  std::string graph_file, family;
  std::size_t robots = 0;
  std::string policy = "first";
  std::uint64_t seed = 1;
  std::string variant = "canonical";
  int algorithm = 1;
  std::string trace, dot_dir;
  std::string json;  // --json FILE ("-": stdout, and only the JSON there)
  bool no_table = false;
  std::uint64_t max_steps = 0;
};

// Prints the summary in words, and writes its JSON to --json FILE.
void print_result(const SimulateOptions& o, const Model& model, const RunRecord& run) {
  if (!o.json.empty()) write_file_atomically(o.json, [&](std::ostream& out) { out << run_json(model, run) << '\n'; });
  if (o.json != "-") print_run_summary(std::cout, model, run, o.policy);
}

int run_simulate(const SimulateOptions& o) {
  Graph graph = load_instance(o.graph_file, o.family);
  Rules rules = parse_rules(o.variant, o.algorithm);
  Model model(std::move(graph), o.robots, rules);
  if (std::optional<std::string> problem = policy_problem(rules, o.policy))
    throw InputError(fmt::format("--policy {}: {}", o.policy, *problem));
  // The trace file is opened first, so that an unwritable one is an error before any output.
  std::unique_ptr<AtomicFile> trace;
  if (!o.trace.empty()) trace = std::make_unique<AtomicFile>(o.trace);
  if (!o.dot_dir.empty()) make_directory(o.dot_dir);
  const bool table = o.json != "-" && !o.no_table;
  if (table) rules.async ? print_event_table_header(std::cout) : print_step_table_header(std::cout, model);
  auto draw = [&](const std::string& name, const std::uint8_t* world, const std::string& title) {
    write_file_atomically(fmt::format("{}/{}.dot", o.dot_dir, name),
                          [&](std::ostream& out) { write_world_dot(out, model, world, title); });
  };
  std::uint64_t n = 0;
  const RunRecord run = simulate_run(
      model, SimulationOptions{o.policy, o.seed, o.max_steps}, trace ? &trace->stream() : nullptr,
      [&](const StepRecord& record, const std::uint8_t* w) {
        // Without a clock (erase-finished) the rows are numbered by their step lines.
        StepRecord numbered = record;
        if (!rules.timed()) numbered.time = static_cast<std::uint32_t>(n);
        if (table) {
          print_step_with_faults(std::cout, model, numbered, w);
        }
        if (!o.dot_dir.empty()) draw(fmt::format("step-{:05}", numbered.time), w, fmt::format("t = {}", numbered.time));
        ++n;
      },
      [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
        ++n;
        if (table) print_event_table_row(std::cout, model, n, e, before, after);
        if (!o.dot_dir.empty()) draw(fmt::format("event-{:05}", n), after, fmt::format("event {}", n));
      });
  if (trace) trace->commit();
  print_result(o, model, run);
  return run.complete ? 0 : 3;
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run MR-DFS once under a deterministic policy and print each step and a summary.\n"
      "Under async the run is a sequence of events (choose, arrive, crash, erase), one per line;\n"
      "--policy random draws the interleaving, the crashes (crash:f) and the erasures\n"
      "(erase-finished:m) from --seed, and first lets the lowest robot act first, without faults.\n"
      "The step table shows, for each time t, every robot's vertex and the move it makes\n"
      "(v>w pP k: from v to w through port P; k = e explore, r retreat by the original\n"
      "entrance edge, b bounce; 'done' = terminates now) and the finished marks made at t\n"
      "(v:v-w = edge v-w finished at v; under durations:D, v~w pP n: on its way from v to w,\n"
      "n time units done, --policy random drawing each traversal's duration uniformly from\n"
      "1..D and first taking 1). The summary gives e, r, k, t_c, each robot's\n"
      "finishing time, each edge's multiplicity and the paper's bounds for the instance.");
  cmd->footer(exit_status({{0, "the run finished (every robot terminated or crashed)"},
                           {2, "bad usage or input (the message names what and where)"},
                           {3, "the step limit (--max-steps) was hit; the trace so far is still written"}}));
  cmd->add_option("--graph", o->graph_file, "Graph file: Graphviz DOT (.dot, .gv) or edge list")
      ->type_name("FILE");
  cmd->add_option("--family", o->family,
                  "One instance in the instance language, e.g. path:n=5, star:n=4, nary:N=2,r=3,\n"
                  "cycle:n=6, complete:n=4, grid:w=3,h=2, trees:e=5,index=3 (mrdfs help instances)")
      ->type_name("SPEC");
  add_robots_option(*cmd, o->robots, "Number of robots k >= 1")->required()->type_name("K");
  cmd->add_option("--policy", o->policy,
                  "How ties are broken: first (lowest robot id announces first, lowest port among\n"
                  "ties), random (seeded), homogeneous (spread the robots of a step evenly)")
      ->capture_default_str()
      ->type_name("NAME");
  cmd->add_option("--seed", o->seed, "Seed of the random policy")->capture_default_str();
  cmd->add_option("--variant", o->variant, variant_help())->capture_default_str()->type_name("NAME");
  cmd->add_option("--algorithm", o->algorithm, "1 = Algorithm 1 (graphs), 2 = Algorithm 2 (trees only)")
      ->capture_default_str();
  cmd->add_option("--trace", o->trace, "Write the execution as a JSON Lines trace (docs/trace-format.md; version 2,\n"
                  "with event lines, under async, crash:f and erase-finished:m)")
      ->type_name("OUT.jsonl");
  cmd->add_option("--dot-dir", o->dot_dir, "Write one Graphviz DOT drawing per time step into DIR")
      ->type_name("DIR");
  add_json_option(*cmd, o->json, "the summary (with '-' it is all that is printed)");
  cmd->add_flag("--no-table", o->no_table, "Do not print the step table");
  cmd->add_option("--max-steps", o->max_steps, "Stop after this many steps (default 8e + 16)");
  cmd->callback([o] { throw CommandResult{run_simulate(*o)}; });
}

}  // namespace mrdfs::cli
