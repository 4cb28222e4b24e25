// The assumption behind Lemma 3's synchronised_returns abstraction, checked on
// the model: in every execution on every small tree, all robots that entered a
// vertex w from its parent return to the parent at the same step
// (docs/proofs.md, "Synchronised returns"). Every execution is enumerated.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "mrdfs/model/successors.hpp"
#include "mrdfs/proofs/offline_optimum.hpp"

namespace mrdfs::proofs {
namespace {

struct Walker {
  const Model& model;
  SuccessorEnumerator enumerator;
  std::size_t executions = 0;
  std::size_t violations = 0;

  explicit Walker(const Model& m) : model(m), enumerator(m) {}

  // returns[w] = the set of steps at which robots came back from w to its parent.
  void walk(const World& world, std::map<Vertex, std::set<std::uint32_t>> returns) {
    if (model.is_final(world.data())) {
      ++executions;
      for (const auto& [w, steps] : returns)
        if (steps.size() != 1) ++violations;
      return;
    }
    std::vector<std::pair<World, std::map<Vertex, std::set<std::uint32_t>>>> next;
    enumerator.for_each(world.data(), [&](std::span<const Port> joint, std::span<const std::uint8_t> successor) {
      const WorldLayout& layout = model.layout();
      const Graph& g = model.graph();
      auto r = returns;
      for (std::size_t i = 0; i < model.robots(); ++i) {
        if (joint[i] == kNoPort) continue;
        const Vertex u = layout.vertex(successor.data(), i);
        const Vertex to = g.target(u, joint[i]).neighbour;
        if (g.depth(to) < g.depth(u)) r[u].insert(layout.time(successor.data()) + 1);
      }
      next.emplace_back(World(successor.begin(), successor.end()), std::move(r));
    });
    for (auto& [w, r] : next) walk(w, std::move(r));
  }
};

void check_all_trees(bool no_preference) {
  std::size_t executions = 0;
  for (unsigned e = 1; e <= 6; ++e)
    for (const Graph& tree : recursive_trees(e))
      for (unsigned k = 1; k <= 3; ++k) {
        Rules rules;
        rules.no_preference = no_preference;
        const Model model(tree, k, rules);
        Walker walker(model);
        walker.walk(model.genesis(), {});
        EXPECT_EQ(walker.violations, 0u) << "e=" << e << " k=" << k;
        executions += walker.executions;
      }
  ::testing::Test::RecordProperty("executions", static_cast<int>(executions));
  EXPECT_GT(executions, 50000u);  // 53000 least-used, 596518 without preference
}

TEST(SynchronisedReturns, HoldInEveryExecutionOnSmallTrees) { check_all_trees(false); }

TEST(SynchronisedReturns, HoldWithoutPreferenceToo) { check_all_trees(true); }

}  // namespace
}  // namespace mrdfs::proofs
