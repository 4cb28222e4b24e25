// Hand-checked scenarios of the exhaustive search: counts, times,
// counterexample paths, limits and the per-instance hook.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <thread>

#include "../model/fixtures.hpp"
#include "mrdfs/checker/pool.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::checker {
namespace {

const Property* claim(std::string_view id) { return &properties::find_claim(id)->property(); }

SearchOptions plain() {
  SearchOptions o;
  o.reductions = Reductions{false, false, false};
  return o;
}

Graph triangle() { return Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}); }

// Replays joint moves with the enumerator from genesis; returns the world reached.
World replay(const Model& model, const std::vector<std::vector<Port>>& moves) {
  SuccessorEnumerator en(model);
  World w = model.genesis();
  for (const std::vector<Port>& move : moves) {
    bool found = false;
    World next;
    en.for_each(w.data(), [&](std::span<const Port> m, std::span<const std::uint8_t> s) {
      if (std::equal(m.begin(), m.end(), move.begin(), move.end())) {
        found = true;
        next.assign(s.begin(), s.end());
      }
    });
    EXPECT_TRUE(found) << "a joint move of the counterexample is not a successor";
    if (!found) return w;
    w = next;
  }
  return w;
}

TEST(Search, PathWithOneRobotHasOneExecution) {
  Model model(test::path(3), 1);
  SearchResult r = search(model, {});
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.summary.executions, Uint128{1});
  EXPECT_EQ(r.summary.min_exploration_time, 6u);
  EXPECT_EQ(r.summary.max_exploration_time, 6u);
  // genesis, times 0..6
  EXPECT_EQ(r.summary.states, 8u);
}

// Root with two leaves. One robot: the tie at the root gives 2 executions of
// time 4. Two robots: least-used sends them apart, robot 0 left or right: 2
// executions of time 2; under no-preference they may also share an edge: 4.
TEST(Search, CherryCountsByHand) {
  Graph cherry = test::tree_from_parents({0, 0});
  SearchResult one = search(Model(cherry, 1), {}, plain());
  EXPECT_EQ(one.summary.executions, Uint128{2});
  EXPECT_EQ(one.summary.min_exploration_time, 4u);
  EXPECT_EQ(one.summary.max_exploration_time, 4u);
  SearchResult two = search(Model(cherry, 2), {}, plain());
  EXPECT_EQ(two.summary.executions, Uint128{2});
  EXPECT_EQ(two.summary.max_exploration_time, 2u);
  Rules free;
  free.no_preference = true;
  SearchResult loose = search(Model(cherry, 2, free), {}, plain());
  EXPECT_EQ(loose.summary.executions, Uint128{4});
  EXPECT_EQ(loose.summary.max_exploration_time, 4u);
}

// Three robots on a star with three leaves: 3! ways to send them apart; the
// symmetric search expands far fewer states and still counts all six.
TEST(Search, RobotSymmetryKeepsTheCount) {
  Model model(test::tree_from_parents({0, 0, 0}), 3);
  SearchResult with = search(model, {});
  SearchResult without = search(model, {}, plain());
  EXPECT_EQ(with.summary.executions, Uint128{6});
  EXPECT_EQ(without.summary.executions, Uint128{6});
  EXPECT_LT(with.summary.states, without.summary.states);
  EXPECT_EQ(with.reductions.names(), "robot-symmetry,automorphisms,partial-order");
  EXPECT_EQ(without.reductions.names(), "none");
}

// literal-bounce on the triangle, one robot: it bounces at 0 through 2-0,
// "last left 0" becomes 2-0, and it goes round again: t_c = 8 > 2e = 6 and
// it traverses 0->1 twice.
TEST(Search, LiteralBounceTriangleCounterexamples) {
  Rules rules;
  rules.literal_bounce = true;
  Model model(triangle(), 1, rules);
  std::vector<const Property*> props{claim("theorem1"), claim("lemma1"), claim("lemma2")};
  for (bool symmetry : {true, false}) {
    SearchOptions o;
    o.reductions.robot_symmetry = symmetry;
    SearchResult r = search(model, props, o);
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.summary.max_exploration_time, 8u);
    ASSERT_EQ(r.properties[0].verdict, Verdict::fails);
    const Counterexample& theorem1 = *r.properties[0].counterexample;
    EXPECT_EQ(theorem1.time, 8u);
    EXPECT_EQ(theorem1.joint_moves.size(), 9u);  // the announcement at time 0, then 8 steps
    EXPECT_NE(theorem1.explanation.find("t_c = 8 > 2e = 6"), std::string::npos) << theorem1.explanation;
    World end = replay(model, theorem1.joint_moves);
    EXPECT_TRUE(model.is_final(end.data()));
    EXPECT_EQ(model.exploration_time(end.data()), 8u);

    ASSERT_EQ(r.properties[1].verdict, Verdict::fails);
    const Counterexample& lemma1 = *r.properties[1].counterexample;
    EXPECT_EQ(lemma1.time, 7u);
    // Round the triangle either way: the automorphism 1 <-> 2 maps one onto the other.
    EXPECT_TRUE(lemma1.explanation == "robot 0 traverses 0->1 a second time (in the step to time 7)" ||
                lemma1.explanation == "robot 0 traverses 0->2 a second time (in the step to time 7)")
        << lemma1.explanation;
    EXPECT_EQ(replay(model, lemma1.joint_moves), replay(model, lemma1.joint_moves));
    EXPECT_EQ(r.properties[2].verdict, Verdict::holds);
  }
}

