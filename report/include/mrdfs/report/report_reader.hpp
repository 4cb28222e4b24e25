// Reading a JSON report (docs/report-format.md) or a checkpoint back into a
// SweepReport, for --baseline, --resume, `mrdfs merge` and the reports that
// other MPI ranks send.
//
// Everything read is validated: each key's presence and type, every number's
// range, every name (claims, variants, reductions), the graphs of the
// counterexamples, and the sums that must agree (a claim's holds + fails +
// unknown = its instances, its verdict and its counterexample, the rows'
// totals and the top level's). Anything wrong throws InputError naming the
// file, the JSON path of the value (RFC 6901, e.g. /claims/3/verdict) and what
// was expected there. A report that passes is one report_json could have
// written, and writing it again gives the same JSON.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::checker {

// How much of a report to read.
enum class ReportParts {
  rows,  // version and rows only: a --baseline, which compares rows (reports
         // of earlier versions of mrdfs lack the counterexamples' graphs)
  all,   // everything: to merge the report or resume from it
};

// A report read back: the SweepReport, and what report_json took besides it.
struct ReadReport {
  SweepReport report;
  std::vector<std::string> specs;
  std::vector<std::string> scopes, statements;  // parallel to report.claims
  // Set iff the file is a checkpoint (it has "checkpoint").
  std::optional<PositionSet> done;

  // Returns the claim labels for report_json; they point into this object.
  std::vector<ClaimLabel> labels() const;
};

// Reads a parsed report. Throws InputError naming `file`, the JSON path and
// what was expected at the first thing wrong.
ReadReport read_report(const nlohmann::json& report, std::string_view file, ReportParts parts = ReportParts::all);

// Parses JSON text and reads it as a report; throws InputError for text that
// is not JSON, as for anything else wrong.
ReadReport read_report_text(std::string_view text, std::string_view file, ReportParts parts = ReportParts::all);

// Reads a report from a stream (a file's contents).
ReadReport read_report(std::istream& in, std::string_view file, ReportParts parts = ReportParts::all);

// Reads a checkpoint (a report with "checkpoint"); throws InputError if the
// file is a report without it, as for anything else wrong.
SweepCheckpoint read_checkpoint(const ReadReport& report, std::string_view file);

}  // namespace mrdfs::checker
