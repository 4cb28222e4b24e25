// Each claim holds on an instance where it must and fails on a broken model
// (a rule variant, or a hand-broken final world where no variant breaks it).
#include <gtest/gtest.h>

#include "../checker/instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {
namespace {

using checker::Verdict;

Graph triangle() { return Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}); }
Graph cherry() { return test::tree_from_parents({0, 0}); }
// The spider with legs of 1, 2, 3 and 4 edges.
Graph spider() { return test::tree_from_parents({0, 0, 2, 0, 4, 5, 0, 7, 8, 9}); }

// Returns the search result of one claim on one instance.
checker::PropertyResult check(std::string_view id, const Graph& g, std::size_t k, Rules rules = {}) {
  const Claim* c = find_claim(id);
  EXPECT_NE(c, nullptr) << id;
  std::vector<const checker::Property*> props{&c->property()};
  checker::SearchResult r = checker::search(Model(g, k, rules), props);
  EXPECT_TRUE(r.complete);
  return r.properties[0];
}

Rules variant(const char* name) { return *parse_variant(name); }

// The final world of the first-policy run, for hand-broken worlds.
World final_world(const Model& model) {
  auto policy = make_policy("first");
  World w;
  RunSummary s = run_policy(model, *policy, 1000, w);
  EXPECT_TRUE(s.complete);
  return w;
}

TEST(Claims, RegistryListsEveryClaimOnce) {
  std::set<std::string_view> ids;
  for (const Claim& c : claims()) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_EQ(c.property().id(), c.id);
    EXPECT_FALSE(c.statement.empty());
  }
  for (const char* id : {"lemma1", "lemma2", "theorem1", "remark1", "lower-bound", "lemma4", "theorem2",
                         "theorem2-excess", "theorem3", "lemma3-subtree", "lemma3-statement", "lemma3-proof", "lemma5",
                         "theorem2-strict", "theorem2-abstract", "theorem3-competitive", "remark3", "nary-symmetry",
                         "alg1-equals-alg2", "compact-device"})
    EXPECT_TRUE(ids.count(id)) << id;
  EXPECT_THROW(parse_claims("lemma1,lemma9"), InputError);
  EXPECT_EQ(parse_claims("lemma1,lemma2,lemma1").size(), 2u);
  EXPECT_EQ(parse_claims("all").size(), claims().size());
}