TEST(Search, StateLimitMakesTheResultIncomplete) {
  Model model(test::tree_from_parents({0, 0, 0}), 2);
  SearchOptions o;
  o.limits.max_states = 3;
  SearchResult r = search(model, std::vector<const Property*>{claim("theorem1")}, o);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.stopped_by, "max-states");
  EXPECT_EQ(r.properties[0].verdict, Verdict::unknown);
}

TEST(Search, TreeClaimIsNotApplicableOnACycle) {
  Model model(triangle(), 2);
  SearchResult r = search(model, std::vector<const Property*>{claim("lemma4"), claim("theorem3")});
  EXPECT_EQ(r.properties[0].verdict, Verdict::not_applicable);
  EXPECT_EQ(r.properties[1].verdict, Verdict::not_applicable);
}

// A per-instance property: every announcement order and tie gives the same
// exploration time.
class SameTimeForAllOrders final : public Property {
 public:
  std::string_view id() const override { return "same-time"; }
  bool applies(const Model&) const override { return true; }
  bool over_all_executions(const Model&, const InstanceSummary& s) const override {
    return s.min_exploration_time == s.max_exploration_time;
  }
};

// Root 0 with children 1, 3, 4 and 2 below 1; two robots: the robots may
// meet early or late, t_c ranges over 4..6.
TEST(Search, OverAllExecutionsHook) {
  SameTimeForAllOrders same;
  std::vector<const Property*> props{&same};
  SearchResult r = search(Model(test::tree_from_parents({0, 1, 0, 0}), 2), props);
  EXPECT_EQ(r.summary.min_exploration_time, 4u);
  EXPECT_EQ(r.summary.max_exploration_time, 6u);
  ASSERT_EQ(r.properties[0].verdict, Verdict::fails);
  EXPECT_EQ(r.properties[0].counterexample->time, 6u);
  SearchResult path = search(Model(test::path(4), 2), props);
  EXPECT_EQ(path.properties[0].verdict, Verdict::holds);
}

TEST(Search, ParseReductions) {
  EXPECT_EQ(parse_reductions("none")->robot_symmetry, false);
  EXPECT_EQ(parse_reductions("robot-symmetry")->robot_symmetry, true);
  EXPECT_FALSE(parse_reductions("graph-automorphism"));
}

// Issue 20, defect 7: an exception in a parallel loop's body (std::bad_alloc
// under a memory limit) reaches the caller, and only after every chunk begun
// on another worker has ended (before, the exception killed a helper thread
// with std::terminate, and the caller freed what helpers still wrote into).
TEST(WorkerPool, AnExceptionInABodyWaitsForTheOtherChunksAndReachesTheCaller) {
  WorkerPool pool(2);
  for (int round = 0; round < 20; ++round) {
    std::atomic<int> running{0}, begun{0};
    bool threw = false;
    try {
      pool.parallel_for(200, 0, [&](std::size_t chunk, std::size_t) {
        ++begun;
        ++running;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --running;
        if (chunk == 5 + static_cast<std::size_t>(round)) throw std::bad_alloc();
      });
    } catch (const std::bad_alloc&) {
      threw = true;
      EXPECT_EQ(running.load(), 0) << "a chunk still runs after parallel_for returned";
    }
    EXPECT_TRUE(threw);
    EXPECT_LT(begun.load(), 200) << "the chunks after the failure should be skipped";
  }
  // The pool still works.
  std::atomic<int> done{0};
  pool.parallel_for(50, 0, [&](std::size_t, std::size_t) { ++done; });
  EXPECT_EQ(done.load(), 50);
}

TEST(WorkerPool, AnExceptionOnAHelperOfRunOnAllReachesTheCaller) {
  WorkerPool pool(1);
  EXPECT_THROW(pool.run_on_all([](std::size_t worker) {
    if (worker == 1) throw std::bad_alloc();
  }),
               std::bad_alloc);
  std::atomic<int> ran{0};
  pool.run_on_all([&](std::size_t) { ++ran; });
  EXPECT_EQ(ran.load(), 2);
}

TEST(Search, ParseMemorySize) {
  EXPECT_EQ(parse_memory_size("512"), 512u);
  EXPECT_EQ(parse_memory_size("2K"), 2048u);
  EXPECT_EQ(parse_memory_size("1.5G"), 1536u * 1024 * 1024);
  EXPECT_EQ(parse_memory_size("800m"), 800u * 1024 * 1024);
  for (const char* bad : {"", "0", "-1", "G", "1GB", "nan", "inf", "1e30T"})
    EXPECT_FALSE(parse_memory_size(bad).has_value()) << bad;
}

}  // namespace
}  // namespace mrdfs::checker
