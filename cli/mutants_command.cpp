// `mrdfs mutants`: mutation analysis. Each seeded fault of the model
// (mrdfs::mutations(), e.g. "a return does not mark its edge finished") is
// checked over a small sweep against every claim, and its executions are
// certified against the canonical model. A mutant is killed when some claim
// fails on it on an instance where the claim holds under the canonical rules
// (claims the paper states wrongly, such as lemma2 on graphs, fail there too
// and must not count), when its search does not terminate within the state limit, or
// when certification rejects one of its executions; a survivor is reported.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mrdfs/checker/certify.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/properties/registry.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

struct MutantsOptions {
  std::vector<std::string> specs{"trees:e=1..5", "graphs:n=2..4"};
  std::string robots = "1..3";
  std::uint64_t max_states = 200000;
  std::string json_out;
};

// One execution of `model` under `policy`, as a trace (moves and choices).
Trace policy_trace(const Model& model, Policy& policy) {
  Trace trace;
  trace.header = TraceHeader{model.graph(), model.robots(), model.rules(), policy.name()};
  World world;
  run_policy(model, policy, 8 * model.graph().edge_count() + 16, world,
             [&](const StepRecord& record, const std::uint8_t* w) {
               TraceStep step{record.time, {}, std::nullopt};
               for (std::size_t i = 0; i < model.robots(); ++i)
                 step.moves.push_back(model.layout().status(w, i) == RobotStatus::active
                                          ? model.layout().next_port(w, i)
                                          : kNoPort);
               trace.steps.push_back(std::move(step));
             });
  return trace;
}

struct Kill {
  std::uint64_t instances = 0;
  std::string first;  // the first instance and the explanation
};

int run_mutants(const MutantsOptions& o) {
  auto [k_min, k_max] = parse_robot_range(o.robots);
  auto claims = properties::parse_claims("all");
  std::vector<std::string> columns;
  for (const auto* c : claims) columns.emplace_back(c->id);
  columns.emplace_back("no-termination");
  columns.emplace_back("certify");

  // The seeded faults, and the literal reading of Algorithm 1 line 2, which
  // the issue lists among the faults to kill.
  struct Mutant {
    std::string name, summary;
    Rules rules;
  };
  std::vector<Mutant> mutants;
  for (const MutationInfo& m : mutations()) {
    Rules rules;
    rules.mutation = m.mutation;
    mutants.push_back({std::string(m.name), std::string(m.summary), rules});
  }
  Rules literal;
  literal.literal_bounce = true;
  mutants.push_back({"literal-bounce", "the rule variant: a bounce sets \"last left\" (Algorithm 1 line 2, literally)",
                     literal});

  nlohmann::json report = nlohmann::json::array();
  std::size_t survivors = 0;
  for (const Mutant& info : mutants) {
    const Rules& mutant = info.rules;
    std::map<std::string, Kill> kills;
    generators::InstanceSource source = generators::InstanceSource::parse(o.specs);
    generators::Instance instance;
    while (source.next(instance)) {
      for (std::size_t k = k_min; k <= k_max; ++k) {
        Model model(instance.graph, k, mutant);
        std::vector<const checker::Property*> chosen;
        std::vector<std::string_view> ids;
        for (const auto* c : claims) {
          const checker::Property& p = c->property();
          if (!p.applies(model)) continue;
          chosen.push_back(&p);
          ids.push_back(c->id);
        }
        checker::SearchOptions options;
        options.limits.max_states = o.max_states;
        auto record = [&](const std::string& column, const std::string& why) {
          Kill& kill = kills[column];
          if (kill.instances++ == 0) kill.first = fmt::format("{} k={}: {}", instance.name, k, why);
        };
        checker::SearchResult r;
        try {
          r = checker::search(model, chosen, options);
        } catch (const ModelLimit& limit) {  // e.g. a departure counter past 255: it never ends
          record("no-termination", limit.what());
          r.complete = true;
          r.properties.assign(chosen.size(), {});
        }
        Model canonical(instance.graph, k);
        checker::SearchResult reference = checker::search(canonical, chosen, options);
        for (std::size_t p = 0; p < chosen.size(); ++p)
          if (r.properties[p].verdict == checker::Verdict::fails &&
              reference.properties[p].verdict == checker::Verdict::holds)
            record(std::string(ids[p]), r.properties[p].counterexample ? r.properties[p].counterexample->explanation
                                                                       : "fails");
        if (!r.complete) record("no-termination", fmt::format("no end within {} states", o.max_states));
        // Certification: the mutant's own executions, checked against the canonical model.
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
    nlohmann::json row = {{"mutant", info.name}, {"summary", info.summary}, {"variant", mutant.variant_name()}};
    for (const std::string& column : columns)
      row["killed_by"][column] = kills.count(column) ? kills[column].instances : 0;
    if (kills.empty()) ++survivors;
    row["survives"] = kills.empty();
    if (!kills.empty()) {
      // The clearest explanation: certification's, else the first claim's.
      const Kill& best = kills.count("certify") ? kills["certify"] : kills.begin()->second;
      row["example"] = best.first;
    }
    report.push_back(row);
  }

  // The kill matrix: mutants x (claims, no-termination, certify).
  std::cout << fmt::format("{:<26}", "mutant");
  for (std::size_t c = 0; c < columns.size(); ++c) std::cout << fmt::format(" {:>3}", c + 1);
  std::cout << "  verdict\n";
  for (const auto& row : report) {
    std::cout << fmt::format("{:<26}", row["mutant"].get<std::string>());
    for (const std::string& column : columns) {
      std::uint64_t n = row["killed_by"][column].get<std::uint64_t>();
      std::cout << fmt::format(" {:>3}", n ? "x" : ".");
    }
    std::cout << (row["survives"].get<bool>() ? "  SURVIVES" : "  killed") << "\n";
  }
  std::cout << "columns:";
  for (std::size_t c = 0; c < columns.size(); ++c) std::cout << fmt::format(" {}={}", c + 1, columns[c]);
  std::cout << "\n(x: the mutant fails there on at least one instance of the sweep)\n";
  for (const auto& row : report)
    if (row.contains("example"))
      std::cout << fmt::format("{}: e.g. {}\n", row["mutant"].get<std::string>(), row["example"].get<std::string>());
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) {
      out << nlohmann::json{{"format", "mrdfs-mutants"}, {"version", 1}, {"specs", o.specs}, {"robots", o.robots},
                            {"mutants", report}}
                 .dump(2)
          << '\n';
    });
  std::cout << fmt::format("mutants: {} of {} killed\n", mutants.size() - survivors, mutants.size());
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
      "canonical model. Exit status: 0 every mutant is killed, 1 some mutant survives.");
  cmd->add_option("specs", o->specs, "Instance specs (default: trees:e=1..5 graphs:n=2..4)")->type_name("SPEC...");
  cmd->add_option("--robots,-k", o->robots, "Numbers of robots, K or A..B")->capture_default_str();
  cmd->add_option("--max-states", o->max_states, "States per search before calling it non-terminating")
      ->capture_default_str();
  cmd->add_option("--json", o->json_out, "Write the kill matrix as JSON")->type_name("OUT");
  cmd->callback([o] { throw CommandResult{run_mutants(*o)}; });
}

}  // namespace mrdfs::cli
