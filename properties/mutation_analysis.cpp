// Mutation analysis (mutants.hpp; `mrdfs mutants`, Python's mutants()). Each
// seeded fault of the model is checked over a small sweep against every
// claim, and its executions are certified against the canonical model. A
// mutant is killed when some claim fails on it on an instance where the
// claim holds under the canonical rules (claims the paper states wrongly,
// such as lemma2 on graphs, fail there too and must not count), when its
// search does not terminate within the state limit, or when certification
// rejects one of its executions; a survivor is reported.
//
// Each mutant is checked under each reading (canonical, async, crash:F,
// erase-finished:M, combinations): the mutant is the reading's rules with the
// fault added, and it is killed under that reading when a claim fails on it
// that holds under the reading's canonical rules on the same instance and k.
// A mutant survives only if no reading kills it. Certification is of
// synchronous traces with a clock, so it is a column of the timed readings only.
#include <fmt/format.h>

#include <tuple>

#include "mrdfs/certify/certify.hpp"
#include "mrdfs/checker/sweep_settings.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/properties/mutants.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {

namespace {

// Per mutant and reading: the columns that killed it.
using KillMap = std::map<std::string, Kill>;

bool stopped(const MutationSettings& s) { return s.stop != nullptr && s.stop->load(); }

// Returns the reference of one instance and k: the claims that apply under
// the reading's canonical rules and their verdicts there (unusable if the
// search stopped or hit a model limit: the instance then says nothing).
Reference reference_of(const Model& canonical, const std::vector<const Claim*>& claims,
                       const checker::SearchOptions& options) {
  Reference ref;
  for (const Claim* c : claims) {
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
  return ref;
}

// Records into `found` what kills one mutant on one instance and k: claims
// failing where the reference holds, no termination, and (timed readings)
// a departure of one of its own executions from the canonical rules.
void judge_mutant(const Model& model, const Model& canonical, const Reference& ref, const std::string& where,
                  const checker::SearchOptions& options, KillMap& found) {
  auto record = [&](const std::string& column, const std::string& why) {
    Kill& kill = found[column];
    if (kill.instances++ == 0) kill.first = fmt::format("{}: {}", where, why);
  };
  checker::SearchResult r;
  try {
    r = checker::search(model, ref.chosen, options);
  } catch (const ModelLimit& limit) {  // e.g. a departure counter past 255: it never ends
    record("no-termination", limit.what());
    r.complete = true;
    r.properties.assign(ref.chosen.size(), {});
  }
  for (std::size_t p = 0; p < ref.chosen.size(); ++p)
    if (r.properties[p].verdict == checker::Verdict::fails && ref.result.properties[p].verdict == checker::Verdict::holds)
      record(std::string(ref.ids[p]), r.properties[p].counterexample
                                          ? r.properties[p].counterexample->explanation
                                          : fmt::format("{} fails: no witness exists", ref.ids[p]));
  if (!r.complete) record("no-termination", fmt::format("no end within {} states", options.limits.max_states));
  // Certification (synchronous traces, with a clock): the mutant's own
  // executions, checked against the canonical rules of the reading.
  if (!canonical.rules().timed()) return;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    auto policy = make_policy(seed == 0 ? "first" : "random", seed);
    Trace trace;
    try {
      trace = policy_trace(model, *policy);
    } catch (const ModelLimit& limit) {
      record("no-termination", limit.what());
      return;
    }
    TraceCertificate c = certify_trace(canonical, trace);
    if (c.departure) {
      record("certify", c.departure->message);
      return;
    }
  }
}

// Adds what one finished instance killed into the matrix of one reading.
void add_kills(MutationAnalysis& a, std::size_t reading, const std::vector<KillMap>& found) {
  for (std::size_t mi = 0; mi < a.mutants.size(); ++mi)
    for (const auto& [column, kill] : found[mi]) {
      Kill& into = a.kills[mi][reading][column];
      if (into.instances == 0) into.first = kill.first;
      into.instances += kill.instances;
    }
}

}  // namespace

std::size_t MutationAnalysis::survivors() const {
  std::size_t n = 0;
  for (const auto& per_reading : kills) {
    bool killed = false;
    for (const KillMap& km : per_reading) killed |= !km.empty();
    n += killed ? 0 : 1;
  }
  return n;
}

MutationSettings mutation_settings(const std::string& robots, const std::string& variants, std::uint64_t max_states) {
  MutationSettings s;
  std::tie(s.min_robots, s.max_robots) = checker::parse_robot_range(robots);
  s.readings = checker::parse_variants(variants, "--variants");
  s.max_states = max_states;
  // crash:f needs f + 1 robots: a reading no robot count of the sweep can run is bad usage.
  for (const Rules& r : s.readings)
    if (r.crash >= s.max_robots)
      throw InputError(fmt::format("--variants {} with --robots {}: {} needs at least {} robots (at least one "
                                   "survives)",
                                   variants, robots, r.variant_name(), r.crash + 1));
  return s;
}

