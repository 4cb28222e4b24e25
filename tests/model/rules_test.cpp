// The table of rule variants and its parser.
#include "mrdfs/model/rules.hpp"

#include <gtest/gtest.h>

namespace mrdfs {
namespace {

TEST(Rules, EveryNamedVariantParsesToItsFlagAndBack) {
  for (const RuleVariant& v : rule_variants()) {
    const std::string_view name = v.example.empty() ? v.name : v.example;
    auto rules = parse_variant(name);
    ASSERT_TRUE(rules.has_value()) << name;
    EXPECT_EQ(rules->variant_name(), name);
    if (v.flag) {
      EXPECT_TRUE((*rules).*(v.flag)) << v.name;
    }
    if (v.count) {
      const std::string_view digits = name.substr(name.find(':') + 1);
      EXPECT_EQ((*rules).*(v.count), std::stoi(std::string(digits))) << v.name;
    }
  }
}

TEST(Rules, CombinationsAndUnknownNames) {
  auto r = parse_variant("literal-bounce+interleaved");
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->literal_bounce);
  EXPECT_TRUE(r->interleaved);
  EXPECT_FALSE(r->no_preference);
  EXPECT_EQ(r->variant_name(), "literal-bounce+interleaved");
  EXPECT_FALSE(parse_variant("literal"));
  EXPECT_FALSE(parse_variant("canonical+"));
  EXPECT_EQ(parse_variant("canonical")->variant_name(), "canonical");
}

TEST(Rules, DurationsParsesComposesAndNamesBadCounts) {
  auto d = parse_variant("durations:3");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->durations, 3);
  EXPECT_TRUE(d->timed());
  EXPECT_EQ(d->longest_traversal(), 3u);
  EXPECT_EQ(Rules{}.longest_traversal(), 1u);
  EXPECT_EQ(d->variant_name(), "durations:3");
  auto combined = parse_variant("literal-bounce+durations:2+crash:1");
  ASSERT_TRUE(combined);
  EXPECT_TRUE(combined->literal_bounce);
  EXPECT_EQ(combined->crash, 1);
  EXPECT_EQ(combined->durations, 2);
  EXPECT_EQ(combined->variant_name(), "literal-bounce+crash:1+durations:2");
  EXPECT_EQ(parse_variant(combined->variant_name()), combined);
  EXPECT_TRUE(parse_variant("interleaved+durations:2"));
  for (const char* bad : {"durations:0", "durations:-1", "durations:x", "durations", "durations:255"}) {
    std::string error;
    EXPECT_FALSE(parse_variant(bad, Algorithm::graph, &error)) << bad;
    EXPECT_NE(error.find(std::string("'") + bad + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("1 to 254"), std::string::npos) << error;
  }
  for (const char* bad : {"async+durations:2", "durations:2+erase-finished:1"}) {
    std::string error;
    EXPECT_FALSE(parse_variant(bad, Algorithm::graph, &error)) << bad;
    EXPECT_NE(error.find(std::string("'") + bad + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("durations times traversals with a clock"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace mrdfs
