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

// Parses a non-negative integer given to `option`; throws InputError naming both.
std::uint64_t parse_count(const std::string& option, std::string_view text);

// Parses --robots: K, A..B or a comma-separated list of those (1 <= k <= 254),
// in the order given, without repeats; throws InputError otherwise.
std::vector<std::size_t> parse_robots(const std::string& text);

// Parses --robots "K" or "A..B" only (a range; the commands that loop over
// k from A to B); throws InputError otherwise.
std::pair<std::size_t, std::size_t> parse_robot_range(const std::string& text);

// Parses a number of seconds given to `option`: a decimal number >= 0, or
// "inf" (returned as infinity, as is a number too large for a double, e.g.
// 1e400); throws InputError naming both for anything else (nan, a negative
// number, text).
double parse_seconds(const std::string& option, std::string_view text);

// Parses --jobs: 0 (the default: one thread per core, at most
// checker::kMaxJobs) or 1..kMaxJobs; throws InputError naming the text.
std::size_t parse_jobs(std::string_view text);

// Returns the deadline `seconds` (parse_seconds) from now for --time-limit:
// nullopt for 0 and for a limit that the clock cannot reach (infinity, or
// past the steady clock's range of about 292 years), which is no limit;
// throws InputError for what parse_seconds refuses.
std::optional<std::chrono::steady_clock::time_point> deadline_after(const std::string& seconds);

// Returns a feed of the instances of the specs (the instance language), for
// the checker's sweeps; throws InputError on a bad spec.
checker::InstanceFeed instance_feed(const std::vector<std::string>& specs);
// Returns a feed of the instances of a source parsed already (so that a
// `file:` is read once: it may be a pipe).
checker::InstanceFeed instance_feed(std::shared_ptr<generators::InstanceSource> source);

// The largest report, checkpoint or other JSON file read (a report of the
// largest sweeps takes a few MiB): a larger file, or /dev/zero, is refused.
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t{256} << 20;

// Returns the text of a JSON file given to `option` (at most
// kMaxJsonFileBytes); throws InputError naming the option and the file.
std::string read_json_text(const std::string& option, const std::string& path);

// Reads a JSON file given to `option`; throws InputError naming the option,
// the file, and whether it is unreadable, too large or not JSON.
nlohmann::json read_json_file(const std::string& option, const std::string& path);

// Parses --variant (or the option named `option`): a comma-separated list of
// rule variants ('+' joins flags), in the order given, without repeats (a
// variant named twice, in any spelling, is kept once); throws InputError
// naming the option, the unknown one and listing the known ones.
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
