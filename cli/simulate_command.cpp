// `mrdfs simulate`: one execution under a deterministic policy, printed as a
// step table and a summary, optionally written as a trace and drawn per step.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "commands.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/checker/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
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
  bool json = false, no_table = false;
  std::uint64_t max_steps = 0;
};

// Async: one run of events, the next event drawn by --policy (first: the
// lowest robot acts first; random: any possible event, faults included).
int run_simulate_events(const SimulateOptions& o, const Model& model) {
  if (o.policy != "first" && o.policy != "random")
    throw InputError("--policy " + o.policy + ": under async the policy is first or random (it chooses who acts)");
  const std::uint64_t max_events = o.max_steps ? o.max_steps : 16 * model.graph().edge_count() * model.robots() + 64;
  std::mt19937_64 rng(o.seed);
  const bool table = !o.json && !o.no_table;
  if (table) print_event_table_header(std::cout);
  if (!o.dot_dir.empty()) make_directory(o.dot_dir);
  std::unique_ptr<AtomicFile> trace;
  if (!o.trace.empty()) {
    trace = std::make_unique<AtomicFile>(o.trace);
    write_trace_header(trace->stream(), TraceHeader{model.graph(), model.robots(), model.rules(), o.policy});
  }
  World world;
  std::uint64_t n = 0;
  EventRunSummary summary = run_events(
      model, o.policy == "random" ? &rng : nullptr, max_events, world,
      [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
        ++n;
        if (table) print_event_table_row(std::cout, model, n, e, before, after);
        if (trace) write_trace_event(trace->stream(), e);
        if (!o.dot_dir.empty()) {
          std::string path = fmt::format("{}/event-{:05}.dot", o.dot_dir, n);
          write_file_atomically(path, [&](std::ostream& out) {
            write_world_dot(out, model, after, fmt::format("event {}", n));
          });
        }
      });
  if (trace) {
    if (summary.complete) write_trace_work_end(trace->stream(), summary.work);
    trace->commit();
  }
  std::uint64_t total = 0;
  for (std::uint64_t w : summary.work) total += w;
  if (o.json) {
    nlohmann::json j = {{"reading", model.rules().variant_name()}, {"complete", summary.complete},
                        {"events", summary.events},                 {"work", summary.work},
                        {"total_work", total},                      {"multiplicity", summary.multiplicity}};
    std::vector<std::string> status;
    for (RobotStatus st : summary.status)
      status.push_back(st == RobotStatus::terminated ? "terminated" : st == RobotStatus::crashed ? "crashed" : "live");
    j["status"] = status;
    std::cout << j.dump() << '\n';
  } else {
    std::cout << fmt::format("{} ({}): {} after {} events; work (edge traversals) per robot:", model.rules().variant_name(),
                             o.policy, summary.complete ? "every robot has terminated or crashed" : "stopped", summary.events);
    for (std::size_t i = 0; i < summary.work.size(); ++i)
      std::cout << fmt::format(" {}{}", summary.work[i], summary.status[i] == RobotStatus::crashed ? " (crashed)" : "");
    std::cout << fmt::format(", total {}; 2e = {}\n", total, 2 * model.graph().edge_count());
  }
  return summary.complete ? 0 : 3;
}

