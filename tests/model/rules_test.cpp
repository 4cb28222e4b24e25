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
      EXPECT_EQ((*rules).*(v.count), 1) << v.name;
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

}  // namespace
}  // namespace mrdfs
