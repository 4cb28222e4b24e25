// Baselines and a sweep's exit code (baseline.hpp).
#include "mrdfs/report/baseline.hpp"

#include <ostream>

#include "mrdfs/report/atomic_file.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs::checker {

nlohmann::json baseline_json(nlohmann::json j) {
  for (const char* key : {"seconds", "jobs", "ranks"}) j.erase(key);
  return j;
}

bool write_baseline(const std::string& path, const SweepReport& report, const nlohmann::json& report_json) {
  if (!report.complete) return false;
  const nlohmann::json j = baseline_json(report_json);
  write_file_atomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  return true;
}

int sweep_exit_code(const SweepReport& report, std::optional<std::size_t> baseline_differences) {
  const bool failed = baseline_differences ? *baseline_differences != 0 : any_claim_fails(report);
  if (failed) return 1;
  return report.complete ? 0 : 3;
}

}  // namespace mrdfs::checker
