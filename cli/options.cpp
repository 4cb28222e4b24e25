// Shared option parsing (see options.hpp).
#include "options.hpp"

#include "mrdfs/generators/automorphisms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <thread>

#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::cli {

Rules parse_rules(const std::string& variant, int algorithm) {
  if (algorithm != 1 && algorithm != 2)
    throw InputError(fmt::format("--algorithm {}: expected 1 (graphs) or 2 (trees)", algorithm));
  std::string why;
  auto rules = parse_variant(variant, static_cast<Algorithm>(algorithm), &why);
  if (!rules) {
    std::string names;
    for (const RuleVariant& v : rule_variants())
      names += (names.empty() ? "" : ", ") + std::string(v.example.empty() ? v.name : v.example);
    throw InputError(fmt::format("--variant {}: {} (expected one of {}, or several joined by '+')", variant, why,
                                 names));
  }
  return *rules;
}

std::string variant_help() {
  std::string text = "Rule variant (SEMANTICS.md); several may be joined by '+':";
  for (const RuleVariant& v : rule_variants())
    text += fmt::format("\n  {:<17} {}", v.example.empty() ? v.name : v.example, v.summary);
  return text;
}

Graph load_instance(const std::string& graph_file, const std::string& family) {
  if (graph_file.empty() == family.empty())
    throw InputError("give exactly one of --graph FILE and --family SPEC");
  if (!graph_file.empty()) return generators::read_graph_file(graph_file);
  return generators::single_instance(family);
}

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
  if (jobs > checker::kMaxJobs)
    throw InputError(fmt::format("--jobs {}: at most {} worker threads (0: one per core)", text, checker::kMaxJobs));
  if (jobs != 0) return static_cast<std::size_t>(jobs);
  return std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, checker::kMaxJobs);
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

checker::InstanceFeed instance_feed(const std::vector<std::string>& specs) {
  return instance_feed(std::make_shared<generators::InstanceSource>(generators::InstanceSource::parse(specs)));
}

checker::InstanceFeed instance_feed(std::shared_ptr<generators::InstanceSource> source) {
  return [source](checker::SweepInstance& out) {
    generators::Instance instance{"", 0, "", Graph::from_edges(1, {})};
    if (!source->next(instance)) return false;
    out.family = std::move(instance.family);
    out.size = instance.size;
    out.name = std::move(instance.name);
    out.graph = std::move(instance.graph);
    out.automorphisms.clear();
    if (!out.graph.is_tree()) out.automorphisms = generators::root_fixing_automorphisms(out.graph);
    return true;
  };
}

std::string read_json_text(const std::string& option, const std::string& path) {
  return generators::read_text_file(path, kMaxJsonFileBytes, option.empty() ? path : option + " " + path);
}

nlohmann::json read_json_file(const std::string& option, const std::string& path) {
  const std::string text = read_json_text(option, path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{} {}: not JSON ({})", option, path, e.what()));
  }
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

}  // namespace mrdfs::cli
