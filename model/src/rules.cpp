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
    RuleVariant{"async",
                "no clock: one robot's event at a time (choose at a vertex, or arrive at the end of "
                "an edge) in any interleaving; claims measure work (edge traversals), not time",
                &Rules::async},
    RuleVariant{"crash",
                "crash:F: before any step (or event), any robot that has not terminated may crash and "
                "stop forever where it is; at most F robots crash (F <= k - 1)",
                nullptr, &Rules::crash, "crash:1"},
    RuleVariant{"erase-finished",
                "erase-finished:M: before any step (or event) an adversary may clear one finished mark "
                "at any vertex, at most M times in a run (erase-finished:inf: no limit); no clock",
                nullptr, &Rules::erase_finished, "erase-finished:1"},
    RuleVariant{"durations",
                "durations:D: the synchronous clock, but every traversal (a bounce's way back included) takes 1 to "
                "D time units, chosen per traversal; durations:1 is the synchronous model",
                nullptr, &Rules::durations, "durations:3", 1},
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
    MutationInfo{Mutation::never_terminate, "never-terminate",
                 "a robot at the root with no eligible edge leaves again by port 0 instead of terminating "
                 "(Algorithm 1 line 16 dropped)",
                 "async"},
    MutationInfo{Mutation::bounce_chooses, "bounce-chooses",
                 "under async a bounce leaves the robot ready to choose at the vertex instead of travelling straight "
                 "back (Algorithm 1 line 3's \"go back\" dropped)",
                 "async"},
    MutationInfo{Mutation::crash_marks_finished, "crash-marks-finished",
                 "a robot that crashes with its next edge chosen leaves that edge marked finished at its vertex, as "
                 "if it had explored it",
                 "crash:1"},
    MutationInfo{Mutation::erasure_ignored, "erasure-ignored",
                 "the adversary's erasure uses up its budget but clears no mark",
                 "erase-finished:inf"},
    MutationInfo{Mutation::retreat_forgets, "retreat-forgets",
                 "a robot that retreats from v after returning there clears its record of v (it forgets it was "
                 "there); a dead end left straight after its first visit stays recorded",
                 "async"},
    MutationInfo{Mutation::durations_overrun, "durations-overrun",
                 "under durations:D a traversal may take D + 1 time units (one more than SEMANTICS.md allows)",
                 "durations:2"},
};

}  // namespace

std::span<const MutationInfo> mutations() { return kMutations; }

std::span<const RuleVariant> rule_variants() { return kVariants; }

std::string Rules::variant_name() const {
  std::string name;
  for (const RuleVariant& v : kVariants) {
    if (v.count != nullptr) {
      const std::uint8_t n = this->*(v.count);
      if (n == 0) continue;
      if (!name.empty()) name += '+';
      name += std::string(v.name) + ':' +
              (v.count == &Rules::erase_finished && n == kUnboundedErasures ? std::string("inf")
                                                                            : std::to_string(n));
      continue;
    }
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

namespace {

// Parses the count of "crash:F" or "erase-finished:M" (0..254, or "inf" where
// `unbounded` allows it); nullopt otherwise.
std::optional<std::uint8_t> parse_count(std::string_view digits, bool unbounded) {
  if (unbounded && digits == "inf") return Rules::kUnboundedErasures;
  if (digits.empty() || digits.size() > 3) return std::nullopt;
  unsigned n = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<unsigned>(c - '0');
  }
  if (n > 254) return std::nullopt;
  return static_cast<std::uint8_t>(n);
}

}  // namespace

std::optional<Rules> parse_variant(std::string_view text, Algorithm algorithm, std::string* error) {
  auto fail = [&](std::string why) -> std::optional<Rules> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  Rules rules;
  rules.algorithm = algorithm;
  if (text == "canonical") return rules;
  const std::string_view whole = text;
  while (true) {
    std::size_t plus = text.find('+');
    std::string_view item = text.substr(0, plus);
    std::size_t colon = item.find(':');
    std::string_view name = item.substr(0, colon);
    const RuleVariant* found = nullptr;
    for (const RuleVariant& v : kVariants)
      if (v.name == name && (v.flag != nullptr || v.count != nullptr)) found = &v;
    if (found == nullptr)
      return fail("unknown rule variant '" + std::string(item) + "' in '" + std::string(whole) + "'");
    if (found->count != nullptr) {
      const bool unbounded = found->count == &Rules::erase_finished;
      std::optional<std::uint8_t> n;
      if (colon != std::string_view::npos) n = parse_count(item.substr(colon + 1), unbounded);
      if (!n || *n < found->least)
        return fail("'" + std::string(item) + "': " + std::string(name) + " takes a count, " +
                    std::string(found->example) + " (" + std::to_string(found->least) +
                    (unbounded ? " to 254, or inf)" : " to 254)") +
                    (found->count == &Rules::durations ? ": the most time units one traversal takes" : ""));
      rules.*(found->count) = *n;
    } else {
      if (colon != std::string_view::npos)
        return fail("'" + std::string(item) + "': " + std::string(name) + " takes no count");
      rules.*(found->flag) = true;
    }
    if (plus == std::string_view::npos) break;
    text.remove_prefix(plus + 1);
  }
  if (rules.async && rules.interleaved)
    return fail("'" + std::string(whole) +
                "': interleaved orders the arrivals and choices within one synchronous step, and "
                "async has no steps");
  if (rules.durations != 0 && (rules.async || rules.erase_finished != 0))
    return fail("'" + std::string(whole) + "': durations times traversals with a clock, and " +
                (rules.async ? "async" : "erase-finished") + " has none");
  return rules;
}

}  // namespace mrdfs
