// Unit tests of the instance language: every error message names the token
// that is wrong and what was expected; every instance's name replays it;
// index= selects positions; specs stream in order, smallest first; the help
// and docs/instances.md list every family.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cerrno>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/generators/rooted_trees.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kFamilies = {"trees", "graphs", "path", "star", "spider",
                                            "caterpillar", "nary", "cycle", "complete", "grid",
                                            "long", "wide", "random-tree", "random-graph", "file"};

std::string parse_error(const std::vector<std::string>& specs) {
  try {
    InstanceSource::parse(specs);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << specs.front() << " was accepted";
  return {};
}

std::string parse_error(const std::string& spec) { return parse_error(std::vector<std::string>{spec}); }

std::vector<Instance> all_instances(const std::vector<std::string>& specs) {
  std::vector<Instance> instances;
  InstanceSource source = InstanceSource::parse(specs);
  for (Instance instance; source.next(instance);) instances.push_back(instance);
  return instances;
}

TEST(InstanceLanguage, BadSpecsNameTheTokenAndWhatWasExpected) {
  EXPECT_EQ(parse_error("trees:e=1..x"), "trees:e=1..x: 'x' is not a number (expected e=N or e=A..B)");
  EXPECT_EQ(parse_error("trees"), "trees: e is missing (expected e=N or e=A..B)");
  EXPECT_EQ(parse_error("trees:e=300"), "trees:e=300: e=300 is out of range (expected e in 0..253)");
  EXPECT_EQ(parse_error("trees:e=5..3"), "trees:e=5..3: '5..3' is an empty range (expected A..B with A <= B)");
  EXPECT_EQ(parse_error("trees:x=3"),
            "trees:x=3: 'x' is not a parameter of trees (expected e=..., index=I)");
  EXPECT_EQ(parse_error("trees:e"), "trees:e: 'e' needs a value (expected e=N or e=A..B)");
  EXPECT_EQ(parse_error("trees:e=1,e=2"), "trees:e=1,e=2: e is given twice (expected each parameter at most once)");
  EXPECT_EQ(parse_error("trees:e=1,,"), "trees:e=1,,: empty item between commas (expected NAME=N, NAME=A..B or FLAG)");
  EXPECT_EQ(parse_error("trees:e=99999999999999999999"),
            "trees:e=99999999999999999999: '99999999999999999999' is too large a number (expected e=N or e=A..B)");
  EXPECT_EQ(parse_error("graphs:n=3,bipartite=1"),
            "graphs:n=3,bipartite=1: 'bipartite' is a flag and takes no value (expected bipartite)");
  EXPECT_EQ(parse_error("graphs:n=4,bipartite,nonbipartite"),
            "graphs:n=4,bipartite,nonbipartite: bipartite and nonbipartite exclude each other (expected at most one of them)");
  EXPECT_EQ(parse_error("graphs:n=11"), "graphs:n=11: n=11 is out of range (expected n in 1..10)");
  EXPECT_EQ(parse_error("long:e=1..5,branches=3"),
            "long:e=1..5,branches=3: at e=1,branches=3: branches=3 is more than e=1 (expected branches <= e)");
  EXPECT_EQ(parse_error("nary:N=10,r=10"),
            "nary:N=10,r=10: the instance has more than 1000000 vertices (expected at most 1000000)");
  EXPECT_EQ(parse_error("random-graph:n=5,edges=3"),
            "random-graph:n=5,edges=3: edges=3 is impossible for a connected graph on 5 vertices (expected edges in 4..10)");
  EXPECT_EQ(parse_error("grid:w=1..10000,h=1..10000"),
            "grid:w=1..10000,h=1..10000: the ranges give more than 1000000 parameter combinations (expected smaller ranges)");
  EXPECT_EQ(parse_error("file:"), "file:: the file path is missing (expected file:PATH)");
  EXPECT_EQ(parse_error(""), "'': empty instance spec (expected FAMILY[:ITEM,...], e.g. trees:e=1..8)");
  EXPECT_EQ(parse_error("trees:e=5,index=20"),
            "trees:e=5,index=20: index 20 is past the end: the rest of the spec names 20 instances (expected index in 0..19)");
  EXPECT_EQ(parse_error("graphs:n=3,edges=0,index=0"),
            "graphs:n=3,edges=0,index=0: index 0 is past the end: the rest of the spec names 0 instances (expected a spec that names some instance)");
  EXPECT_EQ(parse_error("trees:e=5,index=x"), "trees:e=5,index=x: 'x' is not a number (expected index=I, I a position from 0)");
  // The second spec is wrong: the message names it, not the first.
  EXPECT_EQ(parse_error(std::vector<std::string>{"trees:e=2", "stars:n=3"}).substr(0, 30), "stars:n=3: unknown family 'sta");
}

TEST(InstanceLanguage, UnknownFamilyListsExactlyTheFamilies) {
  std::string expected = "foo:n=3: unknown family 'foo' (expected one of ";
  for (std::size_t i = 0; i < kFamilies.size(); ++i) expected += (i ? ", " : "") + kFamilies[i];
  EXPECT_EQ(parse_error("foo:n=3"), expected + ")");
}

TEST(InstanceLanguage, EveryNameReplaysItsInstanceThroughSingleInstance) {
  const std::vector<std::string> specs = {
      "trees:e=0..6",          "graphs:n=1..5,nonbipartite", "graphs:n=4,edges=3..4",
      "path:n=0..3",           "star:n=2..3",                "spider:legs=2..3,length=1..2",
      "caterpillar:spine=1..2,legs=0..1", "nary:N=1..3,r=0..2", "cycle:n=3..5",
      "complete:n=1..4",       "grid:w=1..3,h=2",            "long:e=7..8,seed=1..3",
      "wide:e=9,radius=2..3,seed=5..6", "random-tree:e=4,seed=1..4", "random-graph:n=4..5,edges=5,seed=2..3"};
  std::size_t checked = 0;
  for (const Instance& instance : all_instances(specs)) {
    EXPECT_EQ(single_instance(instance.name), instance.graph) << instance.name;
    ++checked;
  }
  EXPECT_GT(checked, 150u);
}

TEST(InstanceLanguage, NamesAreTheDocumentedSpecs) {
  const auto instances = all_instances({"trees:e=2", "nary:N=2,r=3", "wide:e=40,seed=7", "random-graph:n=5,edges=6"});
  ASSERT_EQ(instances.size(), 5u);
  EXPECT_EQ(instances[0].name, "trees:e=2,index=0");
  EXPECT_EQ(instances[1].name, "trees:e=2,index=1");
  EXPECT_EQ(instances[2].name, "nary:N=2,r=3");
  EXPECT_EQ(instances[3].name, "wide:e=40,radius=3,seed=7");  // defaults are written out
  EXPECT_EQ(instances[4].name, "random-graph:n=5,edges=6,seed=1");
  EXPECT_EQ(instances[2].family, "nary");
  EXPECT_EQ(instances[2].size, 14u);
  EXPECT_EQ(instances[4].size, 5u);  // a graph family counts vertices
}

TEST(InstanceLanguage, SingleInstanceRejectsSpecsOfNoneOrSeveral) {
  try {
    single_instance("trees:e=3");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "trees:e=3: names more than one instance (trees:e=3,index=0, trees:e=3,index=1, ...; "
              "expected exactly one: give single values or index=I)");
  }
  EXPECT_THROW(single_instance("trees:e=300"), InputError);
  EXPECT_EQ(single_instance("trees:e=3,index=3"), star(3));
  EXPECT_EQ(single_instance("nary:N=2,r=1"), star(2));
}

