// docs/claims.md and the registry must not drift apart: every claim of the
// registry has a row in the table of docs/claims.md, and every row names a
// registered claim, with the same scope.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {
namespace {

TEST(ClaimsDoc, TableListsExactlyTheRegisteredClaims) {
  std::ifstream in(std::string(MRDFS_DOCS_DIR) + "/claims.md");
  ASSERT_TRUE(in) << "cannot read docs/claims.md";
  std::map<std::string, std::string> documented;  // id -> scope
  // Rows of the first table look like "| `id` | scope ... | ...".
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    const bool row = line.rfind("| `", 0) == 0;
    if (!row) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    const std::size_t id_end = line.find('`', 3);
    ASSERT_NE(id_end, std::string::npos) << line;
    const std::string id = line.substr(3, id_end - 3);
    const std::size_t scope_begin = line.find("| ", id_end) + 2;
    const std::string scope = line.substr(scope_begin, line.find_first_of(",| ", scope_begin) - scope_begin);
    documented[id] = scope;
  }
  std::map<std::string, std::string> registered;
  for (const Claim& c : claims()) registered[std::string(c.id)] = std::string(checker::scope_name(c.scope));
  EXPECT_EQ(documented, registered);
}

}  // namespace
}  // namespace mrdfs::properties
