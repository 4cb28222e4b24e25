// A run of the claims of `mrdfs prove` (prove_run.hpp).
#include "mrdfs/proofs/prove_run.hpp"

#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::proofs {

namespace {

// Thrown from the result callback once a stop has come: the claim in
// progress stops after the attempt that just ended.
struct Interrupted {};

// Counts the verdicts and judges the run: interrupted, nothing is proved in all.
void judge(ProveRun& run) {
  std::vector<Verdict> verdicts;
  for (const ProofResult& r : run.results) {
    verdicts.push_back(r.verdict);
    ++run.counts[static_cast<int>(r.verdict)];
  }
  const Verdict overall = combine(verdicts);
  run.exit_code = overall == Verdict::proved ? 0 : overall == Verdict::counterexample ? 1 : 3;
  if (run.interrupted && run.exit_code == 0) run.exit_code = 3;
}

}  // namespace

std::vector<const Claim*> select_claims(const std::vector<std::string>& ids) {
  std::vector<const Claim*> selected;
  if (ids.empty()) {
    for (const Claim& c : claims()) selected.push_back(&c);
    return selected;
  }
  for (const std::string& id : ids) {
    const Claim* c = find_claim(id);
    if (!c) throw InputError("prove: unknown claim '" + id + "' (mrdfs prove --help lists the claims)");
    selected.push_back(c);
  }
  return selected;
}

void check_prove_options(const ProveOptions& o) {
  auto require = [](unsigned value, unsigned low, unsigned high, const char* name) {
    if (value < low || value > high)
      throw InputError(fmt::format("prove: {} {} is out of range (expected {}..{})", name, value, low, high));
  };
  require(o.max_j, 1, 12, "--max-j");
  require(o.max_d, 1, 12, "--max-d");
  require(o.max_k, 1, 19, "--max-k");  // the binomial sum at a = K needs (K+1)! in 64 bits
  require(o.max_edges, 1, 7, "--max-edges");
  require(o.max_robots, 1, 4, "--max-robots");
  require(o.max_vertices, 2, 12, "--max-vertices");
}

ProveRun prove_claims(const std::vector<const Claim*>& selected, ProveOptions options,
                      const std::function<void(const ProveRun&)>& after_attempt, const std::atomic<bool>* stop) {
  ProveRun run;
  run.claims = selected.size();
  auto stopped = [stop] { return stop != nullptr && stop->load(); };
  options.on_result = [&](const ProofResult& r) {
    run.results.push_back(r);
    if (after_attempt) after_attempt(run);
    if (stopped()) throw Interrupted{};
  };
  for (const Claim* c : selected) {
    if (stopped()) {
      run.interrupted = true;
      break;
    }
    try {
      c->run(options);
    } catch (const Interrupted&) {
      run.interrupted = true;
      break;
    }
    ++run.claims_done;
    if (after_attempt) after_attempt(run);
  }
  judge(run);
  return run;
}

nlohmann::json prove_json(const ProveRun& run, const ProveOptions& o) {
  nlohmann::json report;
  report["timeout_seconds"] = o.timeout_seconds;
  report["max_j"] = o.max_j;
  report["max_d"] = o.max_d;
  report["max_k"] = o.max_k;
  report["exit_code"] = run.exit_code;
  report["complete"] = !run.interrupted;
  if (run.interrupted) report["stopped_by"] = "interrupted";
  report["results"] = nlohmann::json::array();
  for (const ProofResult& r : run.results)
    report["results"].push_back({{"claim", r.claim},
                                 {"parameters", r.parameters},
                                 {"result", std::string(verdict_name(r.verdict))},
                                 {"seconds", r.seconds},
                                 {"detail", r.detail}});
  return report;
}

}  // namespace mrdfs::proofs
