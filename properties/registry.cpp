// The registry of claims: one row per claim of the paper (see registry.hpp).
// The statements are the paper's words (Section IV); where a claim is a
// reading of a proof rather than of a statement, the row says so.
#include "mrdfs/properties/registry.hpp"

#include <array>
#include <string>

#include "claims.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::properties {
namespace {

using checker::Scope;

constexpr std::string_view kPerStep = "per step";
constexpr std::string_view kAtEnd = "at the end of each execution";
constexpr std::string_view kStepAndEnd = "per step and at the end of each execution";
constexpr std::string_view kOverAll = "over all executions of an instance";
constexpr std::string_view kArithmetic = "per instance, arithmetic of its k and r";

const std::array<Claim, 44> kClaims{{
    {"lemma1", "Each edge is used by each robot at most once in either direction.", Scope::graphs, kPerStep,
     &lemma1_property},
    {"lemma2", "All robots finish their exploration at the same time step.", Scope::graphs, kAtEnd,
     &lemma2_property},
    {"theorem1",
     "MR-DFS explores any connected graph with e edges, traversing each edge, in at most 2e steps "
     "(and every robot ends at the root).",
     Scope::graphs, kStepAndEnd, &theorem1_property},
    {"remark1", "MR-DFS explores any graph completely and is never worse than single-robot DFS (t_c <= 2e).",
     Scope::graphs, kAtEnd, &remark1_property},
    {"lower-bound", "t_c >= max(2e/k, 2r) on trees, t_c >= max(e/k, 2r) on graphs (Section IV-A).", Scope::graphs,
     kAtEnd, &lower_bound_property},
    {"lemma3-subtree", "The edges used by several robots form a subtree (containing the root).", Scope::trees,
     kAtEnd, &lemma3_subtree_property},
    {"lemma3-statement",
     "At a vertex visited by j robots, at most i+1 outgoing edges are taken by at least j-i robots, "
     "for i = 0..j-1 (read literally).",
     Scope::trees, kAtEnd, &lemma3_statement_property},
    {"lemma3-proof",
     "Lemma 3's proof: sorted descending, the outgoing edges are used by at most j, j-1, ..., j-d+1 robots "
     "(j >= d), or j, j-1, ..., 1, 1, ..., 1 (j < d).",
     Scope::trees, kAtEnd, &lemma3_proof_property},
    {"lemma4", "On a tree, t_c = (2e + 2 sum mu(e_i)) / k exactly (mu = robots using e_i, minus one).",
     Scope::trees, kAtEnd, &lemma4_property},
    {"lemma5", "f(k,1) = C(k,2), f(k,r) = C(k,2) + sum_{i=2..k} f(i,r-1) is C(k+r, k-1) - k (numerically).",
     Scope::trees, kArithmetic, &lemma5_property},
    {"theorem2", "On a tree, t_c <= min(2e, 2e/k + (2/k) C(k+r, k-1)).", Scope::trees, kAtEnd,
     &theorem2_property},
    {"theorem2-strict", "On a tree, t_c < 2e/k + (1 + k/r)^(k-1) (2/k!) r^(k-1) (the abstract and (6)).",
     Scope::trees, kAtEnd, &theorem2_strict_property},
    {"theorem2-abstract", "On a tree with r > k, t_c <= 2e/k + 2 r^(k-1) (the abstract).", Scope::trees, kAtEnd,
     &theorem2_abstract_property},
    {"theorem2-excess", "Theorem 2's proof: on a tree, sum mu(e_i) <= C(k+r, k-1) - k.", Scope::trees, kAtEnd,
     &theorem2_excess_property},
    {"remark2",
     "Remark 2: \"if a robots reach a vertex with two outgoing edges before the first of these robot returns to "
     "that vertex, they will have distributed equally over the two edges until one of the two edges is finished by "
     "the first returning robot. At that time, a/2 robots will have entered each branch, so the total multiplicities "
     "of the edges are at most a and a/2\" (a: the robots that chose there before the first return; ceil(a/2) and "
     "floor(a/2) for odd a).",
     Scope::trees, kStepAndEnd, &remark2_property},
    {"theorem3", "On a tree with k = 2 robots, t_c <= e + r.", Scope::trees, kAtEnd, &theorem3_property},
    {"theorem3-competitive", "On a tree with k = 2 robots, t_c <= 3/2 OPT_2 (OPT: the exact offline optimum).",
     Scope::trees, kOverAll, &theorem3_competitive_property},
    {"remark3",
     "No strategy guarantees a competitive factor better than 2 - 1/k; checked: no execution beats OPT_k "
     "(t_c >= OPT_k); the worst t_c/OPT_k per k is reported by --tightness.",
     Scope::trees, kOverAll, &remark3_property},
    {"nary-symmetry",
     "Section V: on a full N-ary tree every tie-break order gives the same exploration time.", Scope::trees,
     kOverAll, &nary_symmetry_property},
    {"alg1-equals-alg2", "On trees, Algorithm 1 and Algorithm 2 give the same executions (joint-move sequences).",
     Scope::trees, kPerStep, &alg1_equals_alg2_property},
    {"compact-device",
     "The compact device (per exit: entered-through mark or departure count) gives the same executions as the "
     "canonical device.",
     Scope::graphs, kPerStep, &compact_device_property},
    {"termination",
     "Every run ends with every robot that has not crashed terminated (Section VI: \"the algorithm itself makes no "
     "assumption on synchronization\"; SEMANTICS.md's terms).",
     Scope::graphs, kOverAll, &termination_property},
    {"success",
     "Every vertex is visited, every edge traversed end to end, and every robot that has not crashed terminates at "
     "the root (Section VI: \"guaranteed to succeed on any graph\").",
     Scope::graphs, kStepAndEnd, &success_property},
    {"crash-tolerance",
     "Under crash:f, f <= k - 1: \"The exploration algorithm will even succeed if some robots are lost or "
     "destroyed\" (Section VI): success for the robots that survive.",
     Scope::graphs, kStepAndEnd, &crash_tolerance_property},
    {"erasure-nontermination",
     "Under erase-finished:m: \"erasure of finished marks can keep the algorithm from terminating\" (Section VI); "
     "some fair run never terminates (a lasso).",
     Scope::graphs, kOverAll, &erasure_nontermination_property},
    {"sync-in-async",
     "Every synchronous execution is an asynchronous one (SEMANTICS.md: all arrivals of a step, then the choices "
     "in announcement order): \"that is artifact of the analysis\" (Section VI).",
     Scope::graphs, kPerStep, &sync_in_async_property},
    {"remark1-work",
     "Remark 1 in work form: no robot makes more than 2e edge traversals (\"never worse than classical "
     "single-robot DFS\"), the measure that needs no clock.",
     Scope::graphs, kPerStep, &remark1_work_property},
    {"theorem3-work",
     "Theorem 3 in work form: on a tree with k = 2 robots, sum mu(e_i) <= r (\"the subtree used by both robots "
     "does not branch\"), so the robots do at most 2(e + r) traversals.",
     Scope::trees, kAtEnd, &theorem3_work_property},
    {"linear-bound-slack",
     "Section V: \"a linear function of k, r and e that [...] upperbounds it more tightly\": on a tree with k = 2..4, "
     "t_c <= a e/k + b r + c with the least-slack fit of `mrdfs prove linear-bound` on trees up to 12 edges "
     "(k = 2: e + r; 3: e + r; 4: 2e/3 + 4r/3).",
     Scope::trees, kAtEnd, &linear_bound_slack_property},
    {"linear-bound-lex",
     "Section V's linear bound, the lexicographically least fit (a, b, c) on trees up to 12 edges: k = 2: e + r; "
     "3: 2e/3 + 4r/3 + 8/3; 4: e/2 + 3r/2 + 3/2.",
     Scope::trees, kAtEnd, &linear_bound_lex_property},
    // The time claims' scaled readings under durations:D (issue 25): the
    // literal reading is the claim's own id, evaluated under durations:D too.
    {"lemma2-scaled", "Lemma 2 scaled by D (durations:D): all robots finish within D - 1 time units of each other.",
     Scope::graphs, kAtEnd, &lemma2_scaled_property},
    {"theorem1-scaled",
     "Theorem 1 scaled by D (durations:D): every edge traversed, every robot at the root, t_c <= 2eD.",
     Scope::graphs, kStepAndEnd, &theorem1_scaled_property},
    {"remark1-scaled", "Remark 1 scaled by D (durations:D): every vertex visited and t_c <= 2eD.", Scope::graphs,
     kAtEnd, &remark1_scaled_property},
    {"lower-bound-scaled", "The lower bound scaled by D (durations:D): t_c >= D max(2e/k, 2r) on trees, D max(e/k, 2r) on graphs.",
     Scope::graphs, kAtEnd, &lower_bound_scaled_property},
    {"lemma4-scaled", "Lemma 4 scaled by D (durations:D), as an upper bound: k t_c <= D (2e + 2 sum mu(e_i)).",
     Scope::trees, kAtEnd, &lemma4_scaled_property},
    {"theorem2-scaled", "Theorem 2 scaled by D (durations:D): t_c <= D min(2e, 2e/k + (2/k) C(k+r, k-1)).",
     Scope::trees, kAtEnd, &theorem2_scaled_property},
    {"theorem2-strict-scaled",
     "Theorem 2's strict form scaled by D (durations:D): t_c < D (2e/k + (1 + k/r)^(k-1) (2/k!) r^(k-1)).",
     Scope::trees, kAtEnd, &theorem2_strict_scaled_property},
    {"theorem2-abstract-scaled", "The abstract's bound scaled by D (durations:D): r > k, t_c <= D (2e/k + 2 r^(k-1)).",
     Scope::trees, kAtEnd, &theorem2_abstract_scaled_property},
    {"theorem3-scaled", "Theorem 3 scaled by D (durations:D): k = 2, t_c <= D (e + r).", Scope::trees, kAtEnd,
     &theorem3_scaled_property},
    {"theorem3-competitive-scaled",
     "Theorem 3's ratio scaled by D (durations:D): k = 2, max t_c <= D 3/2 OPT_2 (OPT with unit traversals).",
     Scope::trees, kOverAll, &theorem3_competitive_scaled_property},
    {"remark3-scaled", "Remark 3's check scaled by D (durations:D): min t_c >= D OPT_k.", Scope::trees, kOverAll,
     &remark3_scaled_property},
    {"nary-symmetry-scaled",
     "Section V's symmetry scaled by D (durations:D): on a full N-ary tree the exploration times of all tie-break "
     "orders differ by less than D.",
     Scope::trees, kOverAll, &nary_symmetry_scaled_property},
    {"linear-bound-slack-scaled", "Section V's least-slack linear bound scaled by D (durations:D).", Scope::trees,
     kAtEnd, &linear_bound_slack_scaled_property},
    {"linear-bound-lex-scaled", "Section V's lexicographically least linear bound scaled by D (durations:D).",
     Scope::trees, kAtEnd, &linear_bound_lex_scaled_property},
}};

}  // namespace

