// Benchmarks of trace certification and replay on long traces (issue 14,
// item 7: certifying or replaying a trace of path:n=10000 with k = 3 took
// 14.8 s, and 63 s at n = 20000; both must be linear in the trace's length).
// Each iteration does what `mrdfs certify TRACE` and `mrdfs replay TRACE` do
// with the trace's text: read it, build the model, check every line, and (for
// certify) evaluate every claim of the paper on the execution. The traces are
// the `first` policy's executions, written with their announcements (as
// `mrdfs simulate --trace` writes them) or with the moves only.
// Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/properties/registry.hpp"

namespace {

using namespace mrdfs;

Graph path(std::size_t edges) {
  std::vector<Edge> e;
  for (Vertex v = 0; v < edges; ++v) e.push_back({v, v + 1});
  return Graph::from_edges(edges + 1, e);
}

// A random recursive tree with `edges` edges (parent of v uniform below v), as in model_bench.
Graph random_tree(std::size_t edges, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Edge> e;
  for (Vertex v = 1; v <= edges; ++v) e.push_back({static_cast<Vertex>(uniform_below(rng, v)), v});
  return Graph::from_edges(edges + 1, e);
}

// The first policy's execution as trace text; returns the number of step lines too.
std::string trace_text(const Model& model, bool choices, std::size_t& lines) {
  std::ostringstream out;
  write_trace_header(out, TraceHeader{model.graph(), model.robots(), model.rules(), "first"});
  auto policy = make_policy("first");
  World world;
  lines = 0;
  RunSummary summary = run_policy(model, *policy, 100 * model.graph().edge_count() + 100, world,
                                  [&](const StepRecord& record, const std::uint8_t* w) {
                                    TraceStep step{record.time, {}, std::nullopt, 0};
                                    for (std::size_t i = 0; i < model.robots(); ++i)
                                      step.moves.push_back(model.layout().status(w, i) == RobotStatus::active
                                                               ? model.layout().next_port(w, i)
                                                               : kNoPort);
                                    if (choices) step.choices = record.choices;
                                    write_trace_step(out, step);
                                    ++lines;
                                  });
  write_trace_end(out, summary.exploration_time, summary.finish_times);
  return out.str();
}

enum class Task { certify, replay };

void run(benchmark::State& state, const Graph& graph, std::size_t k, bool choices, Task task) {
  const Model model(graph, k);
  std::size_t lines = 0;
  const std::string text = trace_text(model, choices, lines);
  const std::vector<const checker::Property*> claims = properties::properties_of(properties::parse_claims("all"));
  for (auto _ : state) {
    std::istringstream in(text);
    Trace trace = read_trace(in, "bench");
    Model m(std::move(trace.header.graph), trace.header.robots, trace.header.rules);
    if (task == Task::certify) {
      TraceCertificate c = certify_trace(m, trace, claims);
      if (!c.conforms || !c.complete) state.SkipWithError("the trace does not conform");
      benchmark::DoNotOptimize(c.claims.data());
    } else {
      Replay r = replay_trace(m, trace, "bench");
      benchmark::DoNotOptimize(r.last.data());
    }
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["lines"] = static_cast<double>(lines);
  state.counters["lines/s"] = benchmark::Counter(iterations * static_cast<double>(lines), benchmark::Counter::kIsRate);
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  state.counters["world_bytes"] = model.layout().bytes;
}

void certify_path(benchmark::State& state) {
  run(state, path(static_cast<std::size_t>(state.range(0)) - 1), 3, state.range(1) != 0, Task::certify);
}
void replay_path(benchmark::State& state) {
  run(state, path(static_cast<std::size_t>(state.range(0)) - 1), 3, state.range(1) != 0, Task::replay);
}
void certify_tree(benchmark::State& state) {
  run(state, random_tree(static_cast<std::size_t>(state.range(0)), 1), 3, state.range(1) != 0, Task::certify);
}
void replay_tree(benchmark::State& state) {
  run(state, random_tree(static_cast<std::size_t>(state.range(0)), 1), 3, state.range(1) != 0, Task::replay);
}

// path: n vertices (the path:n=10000 and 20000), k = 3; with choices (1) or moves only (0).
BENCHMARK(certify_path)->Args({10000, 1})->Args({20000, 1})->Args({10000, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(replay_path)->Args({10000, 1})->Args({20000, 1})->Unit(benchmark::kMillisecond);
// A random recursive tree of 25,000, 50,000 and 100,000 edges, k = 3.
BENCHMARK(certify_tree)
    ->Args({25000, 1})
    ->Args({50000, 1})
    ->Args({100000, 1})
    ->Args({100000, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(replay_tree)->Args({100000, 1})->Unit(benchmark::kMillisecond);

}  // namespace
