// `mrdfs mutants`: mutation analysis (properties/mutants.hpp,
// analyse_mutants): every seeded fault of the model under every reading of
// --variants, killed by a claim, by no termination or by certification.
// This command checks its options, runs the analysis with signals and a
// progress line, prints the kill matrix per reading and writes its JSON.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/certify/certify.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/feeds.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/properties/mutants.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/checker/long_run.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct MutantsOptions {
  std::vector<std::string> specs{"trees:e=1..4", "graphs:n=2..3"};
  std::string robots = "1..3";
  std::string variants =
      "canonical,async,crash:1,async+crash:1,erase-finished:1,async+erase-finished:inf,durations:1,durations:2";
  std::uint64_t max_states = 200000;
  std::string json_out;
  bool progress = false;
};

int run_mutants(const MutantsOptions& o) {
  properties::MutationSettings settings = properties::mutation_settings(o.robots, o.variants, o.max_states);
  const std::vector<Rules>& readings = settings.readings;
  // SIGINT and SIGTERM stop the searches in progress; the kill matrix of the
  // instances finished so far is printed and written, marked incomplete (exit 3).
  StopSignals signals;
  settings.stop = &signals.flag();
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  std::optional<std::uint64_t> instances_total;
  if (std::optional<std::uint64_t> instances = generators::InstanceSource::parse(o.specs).count())
    instances_total = *instances * readings.size();
  if (o.progress || terminal) progress.emplace("mutants", "instances", "searches", instances_total, 0, terminal);
  if (progress) settings.progress = [&](std::uint64_t instances, std::uint64_t searches) { progress->update(instances, searches); };
  // One stream per reading, each of its own source (a spec is parsed again).
  std::shared_ptr<generators::InstanceSource> source;
  const properties::MutationAnalysis analysis = properties::analyse_mutants(
      [&] {
        source = std::make_shared<generators::InstanceSource>(generators::InstanceSource::parse(o.specs));
        return generators::named_graphs(*source);
      },
      settings);
  if (progress) progress->finish();
  const bool interrupted = analysis.interrupted;
  const std::vector<std::string>& columns = analysis.columns;
  const std::vector<std::uint64_t>& searches = analysis.reference_searches;
  std::uint64_t reference_total = 0;
  for (std::uint64_t n : searches) reference_total += n;
  const nlohmann::json json = properties::mutants_report_json(analysis, o.specs, o.robots);
  const nlohmann::json& report = json["mutants"];
  const std::size_t survivors = analysis.survivors();
  const std::size_t mutant_count = analysis.mutants.size();

  for (std::size_t ri = 0; ri < readings.size(); ++ri) {
    const std::string name = readings[ri].variant_name();
    std::size_t killed = 0;
    std::cout << fmt::format("under {} ({} searches of the canonical rules as reference)\n", name, searches[ri]);
    std::cout << fmt::format("{:<26}", "mutant");
    for (std::size_t c = 0; c < columns.size(); ++c) std::cout << fmt::format(" {:>3}", c + 1);
    std::cout << "  verdict\n";
    for (const auto& row : report) {
      const nlohmann::json& cell = row["readings"][name];
      std::cout << fmt::format("{:<26}", row["mutant"].get<std::string>());
      for (const std::string& column : columns)
        std::cout << fmt::format(" {:>3}", cell["killed_by"][column].get<std::uint64_t>() ? "x" : ".");
      const bool k = cell["killed"].get<bool>();
      killed += k;
      std::cout << (k ? "  killed" : "  survives") << "\n";
    }
    std::cout << fmt::format("under {}: {} of {} killed\n\n", name, killed, report.size());
  }
  std::cout << "columns:";
  for (std::size_t c = 0; c < columns.size(); ++c) std::cout << fmt::format(" {}={}", c + 1, columns[c]);
  std::cout << "\n(x: the mutant fails there on at least one instance of the sweep where the canonical rules of the "
               "reading pass)\n";
  for (const auto& row : report)
    for (const auto& [name, cell] : row["readings"].items())
      if (cell.contains("example"))
        std::cout << fmt::format("{} under {}: e.g. {}\n", row["mutant"].get<std::string>(), name,
                                 cell["example"].get<std::string>());
  for (const auto& row : report)
    if (row["survives"].get<bool>())
      std::cout << fmt::format("{}: {} under every reading\n", row["mutant"].get<std::string>(),
                               interrupted ? "not killed so far" : "SURVIVES");
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
  std::cout << fmt::format("mutants: {} of {} killed\n", mutant_count - survivors, mutant_count);
  if (interrupted) {
    std::cout << fmt::format("incomplete: interrupted after {} instances ({} reference searches); a mutant not "
                             "killed so far may still be killed by the rest\n",
                             analysis.instances_done, reference_total);
  }
  return properties::mutants_exit_code(analysis);
}

}  // namespace

void register_mutants(CLI::App& app) {
  auto o = std::make_shared<MutantsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mutants",
      "Mutation analysis: run every seeded fault of the model (a rule of SEMANTICS.md broken on\n"
      "purpose) over a small sweep, against every claim and against certification, and print\n"
      "the kill matrix. A mutant is killed when a claim fails on it, when it does not terminate\n"
      "within --max-states states, or when one of its executions fails certification against the\n"
      "canonical model (synchronous readings). Each mutant is checked under each reading of\n"
      "--variants. SIGINT or SIGTERM stops the searches in progress: the kill matrix of the instances\n"
      "finished so far is printed and --json written, marked incomplete. Progress goes to stderr on a\n"
      "terminal, or with --progress.");
  cmd->footer(exit_status({{0, "every mutant is killed under some reading"},
                           {1, "some mutant survives every reading"},
                           {2, "bad usage or input"},
                           {3, "interrupted: the matrix of the instances finished so far is written"}}));
  cmd->add_option("specs", o->specs, "Instance specs (default: trees:e=1..4 graphs:n=2..3)")->type_name("SPEC...");
  cmd->add_option("--variants", o->variants,
                  "Readings to check each mutant under (comma-separated; canonical, async, crash:F, erase-finished:M "
                  "and '+'-combinations): a mutant is killed under a reading when a claim fails on it that holds "
                  "under the canonical rules of that reading")
      ->capture_default_str();
  add_robots_option(*cmd, o->robots, "Numbers of robots, K or A..B")->capture_default_str();
  cmd->add_option("--max-states", o->max_states, "States per search before calling it non-terminating")
      ->capture_default_str();
  add_json_option(*cmd, o->json_out, "the kill matrix");
  cmd->add_flag("--progress", o->progress,
                "Report progress on stderr (instances done and in all, searches, ETA) as plain lines every\n"
                "10 s; on by default, rewritten in place, when stderr is a terminal");
  cmd->callback([o] { throw CommandResult{run_mutants(*o)}; });
}

}  // namespace mrdfs::cli
