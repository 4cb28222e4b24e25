// Each reduction against the search without it, over whole sweeps (issues
// 12.2 and 13.2): identical verdicts always; identical execution counts and
// min/max times where the reduction preserves them (robot symmetry,
// automorphisms), and "not counted" where it does not (partial-order
// reduction). The result of one instance does not depend on the threads that
// expand its layers (issue 13.3). Automorphisms pay on stars and N-ary trees.
#include <gtest/gtest.h>

#include <map>

#include "instances.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/generators/automorphisms.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::checker {
namespace {

struct AllClaims {
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const Property*> props = properties::properties_of(claims);
  std::vector<ClaimLabel> labels = properties::labels_of(claims);
};

// Rooted trees with up to `edges` edges and connected graphs with up to
// `vertices` vertices, with nauty's root-fixing automorphisms.
std::vector<SweepInstance> instances(std::size_t edges, std::size_t vertices) {
  std::vector<SweepInstance> out;
  for (std::size_t e = 1; e <= edges; ++e) {
    std::size_t index = 0;
    for (Graph& g : test::rooted_trees(e)) {
      SweepInstance s{"trees", e, "trees:e=" + std::to_string(e) + "#" + std::to_string(index++), g, {}};
      s.automorphisms = generators::root_fixing_automorphisms(s.graph);
      out.push_back(std::move(s));
    }
  }
  for (std::size_t n = 2; n <= vertices; ++n) {
    std::size_t index = 0;
    for (Graph& g : test::all_connected_graphs(n)) {
      SweepInstance s{"graphs", n, "graphs:n=" + std::to_string(n) + "#" + std::to_string(index++), g, {}};
      s.automorphisms = generators::root_fixing_automorphisms(s.graph);
      out.push_back(std::move(s));
    }
  }
  return out;
}

InstanceFeed feed_of(const std::vector<SweepInstance>& all) {
  auto next = std::make_shared<std::size_t>(0);
  return [&all, next](SweepInstance& out) {
    if (*next == all.size()) return false;
    out = all[(*next)++];
    return true;
  };
}

// The row fields a reduction must not change (states excepted), and the
// executions when `counts`. A smallest counterexample keeps its instance,
// robots and time; which of the equally short executions it shows may
// differ (a reduction reads back a path through other representatives, e.g.
// a mirror image).
nlohmann::json comparable(const SweepReport& r, const AllClaims& s, bool counts) {
  nlohmann::json j = report_json(r, s.labels, {"test"});
  nlohmann::json out = nlohmann::json::array();
  for (nlohmann::json row : j["rows"]) {
    row.erase("states");
    row.erase("seconds");
    if (!counts) row.erase("executions");
    out.push_back(row);
  }
  nlohmann::json claims = nlohmann::json::array();
  for (nlohmann::json c : j["claims"]) {
    if (!counts) c.erase("executions");
    if (c["smallest_counterexample"].is_object())
      for (const char* field : {"joint_moves", "explanation", "events", "erasures", "loop_start"})
        c["smallest_counterexample"].erase(field);
    claims.push_back(c);
  }
  return {{"rows", out}, {"claims", claims}};
}

void compare_sweeps(const std::vector<SweepInstance>& all, const std::vector<std::size_t>& robots,
                    const std::vector<Rules>& variants, bool partial_order_matters) {
  AllClaims s;
  SweepOptions base;
  base.robots = robots;
  base.variants = variants;
  base.jobs = 2;
  base.reductions = Reductions{false, false, false};
  SweepReport plain = sweep(feed_of(all), s.props, base);
  ASSERT_TRUE(plain.complete);
  const nlohmann::json reference = comparable(plain, s, true);
  std::uint64_t states = plain.states;
  for (Reductions red : {Reductions{true, false, false}, Reductions{true, true, false}, Reductions{false, true, false},
                         Reductions{true, true, true}}) {
    SweepOptions o = base;
    o.reductions = red;
    SweepReport r = sweep(feed_of(all), s.props, o);
    ASSERT_TRUE(r.complete) << red.names();
    EXPECT_LE(r.states, plain.states) << red.names();
    if (red.partial_order && partial_order_matters) {
      // Verdicts, times and violations as without it; counts are not counted.
      EXPECT_EQ(comparable(r, s, false), comparable(plain, s, false)) << red.names();
      EXPECT_EQ(r.executions.kind(), Count::Kind::uncounted) << red.names();
    } else {
      EXPECT_EQ(comparable(r, s, true), reference) << red.names();
      EXPECT_EQ(to_string(r.executions), to_string(plain.executions)) << red.names();
    }
    states = std::min(states, r.states);
  }
  EXPECT_LT(states, plain.states);
}

TEST(Reductions, WholeSweepsOfTheSynchronousReadings) {
  std::vector<Rules> variants;
  for (const char* name : {"canonical", "interleaved", "literal-bounce", "crash:1", "erase-finished:1"})
    variants.push_back(*parse_variant(name));
  compare_sweeps(instances(5, 4), {1, 2, 3}, variants, false);
}

TEST(Reductions, WholeSweepsOfTheAsyncReadings) {
  std::vector<Rules> variants;
  for (const char* name : {"async", "async+crash:1", "async+erase-finished:1"})
    variants.push_back(*parse_variant(name));
  compare_sweeps(instances(3, 3), {1, 2}, variants, true);
}

// One instance, its layers expanded by one thread or by two: the same states,
// counts, verdicts and counterexamples, move for move.
TEST(Reductions, ThreadsDoNotChangeAnything) {
  AllClaims s;
  // Lemma 2's smallest counterexample on graphs (K4 plus a pendant edge, k = 2)
  // and a large tree.
  const Graph k4_pendant = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}});
  const Graph spider = Graph::from_edges(9, {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}, {6, 7}, {0, 8}});
  for (const auto& [g, k] : {std::pair{k4_pendant, std::size_t{2}}, std::pair{spider, std::size_t{3}}}) {
    Model model(g, k);
    SearchOptions one;
    one.automorphism_generators = generators::root_fixing_automorphisms(g);
    SearchOptions two = one;
    two.threads = 2;
    SearchResult a = search(model, s.props, one);
    SearchResult b = search(model, s.props, two);
    ASSERT_TRUE(a.complete && b.complete);
    EXPECT_EQ(a.summary.states, b.summary.states);
    EXPECT_EQ(to_string(a.summary.executions), to_string(b.summary.executions));
    EXPECT_EQ(a.summary.min_exploration_time, b.summary.min_exploration_time);
    EXPECT_EQ(a.summary.max_exploration_time, b.summary.max_exploration_time);
    bool some_failure = false;
    for (std::size_t p = 0; p < s.props.size(); ++p) {
      EXPECT_EQ(a.properties[p].verdict, b.properties[p].verdict) << s.claims[p]->id;
      if (a.properties[p].counterexample && b.properties[p].counterexample) {
        some_failure = true;
        EXPECT_EQ(a.properties[p].counterexample->joint_moves, b.properties[p].counterexample->joint_moves)
            << s.claims[p]->id;
        EXPECT_EQ(a.properties[p].counterexample->explanation, b.properties[p].counterexample->explanation)
            << s.claims[p]->id;
      }
    }
    if (g.edge_count() == 7) {
      EXPECT_TRUE(some_failure);  // Lemma 2 fails there
    }
  }
}

