// `mrdfs merge`: the reports of the shards of one sweep (`mrdfs verify
// --shard i/N --json`, e.g. the jobs of a CI matrix) merged into the report
// of the whole sweep, as if one process had run it.
//
// Each report is read and validated by the report reader; they must come
// from the same sweep (specs, robot counts, variants, claims, reductions,
// state limit, tightness measures) and be its N shards, each once. The merge
// is the one a sweep does with its instances' reports (checker::merge_reports:
// sums, and the smallest counterexample by edges, vertices, robots, time and
// position in the feed), so the merged report equals the unsharded run's,
// apart from "seconds" (the shards' sum) and "jobs" (the first shard's).
// Exit status as verify's: 0 every claim holds, 1 a counterexample, 2 bad
// input, 3 some shard was incomplete.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options.hpp"
#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/report/report.hpp"
#include "mrdfs/report/report_reader.hpp"
#include "mrdfs/model/errors.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> reports;
  std::string json_out;
};

checker::ReadReport read_shard(const std::string& path) {
  checker::ReadReport r = checker::read_report_text(read_json_text("", path), path);
  if (r.done) throw InputError(path + ": a checkpoint, not a report (continue it with mrdfs verify --resume)");
  if (r.report.mode != "exhaustive")
    throw InputError(fmt::format("{}: a {} report; merge reads the reports of mrdfs verify", path, r.report.mode));
  return r;
}

void run_merge(const MergeOptions& o) {
  if (!o.json_out.empty()) check_output("--json", o.json_out);
  std::vector<checker::ReadReport> shards;
  for (const std::string& path : o.reports) shards.push_back(read_shard(path));
  const checker::ReadReport& first = shards.front();
  const std::size_t count = first.report.shard_count;
  std::vector<std::string> given(count);  // shard index -> file
  for (std::size_t s = 0; s < shards.size(); ++s) {
    checker::SweepReport settings = shards[s].report;
    settings.shard_index = first.report.shard_index;  // compared below
    std::vector<std::string> differences =
        checker::settings_differences(first.report, settings, first.specs, shards[s].specs, o.reports[0], o.reports[s]);
    if (!differences.empty()) {
      std::string text;
      for (const std::string& d : differences) text += (text.empty() ? "" : "; ") + d;
      throw InputError(fmt::format("{}: not a shard of the sweep of {} ({})", o.reports[s], o.reports[0], text));
    }
    std::string& seen = given[shards[s].report.shard_index];
    if (!seen.empty())
      throw InputError(fmt::format("{}: shard {}/{} again (already given as {})", o.reports[s],
                                   shards[s].report.shard_index, count, seen));
    seen = o.reports[s];
  }
  std::string missing;
  for (std::size_t i = 0; i < count; ++i)
    if (given[i].empty()) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", i, count);
  if (!missing.empty()) throw InputError(fmt::format("merge: shard {} missing (give every shard's report)", missing));

  checker::SweepReport merged = first.report;
  for (std::size_t s = 1; s < shards.size(); ++s) checker::merge_reports(merged, shards[s].report);
  merged.shard_index = 0;
  merged.shard_count = 1;
  // The instances of the whole sweep: those of each shard that reached all
  // of its own, and the count of each that did not, where it has one.
  merged.sweep_instances = 0;
  for (const checker::ReadReport& shard : shards) {
    const std::optional<std::uint64_t> part =
        shard.report.all_instances_reached ? std::optional(shard.report.instances) : shard.report.sweep_instances;
    merged.sweep_instances = part ? std::optional(*merged.sweep_instances + *part) : std::nullopt;
    if (!merged.sweep_instances) break;
  }

  const std::vector<checker::ClaimLabel> labels = first.labels();
  checker::print_claims_table(std::cout, merged, labels);
  if (!o.json_out.empty()) {
    const nlohmann::json j = checker::report_json(merged, labels, first.specs);
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  }
  if (checker::any_claim_fails(merged)) throw CommandResult{1};
  if (!merged.complete) {
    std::cout << "incomplete: stopped by " << merged.stopped_by
              << " in some shard; the verdicts above cover what was searched\n";
    throw CommandResult{3};
  }
  throw CommandResult{0};
}

}  // namespace

void register_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd =
      app.add_subcommand("merge", "Merge the reports of the shards of one sweep (verify --shard i/N --json)");
  cmd->footer(
      "The reports must be the N shards of one sweep (same specs, --robots, --variant, --claims,\n"
      "--reductions, --max-states, --tightness), each once. The merged report equals the one a\n"
      "single run of the whole sweep writes, apart from seconds (the shards' sum) and jobs.\n"
      "Exit status: 0 every claim holds, 1 a counterexample, 2 bad input, 3 a shard was incomplete.\n"
      "\n"
      "Example:\n"
      "  for i in 0 1 2; do mrdfs verify trees:e=1..10 --shard $i/3 --json shard$i.json; done\n"
      "  mrdfs merge shard0.json shard1.json shard2.json --json all.json");
  cmd->add_option("report", o->reports, "The shards' JSON reports (mrdfs verify --shard i/N --json)")->required();
  add_json_option(*cmd, o->json_out, "the merged report (docs/report-format.md)");
  cmd->callback([o] { run_merge(*o); });
}

}  // namespace mrdfs::cli
