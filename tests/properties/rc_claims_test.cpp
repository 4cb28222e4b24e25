// Property tests of every claim of the catalogue at sizes beyond exhaustive
// reach: random rooted trees (up to 300 edges) and random connected graphs
// (up to 40 vertices), k up to 20, one random execution per case, every claim
// evaluated on it with checker::check_execution's incremental form (per step,
// at the end, and over the one-execution summary).
//
// The tie-breaks are a RapidCheck-generated std::vector<std::uint32_t>
// consumed by ChoicePolicy, one entry per decision (each step of a
// Fisher-Yates shuffle of the robots announcing at a vertex, and each choice
// among two or more least-used eligible edges), cyclically; an empty vector
// means robots announce in id order and take the lowest port. So a failing
// case shrinks to a minimal instance, the fewest robots and the shortest,
// smallest choice sequence.
//
// The claims come from properties::claims(), one test per claim (claims
// added to the registry are picked up without editing this file). A claim
// that does not apply to an instance for any k <= 20 leaves the case vacuous.
//
// Tiers (tests/properties/CMakeLists.txt): ctest label `property` runs each
// test with RC_PARAMS="max_success=100 max_size=100", label `slow` runs the
// binary with RC_PARAMS="max_success=5000 max_size=300". The size bounds the
// tree's edges (and, clamped at 40, the graph's vertices). RapidCheck prints
// the seed it used ("Using configuration: seed=..."); to reproduce a failure
// run this binary with RC_PARAMS="seed=<seed> max_success=... max_size=..."
// (the tier's values) and --gtest_filter=<test>, or with the
// RC_PARAMS="reproduce=..." string RapidCheck prints for a failure
// (docs/sampling.md).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "mrdfs/checker/execution.hpp"
#include "mrdfs/checker/sample.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/rapidcheck.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {

// Shows a claim by its id in test names and messages (found by GoogleTest by ADL).
void PrintTo(const Claim* claim, std::ostream* os) { *os << claim->id; }

namespace {

using checker::Verdict;

constexpr std::size_t kMaxRobots = 20;
constexpr int kMaxTreeEdges = 300;
constexpr int kMaxGraphVertices = 40;

// Resolves every choice of a step from a list of numbers (see the file comment).
class ChoicePolicy final : public Policy {
 public:
  explicit ChoicePolicy(const std::vector<std::uint32_t>& choices) : choices_(choices) {}
  std::string name() const override { return "choices"; }
  void order(const Model&, const std::uint8_t*, Vertex, std::span<RobotId> robots) override {
    for (std::size_t i = 0; i + 1 < robots.size(); ++i)
      std::swap(robots[i], robots[i + draw() % (robots.size() - i)]);
  }
  Port pick(const Model&, const std::uint8_t*, RobotId, std::span<const Port> allowed) override {
    return allowed.size() == 1 ? allowed[0] : allowed[draw() % allowed.size()];
  }

