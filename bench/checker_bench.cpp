// Expanded states per second of the exhaustive checker (issue 4) on sweeps
// of all rooted trees of e edges with k robots, with and without the
// robot-symmetry reduction, with no claims (the bare search) and with every
// claim of properties/ (their monitors enlarge the states). One core.
// one_instance: one large instance (a full N-ary tree, N = 5, depth 2) with
// its layers expanded by 1 or 2 threads (issue 13.3), with and without the
// automorphism reduction. async_instance: the untimed search on a star under
// async, per reduction (issue 12.2).
// Results: docs/performance.md, "Checker" and "Issue 13: goals".
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/automorphisms.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/properties/registry.hpp"

namespace {

// Returns every rooted tree with `edges` edges, from the generators.
const std::vector<mrdfs::Graph>& trees(std::size_t edges) {
  static std::vector<std::vector<mrdfs::Graph>> cache(16);
  if (cache[edges].empty()) {
    auto source = mrdfs::generators::InstanceSource::parse({"trees:e=" + std::to_string(edges)});
    mrdfs::generators::Instance instance{"", 0, "", mrdfs::Graph::from_edges(1, {})};
    while (source.next(instance)) cache[edges].push_back(instance.graph);
  }
  return cache[edges];
}

// Arguments: edges, robots, robot symmetry (0/1), claims (0 none / 1 all).
void tree_sweep(benchmark::State& state) {
  const auto edges = static_cast<std::size_t>(state.range(0));
  const auto robots = static_cast<std::size_t>(state.range(1));
  mrdfs::checker::SearchOptions options;
  options.reductions.robot_symmetry = state.range(2) != 0;
  std::vector<const mrdfs::checker::Property*> properties;
  if (state.range(3) != 0) {
    auto claims = mrdfs::properties::parse_claims("all");
    properties = mrdfs::properties::properties_of(claims);
  }
  std::vector<mrdfs::Model> models;
  for (const mrdfs::Graph& g : trees(edges)) models.emplace_back(g, robots);
  std::uint64_t states = 0;
  mrdfs::checker::Count executions = 0;
  for (auto _ : state) {
    for (const mrdfs::Model& model : models) {
      mrdfs::checker::SearchResult r = mrdfs::checker::search(model, properties, options);
      states += r.summary.states;
      executions += r.summary.executions;
    }
  }
  state.counters["states/s"] = benchmark::Counter(static_cast<double>(states), benchmark::Counter::kIsRate);
  state.counters["instances"] = static_cast<double>(models.size());
  state.counters["states"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
  state.counters["executions"] =
      benchmark::Counter(executions.finite() ? executions.value().convert_to<double>() : 0.0, benchmark::Counter::kAvgIterations);
}

BENCHMARK(tree_sweep)
    ->ArgNames({"e", "k", "symmetry", "claims"})
    ->Args({8, 3, 1, 0})
    ->Args({8, 3, 0, 0})
    ->Args({8, 3, 1, 1})
    ->Args({9, 3, 1, 0})
    ->Args({9, 3, 0, 0})
    ->Args({10, 3, 1, 0})
    ->Args({10, 3, 1, 1})
    ->Args({10, 3, 0, 0})
    ->Args({8, 4, 1, 0})
    ->Args({8, 4, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

// The one graph a spec names.
mrdfs::Graph graph_of(const std::string& spec) {
  auto source = mrdfs::generators::InstanceSource::parse({spec});
  mrdfs::generators::Instance instance{"", 0, "", mrdfs::Graph::from_edges(1, {})};
  source.next(instance);
  return instance.graph;
}

// Arguments: robots, threads, automorphisms (0/1). Every claim.
void one_instance(benchmark::State& state) {
  static const mrdfs::Graph nary = graph_of("nary:N=5,r=2");
  mrdfs::Model model(nary, static_cast<std::size_t>(state.range(0)));
  mrdfs::checker::SearchOptions options;
  options.threads = static_cast<std::size_t>(state.range(1));
  options.reductions.automorphisms = state.range(2) != 0;
  if (options.reductions.automorphisms) options.automorphism_generators = mrdfs::generators::root_fixing_automorphisms(nary);
  auto claims = mrdfs::properties::parse_claims("all");
  std::vector<const mrdfs::checker::Property*> properties = mrdfs::properties::properties_of(claims);
  std::uint64_t states = 0, peak = 0;
  for (auto _ : state) {
    mrdfs::checker::SearchResult r = mrdfs::checker::search(model, properties, options);
    states += r.summary.states;
    peak = r.peak_states;
  }
  state.counters["states/s"] = benchmark::Counter(static_cast<double>(states), benchmark::Counter::kIsRate);
  state.counters["states"] = benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
  state.counters["peak_states"] = static_cast<double>(peak);
}

BENCHMARK(one_instance)
    ->ArgNames({"k", "threads", "automorphisms"})
    ->Args({3, 1, 1})
    ->Args({3, 2, 1})
    ->Args({3, 1, 0})
    ->Args({3, 2, 0})
    ->Args({4, 1, 1})
    ->Args({4, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// Arguments: leaves, robots, reductions (0 robot symmetry, 1 + automorphisms,
// 2 + partial order). Every claim, under async.
void async_instance(benchmark::State& state) {
  const mrdfs::Graph star = graph_of("star:n=" + std::to_string(state.range(0)));
  mrdfs::Model model(star, static_cast<std::size_t>(state.range(1)), *mrdfs::parse_variant("async"));
  mrdfs::checker::SearchOptions options;
  options.reductions = mrdfs::checker::Reductions{true, state.range(2) >= 1, state.range(2) >= 2};
  options.automorphism_generators = mrdfs::generators::root_fixing_automorphisms(star);
  auto claims = mrdfs::properties::parse_claims("all");
  std::vector<const mrdfs::checker::Property*> properties = mrdfs::properties::properties_of(claims);
  std::uint64_t states = 0;
  for (auto _ : state) states += mrdfs::checker::search(model, properties, options).summary.states;
  state.counters["states/s"] = benchmark::Counter(static_cast<double>(states), benchmark::Counter::kIsRate);
  state.counters["states"] = benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
}

BENCHMARK(async_instance)
    ->ArgNames({"leaves", "k", "reductions"})
    ->Args({5, 3, 0})
    ->Args({5, 3, 1})
    ->Args({5, 3, 2})
    ->Args({8, 3, 1})
    ->Args({8, 3, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace
