// Section V's linear bound (`mrdfs prove linear-bound`; docs/proofs.md,
// "Section V's linear bound"): the worst t_c of every rooted tree with
// 1..max_edges edges, searched over every execution (properties/worst_cases),
// the two bounds t_c <= a e/k + b r + c that Z3's optimizer fits to them
// (proofs/linear_bound), each checked to dominate max(2e/k, 2r) and checked on
// every tree with max_edges+1..check_edges edges, and per (e, r) the worst
// case against the lower bound, Theorem 2's bound and the fits. Here because
// it joins proofs/ (the fit) and properties/ (the searches).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/proofs/linear_bound.hpp"
#include "mrdfs/properties/worst_cases.hpp"

namespace mrdfs::experiments {

// The study's settings, as `mrdfs prove linear-bound` spells its options.
struct LinearBoundSettings {
  std::size_t robots = 0;
  std::size_t max_edges = 12;
  std::size_t check_edges = 0;  // 0: max_edges + 3
  std::size_t jobs = 0;         // 0: one thread per core
  unsigned timeout_seconds = 60;
};

// One fitted bound checked on the larger trees.
struct BoundCheck {
  proofs::Objective objective = proofs::Objective::least_slack;
  std::optional<std::size_t> violation;  // index into LinearBoundStudy::further_raw
  proofs::Fraction bound_there = 0;      // the bound at the violation
};

// The worst case of one class (e, r) against the bounds.
struct ClassComparison {
  std::uint64_t edges = 0, radius = 0, trees = 0, worst = 0;
  Rational lower{0, 1};
  std::optional<Rational> theorem2;
  std::string least_slack, lexicographic;  // the fits there, or "-"
};

// What the study found. A search stopped by a limit leaves `stopped` set and
// the parts after it empty: no bound is fitted (or checked) on part of the trees.
struct LinearBoundStudy {
  LinearBoundSettings settings;
  std::size_t check_to = 0;
  std::vector<properties::InstanceWorstCase> raw, further_raw;  // fitted on; checked on
  std::vector<proofs::WorstCase> fitted, further;
  double search_seconds = 0;
  std::optional<std::string> stopped;  // "the search of X stopped (why)"
  bool fitted_done = false;            // the fit ran (the first search finished)
  proofs::LinearBoundResult result;
  std::vector<proofs::ProofResult> dominates;  // per fit with a bound: max(2e/k, 2r) <= it
  std::vector<BoundCheck> checks;
  std::vector<ClassComparison> comparison;
  int exit_code = 3;  // 0 both optimal and holding further out, 1 a bound fails, 3 Z3 gave up or stopped
};

// Runs the study; throws InputError naming the option for settings out of
// range (robots 1..8, max_edges 1..16, check_edges max_edges..18).
LinearBoundStudy linear_bound_study(const LinearBoundSettings& settings);

// Returns the study as `mrdfs prove linear-bound --json` writes it.
nlohmann::json linear_bound_json(const LinearBoundStudy& study);

}  // namespace mrdfs::experiments
