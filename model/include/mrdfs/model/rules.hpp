// The rules the model follows: which algorithm of the paper, and which named
// rule variant of SEMANTICS.md. One value, `Rules`, carries them all; the CLI's
// --variant names, its help text and the JSON report all come from the table
// `rule_variants()` below.
#pragma once

#include <cstdint>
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
  // Faults that show only under the readings beyond the synchronous model
  // (issue 12), each for the claim it is meant to break there:
  never_terminate,        // termination: at the root with no eligible edge, leave again by port 0
  bounce_chooses,         // sync-in-async: an async bounce leaves the robot ready to choose
  crash_marks_finished,   // crash-tolerance: a robot crashing on edge x leaves x finished behind it
  erasure_ignored,        // erasure-nontermination: an erasure uses up the budget, clears nothing
  retreat_forgets,        // lemma3-subtree: a retreat after a return forgets the visit there
  // Issue 25, durations:D:
  durations_overrun,      // the scaled time claims: a traversal may take D + 1 time units
};

struct MutationInfo {
  Mutation mutation;
  std::string_view name;
  std::string_view summary;
  // The reading under which the fault shows (a --variant name; "canonical"
  // for the synchronous fault-free rules): outside it some faults change
  // nothing (a crash fault without crashes).
  std::string_view reading = "canonical";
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

  // The readings beyond the synchronous model (SEMANTICS.md, "Beyond the
  // synchronous model").
  // async: no clock; one robot's event (choose or arrive) at a time, in any
  // interleaving.
  bool async = false;
  // crash:f: at most f robots crash (stop forever where they are).
  std::uint8_t crash = 0;
  // erase-finished:m: an adversary clears at most m finished marks
  // (kUnboundedErasures: erase-finished:inf, no limit and no budget in the state).
  std::uint8_t erase_finished = 0;
  // durations:D (D >= 1; 0: not this reading): the clock of the synchronous
  // model, but every traversal takes 1..D time units, chosen per traversal
  // (SEMANTICS.md, "durations:D"). durations:1 is the synchronous model.
  std::uint8_t durations = 0;

  static constexpr std::uint8_t kUnboundedErasures = 0xFF;

  friend bool operator==(const Rules&, const Rules&) = default;

  // Returns true iff the world carries a clock: synchronous steps and no
  // erasures. Without one the state space may have cycles (SEMANTICS.md:
  // "The clock is then no part of the state").
  bool timed() const { return !async && erase_finished == 0; }

  // Returns the most time units one traversal takes: D under durations:D, else 1.
  std::uint32_t longest_traversal() const { return durations == 0 ? 1 : durations; }

  // The variant's name as listed in rule_variants(), e.g. "canonical",
  // "literal-bounce", or "literal-bounce+interleaved" or "async+crash:1" for a
  // combination.
  std::string variant_name() const;
};

struct RuleVariant {
  std::string_view name;
  std::string_view summary;
  bool Rules::*flag;                      // nullptr for "canonical" and the counted readings
  std::uint8_t Rules::*count = nullptr;   // crash:f, erase-finished:m, durations:D
  std::string_view example = {};          // a name that parses, e.g. "crash:1" (empty: `name`)
  std::uint8_t least = 0;                 // the least count (durations:D: 1)
};

// The table of named rule variants (SEMANTICS.md, "Named rule variants").
std::span<const RuleVariant> rule_variants();

// Parses "canonical" or a '+'-separated list of variant names ("crash:F",
// "erase-finished:M" or "erase-finished:inf", "durations:D" for the counted
// readings); nullopt if a name is unknown, a count is not a number from its
// least (0; durations: 1) to 254, or the combination has no meaning (async
// with interleaved; durations, which has a clock, with async or erase-finished,
// which have none). If `error` is given it receives a sentence naming the
// offending text.
std::optional<Rules> parse_variant(std::string_view text, Algorithm algorithm = Algorithm::graph,
                                   std::string* error = nullptr);

}  // namespace mrdfs
