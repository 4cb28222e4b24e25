// In-process certification: the reference robots conform on every small
// instance under every announcement order; broken robots are rejected with
// the step, the robot and the rule named.
#include "mrdfs/certify/live.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "mrdfs/model/errors.hpp"

#include "../model/fixtures.hpp"

namespace mrdfs {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The options of a check: at most `max_runs` runs, the orders and the seed.
LiveOptions runs_of(std::uint64_t max_runs, OrderSearch orders = OrderSearch::all, std::uint64_t seed = 1) {
  LiveOptions options;
  options.max_runs = max_runs;
  options.orders = orders;
  options.seed = seed;
  return options;
}

TEST(Live, ReferenceRobotsConformUnderEveryAnnouncementOrder) {
  ReferenceImplementation robots;
  std::uint64_t runs = 0;
  for (std::size_t n = 1; n <= 5; ++n)
    for (const Graph& g : test::all_labelled_trees(n))
      for (std::size_t k = 1; k <= 2; ++k) {
        LiveResult r = certify_live(Model(g, k), "tree", robots, runs_of(100000));
        ASSERT_TRUE(r.conforms) << (r.departure ? r.departure->message : r.failure);
        EXPECT_TRUE(r.exhaustive);
        runs += r.runs;
      }
  Graph triangle = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}});
  Graph k4 = Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  for (const Graph& g : {triangle, k4})
    for (std::size_t k = 1; k <= 3; ++k) {
      LiveResult r = certify_live(Model(g, k), "graph", robots, runs_of(100000));
      ASSERT_TRUE(r.conforms) << (r.departure ? r.departure->message : r.failure);
      runs += r.runs;
    }
  EXPECT_GT(runs, 1000u);
}

// The reference robots with one decision changed by `alter`, which sees the
// observation and the reference answer.
class Broken final : public Implementation {
 public:
  using Alter = Port (*)(const Observation&, Port reference);
  Broken(std::string name, Alter alter) : name_(std::move(name)), alter_(alter) {}
  std::string name() const override { return name_; }
  void start_run(std::uint64_t r, std::size_t k, const std::string& i) override { inner_.start_run(r, k, i); }
  void end_run(std::uint64_t r) override { inner_.end_run(r); }
  Port decide(const Observation& o) override { return alter_(o, inner_.decide(o)); }

 private:
  std::string name_;
  Alter alter_;
  ReferenceImplementation inner_;
};

bool eligible(const Observation& o, Port q) {
  for (const auto& v : o.visitors)
    if (v.entrance == q) return false;
  return !o.ports[q].finished;
}

// Ignores the least-used rule: always the highest eligible port.
Port highest_port(const Observation& o, Port reference) {
  if (reference == kNoPort || !eligible(o, reference)) return reference;
  for (Port q = static_cast<Port>(o.ports.size()); q-- > 0;)
    if (eligible(o, q)) return q;
  return reference;
}

// Terminates wherever nothing is eligible, even away from the root.
Port terminate_anywhere(const Observation& o, Port reference) {
  for (Port q = 0; q < o.ports.size(); ++q)
    if (eligible(o, q)) return reference;
  return kNoPort;
}

TEST(Live, IgnoringLeastUsedIsRejectedWithTheRuleNamed) {
  Broken robots("highest port", highest_port);
  LiveResult r = certify_live(Model(test::tree_from_parents({0, 0}), 2), "cherry", robots, runs_of(100));
  ASSERT_FALSE(r.conforms);
  ASSERT_TRUE(r.departure);
  EXPECT_EQ(r.departure->time, 0u);
  EXPECT_EQ(r.departure->robot, 1);
  EXPECT_THAT(r.departure->message, HasSubstr("least-used rule, Algorithm 1 line 13"));
  EXPECT_THAT(r.departure->device, HasSubstr("port 1 (to 2): 1 departure"));
}

TEST(Live, TerminatingAwayFromTheRootIsRejected) {
  Broken robots("terminates anywhere", terminate_anywhere);
  LiveResult r = certify_live(Model(test::path(2), 1), "path", robots, runs_of(10));
  ASSERT_TRUE(r.departure);
  EXPECT_EQ(r.departure->time, 2u);
  EXPECT_EQ(r.departure->vertex, 2u);
  EXPECT_THAT(r.departure->message, HasSubstr("terminated away from the root"));
}

}  // namespace
}  // namespace mrdfs