MutationAnalysis analyse_mutants(const std::function<InstanceStream()>& instances, const MutationSettings& s) {
  const std::vector<const Claim*> claims = parse_claims("all");
  MutationAnalysis a;
  a.mutants = seeded_mutants();
  a.readings = s.readings;
  for (const Claim* c : claims) a.columns.emplace_back(c->id);
  a.columns.emplace_back("no-termination");
  a.columns.emplace_back("certify");
  a.kills.assign(a.mutants.size(), std::vector<KillMap>(a.readings.size()));
  a.reference_searches.assign(a.readings.size(), 0);
  checker::SearchOptions options;
  options.limits.max_states = s.max_states;
  options.limits.stop = s.stop;
  std::uint64_t searches_done = 0;
  for (std::size_t ri = 0; ri < a.readings.size() && !stopped(s); ++ri) {
    const Rules& reading = a.readings[ri];
    InstanceStream next = instances();
    std::string name;
    Graph graph = Graph::from_edges(1, {});
    while (!stopped(s) && next(name, graph)) {
      // What this instance kills is recorded only once it is finished (a stopped search says nothing).
      std::vector<KillMap> found(a.mutants.size());
      std::uint64_t reference_searches = 0;
      for (std::size_t k = s.min_robots; k <= s.max_robots && !stopped(s); ++k) {
        if (reading.crash >= k) continue;  // crash:f needs a survivor
        Model canonical(graph, k, reading);
        const Reference ref = reference_of(canonical, claims, options);
        if (!ref.usable) continue;
        ++reference_searches;
        for (std::size_t mi = 0; mi < a.mutants.size() && !stopped(s); ++mi) {
          ++searches_done;
          judge_mutant(Model(graph, k, a.mutants[mi].under(reading)), canonical, ref,
                       fmt::format("{} k={}", name, k), options, found[mi]);
        }
      }
      if (stopped(s)) break;
      a.reference_searches[ri] += reference_searches;
      add_kills(a, ri, found);
      ++a.instances_done;
      if (s.progress) s.progress(a.instances_done, searches_done);
    }
  }
  a.interrupted = stopped(s);
  return a;
}

nlohmann::json kill_matrix_json(const MutationAnalysis& a) {
  nlohmann::json matrix = nlohmann::json::array();
  for (std::size_t mi = 0; mi < a.mutants.size(); ++mi) {
    const Mutant& m = a.mutants[mi];
    nlohmann::json row = {{"mutant", m.name}, {"summary", m.summary}, {"meant_for", m.reading}};
    nlohmann::json total = nlohmann::json::object();
    for (const std::string& column : a.columns) total[column] = 0;
    std::vector<std::string> killed_under;
    for (std::size_t ri = 0; ri < a.readings.size(); ++ri) {
      const KillMap& km = a.kills[mi][ri];
      nlohmann::json cell = {{"variant", m.under(a.readings[ri]).variant_name()}, {"killed", !km.empty()}};
      for (const std::string& column : a.columns) {
        const auto it = km.find(column);
        const std::uint64_t n = it != km.end() ? it->second.instances : 0;
        cell["killed_by"][column] = n;
        total[column] = total[column].get<std::uint64_t>() + n;
      }
      if (!km.empty()) {
        // The clearest explanation: certification's, else the first claim's.
        const auto certify = km.find("certify");
        cell["example"] = certify != km.end() ? certify->second.first : km.begin()->second.first;
        killed_under.push_back(a.readings[ri].variant_name());
      }
      row["readings"][a.readings[ri].variant_name()] = cell;
    }
    row["killed_by"] = total;
    row["killed_under"] = killed_under;
    row["survives"] = killed_under.empty();
    matrix.push_back(row);
  }
  return matrix;
}

nlohmann::json mutants_report_json(const MutationAnalysis& a, const std::vector<std::string>& specs,
                                   const std::string& robots) {
  std::vector<std::string> names;
  for (const Rules& r : a.readings) names.push_back(r.variant_name());
  nlohmann::json j{{"format", "mrdfs-mutants"}, {"version", 2},     {"specs", specs},
                   {"robots", robots},          {"variants", names}, {"mutants", kill_matrix_json(a)},
                   {"complete", !a.interrupted}};
  if (a.interrupted) j["stopped_by"] = "interrupted";
  return j;
}

int mutants_exit_code(const MutationAnalysis& a) { return a.interrupted ? 3 : a.survivors() ? 1 : 0; }

}  // namespace mrdfs::properties
