// Generation speed of the exhaustive generators, in instances per second
// (Google Benchmark's items_per_second, over wall-clock time, since geng runs
// in a process of its own). Results: docs/performance.md, "Generators".
// Run: build/release/bench/generators_bench --benchmark_repetitions=3
//
//  - TreeInstances/e:   InstanceSource on trees:e=E, a Graph built per tree;
//  - TreeLevelSequences/e: the Beyer–Hedetniemi successor alone, no Graph;
//  - GraphInstances/n:  InstanceSource on graphs:n=N (geng, nauty orbits, Graph);
//  - GraphCount/n:      count() of graphs:n=N (geng and orbits, no Graph);
//  - WideTree/e:        one random wide tree with e edges.
#include <benchmark/benchmark.h>

#include <string>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/generators/rooted_trees.hpp"

namespace {

using mrdfs::generators::Instance;
using mrdfs::generators::InstanceSource;

void stream_all(benchmark::State& state, const std::string& spec) {
  std::int64_t instances = 0;
  for (auto _ : state) {
    InstanceSource source = InstanceSource::parse({spec});
    for (Instance instance; source.next(instance);) {
      benchmark::DoNotOptimize(instance.graph.edge_count());
      ++instances;
    }
  }
  state.SetItemsProcessed(instances);
}

void TreeInstances(benchmark::State& state) {
  stream_all(state, "trees:e=" + std::to_string(state.range(0)));
}
BENCHMARK(TreeInstances)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond)->UseRealTime();

void TreeLevelSequences(benchmark::State& state) {
  std::int64_t trees = 0;
  for (auto _ : state) {
    mrdfs::generators::RootedTreeEnumerator enumerator(static_cast<std::size_t>(state.range(0)));
    do {
      benchmark::DoNotOptimize(enumerator.level_sequence().data());
      ++trees;
    } while (enumerator.advance());
  }
  state.SetItemsProcessed(trees);
}
BENCHMARK(TreeLevelSequences)->Arg(14)->Arg(18)->Unit(benchmark::kMillisecond)->UseRealTime();

void GraphInstances(benchmark::State& state) {
  stream_all(state, "graphs:n=" + std::to_string(state.range(0)));
}
BENCHMARK(GraphInstances)->Arg(6)->Arg(7)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

void GraphCount(benchmark::State& state) {
  std::int64_t counted = 0;
  for (auto _ : state) {
    const auto count = InstanceSource::parse({"graphs:n=" + std::to_string(state.range(0))}).count();
    counted += static_cast<std::int64_t>(count.value_or(0));
  }
  state.SetItemsProcessed(counted);
}
BENCHMARK(GraphCount)->Arg(7)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

void WideTree(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(mrdfs::generators::wide_tree(static_cast<std::size_t>(state.range(0)), 3, seed++));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(WideTree)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
