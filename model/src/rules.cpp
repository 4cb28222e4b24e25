// The table of rule variants and its parser (see rules.hpp).
#include "mrdfs/model/rules.hpp"

#include <array>

namespace mrdfs {

namespace {

constexpr std::array kVariants{
    RuleVariant{"canonical", "SEMANTICS.md exactly: arrivals order-free, then ordered choices with "
                             "the least-used rule; a bounce does not change \"last left\"",
                nullptr},
    RuleVariant{"literal-bounce",
                "a bounce counts as leaving: it sets \"last left v\" := the bounce edge "
                "(Algorithm 1, line 2, read literally)",
                &Rules::literal_bounce},
    RuleVariant{"no-preference",
                "any eligible edge may be taken: the least-used preference of Algorithm 1, "
                "line 13 is dropped",
                &Rules::no_preference},
    RuleVariant{"interleaved",
                "at each vertex the arriving robots are processed one at a time in announcement "
                "order, each doing its arrival update and then its choice",
                &Rules::interleaved},
    RuleVariant{"compact-device",
                "the device keeps per exit only \"a robot entered through it\" or its departure "
                "count; each robot remembers its own entrance and last-left edges",
                &Rules::compact_device},
};

constexpr std::array kMutations{
    MutationInfo{Mutation::no_least_used, "no-least-used",
                 "any eligible edge may be taken (Algorithm 1 line 13's preference dropped)"},
    MutationInfo{Mutation::bounce_not_finished, "bounce-not-finished",
                 "a bounce does not mark its edge finished (Algorithm 1 line 3)"},
    MutationInfo{Mutation::return_not_finished, "return-not-finished",
                 "a return does not mark its edge finished (Algorithm 1 line 10)"},
    MutationInfo{Mutation::others_entrances_eligible, "others-entrances-eligible",
                 "other robots' original entrance edges count as eligible (Algorithm 1 line 12)"},
    MutationInfo{Mutation::most_used, "most-used",
                 "robots prefer the eligible edge with the most departures (Algorithm 1 line 13 reversed)"},
    MutationInfo{Mutation::terminate_anywhere, "terminate-anywhere",
                 "a robot with no eligible edge terminates even away from the root (Algorithm 1 line 15)"},
};

}  // namespace

std::span<const MutationInfo> mutations() { return kMutations; }

std::span<const RuleVariant> rule_variants() { return kVariants; }

std::string Rules::variant_name() const {
  std::string name;
  for (const RuleVariant& v : kVariants) {
    if (v.flag == nullptr || !(this->*(v.flag))) continue;
    if (!name.empty()) name += '+';
    name += v.name;
  }
  if (mutation != Mutation::none)
    for (const MutationInfo& m : kMutations)
      if (m.mutation == mutation) {
        if (!name.empty()) name += '+';
        name += "mutant:";
        name += m.name;
      }
  return name.empty() ? std::string("canonical") : name;
}

std::optional<Rules> parse_variant(std::string_view text, Algorithm algorithm) {
  Rules rules;
  rules.algorithm = algorithm;
  if (text == "canonical") return rules;
  while (!text.empty()) {
    std::size_t plus = text.find('+');
    std::string_view name = text.substr(0, plus);
    bool found = false;
    for (const RuleVariant& v : kVariants) {
      if (v.name == name && v.flag != nullptr) {
        rules.*(v.flag) = true;
        found = true;
      }
    }
    if (!found) return std::nullopt;
    text = plus == std::string_view::npos ? std::string_view{} : text.substr(plus + 1);
  }
  return rules;
}

}  // namespace mrdfs
