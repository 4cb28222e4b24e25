// The settings of a sweep as a user writes them (`mrdfs verify`'s options,
// the Python module's verify()): robot counts, rule variants, reductions,
// limits, jobs and shard, parsed and checked into SweepOptions with messages
// that name the option and what was expected. The front ends parse their
// command lines and call these, so that both accept the same words.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs::checker {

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

// Parses --jobs: 0 (the default: one thread per core, at most kMaxJobs) or
// 1..kMaxJobs; throws InputError naming the text.
std::size_t parse_jobs(std::string_view text);

// Returns the deadline `seconds` (parse_seconds) from now for --time-limit:
// nullopt for 0 and for a limit that the clock cannot reach (infinity, or
// past the steady clock's range of about 292 years), which is no limit;
// throws InputError for what parse_seconds refuses.
std::optional<std::chrono::steady_clock::time_point> deadline_after(const std::string& seconds);

// Parses --variant (or the option named `option`): a comma-separated list of
// rule variants ('+' joins flags), in the order given, without repeats (a
// variant named twice, in any spelling, is kept once); throws InputError
// naming the option, the unknown one and listing the known ones.
std::vector<Rules> parse_variants(const std::string& text, const std::string& option = "--variant");

// A sweep's settings as text, each as `mrdfs verify` spells its option.
struct SweepSettings {
  std::string robots = "1..3";
  std::string variants = "canonical";
  std::string reductions = "robot-symmetry,automorphisms,partial-order";
  std::string max_states = "0";
  std::optional<std::string> max_memory;
  std::string time_limit = "0";
  std::string jobs = "0";
  std::string shard = "0/1";
};

// Returns the SweepOptions of the settings (the deadline counted from now);
// throws InputError naming the option for a bad value and for a reading no
// robot count can run (crash:f needs f + 1 robots: a request that leaves
// nothing to search is bad usage, though other counts of a sweep still run).
SweepOptions sweep_options(const SweepSettings& settings);

}  // namespace mrdfs::checker
