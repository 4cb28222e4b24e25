// Benchmarks of the model's inner loop: successor enumeration (worlds expanded
// and successors produced per second) on a few instances, and single-execution
// simulation speed (robot moves per second) on a large random tree, and the
// exact offline optimum OPT_k over every rooted tree with 14 edges.
// Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/optimum.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/model/successors.hpp"

namespace {

using namespace mrdfs;

// Up to `limit` distinct worlds reachable from genesis, breadth first.
std::vector<World> reachable(const Model& m, std::size_t limit) {
  SuccessorEnumerator en(m);
  std::set<World> seen{m.genesis()};
  std::vector<World> order{m.genesis()};
  for (std::size_t i = 0; i < order.size() && order.size() < limit; ++i)
    en.for_each(order[i].data(), [&](std::span<const Port>, std::span<const std::uint8_t> s) {
      World w(s.begin(), s.end());
      if (order.size() < limit && seen.insert(w).second) order.push_back(std::move(w));
    });
  return order;
}

void enumerate(benchmark::State& state, const char* spec, std::size_t k) {
  Model m(generators::single_instance(spec), k);
  std::vector<World> worlds = reachable(m, 20000);
  SuccessorEnumerator en(m);
  std::size_t successors = 0, expanded = 0;
  for (auto _ : state) {
    for (const World& w : worlds) {
      successors += en.for_each(w.data(), [](std::span<const Port> jm, std::span<const std::uint8_t> s) {
        benchmark::DoNotOptimize(jm.data());
        benchmark::DoNotOptimize(s.data());
      });
    }
    expanded += worlds.size();
  }
  state.counters["worlds/s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
  state.counters["successors/s"] =
      benchmark::Counter(static_cast<double>(successors), benchmark::Counter::kIsRate);
  state.counters["world_bytes"] = m.layout().bytes;
}

BENCHMARK_CAPTURE(enumerate, nary_2_3_k3, "nary:N=2,r=3", 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(enumerate, star_6_k4, "star:n=6", 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(enumerate, path_8_k3, "path:n=8", 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(enumerate, cycle_6_k2, "cycle:n=6", 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(enumerate, complete_5_k3, "complete:n=5", 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(enumerate, grid_3x3_k3, "grid:w=3,h=3", 3)->Unit(benchmark::kMillisecond);

// A random recursive tree with `edges` edges (parent of v uniform below v).
Graph random_tree(std::size_t edges, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Edge> e;
  for (Vertex v = 1; v <= edges; ++v) e.push_back({static_cast<Vertex>(uniform_below(rng, v)), v});
  return Graph::from_edges(edges + 1, e);
}

void simulate_large_tree(benchmark::State& state) {
  const std::size_t edges = static_cast<std::size_t>(state.range(0));
  const std::size_t k = static_cast<std::size_t>(state.range(1));
  Model m(random_tree(edges, 1), k);
  std::uint64_t moves = 0;
  for (auto _ : state) {
    auto policy = make_policy("first");
    World w;
    RunSummary s = run_policy(m, *policy, 10 * edges, w);
    moves += s.moves;
    benchmark::DoNotOptimize(s.exploration_time);
  }
  state.counters["moves/s"] = benchmark::Counter(static_cast<double>(moves), benchmark::Counter::kIsRate);
}

BENCHMARK(simulate_large_tree)->Args({100000, 20})->Args({10000, 20})->Unit(benchmark::kMillisecond);

// OPT_k (model/optimum.hpp) on every rooted tree with range(0) edges for
// k = range(1). Reports the trees per second and the slowest tree (its fastest
// time over the iterations, so that a preempted run does not count; the label
// names it).
void offline_optimum_all_trees(benchmark::State& state) {
  const std::size_t k = static_cast<std::size_t>(state.range(1));
  std::vector<generators::Instance> trees;
  auto source = generators::InstanceSource::parse({"trees:e=" + std::to_string(state.range(0))});
  for (generators::Instance instance; source.next(instance);) trees.push_back(instance);
  std::vector<double> fastest_us(trees.size(), 1e300);
  std::size_t solved = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < trees.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      const OfflineOptimum result = offline_optimum(trees[i].graph, k);
      const std::chrono::duration<double, std::micro> took = std::chrono::steady_clock::now() - start;
      fastest_us[i] = std::min(fastest_us[i], took.count());
      benchmark::DoNotOptimize(result.steps);
    }
    solved += trees.size();
  }
  const std::size_t slowest =
      static_cast<std::size_t>(std::max_element(fastest_us.begin(), fastest_us.end()) - fastest_us.begin());
  state.counters["trees"] = static_cast<double>(trees.size());
  state.counters["trees/s"] = benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kIsRate);
  state.counters["slowest_us"] = fastest_us[slowest];
  state.SetLabel("slowest " + trees[slowest].name);
}

BENCHMARK(offline_optimum_all_trees)
    ->Args({14, 2})
    ->Args({14, 3})
    ->Args({14, 4})
    ->Unit(benchmark::kMillisecond);

}  // namespace
