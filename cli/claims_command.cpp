// `mrdfs claims`: the catalogue of the paper's claims the checker verifies,
// from the one registry table (properties/registry.cpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "options.hpp"
#include "output.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::cli {

void register_claims(CLI::App& app) {
  auto json = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "claims",
      "List the paper's claims that `mrdfs verify --claims` checks: id, scope (trees or graphs),\n"
      "when it is checked, and the statement or reading encoded (docs/claims.md).");
  add_json_option(*cmd, *json, "the catalogue (with '-' it is all that is printed)");
  cmd->footer(exit_status({{0, "the catalogue was printed (and written)"}, {2, "bad usage, or --json cannot be written"}}));
  cmd->callback([json] {
    if (!json->empty()) {
      nlohmann::json out = nlohmann::json::array();
      for (const properties::Claim& c : properties::claims())
        out.push_back({{"id", c.id},
                       {"scope", std::string(checker::scope_name(c.scope))},
                       {"when", c.when},
                       {"statement", c.statement}});
      write_file_atomically(*json, [&](std::ostream& stream) { stream << out.dump(2) << '\n'; });
    }
    if (*json != "-") {
      for (const properties::Claim& c : properties::claims())
        std::cout << fmt::format("{:<18} [{}] checked {}\n    {}\n", c.id, checker::scope_name(c.scope), c.when,
                                 c.statement);
    }
    throw CommandResult{0};
  });
}

}  // namespace mrdfs::cli
