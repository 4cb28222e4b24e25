// Option values shared by several subcommands, parsed with messages that name
// the option and what was expected.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <utility>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/sweep.hpp"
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

// Parses a non-negative integer given to `option`; throws InputError naming both.
std::uint64_t parse_count(const std::string& option, std::string_view text);

// Parses --robots: K, A..B or a comma-separated list of those (1 <= k <= 254),
// in the order given, without repeats; throws InputError otherwise.
std::vector<std::size_t> parse_robots(const std::string& text);

// Parses --robots "K" or "A..B" only (a range; the commands that loop over
// k from A to B); throws InputError otherwise.
std::pair<std::size_t, std::size_t> parse_robot_range(const std::string& text);

// Returns the deadline `seconds` from now for --time-limit (nullopt for 0, no
// limit); throws InputError if seconds < 0.
std::optional<std::chrono::steady_clock::time_point> deadline_after(double seconds);

// Returns a feed of the instances of the specs (the instance language), for
// the checker's sweeps; throws InputError on a bad spec.
checker::InstanceFeed instance_feed(const std::vector<std::string>& specs);

// Reads a JSON file given to `option`; throws InputError naming the option,
// the file, and whether it is unreadable or not JSON.
nlohmann::json read_json_file(const std::string& option, const std::string& path);

// Parses --variant (or the option named `option`): a comma-separated list of
// rule variants ('+' joins flags); throws InputError naming the option, the
// unknown one and listing the known ones.
std::vector<Rules> parse_variants(const std::string& text, const std::string& option = "--variant");

// Adds -k/--robots to a subcommand: what it means in every one, the number of
// robots k (or, where the command runs several, K, A..B or a list of those).
template <class T>
CLI::Option* add_robots_option(CLI::App& command, T& robots, const std::string& help) {
  return command.add_option("-k,--robots", robots, help);
}

// Adds --json FILE to a subcommand: what it means in every one, write the
// command's JSON report (`what`) to FILE, atomically; FILE '-' is stdout.
inline CLI::Option* add_json_option(CLI::App& command, std::string& path, const std::string& what) {
  return command.add_option("--json", path, "Write " + what + " as JSON to FILE (atomically; '-': to stdout)")
      ->type_name("FILE");
}

}  // namespace mrdfs::cli
