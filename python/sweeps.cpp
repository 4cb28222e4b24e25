// The module's sweeps (see sweeps.hpp): the command's library calls, made
// with the command's settings, their results copied out.
#include "sweeps.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/generators/feeds.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/properties/mutants.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/properties/tightness.hpp"
#include "mrdfs/report/atomic_file.hpp"
#include "mrdfs/report/baseline.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs::python {

SweepVerdicts verify(const std::vector<std::string>& specs, const std::string& claim_list,
                     const checker::SweepSettings& settings, bool tightness, const std::string& counterexamples) {
  const std::vector<const properties::Claim*> claims = properties::parse_claims(claim_list);
  const std::vector<const checker::Property*> properties = properties::properties_of(claims);
  const std::vector<checker::ClaimLabel> labels = properties::labels_of(claims);
  checker::SweepOptions options = checker::sweep_options(settings);
  if (tightness) options.tightness = properties::tightness_measures(options.variants);
  if (!counterexamples.empty()) make_directory(counterexamples);
  const checker::SweepReport report = checker::sweep(generators::instance_feed(specs), properties, options);

  SweepVerdicts v;
  v.specs = specs;
  v.complete = report.complete;
  v.stopped_by = report.stopped_by;
  v.exit_code = checker::sweep_exit_code(report);
  v.instances = report.instances;
  const nlohmann::json j = checker::report_json(report, labels, specs);
  for (const nlohmann::json& c : j.at("claims")) v.claims[c.at("id").get<std::string>()] = c.at("verdict").get<std::string>();
  std::ostringstream table;
  checker::print_claims_table(table, report, labels);
  v.table = table.str();
  v.json = j.dump(2);
  for (const checker::ClaimTotals& t : report.claims)
    if (t.smallest && !counterexamples.empty())
      write_counterexample_files(counterexamples, t.id, *t.smallest, "mrdfs.verify: counterexample to " + t.smallest->instance);
  return v;
}

MutationVerdicts mutants(const std::vector<std::string>& specs, const std::string& robots,
                         const std::string& variants, std::uint64_t max_states) {
  std::shared_ptr<generators::InstanceSource> source;
  const properties::MutationAnalysis analysis = properties::analyse_mutants(
      [&] {
        source = std::make_shared<generators::InstanceSource>(generators::InstanceSource::parse(specs));
        return generators::named_graphs(*source);
      },
      properties::mutation_settings(robots, variants, max_states));
  const nlohmann::json j = properties::mutants_report_json(analysis, specs, robots);
  const nlohmann::json& matrix = j.at("mutants");

  MutationVerdicts v;
  v.specs = specs;
  v.variants = j.at("variants").get<std::vector<std::string>>();
  for (const nlohmann::json& row : matrix) {
    MutantVerdict m;
    m.name = row.at("mutant");
    m.summary = row.at("summary");
    m.meant_for = row.at("meant_for");
    m.killed_under = row.at("killed_under").get<std::vector<std::string>>();
    m.killed_by = row.at("killed_by").get<std::map<std::string, std::uint64_t>>();
    for (const auto& [reading, cell] : row.at("readings").items())
      if (cell.contains("example")) m.examples[reading] = cell.at("example");
    m.survives = row.at("survives");
    v.mutants.push_back(std::move(m));
  }
  v.survivors = analysis.survivors();
  v.killed = analysis.mutants.size() - v.survivors;
  v.complete = !analysis.interrupted;
  v.exit_code = properties::mutants_exit_code(analysis);
  v.json = j.dump(2);
  return v;
}

std::vector<ClaimInfo> claim_catalogue() {
  std::vector<ClaimInfo> out;
  for (const properties::Claim& c : properties::claims())
    out.push_back({std::string(c.id), std::string(checker::scope_name(c.scope)), std::string(c.when),
                   std::string(c.statement)});
  return out;
}

}  // namespace mrdfs::python
