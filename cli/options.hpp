// Option values shared by several subcommands, parsed with messages that name
// the option and what was expected.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <utility>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/checker/sweep_settings.hpp"
#include "mrdfs/generators/feeds.hpp"
#include "mrdfs/generators/instances.hpp"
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

// The sweeps' settings are checker/'s (sweep_settings.hpp), their feeds
// generators/' (feeds.hpp).
using checker::deadline_after;
using checker::parse_count;
using checker::parse_jobs;
using checker::parse_robot_range;
using checker::parse_robots;
using checker::parse_seconds;
using checker::parse_variants;
using generators::instance_feed;

// The largest report, checkpoint or other JSON file read (a report of the
// largest sweeps takes a few MiB): a larger file, or /dev/zero, is refused.
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t{256} << 20;

// Returns the text of a JSON file given to `option` (at most
// kMaxJsonFileBytes); throws InputError naming the option and the file.
std::string read_json_text(const std::string& option, const std::string& path);

// Reads a JSON file given to `option`; throws InputError naming the option,
// the file, and whether it is unreadable, too large or not JSON.
nlohmann::json read_json_file(const std::string& option, const std::string& path);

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
