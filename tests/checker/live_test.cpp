// In-process certification: the reference robots conform on every small
// instance under every announcement order; broken robots are rejected with
// the step, the robot and the rule named.
#include "mrdfs/checker/live.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../model/fixtures.hpp"

namespace mrdfs {
namespace {

using ::testing::HasSubstr;

TEST(Live, ReferenceRobotsConformUnderEveryAnnouncementOrder) {
  ReferenceImplementation robots;
  std::uint64_t runs = 0;
  for (std::size_t n = 1; n <= 5; ++n)
    for (const Graph& g : test::all_labelled_trees(n))
      for (std::size_t k = 1; k <= 2; ++k) {
        LiveResult r = certify_live(Model(g, k), "tree", robots, 100000);
        ASSERT_TRUE(r.conforms) << (r.departure ? r.departure->message : r.failure);
        EXPECT_TRUE(r.exhaustive);
        runs += r.runs;
      }
  Graph triangle = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}});
  Graph k4 = Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  for (const Graph& g : {triangle, k4})
    for (std::size_t k = 1; k <= 3; ++k) {
      LiveResult r = certify_live(Model(g, k), "graph", robots, 100000);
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
  LiveResult r = certify_live(Model(test::tree_from_parents({0, 0}), 2), "cherry", robots, 100);
  ASSERT_FALSE(r.conforms);
  ASSERT_TRUE(r.departure);
  EXPECT_EQ(r.departure->time, 0u);
  EXPECT_EQ(r.departure->robot, 1);
  EXPECT_THAT(r.departure->message, HasSubstr("least-used rule, Algorithm 1 line 13"));
  EXPECT_THAT(r.departure->device, HasSubstr("port 1 (to 2): 1 departure"));
}

TEST(Live, TerminatingAwayFromTheRootIsRejected) {
  Broken robots("terminates anywhere", terminate_anywhere);
  LiveResult r = certify_live(Model(test::path(2), 1), "path", robots, 10);
  ASSERT_TRUE(r.departure);
  EXPECT_EQ(r.departure->time, 2u);
  EXPECT_EQ(r.departure->vertex, 2u);
  EXPECT_THAT(r.departure->message, HasSubstr("terminated away from the root"));
}

}  // namespace
}  // namespace mrdfs