namespace mrdfs {
namespace {

// The reference robots, breaking least-used ties at random: every move is
// allowed, but the same history gets different answers.
class RandomTies final : public Implementation {
 public:
  std::string name() const override { return "random ties"; }
  void start_run(std::uint64_t r, std::size_t k, const std::string& i) override { inner_.start_run(r, k, i); }
  void end_run(std::uint64_t r) override { inner_.end_run(r); }
  Port decide(const Observation& o) override {
    const Port reference = inner_.decide(o);
    if (reference == kNoPort || reference == o.arrival_port) return reference;
    std::vector<Port> ties;
    for (Port q = 0; q < o.ports.size(); ++q)
      if (eligible(o, q) && o.ports[q].departures == o.ports[reference].departures) ties.push_back(q);
    return ties.empty() ? reference : ties[rng_() % ties.size()];  // a retreat has no tie
  }

 private:
  ReferenceImplementation inner_;
  std::mt19937_64 rng_{7};
};

TEST(Live, AnImplementationThatContradictsItselfDepartsWithBothRuns) {
  // Issue 20, defect 2: a re-run with fewer robots at a choice point than
  // recorded read past a list; now it is a finding, under both readings.
  for (const char* variant : {"canonical", "async"}) {
    RandomTies robots;
    const LiveResult r =
        certify_live(Model(test::tree_from_parents({0, 0, 0, 1}), 3, *parse_variant(variant)), "tree", robots,
                     runs_of(100000));
    ASSERT_TRUE(r.departure) << variant;
    ASSERT_TRUE(r.nondeterminism) << variant;
    const Nondeterminism& n = *r.nondeterminism;
    EXPECT_LT(n.first_run, n.second_run);
    EXPECT_EQ(n.second_run, r.run);
    EXPECT_NE(n.first_answer, n.second_answer);
    EXPECT_EQ(r.verdict(), LiveVerdict::departs);
    EXPECT_THAT(r.departure->message, HasSubstr("having observed the same things (the same history)"));
    EXPECT_THAT(r.departure->message, HasSubstr(fmt::format("of run {}", n.first_run)));
  }
}

TEST(Live, VerdictsSayWhatWasChecked) {
  ReferenceImplementation robots;
  const Model cherry(test::tree_from_parents({0, 0}), 2);
  EXPECT_EQ(certify_live(cherry, "cherry", robots, runs_of(100000)).verdict(), LiveVerdict::conforms);
  const LiveResult capped = certify_live(cherry, "cherry", robots, runs_of(2));
  EXPECT_TRUE(capped.capped);
  EXPECT_EQ(capped.verdict(), LiveVerdict::partial);
  EXPECT_EQ(certify_live(cherry, "cherry", robots, runs_of(5, OrderSearch::sample)).verdict(), LiveVerdict::sampled);
  LiveOptions pct = runs_of(5, OrderSearch::pct);
  pct.pct_depth = 2;
  EXPECT_EQ(certify_live(cherry, "cherry", robots, pct).verdict(), LiveVerdict::sampled);
  LiveOptions stopped = runs_of(100000);
  stopped.stop = [] { return true; };
  EXPECT_EQ(certify_live(cherry, "cherry", robots, stopped).verdict(), LiveVerdict::partial);
  for (LiveVerdict v : {LiveVerdict::conforms, LiveVerdict::sampled})
    EXPECT_EQ(exit_status(v), 0) << verdict_word(v);
  for (LiveVerdict v : {LiveVerdict::partial, LiveVerdict::nothing_checked})
    EXPECT_EQ(exit_status(v), 3) << verdict_word(v);
  EXPECT_EQ(verdict_word(LiveVerdict::nothing_checked), "nothing checked");
}

TEST(Live, ACertificateOfNoCheckIsNothingChecked) {
  ReferenceImplementation robots;
  const std::size_t ks[] = {1, 2};
  auto none = [](std::string&, Graph&) { return false; };
  LiveCertificate empty = certify_live_instances(none, ks, Rules{}, robots);
  EXPECT_FALSE(empty.checked());
  EXPECT_EQ(empty.verdict(), LiveVerdict::nothing_checked);
  EXPECT_THAT(empty.summary("--max-runs"), HasSubstr("NOTHING CHECKED"));
  // Algorithm 2 on a cycle: dropped, and said so.
  bool given = false;
  auto cycle = [&](std::string& name, Graph& g) {
    if (given) return false;
    given = true;
    name = "cycle";
    g = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}});
    return true;
  };
  Rules tree;
  tree.algorithm = Algorithm::tree;
  const LiveCertificate dropped = certify_live_instances(cycle, ks, tree, robots);
  EXPECT_EQ(dropped.verdict(), LiveVerdict::nothing_checked);
  EXPECT_EQ(dropped.dropped, 1u);
  EXPECT_EQ(dropped.first_dropped, "cycle");
}

