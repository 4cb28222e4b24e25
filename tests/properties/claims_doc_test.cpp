// docs/claims.md and the registry must not drift apart: every claim of the
// registry has a row in the table of docs/claims.md, and every row names a
// registered claim, with the same scope.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <map>
#include <sstream>

#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {
namespace {

TEST(ClaimsDoc, TableListsExactlyTheRegisteredClaims) {
  std::ifstream in(std::string(MRDFS_DOCS_DIR) + "/claims.md");
  ASSERT_TRUE(in) << "cannot read docs/claims.md";
  std::map<std::string, std::string> documented;  // id -> scope
  std::string line;
  const std::regex row(R"(^\| `([a-z0-9-]+)` \| (trees|graphs)[^|]*\| )");
  std::smatch m;
  bool in_first_table = false, done = false;
  while (std::getline(in, line) && !done) {
    if (std::regex_search(line, m, row)) {
      in_first_table = true;
      documented[m[1]] = m[2];
    } else if (in_first_table && line.rfind("|", 0) != 0) {
      done = true;
    }
  }
  std::map<std::string, std::string> registered;
  for (const Claim& c : claims()) registered[std::string(c.id)] = std::string(checker::scope_name(c.scope));
  EXPECT_EQ(documented, registered);
}

}  // namespace
}  // namespace mrdfs::properties