TEST(InstanceLanguage, IndexSelectsAPositionOfTheRestOfTheSpecFromZero) {
  const auto five = all_instances({"trees:e=5"});
  ASSERT_EQ(five.size(), 20u);
  EXPECT_EQ(single_instance("trees:e=5,index=17"), five[17].graph);
  EXPECT_EQ(single_instance("trees:e=5,index=0"), path(5));
  // Over a range the position counts through all of it: 1 + 2 trees come before e=3.
  EXPECT_EQ(single_instance("trees:e=1..3,index=3"), path(3));
  // With filters it counts the filtered stream; the name gives the unfiltered position.
  const auto nontrees = all_instances({"graphs:n=4,nontree"});
  const auto picked = all_instances({"graphs:n=4,nontree,index=2"});
  ASSERT_EQ(picked.size(), 1u);
  EXPECT_EQ(picked[0].name, nontrees[2].name);
  EXPECT_EQ(InstanceSource::parse({"graphs:n=4,nontree,index=2"}).count(), 1u);
  const auto seeds = all_instances({"wide:e=10,seed=1..10,index=4"});
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(seeds[0].name, "wide:e=10,radius=3,seed=5");
}

TEST(InstanceLanguage, SpecsStreamInOrderSmallestFirstWithSeedsInnermost) {
  std::vector<std::string> names;
  for (const Instance& instance : all_instances({"nary:N=2..3,r=1..2", "star:n=1", "wide:e=5..6,seed=1..2"}))
    names.push_back(instance.name);
  EXPECT_EQ(names, (std::vector<std::string>{"nary:N=2,r=1", "nary:N=3,r=1", "nary:N=2,r=2", "nary:N=3,r=2",
                                             "star:n=1", "wide:e=5,radius=3,seed=1", "wide:e=5,radius=3,seed=2",
                                             "wide:e=6,radius=3,seed=1", "wide:e=6,radius=3,seed=2"}));
  std::size_t previous = 0;
  for (const Instance& instance : all_instances({"trees:e=1..6"})) {
    EXPECT_GE(instance.size, previous);
    previous = instance.size;
  }
}

