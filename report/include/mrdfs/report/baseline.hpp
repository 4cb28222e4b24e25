// Baselines (`mrdfs verify --write-baseline`, `--baseline`): a JSON report
// without what changes from run to run when the results do not (seconds,
// jobs, ranks), and the exit code of a sweep judged with or without one. The
// comparison of rows is report.hpp's compare_rows.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::checker {

// Returns the JSON report (report_json) as a baseline: without "seconds",
// "jobs" and "ranks", so that the file changes only when the results do.
nlohmann::json baseline_json(nlohmann::json report_json);

// Writes baseline_json(report_json) to `path` atomically and returns true if
// the run is complete; writes nothing and returns false otherwise (a partial
// run is no baseline).
bool write_baseline(const std::string& path, const SweepReport& report, const nlohmann::json& report_json);

// Returns the exit code of a sweep (README's contract): without a baseline,
// 1 if a claim fails, else 3 if incomplete, else 0; with one (the number of
// differences from it), its findings are known: 1 if any row differs, else 3
// if incomplete, else 0. A counterexample outranks incomplete.
int sweep_exit_code(const SweepReport& report, std::optional<std::size_t> baseline_differences = std::nullopt);

}  // namespace mrdfs::checker