TEST(Live, ReadingsLiveCertificationDoesNotTakeAreRefused) {
  ReferenceImplementation robots;
  EXPECT_THROW(certify_live(Model(test::path(2), 1, *parse_variant("erase-finished:1")), "p", robots),
               InputError);
  EXPECT_THROW(certify_live(Model(test::path(2), 1), "p", robots, runs_of(0)), InputError);
  EXPECT_FALSE(parse_orders("pct:0"));
  EXPECT_EQ(parse_orders("pct:3")->second, 3u);
  EXPECT_EQ(orders_name(OrderSearch::pct, 3), "pct:3");
}

// The reference robots that terminate where they stand once told a peer is lost.
class QuitsOnCrash final : public Implementation {
 public:
  std::string name() const override { return "quits on crash"; }
  void start_run(std::uint64_t r, std::size_t k, const std::string& i) override {
    inner_.start_run(r, k, i);
    lost_ = false;
  }
  void end_run(std::uint64_t r) override { inner_.end_run(r); }
  void crashed(std::uint64_t, RobotId, std::uint32_t) override {
    lost_ = true;
    ++told_;
  }
  Port decide(const Observation& o) override { return lost_ ? kNoPort : inner_.decide(o); }
  std::uint64_t told_ = 0;

 private:
  ReferenceImplementation inner_;
  bool lost_ = false;
};

TEST(Live, CrashesAreMadeLiveUnderEveryReading) {
  // Issue 20, defect 1: crash:1 without async once played no crash at all.
  for (const auto& [variant, fault_free] : {std::pair{"crash:1", "canonical"}, std::pair{"async+crash:1", "async"}}) {
    const Model model(test::path(2), 2, *parse_variant(variant));
    ReferenceImplementation robots;
    const LiveResult ok = certify_live(model, "path", robots, runs_of(100000));
    EXPECT_EQ(ok.verdict(), LiveVerdict::conforms) << variant;
    EXPECT_GT(ok.crashes, 0u) << variant;
    const LiveResult plain = certify_live(Model(test::path(2), 2, *parse_variant(fault_free)), "path", robots,
                                          runs_of(100000));
    EXPECT_GT(ok.runs, plain.runs) << variant;  // the crash points are tried too
    QuitsOnCrash quitter;
    const LiveResult caught = certify_live(model, "path", quitter, runs_of(100000));
    ASSERT_TRUE(caught.departure) << variant;
    EXPECT_GT(quitter.told_, 0u) << variant;
    EXPECT_THAT(caught.departure->message, HasSubstr("terminated")) << variant;
  }
}

TEST(Live, CoverageCountsEveryDecisionOnce) {
  ReferenceImplementation robots;
  const Model triangle(Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}), 2, *parse_variant("async"));
  const LiveResult r = certify_live(triangle, "triangle", robots, runs_of(100000));
  ASSERT_EQ(r.verdict(), LiveVerdict::conforms);
  const Coverage& c = r.coverage;
  EXPECT_EQ(c[CoveredRule::first_visit] + c[CoveredRule::return_] + c[CoveredRule::bounce], r.decisions);
  EXPECT_EQ(c[CoveredRule::least_used] + c[CoveredRule::retreat] + c[CoveredRule::terminate] + c[CoveredRule::bounce],
            r.decisions);
  EXPECT_GT(c[CoveredRule::bounce], 0u);
  EXPECT_GT(c[CoveredRule::tie], 0u);
  EXPECT_EQ(c[CoveredRule::terminate], 2 * r.runs);  // each robot terminates once per run
  // On a path the robots never bounce nor tie: the certificate names both.
  LiveCertificate certificate;
  certificate.add(certify_live(Model(test::path(3), 1), "path", robots, runs_of(10)));
  EXPECT_THAT(certificate.summary("--max-runs"),
              HasSubstr("never reached: bounce (Algorithm 1 lines 2-3), least-used-tie (Algorithm 1 line 13)"));
}

TEST(Live, AsyncMessagesNameTheEventNotATime) {
  // Issue 20, defect 4: async departures said "at t = 0".
  Broken robots("highest port", highest_port);
  const LiveResult r = certify_live(Model(test::tree_from_parents({0, 0}), 2, *parse_variant("async")), "cherry",
                                    robots, runs_of(1000));
  ASSERT_TRUE(r.departure);
  EXPECT_THAT(r.departure->message, HasSubstr(fmt::format("at vertex 0 at event {} took", r.departure->time)));
  EXPECT_THAT(r.departure->message, Not(HasSubstr("t = ")));
}

}  // namespace
}  // namespace mrdfs
