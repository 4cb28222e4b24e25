// The report of a sweep: the claims table for people (stdout) and the JSON
// report for programs (docs/report-format.md). Both are computed from a
// SweepReport only; claim scopes and statements come from the caller (the
// checker knows no claim by name).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::checker {

inline constexpr int kReportVersion = 1;

// What the report says about a claim besides its results.
struct ClaimLabel {
  std::string_view id;
  std::string_view scope;      // "trees" or "graphs"
  std::string_view statement;
};

// Prints the claims table: claim | scope | instances | executions | verdict |
// smallest counterexample, one line per claim, then a one-line summary.
// `labels` is parallel to report.claims.
void print_claims_table(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels);

// Returns the JSON report: version, settings, rows, claims (see docs/report-format.md).
nlohmann::json report_json(const SweepReport& report, const std::vector<ClaimLabel>& labels,
                           const std::vector<std::string>& specs);

// Returns the checkpoint as JSON (checkpoint.hpp): the report of the finished
// instances (report_json) with "checkpoint": {"done": [[begin, end], ...]}.
nlohmann::json checkpoint_json(const SweepCheckpoint& checkpoint, const std::vector<ClaimLabel>& labels,
                               const std::vector<std::string>& specs);

// Writes a JUnit XML report: one test suite, one test case per claim
// (failure: the smallest counterexample; skipped: not applicable or unknown).
void write_junit(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels);

// Returns the differences between two reports' rows (matched by family,
// size, robots, variant): rows missing on either side and rows whose
// instances, executions, sums of times or violations differ (not states,
// which depend on the reductions). Empty if equal.
std::vector<std::string> compare_rows(const std::map<RowKey, Row>& baseline, const std::map<RowKey, Row>& current);

// Returns a graph as {"vertices": n, "edges": [[u, v], ...], "root": r}, the
// edges in port order (as in a trace header, docs/trace-format.md).
nlohmann::json graph_json(const Graph& graph);

// Returns the joint moves of a counterexample as JSON: a list, per time, of
// per-robot ports (null for none).
nlohmann::json joint_moves_json(const Counterexample& counterexample);
nlohmann::json joint_moves_json(const std::vector<std::vector<Port>>& joint_moves);

// Prints the tightness table: per row with a measure, the largest t_c /
// reference and the instance reaching it (report.tightness_measures order).
void print_tightness_table(std::ostream& out, const SweepReport& report);

// Prints, per k, the worst t_c / OPT_k of the tightness table against Remark
// 3's 2 - 1/k (no online strategy guarantees a better competitive factor).
void print_remark3_summary(std::ostream& out, const SweepReport& report);

// Returns the tightness table as JSON: {"measures": [...], "rows": [{family,
// size, robots, variant, "worst": {measure: {ratio, value, time, reference,
// instance, joint_moves}}}]} (docs/report-format.md).
nlohmann::json tightness_json(const SweepReport& report);

// Returns "4/3", or "2" for an integer, in lowest terms.
std::string rational_text(Rational x);

// Returns text with the five XML special characters escaped (also right for
// HTML text and attribute values).
std::string xml_escape(std::string_view text);

// Returns "trees:e=2,index=0, k=1, canonical, t=4" for the table.
std::string counterexample_summary(const FoundCounterexample& found);

}  // namespace mrdfs::checker
