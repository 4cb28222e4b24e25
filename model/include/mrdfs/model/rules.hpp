// The rules the model follows: which algorithm of the paper, and which named
// rule variant of SEMANTICS.md. One value, `Rules`, carries them all; the CLI's
// --variant names, its help text and the JSON report all come from the table
// `rule_variants()` below.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mrdfs {

enum class Algorithm : unsigned char {
  graph = 1,  // Algorithm 1, general graphs (per-robot entrance edges, bounces)
  tree = 2,   // Algorithm 2, trees (one original entrance edge per vertex)
};

// Seeded faults for mutation analysis (issue 8): each breaks one rule of
// SEMANTICS.md on purpose, so that the suite can show it notices. Never part
// of a variant a user verifies against.
enum class Mutation : unsigned char {
  none,
  no_least_used,              // Alg. 1 line 13 dropped: any eligible edge
  bounce_not_finished,        // a bounce does not mark its edge finished
  return_not_finished,        // a return does not mark its edge finished
  others_entrances_eligible,  // other robots' original entrance edges count as eligible
  most_used,                  // prefer the edge with the most departures
  terminate_anywhere,         // with no eligible edge, terminate even away from the root
};

struct MutationInfo {
  Mutation mutation;
  std::string_view name;
  std::string_view summary;
};

// The table of seeded faults (none excluded).
std::span<const MutationInfo> mutations();

struct Rules {
  Algorithm algorithm = Algorithm::graph;
  // literal-bounce: a bounce sets "last left v" := the bounce edge (Alg. 1 line 2, literally).
  bool literal_bounce = false;
  // no-preference: any eligible edge may be taken (no least-used rule, Alg. 1 line 13).
  bool no_preference = false;
  // interleaved: at a vertex, arriving robots do arrival update then choice one
  // at a time in announcement order.
  bool interleaved = false;
  // compact-device: the device keeps per exit only "entered through" or the
  // departure count; robots remember their own entrance and last-left edges.
  bool compact_device = false;
  // A seeded fault (mutation analysis only).
  Mutation mutation = Mutation::none;
  // Room for the fault models (crash, erase-finished) and async: later issues.

  friend bool operator==(const Rules&, const Rules&) = default;

  // The variant's name as listed in rule_variants(), e.g. "canonical",
  // "literal-bounce", or "literal-bounce+interleaved" for a combination.
  std::string variant_name() const;
};

struct RuleVariant {
  std::string_view name;
  std::string_view summary;
  bool Rules::*flag;  // nullptr for "canonical"
};

// The table of named rule variants (SEMANTICS.md, "Named rule variants").
std::span<const RuleVariant> rule_variants();

// Parses "canonical" or a '+'-separated list of variant names; nullopt if a
// name is unknown (the caller reports it as bad input).
std::optional<Rules> parse_variant(std::string_view text, Algorithm algorithm = Algorithm::graph);

}  // namespace mrdfs
