// One instance split between ranks (issue 13.4): each layer's states hashed
// to owner ranks and exchanged once per layer (exchange.hpp). The ranks are
// threads here (thread_exchange.hpp); tests/cli/mpi_test.py runs the same
// under mpirun. Every rank's result must be the single process's, field for
// field: states, counts, times, verdicts, counterexamples move for move, the
// largest execution, and where a limit stops the search.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <mutex>

#include "describe.hpp"
#include "instances.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/automorphisms.hpp"
#include "mrdfs/properties/registry.hpp"
#include "thread_exchange.hpp"

namespace mrdfs::checker {
namespace {

using test::AllClaims;
using test::describe;

// Searches `model` on `ranks` ranks of `threads` threads each; expects every
// rank's result to equal `reference`.
void expect_distributed_equal(const Model& model, const SearchOptions& options, std::size_t ranks,
                              std::size_t threads, const std::string& reference, const AllClaims& s,
                              const std::string& what) {
  test::ThreadRanks group(ranks);
  std::mutex lock;
  std::vector<std::string> results(ranks);
  group.run([&](Exchange& exchange) {
    SearchOptions o = options;
    o.exchange = &exchange;
    o.threads = threads;
    const std::string d = describe(search(model, s.props, o), s);
    std::lock_guard<std::mutex> guard(lock);
    results[exchange.rank()] = d;
  });
  for (std::size_t r = 0; r < ranks; ++r)
    EXPECT_EQ(results[r], reference) << what << ", rank " << r << " of " << ranks << ", " << threads << " threads";
}

TEST(Distributed, EverySmallInstanceAsOneProcess) {
  AllClaims s;
  std::vector<std::pair<std::string, Graph>> graphs;
  for (std::size_t e = 1; e <= 5; ++e)
    for (Graph& g : test::rooted_trees(e)) graphs.emplace_back("tree e=" + std::to_string(e), g);
  for (std::size_t n = 2; n <= 4; ++n)
    for (Graph& g : test::all_connected_graphs(n)) graphs.emplace_back("graph n=" + std::to_string(n), g);
  std::size_t failures = 0, searches = 0;
  for (const char* variant : {"canonical", "crash:1", "erase-finished:1", "async", "async+crash:1"})
    for (const auto& [name, g] : graphs)
      for (std::size_t k = 1; k <= 3; ++k) {
        const Rules rules = *parse_variant(variant);
        if (rules.crash >= k) continue;
        if (rules.async && k == 3 && g.edge_count() > 3) continue;  // the unit's time
        Model model(g, k, rules);
        SearchOptions o;
        o.automorphism_generators = generators::root_fixing_automorphisms(g);
        o.record_largest = true;
        const SearchResult single = search(model, s.props, o);
        const std::string reference = describe(single, s);
        for (const PropertyResult& p : single.properties) failures += p.verdict == Verdict::fails;
        ++searches;
        const std::string what = fmt::format("{} {} k={} {}", variant, name, k, g.edge_count());
        expect_distributed_equal(model, o, 2, 1, reference, s, what);
        expect_distributed_equal(model, o, 3, 1, reference, s, what);
      }
  // Counterexamples were read back across ranks.
  EXPECT_GT(failures, 20u);
  EXPECT_GT(searches, 100u);
}

// Layers large enough to be expanded by every thread of every rank, a
// counterexample read back through several ranks, and a search stopped by
// max-states at the same point.
TEST(Distributed, LargeLayersThreadsAndLimits) {
  AllClaims s;
  const Graph k4_pendant = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}});
  std::vector<Edge> leaves;
  for (Vertex v = 1; v <= 8; ++v) leaves.push_back({0, v});
  const Graph star = Graph::from_edges(9, leaves);
  std::vector<Edge> five;
  for (Vertex v = 1; v <= 5; ++v) five.push_back({0, v});
  const Graph small_star = Graph::from_edges(6, five);
  struct Case {
    Graph graph;
    std::size_t robots;
    const char* reading;
  };
  for (const auto& [g, k, name] : {Case{k4_pendant, 2, "canonical"}, Case{star, 3, "canonical"},
                                   Case{small_star, 3, "async"}, Case{k4_pendant, 2, "async+crash:1"}}) {
    Model model(g, k, *parse_variant(name));
    SearchOptions o;
    o.reductions = Reductions{true, false, false};  // larger layers
    o.record_largest = true;
    const SearchResult single = search(model, s.props, o);
    ASSERT_TRUE(single.complete);
    if (g.vertex_count() == 9 || model.rules().async) {
      EXPECT_GT(single.peak_states, 2 * 2048u) << name;  // a layer above 2048 states: expanded by every thread
    }
    const std::string reference = describe(single, s);
    expect_distributed_equal(model, o, 2, 2, reference, s, std::string(name) + " threads");
    expect_distributed_equal(model, o, 3, 1, reference, s, std::string(name) + " three ranks");

    SearchOptions limited = o;
    limited.limits.max_states = single.summary.states / 2;
    const SearchResult cut = search(model, s.props, limited);
    ASSERT_FALSE(cut.complete);
    EXPECT_EQ(cut.stopped_by, "max-states");
    expect_distributed_equal(model, limited, 2, 1, describe(cut, s), s, std::string(name) + " max-states");
  }
}

}  // namespace
}  // namespace mrdfs::checker
