// `mrdfs mutants`: mutation analysis. Each seeded fault of the model
// (mrdfs::mutations(), e.g. "a return does not mark its edge finished") is
// checked over a small sweep against every claim, and its executions are
// certified against the canonical model. A mutant is killed when some claim
// fails on it on an instance where the claim holds under the canonical rules
// (claims the paper states wrongly, such as lemma2 on graphs, fail there too
// and must not count), when its search does not terminate within the state limit, or
// when certification rejects one of its executions; a survivor is reported.
//
// Each mutant is checked under each reading of --variants (canonical, async,
// crash:F, erase-finished:M, combinations): the mutant is the reading's rules
// with the fault added, and it is killed under that reading when a claim fails
// on it that holds under the reading's canonical rules on the same instance
// and k. Some faults show only under some readings (a crash fault needs
// crashes); a mutant survives only if no reading kills it. Certification is of
// synchronous traces with a clock, so it is a column of the timed readings only.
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

using properties::Kill;
using properties::Mutant;
using properties::Reference;
using properties::policy_trace;

struct MutantsOptions {
  std::vector<std::string> specs{"trees:e=1..4", "graphs:n=2..3"};
  std::string robots = "1..3";
  std::string variants =
      "canonical,async,crash:1,async+crash:1,erase-finished:1,async+erase-finished:inf,durations:1,durations:2";
  std::uint64_t max_states = 200000;
  std::string json_out;
  bool progress = false;
};

// Per mutant and reading: the columns that killed it.
using KillMap = std::map<std::string, Kill>;

