// Each seeded fault changes the model somewhere small: otherwise mutation
// analysis could not tell it from the canonical rules.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fixtures.hpp"

namespace mrdfs {
namespace {

// Returns true iff the two rules offer different joint moves at some pair of
// worlds reached by the same joint moves, or one run stops growing in time
// (a world past time `limit`).
bool differs(const Graph& g, std::size_t k, Rules a, Rules b, std::uint32_t limit) {
  Model ma(g, k, a), mb(g, k, b);
  SuccessorEnumerator ea(ma), eb(mb);
  std::set<std::pair<World, World>> seen;
  std::vector<std::pair<World, World>> stack{{ma.genesis(), mb.genesis()}};
  while (!stack.empty()) {
    auto [wa, wb] = stack.back();
    stack.pop_back();
    if (!seen.insert({wa, wb}).second) continue;
    if (ma.layout().time(wa.data()) > limit || mb.layout().time(wb.data()) > limit) return true;
    std::map<std::vector<Port>, World> na, nb;
    ea.for_each(wa.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
      na[std::vector<Port>(jm.begin(), jm.end())] = World(s.begin(), s.end());
    });
    eb.for_each(wb.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
      nb[std::vector<Port>(jm.begin(), jm.end())] = World(s.begin(), s.end());
    });
    if (na.size() != nb.size()) return true;
    for (auto& [jm, s] : na) {
      auto it = nb.find(jm);
      if (it == nb.end()) return true;
      stack.push_back({s, it->second});
    }
  }
  return false;
}

TEST(Mutation, EveryMutationChangesTheModelOnASmallInstance) {
  std::vector<Graph> graphs{test::tree_from_parents({0, 0}), test::tree_from_parents({0, 0, 1}),
                            test::path(2), Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}),
                            Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}})};
  for (const MutationInfo& info : mutations()) {
    Rules mutant;
    mutant.mutation = info.mutation;
    bool found = false;
    for (const Graph& g : graphs)
      for (std::size_t k = 1; k <= 3 && !found; ++k)
        found = differs(g, k, Rules{}, mutant, static_cast<std::uint32_t>(8 * g.edge_count() + 16));
    EXPECT_TRUE(found) << info.name << " behaves like the canonical rules on every instance tried";
    EXPECT_NE(mutant.variant_name().find(std::string(info.name)), std::string::npos);
  }
}

TEST(Mutation, TheCanonicalRulesDoNotDifferFromThemselves) {
  EXPECT_FALSE(differs(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}), 2, Rules{}, Rules{}, 100));
}

}  // namespace
}  // namespace mrdfs
