// Issue 12, "Done when": every new claim, and every claim evaluated under a
// reading beyond the synchronous model, holds on a named instance under the
// canonical rules of its reading and fails there under a seeded fault
// (Rules::mutation, docs/design.md "Seeded faults"). Each row names the
// instance, the reading, the claim and the fault, and the words the
// counterexample (or the lasso) must contain.
#include <gtest/gtest.h>

#include "../checker/instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {
namespace {

using checker::Verdict;

Graph triangle() { return Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}); }
Graph cherry() { return test::tree_from_parents({0, 0}); }

// Returns the verdict of one claim and its counterexample's explanation ("" if none).
std::pair<Verdict, std::string> check(std::string_view id, const Graph& g, std::size_t k, Rules rules) {
  const Claim* c = find_claim(id);
  EXPECT_NE(c, nullptr) << id;
  std::vector<const checker::Property*> props{&c->property()};
  checker::SearchResult r = checker::search(Model(g, k, rules), props);
  EXPECT_TRUE(r.complete) << id << " " << rules.variant_name();
  const checker::PropertyResult& p = r.properties[0];
  return {p.verdict, p.counterexample ? p.counterexample->explanation : std::string()};
}

Mutation mutation_named(std::string_view name) {
  for (const MutationInfo& m : mutations())
    if (m.name == name) return m.mutation;
  ADD_FAILURE() << "no mutation " << name;
  return Mutation::none;
}

struct Row {
  const char* claim;
  const char* reading;
  const char* instance;  // for the messages
  Graph graph;
  std::size_t robots;
  const char* mutation;
  const char* says;  // a fragment of the mutant's counterexample ("" for lassos without words to pin)
};