std::span<const Claim> claims() { return kClaims; }

const Claim* find_claim(std::string_view id) {
  for (const Claim& c : kClaims)
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<const Claim*> parse_claims(std::string_view list) {
  std::vector<const Claim*> out;
  if (list == "all") {
    for (const Claim& c : kClaims) out.push_back(&c);
    return out;
  }
  if (list == "none") return out;  // the bare search: executions, states and times only
  while (true) {
    std::size_t comma = list.find(',');
    std::string_view id = list.substr(0, comma);
    const Claim* c = find_claim(id);
    if (c == nullptr) {
      std::string known;
      for (const Claim& k : kClaims) known += (known.empty() ? "" : ", ") + std::string(k.id);
      throw InputError("--claims: unknown claim '" + std::string(id) + "'; expected 'all', 'none' or a comma-separated list of: " +
                       known);
    }
    bool seen = false;
    for (const Claim* o : out) seen |= o == c;
    if (!seen) out.push_back(c);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return out;
}

std::vector<const checker::Property*> properties_of(std::span<const Claim* const> chosen) {
  std::vector<const checker::Property*> out;
  for (const Claim* c : chosen) out.push_back(&c->property());
  return out;
}

std::vector<checker::ClaimLabel> labels_of(std::span<const Claim* const> chosen) {
  std::vector<checker::ClaimLabel> out;
  for (const Claim* c : chosen) out.push_back({c->id, checker::scope_name(c->scope), c->statement});
  return out;
}

}  // namespace mrdfs::properties
