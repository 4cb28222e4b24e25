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

}  // namespace mrdfs::cli
