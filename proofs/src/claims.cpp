// The table of claims (claims.hpp) and the strategy that settles Lemma 3.
//
// Lemma 3 is tried under the weakest abstraction first (free durations: only
// that excursions are closed walks); a model there may be spurious, so the
// query is repeated under synchronised returns, and a model that survives is
// replayed through the model on a spider. Only a replayed schedule counts as a
// counterexample.
#include <fmt/format.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/bounded_model_check.hpp"
#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/offline_optimum.hpp"

namespace mrdfs::proofs {

Lemma3Outcome settle_lemma3(Lemma3Query q, std::string claim) {
  q.abstraction = Abstraction::free_durations;
  q.arrivals_together = false;
  Lemma3Outcome free_outcome = check_lemma3(q);
  double seconds = free_outcome.result.seconds;
  auto finish = [&](Lemma3Outcome o, const std::string& detail) {
    o.result.claim = claim;
    o.result.seconds = seconds;
    o.result.detail = detail;
    return o;
  };
  if (free_outcome.result.verdict == Verdict::proved)
    return finish(std::move(free_outcome), "unsat under free durations");

  q.abstraction = Abstraction::synchronised_returns;
  Lemma3Outcome sync = check_lemma3(q);
  seconds += sync.result.seconds;
  const std::string free_note = fmt::format("free durations: {}", free_outcome.result.verdict == Verdict::counterexample
                                                                      ? "sat (abstract schedule)"
                                                                      : free_outcome.result.detail);
  if (sync.result.verdict == Verdict::proved)
    return finish(std::move(sync), "unsat under synchronised returns; " + free_note);
  if (sync.result.verdict != Verdict::counterexample)
    return finish(std::move(sync), "synchronised returns: " + sync.result.detail + "; " + free_note);

  q.arrivals_together = true;
  Lemma3Outcome together = check_lemma3(q);
  seconds += together.result.seconds;
  if (together.result.verdict == Verdict::counterexample) {
    Lemma3Replay replay = replay_on_spider(*together.schedule, q.rule);
    if (replay.realised) {
      std::string text = together.schedule->text();
      return finish(std::move(together), "replayed in the model: " + replay.message + "\n" + text);
    }
    Lemma3Outcome o = std::move(together);
    o.result.verdict = Verdict::unknown;
    o.schedule.reset();
    return finish(std::move(o), "abstract schedule not realised by the model (" + replay.message + ")");
  }
  Lemma3Outcome o = std::move(sync);
  o.result.verdict = together.result.verdict == Verdict::proved ? Verdict::unknown : together.result.verdict;
  o.schedule.reset();
  return finish(std::move(o), "sat under synchronised returns only with staggered arrivals (not replayed):\n" +
                                  sync.result.detail);
}

namespace {

std::vector<ProofResult> emit(const ProveOptions& o, std::vector<ProofResult>& out, ProofResult r) {
  if (o.on_result) o.on_result(r);
  out.push_back(std::move(r));
  return {};
}

unsigned timeout_ms(const ProveOptions& o) { return o.timeout_seconds * 1000u; }

std::vector<ProofResult> run_lemma3(const ProveOptions& o, Lemma3Reading reading, ChoiceRule rule,
                                    const char* claim) {
  std::vector<ProofResult> out;
  for (unsigned j = 1; j <= o.max_j; ++j)
    for (unsigned d = 1; d <= o.max_d; ++d) {
      const unsigned readings = reading == Lemma3Reading::statement ? j : 1;
      for (unsigned i = 0; i < readings; ++i) {
        Lemma3Query q;
        q.robots = j;
        q.edges = d;
        q.reading = reading;
        q.statement_i = i;
        q.rule = rule;
        q.timeout_ms = timeout_ms(o);
        emit(o, out, settle_lemma3(q, claim).result);
      }
    }
  return out;
}

std::vector<ProofResult> run_lemma3_statement(const ProveOptions& o) {
  return run_lemma3(o, Lemma3Reading::statement, ChoiceRule::least_used, "lemma3-statement");
}
std::vector<ProofResult> run_lemma3_proof(const ProveOptions& o) {
  return run_lemma3(o, Lemma3Reading::proof, ChoiceRule::least_used, "lemma3-proof");
}
std::vector<ProofResult> run_lemma3_no_preference(const ProveOptions& o) {
  return run_lemma3(o, Lemma3Reading::proof, ChoiceRule::no_preference, "lemma3-no-preference");
}
std::vector<ProofResult> run_lemma3_worst_case(const ProveOptions& o) {
  return run_lemma3(o, Lemma3Reading::worst_case, ChoiceRule::least_used, "lemma3-worst-case");
}
std::vector<ProofResult> run_lemma3_worst_case_no_preference(const ProveOptions& o) {
  return run_lemma3(o, Lemma3Reading::worst_case, ChoiceRule::no_preference, "lemma3-worst-case-no-preference");
}

template <ProofResult (*Check)(unsigned, unsigned)>
std::vector<ProofResult> per_k(const ProveOptions& o, unsigned first) {
  std::vector<ProofResult> out;
  for (unsigned k = first; k <= o.max_k; ++k) emit(o, out, Check(k, timeout_ms(o)));
  return out;
}

std::vector<ProofResult> run_lemma5(const ProveOptions& o) { return per_k<check_lemma5>(o, 1); }
std::vector<ProofResult> run_binomial_sum(const ProveOptions& o) { return per_k<check_binomial_sum>(o, 0); }
std::vector<ProofResult> run_theorem2_strict(const ProveOptions& o) { return per_k<check_theorem2_strict>(o, 1); }
std::vector<ProofResult> run_theorem2_abstract(const ProveOptions& o) { return per_k<check_theorem2_abstract>(o, 1); }
std::vector<ProofResult> run_theorem3(const ProveOptions& o) {
  std::vector<ProofResult> out;
  emit(o, out, check_theorem3_arithmetic(timeout_ms(o)));
  return out;
}
std::vector<ProofResult> run_offline(const ProveOptions& o) {
  std::vector<ProofResult> out;
  emit(o, out, check_offline_optimum(o.max_edges, o.max_robots, timeout_ms(o)));
  return out;
}

std::vector<ProofResult> run_bmc_theorem1(const ProveOptions& o) {
  std::vector<ProofResult> out;
  for (unsigned n = 2; n <= o.max_vertices; ++n)
    for (unsigned k = 1; k <= 3; ++k) emit(o, out, check_bounded(BoundedProperty::theorem1, n, k, timeout_ms(o)));
  return out;
}
std::vector<ProofResult> run_bmc_theorem3(const ProveOptions& o) {
  std::vector<ProofResult> out;
  for (unsigned n = 2; n <= o.max_vertices; ++n)
    emit(o, out, check_bounded(BoundedProperty::theorem3, n, 2, timeout_ms(o)));
  return out;
}

constexpr Claim kClaims[] = {
    {"lemma3-statement",
     "Lemma 3 as stated: at a vertex visited by j robots, at most i+1 outgoing edges are taken by >= j-i robots, "
     "i = 0..j-1 (one row per i)",
     "--max-j, --max-d", run_lemma3_statement},
    {"lemma3-proof",
     "Lemma 3's proof: sorted, the d outgoing edges are used by at most j, j-1, ..., j-d+1 (j >= d) or "
     "j, ..., 1, 1, ..., 1 (j < d) robots",
     "--max-j, --max-d", run_lemma3_proof},
    {"lemma3-no-preference",
     "Lemma 3's proof bound under the no-preference variant (any eligible edge, no least-used rule)",
     "--max-j, --max-d", run_lemma3_no_preference},
    {"lemma3-worst-case",
     "Lemma 3's proof: its worst case (sorted counts exactly j, j-1, ..., e.g. 4,3,2,1 at d = j = 4, Fig. 3) is "
     "never attained under least-used (proved = unreachable)",
     "--max-j, --max-d", run_lemma3_worst_case},
    {"lemma3-worst-case-no-preference",
     "The same under no-preference (a counterexample = the worst case is reached, replayed in the model)",
     "--max-j, --max-d", run_lemma3_worst_case_no_preference},
    {"lemma5", "Lemma 5: f(k,1) = C(k,2), f(k,r) = C(k,2) + sum_{i=2..k} f(i,r-1) is C(k+r,k-1) - k, all r >= 1",
     "--max-k", run_lemma5},
    {"lemma5-binomial-sum", "Lemma 5 (4): C(a,a) + C(a+1,a) + ... + C(b,a) = C(b+1,a+1), all b >= a (a = 0..max-k)",
     "--max-k", run_binomial_sum},
    {"theorem2-strict", "Theorem 2 (6): (2/k)C(k+r,k-1) < (1+k/r)^(k-1) (2/k!) r^(k-1) for all r >= 1", "--max-k",
     run_theorem2_strict},
    {"theorem2-abstract", "Theorem 2 for r >= k: (1/k)C(k+r,k-1) <= r^(k-1) (the abstract's 2e/k + 2r^(k-1))",
     "--max-k", run_theorem2_abstract},
    {"theorem3-arithmetic", "Theorem 3: e + r <= 3/2 max(e, 2r) for all e, r >= 0", "(none)", run_theorem3},
    {"offline-optimum",
     "Section IV-A: on small trees Z3 Optimize's OPT_k equals brute force and is >= max(2e/k, 2r)",
     "--max-edges, --max-robots", run_offline},
    {"bmc-theorem1",
     "Theorem 1 by bounded model checking on a symbolic tree: every robot terminates by step 2e (k = 1..3)",
     "--max-vertices", run_bmc_theorem1},
    {"bmc-theorem3",
     "Theorem 3 by bounded model checking on a symbolic tree: two robots terminate by step e + r",
     "--max-vertices", run_bmc_theorem3},
};

}  // namespace

std::span<const Claim> claims() { return kClaims; }

const Claim* find_claim(std::string_view id) {
  for (const Claim& c : kClaims)
    if (c.id == id) return &c;
  return nullptr;
}

}  // namespace mrdfs::proofs
