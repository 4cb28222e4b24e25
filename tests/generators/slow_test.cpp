// The larger exhaustive counts, labelled `slow` (CI leaves them out): rooted
// connected graphs on 8 vertices (OEIS A126100) and rooted trees with 15 to 18
// edges (OEIS A000081).
#include <gtest/gtest.h>

#include "mrdfs/generators/instances.hpp"
#include "mrdfs/generators/rooted_trees.hpp"

namespace mrdfs::generators {
namespace {

TEST(RootedGraphsSlow, EightVerticesGive72489RootedGraphs) {
  InstanceSource source = InstanceSource::parse({"graphs:n=8"});
  EXPECT_EQ(source.count(), 72489u);
  std::uint64_t streamed = 0;
  for (Instance instance; source.next(instance); ++streamed) ASSERT_EQ(instance.graph.vertex_count(), 8u);
  EXPECT_EQ(streamed, 72489u);
}

TEST(RootedTreesSlow, FifteenToEighteenEdgesMatchA000081) {
  const std::uint64_t expected[] = {235381, 634847, 1721159, 4688676};
  for (std::size_t e = 15; e <= 18; ++e) {
    RootedTreeEnumerator trees(e);
    std::uint64_t count = 1;
    while (trees.advance()) ++count;
    EXPECT_EQ(count, expected[e - 15]) << "e=" << e;
  }
}

TEST(RootedTreesSlow, FifteenEdgesStreamAsInstances) {
  InstanceSource source = InstanceSource::parse({"trees:e=15"});
  std::uint64_t streamed = 0;
  for (Instance instance; source.next(instance); ++streamed) ASSERT_TRUE(instance.graph.is_tree());
  EXPECT_EQ(streamed, 235381u);
}

}  // namespace
}  // namespace mrdfs::generators
