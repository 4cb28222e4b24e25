// Shared option parsing (see options.hpp).
#include "options.hpp"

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

}  // namespace mrdfs::cli
