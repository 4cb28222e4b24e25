// Reports the findings tests read: the committed reports of docs/findings/
// and small ones written by hand.
#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "mrdfs/findings/reports.hpp"

namespace mrdfs::findings::test {

inline std::string docs(const std::string& path) { return std::string(MRDFS_DOCS_DIR) + "/" + path; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline Report read_report(const std::string& path) { return Report{nlohmann::json::parse(read_text(path)), path}; }

// The smallest counterexample of lemma3-statement from docs/findings: one
// robot on the star 0-1, 0-2, out and back twice.
inline nlohmann::json star_counterexample() {
  return nlohmann::json::parse(R"({"instance": "trees:e=2,index=1", "family": "trees", "size": 2, "robots": 1,
    "variant": "canonical", "time": 4, "explanation": "vertex 0 ...",
    "joint_moves": [[0], [0], [1], [0], [null]]})");
}

// A small report of two rows under two variants, one claim failing in one.
inline Report two_variant_report() {
  return Report{nlohmann::json::parse(R"({"version": 1, "mode": "exhaustive", "specs": ["trees:e=1..2"],
    "reductions": "none", "complete": true, "instances": 3, "searches": 6, "executions": "9", "states": 20,
    "rows": [
      {"family": "trees", "size": 1, "robots": 1, "variant": "canonical", "violations": {},
       "decided": {"lemma1": 1, "lemma3-statement": 1}},
      {"family": "trees", "size": 2, "robots": 1, "variant": "canonical", "violations": {"lemma3-statement": 1},
       "decided": {"lemma1": 2, "lemma3-statement": 2}},
      {"family": "trees", "size": 2, "robots": 2, "variant": "canonical", "violations": {},
       "decided": {"lemma1": 2}},
      {"family": "trees", "size": 2, "robots": 1, "variant": "no-preference", "violations": {"lemma1": 2},
       "decided": {"lemma1": 2}}],
    "claims": [
      {"id": "lemma1", "scope": "graphs", "statement": "s1", "verdict": "fails", "instances": 7,
       "executions": "9", "smallest_counterexample": null},
      {"id": "lemma3-statement", "scope": "trees", "statement": "s3", "verdict": "fails", "instances": 3,
       "executions": "4", "smallest_counterexample": null}]})"),
                "two.json"};
}

// The two-variant report with a confirmed prediction: erasure-nontermination's
// lasso (an existential claim's witness), as `mrdfs verify star:n=2 --robots 1
// --variant erase-finished:inf` reports it.
inline Report witness_report() {
  Report r = two_variant_report();
  r.json["claims"].push_back(nlohmann::json::parse(R"({"id": "erasure-nontermination", "scope": "graphs",
    "statement": "erasure can keep it from terminating", "verdict": "holds", "quantifier": "existential",
    "instances": 1, "holds": 1, "fails": 0, "unknown": 0, "executions": "0", "smallest_counterexample": {"instance": "star:n=2", "robots": 1,
    "variant": "erase-finished:inf", "time": 9, "explanation": "it repeats its loop forever",
    "graph": {"vertices": 3, "edges": [[0, 1], [0, 2]], "root": 0},
    "joint_moves": [[0], [0], [1], [0], [0], [0], [1], [0], [0]],
    "erasures": [null, null, null, null, 0, 1, 2, 0, 3], "loop_start": 5}})"));
  return r;
}

}  // namespace mrdfs::findings::test