 private:
  std::uint32_t draw() { return choices_.empty() ? 0 : choices_[next_++ % choices_.size()]; }
  const std::vector<std::uint32_t>& choices_;
  std::size_t next_ = 0;
};

// One execution, as the checker sees it.
struct Run {
  std::vector<World> worlds;                  // after each step
  std::vector<std::vector<Port>> joint_moves;  // announced in each step
  bool complete = false;
};

// Runs the model under the choices from genesis, for at most 8e + 64 steps.
Run run_with_choices(const Model& model, const std::vector<std::uint32_t>& choices) {
  ChoicePolicy policy(choices);
  const WorldLayout& L = model.layout();
  Run run;
  World world = model.genesis();
  StepRecord record;
  const std::size_t limit = 8 * model.graph().edge_count() + 64;
  while (!model.is_final(world.data()) && run.worlds.size() < limit) {
    policy_step(model, world.data(), policy, record);
    std::vector<Port> move(model.robots());
    for (std::size_t i = 0; i < model.robots(); ++i)
      move[i] = L.status(world.data(), i) == RobotStatus::active ? L.next_port(world.data(), i) : kNoPort;
    run.joint_moves.push_back(std::move(move));
    run.worlds.push_back(world);
  }
  run.complete = model.is_final(world.data());
  return run;
}

// Evaluates one claim on one run with checker::check_execution.
checker::ExecutionVerdict verdict_on(const Claim& claim, const Model& model, const Run& run) {
  const checker::Property* property = &claim.property();
  const World genesis = model.genesis();
  return checker::check_execution(model, std::span<const checker::Property* const>(&property, 1), genesis.data(),
                                  run.worlds, run.joint_moves, run.complete)
      .front();
}

// The claims refuted on purpose (docs/findings.md), by scope of the
// instances: they are skipped in the generic tests below, and the tests
// KnownRefutation.* assert that the refutation is still found.
bool known_refuted(std::string_view id, bool graphs) {
  // remark2 fails from 4 edges on (trees:e=4,index=5), linear-bound-lex from 13
  // edges on and on sampled random trees of 40 (docs/claims.md).
  return id == "lemma3-statement" || id == "remark2" || id == "linear-bound-lex" || (graphs && id == "lemma2");
}

// How far a claim is tested: the most robots, tree edges and graph vertices.
struct Reach {
  std::size_t robots = kMaxRobots;
  int tree_edges = kMaxTreeEdges;
  int graph_vertices = kMaxGraphVertices;
};

// Returns how far the claim is tested. A few claims cost more than a run on
// large instances: the execution-equivalence claims count the successors of
// every step under two rule sets (a product over vertices of the robots'
// assignments to edges, exponential in the robots meeting at a vertex), and
// the competitive claims compute the exact offline optimum (exponential in
// the leaves, model/optimum.hpp). They are tested on smaller instances.
Reach reach_of(std::string_view id) {
  if (id == "alg1-equals-alg2" || id == "compact-device") return Reach{4, 40, 12};
  if (id == "remark3" || id == "theorem3-competitive") return Reach{kMaxRobots, 30, kMaxGraphVertices};
  return Reach{};
}

// Checks that `claim` holds on one random run of `g` with a random k among
// those the claim applies to (up to `most_robots`) and random tie-breaks.
void check_claim_on_one_run(const Claim& claim, const Graph& g, std::size_t most_robots) {
  std::vector<std::size_t> robots;
  for (std::size_t k = 1; k <= most_robots; ++k)
    if (claim.property().applies(Model(g, k))) robots.push_back(k);
  if (robots.empty()) {
    RC_TAG("not applicable");
    return;
  }
  const std::size_t k = *rc::gen::elementOf(robots);
  const auto choices =
      *rc::gen::resize(1000, rc::gen::container<std::vector<std::uint32_t>>(rc::gen::arbitrary<std::uint32_t>()));
  const Model model(g, k);
  const Run run = run_with_choices(model, choices);
  RC_ASSERT(run.complete);
  const checker::ExecutionVerdict v = verdict_on(claim, model, run);
  RC_ASSERT(v.verdict != Verdict::not_applicable);
  if (v.verdict == Verdict::fails)
    RC_FAIL(std::string(claim.id) + " fails at t = " + std::to_string(v.time) + " with k = " + std::to_string(k) +
            ": " + v.explanation);
  RC_ASSERT(v.verdict == Verdict::holds);
}

// Returns a random rooted tree with at most min(size, most) edges.
rc::Gen<Graph> trees(int most = kMaxTreeEdges) {
  return rc::gen::withSize(
      [most](int size) { return rc::gen::resize(std::min(size, most), generators::gen::rooted_tree()); });
}

// Returns a random rooted connected graph with at most min(size, most) vertices.
rc::Gen<Graph> graphs(int most = kMaxGraphVertices) {
  return rc::gen::withSize([most](int size) {
    return rc::gen::resize(std::min(size, most), generators::gen::rooted_connected_graph());
  });
}

std::vector<const Claim*> claims_of_scope(bool graphs_only) {
  std::vector<const Claim*> out;
  for (const Claim& c : claims())
    if (!graphs_only || c.scope == checker::Scope::graphs) out.push_back(&c);
  return out;
}

std::string test_name(const ::testing::TestParamInfo<const Claim*>& info) {
  std::string name(info.param->id);
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

class ClaimOnRandomTrees : public ::testing::TestWithParam<const Claim*> {};
class ClaimOnRandomGraphs : public ::testing::TestWithParam<const Claim*> {};

TEST_P(ClaimOnRandomTrees, HoldsOnARandomRun) {
  const Claim& claim = *GetParam();
  if (known_refuted(claim.id, false)) GTEST_SKIP() << claim.id << " is refuted on trees (docs/findings.md)";
  const Reach reach = reach_of(claim.id);
  rc::detail::checkGTest([&] { check_claim_on_one_run(claim, *trees(reach.tree_edges), reach.robots); });
}

// Only the claims about graphs: a tree claim says nothing about most graphs.
TEST_P(ClaimOnRandomGraphs, HoldsOnARandomRun) {
  const Claim& claim = *GetParam();
  if (known_refuted(claim.id, true)) GTEST_SKIP() << claim.id << " is refuted on graphs (docs/findings.md)";
  const Reach reach = reach_of(claim.id);
  rc::detail::checkGTest([&] { check_claim_on_one_run(claim, *graphs(reach.graph_vertices), reach.robots); });
}

INSTANTIATE_TEST_SUITE_P(Registry, ClaimOnRandomTrees, ::testing::ValuesIn(claims_of_scope(false)), test_name);
INSTANTIATE_TEST_SUITE_P(Registry, ClaimOnRandomGraphs, ::testing::ValuesIn(claims_of_scope(true)), test_name);

// The runs the tests draw are executions of the model: every joint move is
// one the successor enumerator lists (small instances, where it is cheap).
RC_GTEST_PROP(ChoicePolicyRuns, AreExecutionsOfTheModel, ()) {
  const Graph g = *rc::gen::resize(6, generators::gen::rooted_connected_graph());
  const std::size_t k = *rc::gen::inRange<std::size_t>(1, 4);
  const auto choices = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::arbitrary<std::uint32_t>());
  const Model model(g, k);
  const Run run = run_with_choices(model, choices);
  RC_ASSERT(run.complete);
  SuccessorEnumerator enumerator(model);
  World before = model.genesis(), found(model.layout().bytes);
  for (std::size_t s = 0; s < run.worlds.size(); ++s) {
    RC_ASSERT(enumerator.find(before.data(), run.joint_moves[s], found.data()));
    RC_ASSERT(found == run.worlds[s]);
    before = run.worlds[s];
  }
}

// One run agrees with the exhaustive search: on small instances a claim that
// holds on every execution holds on the run, and a claim that fails on the
// run fails in the search. This ties check_execution to the search's
// evaluation (per step, at the end and over all executions).
RC_GTEST_PROP(CheckExecution, AgreesWithTheExhaustiveSearch, ()) {
  const bool tree = *rc::gen::arbitrary<bool>();
  const Graph g = tree ? *rc::gen::resize(6, generators::gen::rooted_tree())
                       : *rc::gen::resize(5, generators::gen::rooted_connected_graph());
  const std::size_t k = *rc::gen::inRange<std::size_t>(1, 4);
  const auto choices = *rc::gen::container<std::vector<std::uint32_t>>(rc::gen::arbitrary<std::uint32_t>());
  const Model model(g, k);
  std::vector<const checker::Property*> all;
  for (const Claim& c : claims()) all.push_back(&c.property());
  const checker::SearchResult search = checker::search(model, all);
  RC_PRE(search.complete);
  const Run run = run_with_choices(model, choices);
  const World genesis = model.genesis();
  const std::vector<checker::ExecutionVerdict> verdicts =
      checker::check_execution(model, all, genesis.data(), run.worlds, run.joint_moves, run.complete);
  RC_ASSERT(verdicts.size() == all.size());
  for (std::size_t p = 0; p < all.size(); ++p) {
    RC_ASSERT(verdicts[p].id == std::string(all[p]->id()));
    const Verdict exhaustive = search.properties[p].verdict;
    if (exhaustive == Verdict::not_applicable) RC_ASSERT(verdicts[p].verdict == Verdict::not_applicable);
    if (exhaustive == Verdict::holds) RC_ASSERT(verdicts[p].verdict == Verdict::holds);
    if (verdicts[p].verdict == Verdict::fails) RC_ASSERT(exhaustive == Verdict::fails);
  }
}

// Known refutation (docs/findings.md): Lemma 3's statement read literally
// fails for one robot exactly on the trees with a vertex of two or more
// children (j = 1, i = 0: at most one outgoing edge may be taken), whatever
// the tie-breaks, and holds on paths.
RC_GTEST_PROP(KnownRefutation, Lemma3StatementFailsForOneRobotIffTheTreeBranches, ()) {
  const Graph tree = *trees();
  bool branches = false;
  for (Vertex v = 0; v < tree.vertex_count(); ++v)
    branches |= tree.degree(v) >= (v == tree.root() ? 2u : 3u);
  const Model model(tree, 1);
  const Run run = run_with_choices(model, {});
  RC_ASSERT(run.complete);
  const checker::ExecutionVerdict v = verdict_on(*find_claim("lemma3-statement"), model, run);
  RC_ASSERT(v.verdict == (branches ? Verdict::fails : Verdict::holds));
}

// Known refutation (docs/findings.md): Lemma 2 fails with two robots on K4
// with a pendant edge at the root; random runs find it. The sample is seeded,
// so its counts are fixed; a failing run is replayed joint move by joint move
// and ends at the counterexample's time with the two finishing times apart.
TEST(KnownRefutation, Lemma2FailsOnSampledRunsOfK4WithAPendantEdge) {
  const Graph g = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {2, 3}});
  bool given = false;
  checker::InstanceFeed feed = [&](checker::SweepInstance& out) {
    if (given) return false;
    given = true;
    out = checker::SweepInstance{"file", 5, "k4-with-pendant", g, {}};
    return true;
  };
  std::vector<const checker::Property*> properties{&find_claim("lemma2")->property(),
                                                   &find_claim("theorem1")->property()};
  checker::SampleOptions options;
  options.robots = {2};
  options.runs = 400;
  options.seed = 1;
  options.jobs = 2;
  const checker::SampleResult result = checker::sample(feed, properties, options);
  const checker::SweepReport& report = result.report;
  EXPECT_EQ(report.mode, "sampled");
  EXPECT_EQ(report.searches, 400u);
  ASSERT_EQ(report.claims.size(), 2u);
  EXPECT_EQ(report.claims[0].instances, 400u);
  EXPECT_GT(report.claims[0].fails, 0u);
  EXPECT_GT(report.claims[0].holds, 0u);
  EXPECT_EQ(report.claims[1].verdict(), Verdict::holds);  // Theorem 1 survives (docs/findings.md)
  ASSERT_TRUE(report.claims[0].smallest);
  const checker::FoundCounterexample& found = *report.claims[0].smallest;
  EXPECT_EQ(found.counterexample.time, 12u);
  ASSERT_TRUE(result.counterexample_seeds[0]);
  // The counterexample's joint moves replay in the model to a final world at t = 12.
  const Model model(g, 2);
  SuccessorEnumerator enumerator(model);
  World world = model.genesis(), next(model.layout().bytes);
  for (const std::vector<Port>& move : found.counterexample.joint_moves) {
    ASSERT_TRUE(enumerator.find(world.data(), move, next.data()));
    world.swap(next);
  }
  ASSERT_TRUE(model.is_final(world.data()));
  EXPECT_EQ(model.exploration_time(world.data()), 12u);
  // The same seed gives the same sample, whatever the number of jobs.
  given = false;
  options.jobs = 1;
  const checker::SampleResult again = checker::sample(feed, properties, options);
  EXPECT_EQ(again.report.claims[0].fails, report.claims[0].fails);
  EXPECT_EQ(again.counterexample_seeds[0], result.counterexample_seeds[0]);
  EXPECT_EQ(again.report.states, report.states);
}

