// Each seeded fault changes the model somewhere small, under the reading it
// is meant for (MutationInfo::reading): otherwise mutation analysis could not
// tell it from the canonical rules.
#include <gtest/gtest.h>

#include <set>

#include "fixtures.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"

namespace mrdfs {
namespace {

constexpr std::size_t kStateCap = 20000;

// The worlds reachable from genesis (at most kStateCap + 1 of them; a model
// limit hit on the way, such as a departure counter past 255, adds an empty
// world, which no real world equals).
std::set<World> reachable(const Model& model) {
  std::set<World> seen{model.genesis()};
  std::vector<World> stack{model.genesis()};
  try {
    while (!stack.empty() && seen.size() <= kStateCap) {
      World w = stack.back();
      stack.pop_back();
      auto visit = [&](std::span<const std::uint8_t> s) {
        World next(s.begin(), s.end());
        if (seen.insert(next).second) stack.push_back(std::move(next));
      };
      if (model.rules().async) {
        EventEnumerator e(model);
        e.for_each(w.data(), [&](const Event&, std::span<const std::uint8_t> s) { visit(s); });
      } else {
        SuccessorEnumerator e(model);
        e.for_each(w.data(), [&](std::span<const Port>, std::span<const std::uint8_t> s) { visit(s); });
      }
    }
  } catch (const ModelLimit&) {
    seen.insert(World{});
  }
  return seen;
}

// Returns true iff the two rules reach different worlds (the fault lives in
// the rules, not in the bytes of a world, so equal rules reach equal worlds).
bool differs(const Graph& g, std::size_t k, Rules a, Rules b) {
  return reachable(Model(g, k, a)) != reachable(Model(g, k, b));
}

TEST(Mutation, EveryMutationChangesTheModelOnASmallInstanceOfItsReading) {
  std::vector<Graph> graphs{test::tree_from_parents({0, 0}), test::tree_from_parents({0, 0, 1}),
                            test::path(2), Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}),
                            Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}})};
  for (const MutationInfo& info : mutations()) {
    std::optional<Rules> reading = parse_variant(info.reading);
    ASSERT_TRUE(reading) << info.name << ": reading " << info.reading;
    Rules mutant = *reading;
    mutant.mutation = info.mutation;
    bool found = false;
    for (const Graph& g : graphs)
      for (std::size_t k = std::max<std::size_t>(1, reading->crash + 1); k <= 3 && !found; ++k)
        found = differs(g, k, *reading, mutant);
    EXPECT_TRUE(found) << info.name << " behaves like the canonical rules of " << info.reading
                       << " on every instance tried";
    EXPECT_NE(mutant.variant_name().find(std::string(info.name)), std::string::npos);
  }
}

// The faults meant for a reading beyond the synchronous model change nothing
// outside it where they cannot: a crash fault without crashes, an erasure
// fault without erasures, an async fault in synchronous steps.
TEST(Mutation, FaultsOfAReadingAreInvisibleWithoutIt) {
  const Graph triangle = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}});
  for (Mutation m : {Mutation::crash_marks_finished, Mutation::erasure_ignored, Mutation::bounce_chooses}) {
    Rules mutant;
    mutant.mutation = m;
    for (std::size_t k = 1; k <= 2; ++k) EXPECT_FALSE(differs(triangle, k, Rules{}, mutant)) << static_cast<int>(m);
  }
}

TEST(Mutation, TheCanonicalRulesDoNotDifferFromThemselves) {
  for (const char* reading : {"canonical", "async", "crash:1", "erase-finished:inf"})
    EXPECT_FALSE(differs(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}), 2, *parse_variant(reading),
                         *parse_variant(reading)))
        << reading;
}

}  // namespace
}  // namespace mrdfs
