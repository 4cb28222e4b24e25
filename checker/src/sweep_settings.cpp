// A sweep's settings parsed and checked (sweep_settings.hpp).
#include "mrdfs/checker/sweep_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <thread>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

std::uint64_t parse_count(const std::string& option, std::string_view text) {
  std::uint64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw InputError(fmt::format("{} {}: expected a non-negative integer", option, text));
  return value;
}

std::vector<std::size_t> parse_robots(const std::string& text) {
  std::vector<std::size_t> out;
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const std::size_t dots = item.find("..");
    auto number = [&](std::string_view part) -> std::size_t {
      if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos || part.size() > 4)
        throw InputError(fmt::format("--robots {}: '{}' is not a number (expected K, A..B or a comma-separated "
                                     "list of those, e.g. 1..3)",
                                     text, part));
      return static_cast<std::size_t>(parse_count("--robots", part));
    };
    const std::size_t from = number(item.substr(0, dots));
    const std::size_t to = dots == std::string_view::npos ? from : number(item.substr(dots + 2));
    if (from < 1) throw InputError(fmt::format("--robots {}: the number of robots k must be at least 1", text));
    if (to < from) throw InputError(fmt::format("--robots {}: empty range ({} > {})", text, from, to));
    if (to > kMaxRobots) throw InputError(fmt::format("--robots {}: at most {} robots are supported", text, kMaxRobots));
    for (std::size_t k = from; k <= to; ++k)
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return out;
}

std::pair<std::size_t, std::size_t> parse_robot_range(const std::string& text) {
  if (text.find(',') != std::string::npos)
    throw InputError(fmt::format("--robots {}: expected K or A..B here (this command runs k = A, A+1, ..., B)", text));
  const std::vector<std::size_t> robots = parse_robots(text);
  return {robots.front(), robots.back()};
}

double parse_seconds(const std::string& option, std::string_view text) {
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool whole = !text.empty() && end == text.data() + text.size();
  // Out of range without a minus sign is too large (1e400), not too small
  // (1e-400, refused below): longer than any clock counts.
  if (whole && error == std::errc::result_out_of_range && text.find('-') == std::string_view::npos)
    return std::numeric_limits<double>::infinity();
  if (!whole || error != std::errc() || std::isnan(value) || value < 0)
    throw InputError(fmt::format("{} {}: expected a number of seconds >= 0, or inf", option, text));
  return value;
}

std::size_t parse_jobs(std::string_view text) {
  const std::uint64_t jobs = parse_count("--jobs", text);
  if (jobs > kMaxJobs)
    throw InputError(fmt::format("--jobs {}: at most {} worker threads (0: one per core)", text, kMaxJobs));
  if (jobs != 0) return static_cast<std::size_t>(jobs);
  return std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, kMaxJobs);
}

std::optional<std::chrono::steady_clock::time_point> deadline_after(const std::string& text) {
  const double seconds = parse_seconds("--time-limit", text);
  if (seconds == 0) return std::nullopt;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point now = Clock::now();
  // The limit in the clock's ticks, if it fits before the clock's end.
  const double ticks = std::chrono::duration<double, Clock::period>(std::chrono::duration<double>(seconds)).count();
  const double room = static_cast<double>((Clock::time_point::max() - now).count());
  if (!(ticks < room)) return std::nullopt;
  return now + Clock::duration(static_cast<Clock::rep>(ticks));
}

std::vector<Rules> parse_variants(const std::string& text, const std::string& option) {
  std::vector<Rules> out;
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string name(rest.substr(0, comma));
    std::string why;
    std::optional<Rules> rules = parse_variant(name, Algorithm::graph, &why);
    if (!rules) {
      std::string names;
      for (const RuleVariant& v : rule_variants())
        names += (names.empty() ? "" : ", ") + std::string(v.example.empty() ? v.name : v.example);
      throw InputError(fmt::format("{} {}: {} (expected a comma-separated list of {}, or several joined "
                                   "by '+')",
                                   option, text, why, names));
    }
    // A variant named twice (or in another spelling: crash:1+async is
    // async+crash:1) is searched once, as --robots drops repeats.
    if (std::none_of(out.begin(), out.end(),
                     [&](const Rules& r) { return r.variant_name() == rules->variant_name(); }))
      out.push_back(*rules);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return out;
}

namespace {

// Refuses a reading that no robot count of the sweep can run (crash:f needs
// f + 1 robots, so that one survives).
void require_runnable_readings(const SweepOptions& options, const std::string& robots_text) {
  for (const Rules& rules : options.variants) {
    bool any = false;
    for (std::size_t k : options.robots) any |= rules.crash < k;
    if (!any)
      throw InputError(fmt::format("--variant {} with --robots {}: crash:{} needs at least {} robots (at least one "
                                   "survives)",
                                   rules.variant_name(), robots_text, rules.crash, rules.crash + 1));
  }
}

// Parses --reductions; an empty list, or an empty name in one, is a slip, not "none".
Reductions parse_reduction_list(const std::string& text) {
  std::optional<Reductions> reductions = parse_reductions(text);
  const bool empty_name =
      text.empty() || text.front() == ',' || text.back() == ',' || text.find(",,") != std::string::npos;
  if (!reductions || empty_name) {
    std::string names;
    for (std::string_view n : reduction_names()) names += (names.empty() ? "" : ", ") + std::string(n);
    throw InputError(fmt::format("--reductions '{}': expected 'none' or a comma-separated list of {}", text, names));
  }
  return *reductions;
}

// Parses --shard i/N (0 <= i < N).
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard " + text + ": expected i/N with 0 <= i < N");
  const std::size_t index = parse_count("--shard", std::string_view(text).substr(0, slash));
  const std::size_t count = parse_count("--shard", std::string_view(text).substr(slash + 1));
  if (count == 0 || index >= count) throw InputError("--shard " + text + ": expected i/N with 0 <= i < N");
  return {index, count};
}

}  // namespace

SweepOptions sweep_options(const SweepSettings& s) {
  SweepOptions options;
  options.robots = parse_robots(s.robots);
  options.variants = parse_variants(s.variants);
  require_runnable_readings(options, s.robots);
  options.reductions = parse_reduction_list(s.reductions);
  options.max_states = parse_count("--max-states", s.max_states);
  if (s.max_memory && !(options.max_memory = parse_memory_size(*s.max_memory).value_or(0)))
    throw InputError("--max-memory " + *s.max_memory + ": expected a positive size such as 800M or 2G");
  options.deadline = deadline_after(s.time_limit);
  options.jobs = parse_jobs(s.jobs);
  std::tie(options.shard_index, options.shard_count) = parse_shard(s.shard);
  return options;
}

}  // namespace mrdfs::checker
