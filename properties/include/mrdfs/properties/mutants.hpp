// The pieces of mutation analysis (`mrdfs mutants`; docs/claims.md): the
// mutants, one per seeded fault of the model (mrdfs::mutations()) and the
// literal reading of Algorithm 1 line 2, each added to a reading's rules;
// the reference verdicts they are judged against; and what killed them. A
// mutant is killed when a claim fails on it where the claim holds under the
// reading's canonical rules, when its search does not terminate within the
// state limit, or when certification rejects one of its executions.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/certify/live.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/rules.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::properties {

// What killed a mutant in one column: on how many instances, and the first.
struct Kill {
  std::uint64_t instances = 0;
  std::string first;  // the first instance and the explanation
};

// A mutant: a seeded fault (or the literal reading of Algorithm 1 line 2,
// which the issue lists among the faults to kill), added to each reading.
struct Mutant {
  std::string name, summary, reading;  // reading: where the fault is meant to show
  Mutation mutation = Mutation::none;
  bool literal_bounce = false;

  Rules under(Rules reading_rules) const {
    reading_rules.mutation = mutation;
    reading_rules.literal_bounce = reading_rules.literal_bounce || literal_bounce;
    return reading_rules;
  }
};

// The reference verdicts of one search of the canonical rules of a reading:
// the claims that apply there, and whether the search could be made at all.
struct Reference {
  std::vector<const checker::Property*> chosen;
  std::vector<std::string_view> ids;
  checker::SearchResult result;
  bool usable = false;  // complete, and no model limit hit
};

// Returns the mutants: one per seeded fault, in mutations() order, then literal-bounce.
std::vector<Mutant> seeded_mutants();

// Returns one execution of `model` under `policy` as a trace (moves and
// choices), for certification against the canonical model.
Trace policy_trace(const Model& model, Policy& policy);

// What one mutation analysis runs: the readings each mutant is checked
// under, the robot counts k_min..k_max, the state limit past which a search
// counts as non-terminating, a stop flag (SIGINT) and a progress callback
// (instances finished over all readings, mutant searches made).
struct MutationSettings {
  std::vector<Rules> readings;
  std::size_t min_robots = 1, max_robots = 3;
  std::uint64_t max_states = 200000;
  const std::atomic<bool>* stop = nullptr;
  std::function<void(std::uint64_t instances, std::uint64_t searches)> progress;
};

// The kill matrix: per mutant and reading, the columns (claim ids, then
// "no-termination" and "certify") that killed it, from the instances
// finished before a stop.
struct MutationAnalysis {
  std::vector<Mutant> mutants;
  std::vector<Rules> readings;
  std::vector<std::string> columns;
  std::vector<std::vector<std::map<std::string, Kill>>> kills;  // [mutant][reading][column]
  std::vector<std::uint64_t> reference_searches;                // per reading
  std::uint64_t instances_done = 0;                             // over all readings
  bool interrupted = false;  // stopped: a mutant not killed so far may be killed by the rest

  // Returns how many mutants no reading killed.
  std::size_t survivors() const;
};

// Returns the settings `mrdfs mutants --robots R --variants V --max-states N`
// spells (R: K or A..B); throws InputError naming the option for a bad
// value and for a reading no k can run (crash:f needs f + 1 robots).
MutationSettings mutation_settings(const std::string& robots, const std::string& variants, std::uint64_t max_states);

// Runs every seeded mutant under every reading over the instances of a
// fresh stream of `instances()` each (certify's InstanceStream), judged
// against the reading's canonical rules on the same instance and k (see the
// file comment). A reading no k can run (crash:f with f >= max_robots) is
// the caller's to refuse.
MutationAnalysis analyse_mutants(const std::function<InstanceStream()>& instances, const MutationSettings& settings);

// Returns the kill matrix as the "mutants" array of `mrdfs mutants --json`:
// per mutant its name, summary, reading meant for, per reading a cell
// (variant, killed, killed_by per column, an example), the totals per
// column, the readings that killed it and whether it survives.
nlohmann::json kill_matrix_json(const MutationAnalysis& analysis);

// Returns `mrdfs mutants --json`: format, version, specs, robots, variants,
// the kill matrix (kill_matrix_json), complete, and stopped_by if stopped.
nlohmann::json mutants_report_json(const MutationAnalysis& analysis, const std::vector<std::string>& specs,
                                   const std::string& robots);

// Returns the exit code of an analysis: 3 if stopped, else 1 if a mutant
// survives every reading, else 0.
int mutants_exit_code(const MutationAnalysis& analysis);

}  // namespace mrdfs::properties
