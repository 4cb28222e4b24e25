// Section V's linear bound, fitted and checked (linear_bound_study.hpp): a
// short driver over its phases, each a function: search the worst cases, fit,
// check the fits dominate the lower bound, check them further out, compare
// per class, and judge.
#include "mrdfs/experiments/linear_bound_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "mrdfs/generators/feeds.hpp"
#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs::experiments {

namespace {

// Refuses settings out of the ranges the searches and Z3 are measured on.
std::size_t checked_range(const LinearBoundSettings& s) {
  if (s.robots < 1 || s.robots > 8)
    throw InputError(fmt::format("prove linear-bound: --robots {} is out of range (expected 1..8)", s.robots));
  if (s.max_edges < 1 || s.max_edges > 16)
    throw InputError(fmt::format("prove linear-bound: --max-edges {} is out of range (expected 1..16)", s.max_edges));
  const std::size_t check_to = s.check_edges != 0 ? s.check_edges : s.max_edges + 3;
  if (check_to < s.max_edges || check_to > 18)
    throw InputError(fmt::format("prove linear-bound: --check-edges {} is out of range (expected {}..18)", check_to,
                                 s.max_edges));
  return check_to;
}

// Searches the worst t_c of every tree with from..to edges (every execution);
// returns nullopt, and says which, if a search stopped: no bound is fitted on
// part of the trees.
std::optional<std::vector<proofs::WorstCase>> searched_worst_cases(const LinearBoundSettings& s, std::size_t from,
                                                                   std::size_t to,
                                                                   std::vector<properties::InstanceWorstCase>& raw,
                                                                   std::optional<std::string>& stopped) {
  const std::size_t jobs = s.jobs != 0 ? s.jobs : std::max(1u, std::thread::hardware_concurrency());
  raw = properties::worst_cases(generators::instance_feed({fmt::format("trees:e={}..{}", from, to)}), s.robots,
                                Rules{}, jobs);
  std::vector<proofs::WorstCase> out;
  for (const properties::InstanceWorstCase& w : raw) {
    if (!w.complete) {
      stopped = fmt::format("the search of {} stopped ({})", w.instance, w.stopped_by);
      return std::nullopt;
    }
    out.push_back({w.instance, w.edges, w.radius, w.time});
  }
  return out;
}

// Returns the fits that found a bound, in the order printed.
std::vector<const proofs::LinearFit*> fits_with_bounds(const proofs::LinearBoundResult& result) {
  std::vector<const proofs::LinearFit*> out;
  for (const proofs::LinearFit* fit : {&result.least_slack, &result.lexicographic})
    if (fit->bound) out.push_back(fit);
  return out;
}

// Checks each bound on the trees beyond those fitted: the first tree whose
// worst case exceeds it, if any.
void check_further(LinearBoundStudy& study) {
  for (const proofs::LinearFit* fit : fits_with_bounds(study.result)) {
    BoundCheck c{fit->objective, proofs::first_violation(*fit->bound, study.further, study.settings.robots), 0};
    if (c.violation) {
      const auto& w = study.further_raw[*c.violation];
      c.bound_there = fit->bound->at(w.edges, w.radius, study.settings.robots);
    }
    study.checks.push_back(c);
  }
}

// Per (e, r): the worst case against the lower bound, Theorem 2's bound and the fits.
void compare_by_class(LinearBoundStudy& study) {
  const std::uint64_t k = study.settings.robots;
  auto fit_value = [&](const proofs::LinearFit& f, std::uint64_t e, std::uint64_t r) {
    return f.bound ? proofs::fraction_text(f.bound->at(e, r, k)) : std::string("-");
  };
  for (const auto& [er, c] : proofs::worst_by_class(study.fitted)) {
    const auto [e, r] = er;
    study.comparison.push_back({e, r, c.trees, c.worst, lower_bound(e, r, k, true), theorem2_bound(e, r, k),
                                fit_value(study.result.least_slack, e, r), fit_value(study.result.lexicographic, e, r)});
  }
}

// Judges the study: a bound failing further out is a counterexample; both
// fits optimal and dominating the lower bound is 0; anything Z3 gave up on is 3.
int judged(const LinearBoundStudy& study) {
  std::vector<proofs::Verdict> verdicts{study.result.least_slack.verdict, study.result.lexicographic.verdict};
  for (const proofs::ProofResult& p : study.dominates) verdicts.push_back(p.verdict);
  const bool violated = std::any_of(study.checks.begin(), study.checks.end(), [](const BoundCheck& c) { return c.violation.has_value(); });
  const proofs::Verdict overall = proofs::combine(verdicts);
  return overall == proofs::Verdict::counterexample || violated ? 1 : overall == proofs::Verdict::proved ? 0 : 3;
}

// Returns a fit as JSON: its objective, Z3's answer and certificate, the
// bound, and the first tight trees with their executions.
nlohmann::json fit_json(const proofs::LinearFit& fit, const std::vector<properties::InstanceWorstCase>& raw) {
  nlohmann::json j = {{"objective", std::string(proofs::objective_name(fit.objective))},
                      {"result", std::string(proofs::verdict_name(fit.verdict))},
                      {"certificate", fit.certificate},
                      {"seconds", fit.seconds}};
  if (fit.bound) {
    j["a"] = proofs::fraction_text(fit.bound->a);
    j["b"] = proofs::fraction_text(fit.bound->b);
    j["c"] = proofs::fraction_text(fit.bound->c);
    j["total_slack"] = proofs::fraction_text(fit.total_slack);
    // The first kTightListed tight trees with their executions, and how many there are.
    constexpr std::size_t kTightListed = 20;
    j["tight_count"] = fit.tight.size();
    nlohmann::json tight = nlohmann::json::array();
    for (std::size_t n = 0; n < fit.tight.size() && n < kTightListed; ++n) {
      const std::size_t i = fit.tight[n];
      tight.push_back({{"instance", raw[i].instance},
                       {"edges", raw[i].edges},
                       {"radius", raw[i].radius},
                       {"time", raw[i].time},
                       {"joint_moves", checker::joint_moves_json(raw[i].execution)}});
    }
    j["tight"] = tight;
  }
  return j;
}

}  // namespace