TEST(KnownRefutation, Remark2FailsOnSampledRunsOfItsSmallestCounterexample) {
  // trees:e=4,index=5: the root with a leaf (4) and a child 1 with two leaves.
  const Graph g = Graph::from_edges(5, {{0, 1}, {0, 4}, {1, 2}, {1, 3}});
  bool given = false;
  checker::InstanceFeed feed = [&](checker::SweepInstance& out) {
    if (given) return false;
    given = true;
    out = checker::SweepInstance{"file", 4, "remark2-smallest", g, {}};
    return true;
  };
  std::vector<const checker::Property*> properties{&find_claim("remark2")->property()};
  checker::SampleOptions options;
  options.robots = {2};
  options.runs = 400;
  options.seed = 1;
  options.jobs = 2;
  const checker::SampleResult result = checker::sample(feed, properties, options);
  ASSERT_EQ(result.report.claims.size(), 1u);
  // Every run fails: the robots split at the root (least-used), the one at the
  // leaf is back at t = 2 and reaches 1 at t = 3, when the other returns from a leaf of 1.
  EXPECT_EQ(result.report.claims[0].fails, 400u);
  EXPECT_EQ(result.report.claims[0].holds, 0u);
  ASSERT_TRUE(result.report.claims[0].smallest);
  EXPECT_EQ(result.report.claims[0].smallest->counterexample.time, 6u);
}

}  // namespace
}  // namespace mrdfs::properties