TEST(InstanceLanguage, CountsAddUpOverSpecs) {
  EXPECT_EQ(InstanceSource::parse({"trees:e=12"}).count(), 12486u);
  EXPECT_EQ(InstanceSource::parse({"trees:e=1..3", "graphs:n=4", "wide:e=40,seed=1..100", "cycle:n=3..9"}).count(),
            1u + 2 + 4 + 11 + 100 + 7);
  EXPECT_EQ(InstanceSource::parse({"random-tree:e=3,seed=0..18446744073709551615"}).count(), std::nullopt);
  EXPECT_EQ(InstanceSource::parse({"trees:e=200"}).count(), std::nullopt);
  EXPECT_EQ(InstanceSource::parse({"trees:e=12,index=5"}).count(), 1u);
}

// Issue 20, defect 9: counts past 2^64 are exact (`mrdfs generate --count`
// enumerated them, and hung), and so is the count of each family and size.
TEST(InstanceLanguage, CountsArePreciseOfAnySize) {
  using Big = boost::multiprecision::cpp_int;
  EXPECT_EQ(InstanceSource::parse({"trees:e=47"}).exact_count(), Big("51842285219378800562"));  // OEIS A000081(48)
  EXPECT_EQ(InstanceSource::parse({"trees:e=46"}).count(), 18103111141539779470u);         // A000081(47)
  EXPECT_EQ(InstanceSource::parse({"random-tree:e=3,seed=0..18446744073709551615"}).exact_count(),
            Big(1) << 64);
  EXPECT_EQ(exact_rooted_tree_count(253).str().size(), 116u);
  EXPECT_EQ(exact_rooted_tree_count(253).str().substr(0, 10), "3858939796");
  EXPECT_EQ(InstanceSource::parse({"trees:e=1..3", "graphs:n=4", "trees:e=200"}).exact_count(),
            Big(7 + 11) + exact_rooted_tree_count(200));
}

TEST(InstanceLanguage, ClassesCountEachFamilyAndSizeInFeedOrder) {
  const std::vector<InstanceClassCount> classes =
      InstanceSource::parse({"trees:e=2..3", "path:n=2..3", "graphs:n=3", "wide:e=5..6,radius=3,seed=1..4",
                             "trees:e=5,index=3", "star:n=4,index=0"})
          .classes();
  std::vector<std::tuple<std::string, std::size_t, std::string>> got;
  for (const InstanceClassCount& c : classes) got.emplace_back(c.family, c.size, c.count.str());
  const std::vector<std::tuple<std::string, std::size_t, std::string>> expected{
      {"trees", 2, "2"}, {"trees", 3, "4"}, {"path", 2, "1"}, {"path", 3, "1"}, {"graphs", 3, "3"},
      {"wide", 5, "4"},  {"wide", 6, "4"},  {"trees", 5, "1"}, {"star", 4, "1"}};
  EXPECT_EQ(got, expected);
}

TEST(InstanceLanguage, SourcesAreMovableInTheMiddleOfAStream) {
  InstanceSource source = InstanceSource::parse({"trees:e=4", "graphs:n=3"});
  Instance instance;
  ASSERT_TRUE(source.next(instance));
  InstanceSource moved = std::move(source);
  std::vector<std::string> names;
  while (moved.next(instance)) names.push_back(instance.name);
  EXPECT_EQ(names.size(), 8u + 3u);
  EXPECT_EQ(names.front(), "trees:e=4,index=1");
  EXPECT_EQ(names.back(), "graphs:n=3,index=2");
  InstanceSource assigned = InstanceSource::parse({"star:n=2"});
  assigned = std::move(moved);
  EXPECT_FALSE(assigned.next(instance));
}

TEST(InstanceLanguage, GengIsReapedWhetherAStreamEndsOrIsDropped) {
  {
    InstanceSource source = InstanceSource::parse({"graphs:n=9"});
    Instance instance;
    ASSERT_TRUE(source.next(instance));  // geng runs now
    EXPECT_EQ(instance.name, "graphs:n=9,index=0");
  }
  int status = 0;
  EXPECT_EQ(waitpid(-1, &status, WNOHANG), -1) << "a geng process was left behind";
  EXPECT_EQ(errno, ECHILD);
  EXPECT_EQ(all_instances({"graphs:n=4"}).size(), 11u);
  EXPECT_EQ(waitpid(-1, &status, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(InstanceLanguage, HelpAndDocsListEveryFamily) {
  const std::string help(instance_language_help());
  std::ifstream docs(std::string(MRDFS_SOURCE_DIR) + "/docs/instances.md");
  ASSERT_TRUE(docs) << "docs/instances.md";
  const std::string text{std::istreambuf_iterator<char>(docs), std::istreambuf_iterator<char>()};
  for (const std::string& family : kFamilies) {
    EXPECT_THAT(help, HasSubstr("\n  " + family + " ")) << family;
    EXPECT_THAT(text, HasSubstr("`" + family + "`")) << family;
  }
  EXPECT_THAT(help, HasSubstr("index=I"));
}

}  // namespace
}  // namespace mrdfs::generators
