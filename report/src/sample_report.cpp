// What `mrdfs sample` says (see sample_report.hpp).
#include "mrdfs/report/sample_report.hpp"

#include <fmt/format.h>

#include <ostream>

namespace mrdfs::checker {

std::string sample_seed_line(std::uint64_t seed, std::uint64_t runs) {
  return fmt::format("sample: seed {} (give --seed {} to draw the same runs), {} random run{} per "
                     "instance, robot count and variant\n",
                     seed, seed, runs, runs == 1 ? "" : "s");
}

void print_sample_table(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels) {
  print_claims_table(out, report, labels);
  out << fmt::format("sampled {} runs, not exhaustive: 'holds' means the claim held on every run drawn, "
                     "not on every execution\n",
                     report.searches);
}

nlohmann::json sample_json(const SweepReport& report, const std::vector<ClaimLabel>& labels,
                           const std::vector<std::string>& specs, std::uint64_t seed, std::uint64_t runs) {
  nlohmann::json j = report_json(report, labels, specs);
  j["seed"] = seed;
  j["runs_per_combination"] = runs;
  return j;
}

std::string sample_reproduce_line(const ClaimTotals& totals, std::uint64_t seed) {
  return fmt::format("{}: reproduce with mrdfs simulate --family '{}' --robots {} --variant {} --policy "
                     "random --seed {}\n",
                     totals.id, totals.smallest->instance, totals.smallest->robots,
                     totals.smallest->rules.variant_name(), seed);
}

}  // namespace mrdfs::checker