LinearBoundStudy linear_bound_study(const LinearBoundSettings& settings) {
  LinearBoundStudy study;
  study.settings = settings;
  study.check_to = checked_range(settings);
  const unsigned timeout_ms = settings.timeout_seconds * 1000;
  proofs::Stopwatch watch;
  std::optional<std::vector<proofs::WorstCase>> fitted =
      searched_worst_cases(settings, 1, settings.max_edges, study.raw, study.stopped);
  if (!fitted) return study;
  study.fitted = std::move(*fitted);
  study.search_seconds = watch.seconds();
  study.result = proofs::fit_linear_bound(study.fitted, settings.robots, timeout_ms);
  study.fitted_done = true;
  for (const proofs::LinearFit* fit : fits_with_bounds(study.result))
    study.dominates.push_back(proofs::check_dominates_lower_bound(*fit->bound, settings.robots, timeout_ms));
  if (study.check_to > settings.max_edges) {
    std::optional<std::vector<proofs::WorstCase>> further =
        searched_worst_cases(settings, settings.max_edges + 1, study.check_to, study.further_raw, study.stopped);
    if (!further) return study;
    study.further = std::move(*further);
    check_further(study);
  }
  compare_by_class(study);
  study.exit_code = judged(study);
  return study;
}

nlohmann::json linear_bound_json(const LinearBoundStudy& study) {
  const LinearBoundSettings& s = study.settings;
  nlohmann::json checks = nlohmann::json::array();
  for (const BoundCheck& c : study.checks) {
    nlohmann::json j = {{"objective", std::string(proofs::objective_name(c.objective))},
                        {"edges", {s.max_edges + 1, study.check_to}},
                        {"trees", study.further.size()},
                        {"holds", !c.violation}};
    if (c.violation) {
      const auto& w = study.further_raw[*c.violation];
      j["counterexample"] = {{"instance", w.instance}, {"edges", w.edges},
                             {"radius", w.radius},     {"time", w.time},
                             {"bound", proofs::fraction_text(c.bound_there)},
                             {"joint_moves", checker::joint_moves_json(w.execution)}};
    }
    checks.push_back(j);
  }
  nlohmann::json comparison = nlohmann::json::array();
  for (const ClassComparison& c : study.comparison)
    comparison.push_back({{"edges", c.edges},
                          {"radius", c.radius},
                          {"trees", c.trees},
                          {"worst", c.worst},
                          {"lower_bound", fmt::format("{}/{}", c.lower.p, c.lower.q)},
                          {"theorem2", c.theorem2 ? fmt::format("{}/{}", c.theorem2->p, c.theorem2->q) : std::string()},
                          {"least_slack", c.least_slack},
                          {"lexicographic", c.lexicographic}});
  nlohmann::json j = {{"robots", s.robots},
                      {"max_edges", s.max_edges},
                      {"check_edges", study.check_to},
                      {"trees", study.fitted.size()},
                      {"search_seconds", study.search_seconds},
                      {"least_slack", fit_json(study.result.least_slack, study.raw)},
                      {"lexicographic", fit_json(study.result.lexicographic, study.raw)},
                      {"without_necessary_conditions", study.result.without_necessary_conditions},
                      {"checks", checks},
                      {"comparison", comparison},
                      {"exit_code", study.exit_code}};
  nlohmann::json v = nlohmann::json::array();
  for (const proofs::ProofResult& p : study.dominates)
    v.push_back({{"result", std::string(proofs::verdict_name(p.verdict))}, {"detail", p.detail}});
  j["dominates_lower_bound"] = v;
  return j;
}

}  // namespace mrdfs::experiments