int run_mutants(const MutantsOptions& o) {
  auto [k_min, k_max] = parse_robot_range(o.robots);
  const std::vector<Rules> readings = parse_variants(o.variants, "--variants");
  // crash:f needs f + 1 robots: a reading no robot count of the sweep can run is bad usage.
  for (const Rules& r : readings)
    if (r.crash >= k_max)
      throw InputError(fmt::format("--variants {} with --robots {}: {} needs at least {} robots (at least one "
                                   "survives)",
                                   o.variants, o.robots, r.variant_name(), r.crash + 1));
  auto claims = properties::parse_claims("all");
  std::vector<std::string> columns;
  for (const auto* c : claims) columns.emplace_back(c->id);
  columns.emplace_back("no-termination");
  columns.emplace_back("certify");

  const std::vector<Mutant> mutants = properties::seeded_mutants();

  // kills[mutant][reading][column]
  std::vector<std::vector<KillMap>> kills(mutants.size(), std::vector<KillMap>(readings.size()));
  std::vector<std::uint64_t> searches(readings.size(), 0);
  checker::SearchOptions options;
  options.limits.max_states = o.max_states;
  // SIGINT and SIGTERM stop the searches in progress; the kill matrix of the
  // instances finished so far is printed and written, marked incomplete (exit 3).
  StopSignals signals;
  options.limits.stop = &signals.flag();
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  std::optional<std::uint64_t> instances_total;
  if (std::optional<std::uint64_t> instances = generators::InstanceSource::parse(o.specs).count())
    instances_total = *instances * readings.size();
  if (o.progress || terminal) progress.emplace("mutants", "instances", "searches", instances_total, 0, terminal);
  std::uint64_t instances_done = 0, searches_done = 0, reference_total = 0;
  for (std::size_t ri = 0; ri < readings.size() && !signals.raised(); ++ri) {
    const Rules& reading = readings[ri];
    generators::InstanceSource source = generators::InstanceSource::parse(o.specs);
    generators::Instance instance;
    while (!signals.raised() && source.next(instance)) {
      // What this instance kills is recorded only once it is finished (a stopped search says nothing).
      std::vector<KillMap> found(mutants.size());
      std::uint64_t reference_searches = 0;
      for (std::size_t k = k_min; k <= k_max && !signals.raised(); ++k) {
        if (reading.crash >= k) continue;  // crash:f needs a survivor
        Reference ref;
        Model canonical(instance.graph, k, reading);
        for (const auto* c : claims) {
          const checker::Property& p = c->property();
          if (!p.applies(canonical)) continue;
          ref.chosen.push_back(&p);
          ref.ids.push_back(c->id);
        }
        try {
          ref.result = checker::search(canonical, ref.chosen, options);
          ref.usable = ref.result.complete;
        } catch (const ModelLimit&) {
          ref.usable = false;
        }
        if (!ref.usable) continue;  // no reference: the instance says nothing about the mutants
        ++reference_searches;
        for (std::size_t mi = 0; mi < mutants.size() && !signals.raised(); ++mi) {
          Model model(instance.graph, k, mutants[mi].under(reading));
          auto record = [&](const std::string& column, const std::string& why) {
            Kill& kill = found[mi][column];
            if (kill.instances++ == 0) kill.first = fmt::format("{} k={}: {}", instance.name, k, why);
          };
          ++searches_done;
          checker::SearchResult r;
          try {
            r = checker::search(model, ref.chosen, options);
          } catch (const ModelLimit& limit) {  // e.g. a departure counter past 255: it never ends
            record("no-termination", limit.what());
            r.complete = true;
            r.properties.assign(ref.chosen.size(), {});
          }
          for (std::size_t p = 0; p < ref.chosen.size(); ++p)
            if (r.properties[p].verdict == checker::Verdict::fails &&
                ref.result.properties[p].verdict == checker::Verdict::holds)
              record(std::string(ref.ids[p]), r.properties[p].counterexample
                                                  ? r.properties[p].counterexample->explanation
                                                  : fmt::format("{} fails: no witness exists", ref.ids[p]));
          if (!r.complete) record("no-termination", fmt::format("no end within {} states", o.max_states));
          // Certification (synchronous traces, with a clock): the mutant's own
          // executions, checked against the canonical rules of the reading.
          if (!reading.timed()) continue;
          for (std::uint64_t seed = 0; seed < 3; ++seed) {
            auto policy = make_policy(seed == 0 ? "first" : "random", seed);
            Trace trace;
            try {
              trace = policy_trace(model, *policy);
            } catch (const ModelLimit& limit) {
              record("no-termination", limit.what());
              break;
            }
            TraceCertificate c = certify_trace(canonical, trace);
            if (c.departure) {
              record("certify", c.departure->message);
              break;
            }
          }
        }
      }
      if (signals.raised()) break;
      searches[ri] += reference_searches;
      for (std::size_t mi = 0; mi < mutants.size(); ++mi)
        for (auto& [column, kill] : found[mi]) {
          Kill& into = kills[mi][ri][column];
          if (into.instances == 0) into.first = kill.first;
          into.instances += kill.instances;
        }
      ++instances_done;
      if (progress) progress->update(instances_done, searches_done);
    }
  }
  if (progress) progress->finish();
  const bool interrupted = signals.raised();
  for (std::size_t ri = 0; ri < readings.size(); ++ri) reference_total += searches[ri];

  // The kill matrix per reading: mutants x (claims, no-termination, certify).
  nlohmann::json report = nlohmann::json::array();
  std::size_t survivors = 0;
  for (std::size_t mi = 0; mi < mutants.size(); ++mi) {
    const Mutant& m = mutants[mi];
    nlohmann::json row = {{"mutant", m.name}, {"summary", m.summary}, {"meant_for", m.reading}};
    nlohmann::json total = nlohmann::json::object();
    for (const std::string& column : columns) total[column] = 0;
    std::vector<std::string> killed_under;
    for (std::size_t ri = 0; ri < readings.size(); ++ri) {
      KillMap& km = kills[mi][ri];
      nlohmann::json cell = {{"variant", m.under(readings[ri]).variant_name()}, {"killed", !km.empty()}};
      for (const std::string& column : columns) {
        const std::uint64_t n = km.count(column) ? km[column].instances : 0;
        cell["killed_by"][column] = n;
        total[column] = total[column].get<std::uint64_t>() + n;
      }
      if (!km.empty()) {
        // The clearest explanation: certification's, else the first claim's.
        cell["example"] = km.count("certify") ? km["certify"].first : km.begin()->second.first;
        killed_under.push_back(readings[ri].variant_name());
      }
      row["readings"][readings[ri].variant_name()] = cell;
    }
    row["killed_by"] = total;
    row["killed_under"] = killed_under;
    row["survives"] = killed_under.empty();
    if (killed_under.empty()) ++survivors;
    report.push_back(row);
  }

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
    write_file_atomically(o.json_out, [&](std::ostream& out) {
      std::vector<std::string> names;
      for (const Rules& r : readings) names.push_back(r.variant_name());
      nlohmann::json j{{"format", "mrdfs-mutants"}, {"version", 2},     {"specs", o.specs},
                       {"robots", o.robots},        {"variants", names}, {"mutants", report},
                       {"complete", !interrupted}};
      if (interrupted) j["stopped_by"] = "interrupted";
      out << j.dump(2) << '\n';
    });
  std::cout << fmt::format("mutants: {} of {} killed\n", mutants.size() - survivors, mutants.size());
  if (interrupted) {
    std::cout << fmt::format("incomplete: interrupted after {} instances ({} reference searches); a mutant not "
                             "killed so far may still be killed by the rest\n",
                             instances_done, reference_total);
    return 3;
  }
  return survivors ? 1 : 0;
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
