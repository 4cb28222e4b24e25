// Option values shared by several subcommands, parsed with messages that name
// the option and what was expected.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>

#include "mrdfs/model/rules.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::cli {

// Returns the rules for --variant and --algorithm; throws InputError naming
// the unknown variant and listing the known ones.
Rules parse_rules(const std::string& variant, int algorithm);

// The --variant help text, from the table of rule variants.
std::string variant_help();

// Returns the graph of --graph FILE or --family SPEC (exactly one must be given).
Graph load_instance(const std::string& graph_file, const std::string& family);

// Parses --robots "K" or "A..B" (1 <= A <= B <= 254); throws InputError otherwise.
std::pair<std::size_t, std::size_t> parse_robot_range(const std::string& text);

}  // namespace mrdfs::cli