// Stars and full N-ary trees, where the automorphism group is large: far
// fewer states, the same counts and verdicts.
TEST(Reductions, AutomorphismsPayOnStarsAndNaryTrees) {
  AllClaims s;
  std::vector<Edge> star;
  for (Vertex v = 1; v <= 6; ++v) star.push_back({0, v});
  std::vector<Edge> nary;  // N = 3, depth 2: 13 vertices
  for (Vertex c = 1; c <= 3; ++c) {
    nary.push_back({0, c});
    for (Vertex d = 0; d < 3; ++d) nary.push_back({c, static_cast<Vertex>(4 + 3 * (c - 1) + d)});
  }
  for (const Graph& g : {Graph::from_edges(7, star), Graph::from_edges(13, nary)}) {
    Model model(g, 3);
    SearchOptions without;
    without.reductions = Reductions{true, false, false};
    SearchOptions with;
    with.automorphism_generators = generators::root_fixing_automorphisms(g);
    with.reductions = Reductions{true, true, false};
    SearchResult a = search(model, s.props, without);
    SearchResult b = search(model, s.props, with);
    ASSERT_TRUE(a.complete && b.complete);
    EXPECT_EQ(to_string(a.summary.executions), to_string(b.summary.executions));
    EXPECT_EQ(a.summary.max_exploration_time, b.summary.max_exploration_time);
    for (std::size_t p = 0; p < s.props.size(); ++p)
      EXPECT_EQ(a.properties[p].verdict, b.properties[p].verdict) << s.claims[p]->id;
    EXPECT_LT(b.summary.states * 5, a.summary.states) << g.vertex_count() << " vertices";
  }
}

}  // namespace
}  // namespace mrdfs::checker