TEST(MutantsOfTheNewReadings, EachClaimHoldsCanonicallyAndFailsUnderItsFault) {
  const Row rows[] = {
      // A robot at the root that never terminates walks port 0 for ever: a lasso.
      {"termination", "async", "path of 2 edges", test::path(2), 1, "never-terminate", "never terminates"},
      {"success", "async", "path of 2 edges", test::path(2), 1, "terminate-anywhere", "terminated away from the root"},
      // Robot 0 crashes setting out for leaf 1; the fault leaves the edge
      // finished, so robot 1 never goes there.
      {"crash-tolerance", "crash:1", "cherry", cherry(), 2, "crash-marks-finished", "is never visited"},
      {"crash-tolerance", "async+crash:1", "cherry", cherry(), 2, "crash-marks-finished", "is never visited"},
      // With erasures that clear nothing, no run loops: the prediction has no witness.
      {"erasure-nontermination", "async+erase-finished:inf", "single edge", test::path(1), 1, "erasure-ignored", ""},
      {"erasure-nontermination", "erase-finished:inf", "cherry", cherry(), 1, "erasure-ignored", ""},
      // One robot round the triangle bounces at the root; an async robot that
      // chooses after its bounce is no longer the synchronous one.
      {"sync-in-async", "canonical", "triangle", triangle(), 1, "bounce-chooses", "is no async run"},
      {"remark1-work", "async", "triangle", triangle(), 1, "bounce-not-finished", "more than 2e = 6"},
      {"lemma1", "async", "triangle", triangle(), 1, "bounce-not-finished", "a second time"},
      // Two robots that prefer the most-used edge walk both leaves together.
      {"theorem3-work", "async", "cherry", cherry(), 2, "most-used", "sum mu(e_i) = 2 edges are used by both robots"},
      {"lemma3-proof", "async", "cherry", cherry(), 2, "most-used", "2,2"},
      {"theorem2-excess", "async", "cherry", cherry(), 2, "most-used", "sum mu = 2 > C(k+r, k-1) - k = 1"},
      // Both robots reach the leaf of the path; retreating from vertex 1 after
      // their return there, both forget it: the leaf's edge is used by two
      // robots, the edge into vertex 1 by none.
      {"lemma3-subtree", "async", "path of 2 edges", test::path(2), 2, "retreat-forgets",
       "edge 1-2 is used by 2 robots but edge into 1 by only 0"},
      // Issue 25. Two robots that prefer the most-used edge do not distribute
      // over the root's two leaves.
      {"remark2", "canonical", "cherry", cherry(), 2, "most-used", "have taken its two outgoing edges 2 and 0 times"},
      // Section V's linear bounds (e + r for k = 2): both robots walk both leaves.
      {"linear-bound-slack", "canonical", "cherry", cherry(), 2, "most-used", "t_c = 4 > the least-slack linear bound"},
      {"linear-bound-lex", "canonical", "cherry", cherry(), 2, "most-used",
       "t_c = 4 > the lexicographically least linear bound"},
      // The scaled time claims under durations:D: a traversal of D + 1 time
      // units (durations-overrun) exceeds D times the bound where it is tight
      // (a path), and under durations:1, where the scaled claim is the
      // literal one, it desynchronises robots that the clock kept together.
      {"theorem1-scaled", "durations:2", "single edge", test::path(1), 1, "durations-overrun", "> 2 * 2e = 4"},
      {"remark1-scaled", "durations:2", "single edge", test::path(1), 1, "durations-overrun",
       "worse than single-robot DFS, 2 * 2e = 4"},
      {"theorem2-scaled", "durations:2", "single edge", test::path(1), 1, "durations-overrun",
       "> 2 * Theorem 2's bound"},
      {"theorem2-strict-scaled", "durations:2", "path of 3 edges", test::path(3), 1, "durations-overrun",
       "t_c = 16 >= 2 * 2e/k"},
      {"theorem2-abstract-scaled", "durations:2", "path of 3 edges", test::path(3), 1, "durations-overrun",
       "t_c = 17 > 2 * 2e/k + 2r^(k-1)"},
      {"theorem3-scaled", "durations:2", "single edge", test::path(1), 2, "durations-overrun", "t_c = 5 > 2 * e + r"},
      {"theorem3-competitive-scaled", "durations:1", "single edge", test::path(1), 2, "durations-overrun",
       "the largest t_c = 4 > 1 * 3/2 OPT_2"},
      {"lemma2-scaled", "durations:1", "cherry", cherry(), 2, "durations-overrun", "not less than D = 1"},
      {"lemma4-scaled", "durations:1", "single edge", test::path(1), 1, "durations-overrun",
       "> 1 * (2e + 2 sum mu)"},
      {"nary-symmetry-scaled", "durations:1", "cherry", cherry(), 2, "durations-overrun", "differ by D = 1 or more"},
      {"linear-bound-slack-scaled", "durations:1", "cherry", cherry(), 2, "durations-overrun",
       "> 1 * the least-slack linear bound"},
      {"linear-bound-lex-scaled", "durations:1", "cherry", cherry(), 2, "durations-overrun",
       "> 1 * the lexicographically least linear bound"},
      // The lower bounds: a robot that terminates at the leaf is back "home" too early.
      {"lower-bound-scaled", "durations:1", "path of 2 edges", test::path(2), 1, "terminate-anywhere",
       "t_c = 2 < 1 * lower bound = 4/1"},
      {"remark3-scaled", "durations:1", "path of 2 edges", test::path(2), 1, "terminate-anywhere",
       "before 1 * the offline optimum OPT_1 = 4"},
  };
  for (const Row& row : rows) {
    const std::string at = std::string(row.claim) + " under " + row.reading + " on the " + row.instance +
                           ", k = " + std::to_string(row.robots) + ", mutant " + row.mutation;
    Rules canonical = *parse_variant(row.reading);
    EXPECT_EQ(check(row.claim, row.graph, row.robots, canonical).first, Verdict::holds) << at;
    Rules mutant = canonical;
    mutant.mutation = mutation_named(row.mutation);
    auto [verdict, explanation] = check(row.claim, row.graph, row.robots, mutant);
    EXPECT_EQ(verdict, Verdict::fails) << at;
    EXPECT_NE(explanation.find(row.says), std::string::npos) << at << ": " << explanation;
  }
}

}  // namespace
}  // namespace mrdfs::properties
