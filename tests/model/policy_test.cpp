// The deterministic policies on hand-checked steps.
#include "mrdfs/model/policy.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace mrdfs {
namespace {

// Star with three leaves, k = 3, at genesis, with port 2 of the root already
// left once (set by hand): departures 0, 0, 1.
struct Uneven {
  Model model{test::tree_from_parents({0, 0, 0}), 3};
  World world = model.genesis();
  Uneven() { model.layout().departures(world.data(), model.graph().first_slot(0) + 2) = 1; }
};

std::vector<Port> ports_taken(const char* policy) {
  Uneven u;
  auto p = make_policy(policy);
  StepRecord record;
  policy_step(u.model, u.world.data(), *p, record);
  return record.choices.at(0).ports;
}

TEST(Policy, FirstTakesTheLowestLeastUsedPort) {
  // Robots 0, 1 take ports 0, 1; then all are at 1 departure and robot 2 takes port 0.
  EXPECT_EQ(ports_taken("first"), (std::vector<Port>{0, 1, 0}));
}

TEST(Policy, HomogeneousSpreadsTheRobotsOfAStep) {
  // The same step, but robot 2 takes port 2, which no robot of this step took.
  EXPECT_EQ(ports_taken("homogeneous"), (std::vector<Port>{0, 1, 2}));
}

TEST(Policy, RandomIsReproducibleBySeed) {
  Graph star = test::tree_from_parents({0, 0, 0, 0, 0});
  Model m(star, 4);
  auto order_of = [&](std::uint64_t seed) {
    auto p = make_policy("random", seed);
    World w = m.genesis();
    StepRecord record;
    policy_step(m, w.data(), *p, record);
    return std::pair{record.choices[0].order, record.choices[0].ports};
  };
  EXPECT_EQ(order_of(7), order_of(7));
  bool differs = false;
  for (std::uint64_t s = 1; s < 20 && !differs; ++s) differs = order_of(s) != order_of(7);
  EXPECT_TRUE(differs);
}

TEST(Policy, UniformBelowIsPortable) {
  // The first draws for seed 42 are fixed by std::mt19937_64 and our sampling,
  // the same with every standard library.
  std::mt19937_64 rng(42);
  std::vector<std::uint64_t> draws;
  for (int i = 0; i < 5; ++i) draws.push_back(uniform_below(rng, 10));
  // std::mt19937_64's output is fixed by the C++ standard (its 10000th value is
  // 9981545732273789042), so these draws are the same everywhere.
  EXPECT_EQ(draws, (std::vector<std::uint64_t>{6, 4, 0, 2, 1}));
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ull);
  EXPECT_EQ(make_policy("nonsense"), nullptr);
}

}  // namespace
}  // namespace mrdfs