TEST(Claims, Lemma1) {
  for (std::size_t k = 1; k <= 3; ++k) EXPECT_EQ(check("lemma1", triangle(), k).verdict, Verdict::holds);
  checker::PropertyResult broken = check("lemma1", triangle(), 1, variant("literal-bounce"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_EQ(broken.counterexample->time, 7u);
  // Round the triangle either way (the automorphism 1 <-> 2).
  EXPECT_TRUE(broken.counterexample->explanation.find("0->1") != std::string::npos ||
              broken.counterexample->explanation.find("0->2") != std::string::npos)
      << broken.counterexample->explanation;
}

TEST(Claims, Lemma2) {
  EXPECT_EQ(check("lemma2", cherry(), 2).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma2", triangle(), 3).verdict, Verdict::holds);
  // interleaved: back at the root at time 2, the robot processed first does not
  // yet see the other's return mark, enters the other's finished leaf and ends
  // at 4, while the other terminates at 2.
  checker::PropertyResult broken = check("lemma2", cherry(), 2, variant("interleaved"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("robot 0 at 4, robot 1 at 2"), std::string::npos)
      << broken.counterexample->explanation;
}

TEST(Claims, Theorem1AndRemark1) {
  for (const char* id : {"theorem1", "remark1"}) {
    EXPECT_EQ(check(id, triangle(), 1).verdict, Verdict::holds) << id;
    EXPECT_EQ(check(id, spider(), 3).verdict, Verdict::holds) << id;
    checker::PropertyResult broken = check(id, triangle(), 1, variant("literal-bounce"));
    ASSERT_EQ(broken.verdict, Verdict::fails) << id;
    EXPECT_EQ(broken.counterexample->time, 8u) << id;
  }
}

TEST(Claims, LowerBoundHoldsAndFailsOnAHandBrokenWorld) {
  EXPECT_EQ(check("lower-bound", spider(), 3).verdict, Verdict::holds);
  EXPECT_EQ(check("lower-bound", triangle(), 2).verdict, Verdict::holds);
  // No rule variant is faster than the bound: break a final world instead.
  Model model(test::path(3), 1);
  World w = final_world(model);
  const checker::Property& p = find_claim("lower-bound")->property();
  EXPECT_TRUE(p.at_end(model, w.data(), {}));
  model.layout().set_finish_time(w.data(), 0, 5);  // 5 < 2r = 6
  EXPECT_FALSE(p.at_end(model, w.data(), {}));
}

TEST(Claims, Lemma3Subtree) {
  EXPECT_EQ(check("lemma3-subtree", spider(), 4).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma3-subtree", spider(), 3, variant("no-preference")).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma3-subtree", triangle(), 2).verdict, Verdict::not_applicable);
  // No rule variant breaks it: a world where two robots used 1-2 but one used 0-1.
  Model model(test::path(2), 2);
  World w = final_world(model);
  const checker::Property& p = find_claim("lemma3-subtree")->property();
  EXPECT_TRUE(p.at_end(model, w.data(), {}));
  model.layout().entrance(w.data(), 1, 1) = kNotVisited;
  EXPECT_FALSE(p.at_end(model, w.data(), {}));
}

// Finding: the statement read literally fails under the canonical rules on
// the smallest branching tree, one robot at a root with two leaves: for
// i = j-1 = 0 it allows at most one outgoing edge taken by at least one robot.
TEST(Claims, Lemma3StatementFailsLiterallyOnTheCherry) {
  for (std::size_t k = 1; k <= 3; ++k) EXPECT_EQ(check("lemma3-statement", test::path(4), k).verdict, Verdict::holds);
  checker::PropertyResult r = check("lemma3-statement", cherry(), 1);
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.counterexample->time, 4u);
  EXPECT_NE(r.counterexample->explanation.find("for i = 0"), std::string::npos);
}

TEST(Claims, Lemma3Proof) {
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("lemma3-proof", spider(), k).verdict, Verdict::holds) << k;
  // no-preference: two robots at the cherry's root may both take both edges (2,2 > 2,1).
  checker::PropertyResult broken = check("lemma3-proof", cherry(), 2, variant("no-preference"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("2,2"), std::string::npos);
}

TEST(Claims, Lemma4) {
  for (std::size_t k = 1; k <= 3; ++k) EXPECT_EQ(check("lemma4", spider(), k).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma4", spider(), 3, variant("no-preference")).verdict, Verdict::holds);
  checker::PropertyResult broken = check("lemma4", cherry(), 2, variant("interleaved"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("k t_c = 2 * 4 = 8"), std::string::npos);
}

TEST(Claims, Theorem2) {
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("theorem2", spider(), k).verdict, Verdict::holds);
  // no-preference: both robots walk the star's four edges together, t_c = 8 > 4 + C(3,1) = 7.
  checker::PropertyResult broken = check("theorem2", test::tree_from_parents({0, 0, 0, 0}), 2, variant("no-preference"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_EQ(broken.counterexample->time, 8u);
}

TEST(Claims, Theorem2Excess) {
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("theorem2-excess", spider(), k).verdict, Verdict::holds);
  checker::PropertyResult broken = check("theorem2-excess", cherry(), 2, variant("no-preference"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("sum mu = 2 > C(k+r, k-1) - k = 1"), std::string::npos);
}

TEST(Claims, Theorem3) {
  EXPECT_EQ(check("theorem3", spider(), 2).verdict, Verdict::holds);
  EXPECT_EQ(check("theorem3", spider(), 3).verdict, Verdict::not_applicable);
  checker::PropertyResult broken = check("theorem3", cherry(), 2, variant("no-preference"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_EQ(broken.counterexample->time, 4u);
}

// The spider with legs 1..4 and four robots under no-preference: root-edge
// counts 4,3,2,1 would still meet the proof's bound j..j-d+1; what breaks it
// is a robot entering a fourth leg when the others share the rest: the
// shortest violations have counts 3,2,2,2 or 2,2,2,2 at the root (which one
// is reported depends on the search's order).
TEST(Claims, SpiderUnderNoPreference) {
  checker::PropertyResult r = check("lemma3-proof", spider(), 4, variant("no-preference"));
  ASSERT_EQ(r.verdict, Verdict::fails);
  const std::string& why = r.counterexample->explanation;
  EXPECT_TRUE(why.find("vertex 0 is visited by j = 4 robots and has d = 4 outgoing edges used by 3,2,2,2") !=
                  std::string::npos ||
              why.find("vertex 0 is visited by j = 4 robots and has d = 4 outgoing edges used by 2,2,2,2") !=
                  std::string::npos)
      << why;
  EXPECT_EQ(check("lemma3-proof", spider(), 4).verdict, Verdict::holds);
}

}  // namespace
}  // namespace mrdfs::properties

namespace mrdfs::properties {
namespace {

// Finding: Lemma 2 fails under the canonical rules. With two robots the
// smallest instance (nothing on <= 4 vertices or with <= 6 edges on 5
// vertices) is K4 on {0,1,2,3} with a pendant edge 0-4 at the root 0: in some
// execution one robot terminates at the root at time 10 while the other is
// still out and finishes at 12. The naive enumerator (perform_step only)
// agrees.
TEST(Claims, Lemma2FailsOnK4WithAPendantEdgeAtTheRoot) {
  Graph g = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {2, 3}});
  checker::PropertyResult r = check("lemma2", g, 2);
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.counterexample->time, 12u);
  EXPECT_NE(r.counterexample->explanation.find(" at 10"), std::string::npos) << r.counterexample->explanation;
  EXPECT_NE(r.counterexample->explanation.find(" at 12"), std::string::npos) << r.counterexample->explanation;
  EXPECT_EQ(check("theorem1", g, 2).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma2", g, 1).verdict, Verdict::holds);
}

}  // namespace
}  // namespace mrdfs::properties

namespace mrdfs::properties {
namespace {

// Finding: the smallest Lemma 2 counterexample overall (fewest vertices and
// edges; the triangle holds for k <= 8, the 4-cycle too): the diamond, K4
// without the edge 0-1, rooted at 0, with k = 4. Two robots cross edge 2-3
// in opposite directions in step 2, so 2-3 becomes an original entrance edge
// in both directions (the proof of Lemma 2 says this cannot happen); the two
// robots returning to the root at time 4 find nothing eligible and terminate,
// while the two others are still out and finish at 6.
TEST(Claims, Lemma2FailsOnTheDiamondWithFourRobots) {
  Graph diamond = Graph::from_edges(4, {{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  checker::PropertyResult r = check("lemma2", diamond, 4);
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.counterexample->time, 6u);
  EXPECT_NE(r.counterexample->explanation.find(" at 4"), std::string::npos) << r.counterexample->explanation;
  for (std::size_t k = 1; k <= 3; ++k) EXPECT_EQ(check("lemma2", diamond, k).verdict, Verdict::holds) << k;
  Graph cycle = Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  for (std::size_t k = 1; k <= 8; ++k) {
    EXPECT_EQ(check("lemma2", triangle(), k).verdict, Verdict::holds) << k;
    EXPECT_EQ(check("lemma2", cycle, k).verdict, Verdict::holds) << k;
  }
}

}  // namespace
}  // namespace mrdfs::properties

#include "execution_equivalence.hpp"
#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {
namespace {

Rules mutated(Mutation m) {
  Rules r;
  r.mutation = m;
  return r;
}

Graph star(std::size_t leaves) { return test::tree_from_parents(std::vector<Vertex>(leaves, 0)); }

TEST(Claims, Lemma5) {
  EXPECT_EQ(check("lemma5", spider(), 4).verdict, Verdict::holds);
  EXPECT_EQ(check("lemma5", triangle(), 2).verdict, Verdict::not_applicable);
  // The recursion with its base case off by one: f(k,1) = C(k,2) + 1.
  auto broken_recursion = [](std::uint64_t k, std::uint64_t r) -> std::optional<std::uint64_t> {
    return *lemma5_recursion(k, r) + (r == 1 ? 1 : 0);
  };
  std::unique_ptr<checker::Property> broken = make_lemma5_property(broken_recursion);
  std::vector<const checker::Property*> props{broken.get()};
  checker::SearchResult r = checker::search(Model(cherry(), 2), props);
  ASSERT_EQ(r.properties[0].verdict, Verdict::fails);
  EXPECT_NE(r.properties[0].counterexample->explanation.find("f(1, 1) = 1 by the recursion, but C(k+r, k-1) - k = 0"),
            std::string::npos)
      << r.properties[0].counterexample->explanation;
}

TEST(Claims, Theorem2StrictAndAbstract) {
  // The spider: e = 10, r = 4. Strict bound at k = 2: 10 + (4+2)^1 * 2/2 = 16.
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("theorem2-strict", spider(), k).verdict, Verdict::holds) << k;
  for (std::size_t k = 1; k <= 3; ++k)
    EXPECT_EQ(check("theorem2-abstract", spider(), k).verdict, Verdict::holds) << k;
  EXPECT_EQ(check("theorem2-abstract", spider(), 4).verdict, Verdict::not_applicable);  // r = k
  // most-used: both robots take the same edges, t_c = 2e = 20 >= 16, and
  // > 2e/k + 2 r^(k-1) = 10 + 8 = 18.
  checker::PropertyResult strict = check("theorem2-strict", spider(), 2, mutated(Mutation::most_used));
  ASSERT_EQ(strict.verdict, Verdict::fails);
  EXPECT_EQ(strict.counterexample->time, 20u);
  EXPECT_NE(strict.counterexample->explanation.find("32/2"), std::string::npos) << strict.counterexample->explanation;
  checker::PropertyResult abstract = check("theorem2-abstract", spider(), 2, mutated(Mutation::most_used));
  ASSERT_EQ(abstract.verdict, Verdict::fails);
  EXPECT_NE(abstract.counterexample->explanation.find("36/2"), std::string::npos)
      << abstract.counterexample->explanation;
}

TEST(Claims, Theorem3Competitive) {
  // OPT_2 of the spider: legs {4,1} and {3,2}, 5 edges each, 10 steps; 3/2 OPT = 15.
  EXPECT_EQ(check("theorem3-competitive", spider(), 2).verdict, Verdict::holds);
  EXPECT_EQ(check("theorem3-competitive", spider(), 3).verdict, Verdict::not_applicable);
  checker::PropertyResult broken = check("theorem3-competitive", spider(), 2, mutated(Mutation::most_used));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_EQ(broken.counterexample->time, 20u);
  EXPECT_NE(broken.counterexample->explanation.find("3/2 * 10 = 15"), std::string::npos)
      << broken.counterexample->explanation;
}

TEST(Claims, Remark3) {
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("remark3", spider(), k).verdict, Verdict::holds) << k;
  // terminate-anywhere: a robot with nothing eligible stops where it stands,
  // so the star is "explored" when its last robot stops at a leaf, before
  // it could have walked back: t_c = 3 < OPT_2 = 4 on the star with 3 leaves.
  checker::PropertyResult broken = check("remark3", star(3), 2, mutated(Mutation::terminate_anywhere));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("before the offline optimum OPT_2 = 4"), std::string::npos)
      << broken.counterexample->explanation;
}

TEST(Claims, NarySymmetry) {
  Graph binary = test::tree_from_parents({0, 0, 1, 1, 2, 2});  // full binary tree of radius 2
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check("nary-symmetry", binary, k).verdict, Verdict::holds) << k;
  EXPECT_EQ(check("nary-symmetry", spider(), 2).verdict, Verdict::not_applicable);
  EXPECT_EQ(check("nary-symmetry", test::tree_from_parents({0, 0, 1}), 2).verdict, Verdict::not_applicable);
  // no-preference on the star: the two robots may share a leaf or not.
  checker::PropertyResult broken = check("nary-symmetry", star(2), 2, variant("no-preference"));
  ASSERT_EQ(broken.verdict, Verdict::fails);
  EXPECT_NE(broken.counterexample->explanation.find("the least t_c is 2, the largest 4"), std::string::npos)
      << broken.counterexample->explanation;
  EXPECT_EQ(broken.counterexample->time, 4u);
}

TEST(Claims, ExecutionEquivalences) {
  Graph diamond = Graph::from_edges(4, {{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  for (std::size_t k = 1; k <= 3; ++k) {
    EXPECT_EQ(check("alg1-equals-alg2", spider(), k).verdict, Verdict::holds) << k;
    Rules tree_rules;
    tree_rules.algorithm = Algorithm::tree;
    EXPECT_EQ(check("alg1-equals-alg2", spider(), k, tree_rules).verdict, Verdict::holds) << k;
    EXPECT_EQ(check("alg1-equals-alg2", spider(), k, variant("interleaved")).verdict, Verdict::holds) << k;
    EXPECT_EQ(check("compact-device", diamond, k).verdict, Verdict::holds) << k;
    EXPECT_EQ(check("compact-device", diamond, k, variant("compact-device")).verdict, Verdict::holds) << k;
    EXPECT_EQ(check("compact-device", spider(), k, variant("literal-bounce")).verdict, Verdict::holds) << k;
  }
  EXPECT_EQ(check("alg1-equals-alg2", diamond, 2).verdict, Verdict::not_applicable);

  // A counterpart that is not equivalent: the same rules without the
  // least-used preference. At the star's root the canonical rules send the two
  // robots to different leaves (2 joint moves), no-preference allows 4.
  const ExecutionEquivalence broken("broken", [](const Model& m) -> std::optional<Rules> {
    Rules other = m.rules();
    other.no_preference = true;
    return other;
  });
  std::vector<const checker::Property*> props{&broken};
  checker::SearchResult r = checker::search(Model(star(2), 2), props);
  ASSERT_EQ(r.properties[0].verdict, Verdict::fails);
  EXPECT_EQ(r.properties[0].counterexample->joint_moves.size(), 1u);  // the first step already differs
  EXPECT_NE(r.properties[0].counterexample->explanation.find("allows 2 joint moves, Algorithm 1 no-preference allows 4"),
            std::string::npos)
      << r.properties[0].counterexample->explanation;
}

}  // namespace
}  // namespace mrdfs::properties

namespace mrdfs::properties {
namespace {

// Finding: Section V's symmetry argument ("due to the symmetry of the tree,
// the algorithm will make the robots explore the tree in the same way all the
// time") fails on the full binary tree of radius 4 (30 edges) with k = 3:
// some tie-break orders finish at 24, others at 26. With three robots the
// root's two subtrees get one and two robots; which robot a returning robot
// meets where depends on the announcement order. Smaller full N-ary trees
// (N = 2, r <= 3; N = 3, r = 2; N = 4, r = 2) hold for k = 2..7.
TEST(Claims, NarySymmetryFailsOnTheBinaryTreeOfRadiusFour) {
  std::vector<Vertex> parents;
  for (Vertex v = 1; v <= 30; ++v) parents.push_back((v - 1) / 2);
  Graph binary = test::tree_from_parents(parents);
  ASSERT_EQ(binary.radius(), 4u);
  checker::PropertyResult r = check("nary-symmetry", binary, 3);
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.counterexample->explanation.find("the least t_c is 24, the largest 26"), std::string::npos)
      << r.counterexample->explanation;
  EXPECT_EQ(r.counterexample->time, 26u);
  EXPECT_EQ(check("nary-symmetry", binary, 2).verdict, Verdict::holds);
}

}  // namespace
}  // namespace mrdfs::properties