int run_simulate(const SimulateOptions& o) {
  Graph graph = load_instance(o.graph_file, o.family);
  Rules rules = parse_rules(o.variant, o.algorithm);
  Model model(std::move(graph), o.robots, rules);
  if (rules.async) return run_simulate_events(o, model);
  auto policy = make_policy(o.policy, o.seed);
  if (!policy) throw InputError("--policy " + o.policy + ": expected first, random or homogeneous");
  const bool faults = rules.crash > 0 || rules.erase_finished > 0;
  const std::uint64_t max_steps = o.max_steps ? o.max_steps : 8 * model.graph().edge_count() + 16;
  std::mt19937_64 fault_rng(o.seed ^ 0x5EEDFA17u);

  std::unique_ptr<AtomicFile> trace;
  if (!o.trace.empty()) {
    trace = std::make_unique<AtomicFile>(o.trace);
    write_trace_header(trace->stream(), TraceHeader{model.graph(), model.robots(), rules, policy->name()});
  }
  if (!o.dot_dir.empty()) make_directory(o.dot_dir);
  const bool table = !o.json && !o.no_table;
  if (table) print_step_table_header(std::cout, model);

  World world;
  std::vector<std::uint64_t> work(model.robots(), 0);
  std::size_t steps_written = 0;
  // durations:D: a step line records the duration of each traversal it
  // begins, known only when the traversal ends, so the lines wait until the
  // run is over (each with the fault lines before it).
  struct PendingLine {
    std::vector<Event> faults;
    TraceStep step;
  };
  std::vector<PendingLine> pending;
  RunSummary summary = run_policy(model, *policy, max_steps, world, [&](const StepRecord& record,
                                                                        const std::uint8_t* w) {
    if (table) {
      for (RobotId r : record.crashed) std::cout << fmt::format("  (before t = {}: robot {} crashes)\n", record.time, r);
      if (record.erased_slot != kNoSlot) std::cout << fmt::format("  (before t = {}: a finished mark is erased, port slot {})\n", record.time, record.erased_slot);
      print_step_table_row(std::cout, model, record, w);
    }
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (record.moved[i] != kNoPort) ++work[i];
    if (trace) {
      // The faults made before this step come first (trace format v2).
      PendingLine line;
      for (RobotId r : record.crashed) line.faults.push_back(Event{EventKind::crash, r, kNoPort, 0});
      if (record.erased_slot != kNoSlot) line.faults.push_back(erasure_of_slot(model.graph(), record.erased_slot));
      line.step = TraceStep{static_cast<std::uint32_t>(steps_written++), {}, record.choices};
      for (Port p : joint_move_of(model, record, w)) line.step.moves.push_back(p == kCrashed ? kNoPort : p);
      pending.push_back(std::move(line));
    }
    if (!o.dot_dir.empty()) {
      std::string path = fmt::format("{}/step-{:05}.dot", o.dot_dir, record.time);
      write_file_atomically(path, [&](std::ostream& out) {
        write_world_dot(out, model, w, fmt::format("t = {}", record.time));
      });
    }
  }, faults && o.policy == "random" ? &fault_rng : nullptr);
  if (trace) {
    std::vector<std::vector<Port>> moves;
    for (const PendingLine& line : pending) moves.push_back(line.step.moves);
    const std::vector<std::vector<std::uint8_t>> durations = traversal_durations(moves);
    for (std::size_t t = 0; t < pending.size(); ++t) {
      for (const Event& e : pending[t].faults) write_trace_event(trace->stream(), e);
      if (rules.durations != 0) pending[t].step.durations = durations[t];
      write_trace_step(trace->stream(), pending[t].step);
    }
    if (summary.complete && rules.timed())
      write_trace_end(trace->stream(), summary.exploration_time, summary.finish_times);
    else if (summary.complete)
      write_trace_work_end(trace->stream(), work);
    trace->commit();
  }
  if (o.json)
    std::cout << summary_json(model, summary, policy->name()) << '\n';
  else
    print_summary(std::cout, model, summary);
  return summary.complete ? 0 : 3;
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
      "finishing time, each edge's multiplicity and the paper's bounds for the instance.\n"
      "Exit status: 0 the run finished, 2 bad input, 3 the step limit was hit.");
  cmd->add_option("--graph", o->graph_file, "Graph file: Graphviz DOT (.dot, .gv) or edge list")
      ->type_name("FILE");
  cmd->add_option("--family", o->family,
                  "One instance in the instance language, e.g. path:n=5, star:n=4, nary:N=2,r=3,\n"
                  "cycle:n=6, complete:n=4, grid:w=3,h=2, trees:e=5,index=3 (mrdfs help instances)")
      ->type_name("SPEC");
  cmd->add_option("--robots,-k", o->robots, "Number of robots k >= 1")->required()->type_name("K");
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
  cmd->add_flag("--json", o->json, "Print only the summary, as one JSON object");
  cmd->add_flag("--no-table", o->no_table, "Do not print the step table");
  cmd->add_option("--max-steps", o->max_steps, "Stop after this many steps (default 8e + 16)");
  cmd->callback([o] { throw CommandResult{run_simulate(*o)}; });
}

}  // namespace mrdfs::cli
