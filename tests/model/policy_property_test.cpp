// Property: every step a policy takes is one of the enumerated successors,
// and policy runs on trees finish within 2e, all robots together.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "fixtures.hpp"

namespace mrdfs {
namespace {

// A random tree on n vertices from a parent array (parent[v] < v).
Graph random_tree(const std::vector<std::size_t>& choices) {
  std::vector<Vertex> parent;
  for (std::size_t v = 1; v <= choices.size(); ++v) parent.push_back(static_cast<Vertex>(choices[v - 1] % v));
  return test::tree_from_parents(parent);
}

RC_GTEST_PROP(Policy, EveryPolicyStepIsAnEnumeratedSuccessor, ()) {
  auto choices = *rc::gen::container<std::vector<std::size_t>>(
      *rc::gen::inRange<std::size_t>(1, 12), rc::gen::inRange<std::size_t>(0, 1000));
  const std::size_t k = *rc::gen::inRange<std::size_t>(1, 5);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const char* name = *rc::gen::element("first", "random", "homogeneous");
  Graph g = random_tree(choices);
  Model m(g, k);
  SuccessorEnumerator en(m);
  auto policy = make_policy(name, seed);
  World w = m.genesis(), before;
  StepRecord record;
  while (!m.is_final(w.data())) {
    before = w;
    policy_step(m, w.data(), *policy, record);
    bool found = false;
    en.for_each(before.data(), [&](std::span<const Port>, std::span<const std::uint8_t> s) {
      found = found || std::equal(s.begin(), s.end(), w.begin());
    });
    RC_ASSERT(found);
    // Replaying the recorded announcements gives the same world.
    World replay = before;
    RC_ASSERT(!perform_step(m, replay.data(), record.choices));
    RC_ASSERT(replay == w);
  }
  RC_ASSERT(m.exploration_time(w.data()) <= 2 * g.edge_count());
  for (std::size_t i = 0; i < k; ++i)
    RC_ASSERT(m.layout().finish_time(w.data(), i) == m.exploration_time(w.data()));
}

}  // namespace
}  // namespace mrdfs
