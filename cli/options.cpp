// Shared option parsing (see options.hpp).
#include "options.hpp"

#include <fmt/format.h>

#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::cli {

Rules parse_rules(const std::string& variant, int algorithm) {
  if (algorithm != 1 && algorithm != 2)
    throw InputError(fmt::format("--algorithm {}: expected 1 (graphs) or 2 (trees)", algorithm));
  auto rules = parse_variant(variant, static_cast<Algorithm>(algorithm));
  if (!rules) {
    std::string names;
    for (const RuleVariant& v : rule_variants()) names += (names.empty() ? "" : ", ") + std::string(v.name);
    throw InputError(fmt::format("--variant {}: unknown rule variant (expected one of {}, or several "
                                 "joined by '+')",
                                 variant, names));
  }
  return *rules;
}

std::string variant_help() {
  std::string text = "Rule variant (SEMANTICS.md); several may be joined by '+':";
  for (const RuleVariant& v : rule_variants()) text += fmt::format("\n  {:<15} {}", v.name, v.summary);
  return text;
}

Graph load_instance(const std::string& graph_file, const std::string& family) {
  if (graph_file.empty() == family.empty())
    throw InputError("give exactly one of --graph FILE and --family SPEC");
  if (!graph_file.empty()) return generators::read_graph_file(graph_file);
  return generators::single_instance(family);
}

std::pair<std::size_t, std::size_t> parse_robot_range(const std::string& text) {
  auto number = [&](const std::string& part) -> std::size_t {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 4)
      throw InputError(fmt::format("--robots {}: '{}' is not a number (expected K or A..B, e.g. 1..3)", text,
                                   part));
    return std::stoul(part);
  };
  std::size_t dots = text.find("..");
  std::size_t a = number(dots == std::string::npos ? text : text.substr(0, dots));
  std::size_t b = dots == std::string::npos ? a : number(text.substr(dots + 2));
  if (a < 1) throw InputError(fmt::format("--robots {}: the number of robots k must be at least 1", text));
  if (b < a) throw InputError(fmt::format("--robots {}: empty range ({} > {})", text, a, b));
  if (b > kMaxRobots)
    throw InputError(fmt::format("--robots {}: at most {} robots are supported", text, kMaxRobots));
  return {a, b};
}

}  // namespace mrdfs::cli
