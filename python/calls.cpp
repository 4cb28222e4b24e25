// The module's calls (see calls.hpp): arguments checked and named as the
// Python caller wrote them, the checker called, its results copied out.
//
// Checker functions called (the surface to adapt when certification
// changes): certify_live and the Implementation interface (live.hpp, through
// PythonRobots); certify_trace and check_claims_on_execution (certify.hpp);
// read_trace, replay_trace and write_trace_header/_step/_end (trace.hpp).
#include "calls.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mrdfs/checker/certify.hpp"
#include "mrdfs/checker/live.hpp"
#include "mrdfs/checker/trace.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/properties/registry.hpp"
#include "python_robots.hpp"

namespace mrdfs::python {

namespace {

Rules rules_of(const std::string& variant, int algorithm) {
  if (algorithm != 1 && algorithm != 2)
    throw InputError(fmt::format("algorithm={}: expected 1 (Algorithm 1, graphs) or 2 (Algorithm 2, trees)", algorithm));
  std::optional<Rules> rules = parse_variant(variant, static_cast<Algorithm>(algorithm));
  if (!rules) {
    std::string names;
    for (const RuleVariant& v : rule_variants()) names += (names.empty() ? "" : ", ") + std::string(v.name);
    throw InputError(fmt::format("variant='{}': unknown rule variant (expected one of {}, or several joined by '+')",
                                 variant, names));
  }
  return *rules;
}

std::vector<Vertex> positions_of(const Model& model, const std::uint8_t* world) {
  std::vector<Vertex> at(model.robots());
  for (std::size_t i = 0; i < model.robots(); ++i) at[i] = model.layout().vertex(world, i);
  return at;
}

// The fields of an execution that come from the model and its summary.
Execution execution_of(const Model& model, const RunSummary& summary) {
  Execution x;
  x.robots = model.robots();
  for (const Edge& e : model.graph().edges()) x.edges.emplace_back(e.u, e.v);
  x.root = model.graph().root();
  x.variant = model.rules().variant_name();
  x.algorithm = static_cast<int>(model.rules().algorithm);
  x.complete = summary.complete;
  x.exploration_time = summary.exploration_time;
  x.finish_times = summary.finish_times;
  x.multiplicity = summary.multiplicity;
  x.moves = summary.moves;
  x.steps = summary.steps;
  return x;
}

DepartureRecord departure_of(const Departure& d, const std::string& instance, std::size_t robots,
                             std::uint64_t run) {
  return DepartureRecord{instance, robots, run, d.time, d.robot, d.vertex, d.device, d.allowed, d.rule, d.message};
}

Trace read_trace_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return read_trace(in, source);
}

}  // namespace

Execution simulate(const std::string& instance, std::size_t robots, const std::string& policy_name,
                   std::uint64_t seed, const std::string& variant, int algorithm, std::uint64_t max_steps) {
  Rules rules = rules_of(variant, algorithm);
  Model model(generators::single_instance(instance), robots, rules);
  std::unique_ptr<Policy> policy = make_policy(policy_name, seed);
  if (!policy) throw InputError("policy='" + policy_name + "': expected first, random or homogeneous");
  if (max_steps == 0) max_steps = 8 * model.graph().edge_count() + 16;
  std::ostringstream trace;
  write_trace_header(trace, TraceHeader{model.graph(), model.robots(), rules, policy->name()});
  std::vector<std::vector<Vertex>> positions;
  World world;
  RunSummary summary = run_policy(model, *policy, max_steps, world, [&](const StepRecord& record,
                                                                        const std::uint8_t* w) {
    TraceStep step{record.time, {}, record.choices};
    for (std::size_t i = 0; i < model.robots(); ++i)
      step.moves.push_back(model.layout().status(w, i) == RobotStatus::active ? model.layout().next_port(w, i)
                                                                              : kNoPort);
    write_trace_step(trace, step);
    positions.push_back(positions_of(model, w));
  });
  if (summary.complete) write_trace_end(trace, summary.exploration_time, summary.finish_times);
  Execution x = execution_of(model, summary);
  x.instance = instance;
  x.policy = policy->name();
  x.positions = std::move(positions);
  x.trace = trace.str();
  return x;
}

Execution replay(const std::string& text, const std::string& source) {
  Trace trace = read_trace_text(text, source);
  Model model(trace.header.graph, trace.header.robots, trace.header.rules);
  EdgeUsage usage(model);
  std::uint64_t moves = 0, records = 0;
  std::vector<std::vector<Vertex>> positions;
  const Replay replayed = replay_trace(model, trace, source, [&](const StepRecord& record, const std::uint8_t* world) {
    moves += usage.add(record);
    ++records;
    positions.push_back(positions_of(model, world));
  });
  // The first record is genesis (the announcements at time 0), not a step of time.
  const std::uint64_t steps = records == 0 ? 0 : records - 1;
  const World last = records == 0 ? model.genesis() : replayed.last;
  Execution x = execution_of(model, summarize(model, last.data(), usage, moves, steps));
  x.instance = source;
  x.policy = trace.header.policy;
  x.positions = std::move(positions);
  x.trace = text;
  return x;
}

TraceVerdict certify_trace(const std::string& text, const std::string& source) {
  Trace trace = read_trace_text(text, source);
  Model model(trace.header.graph, trace.header.robots, trace.header.rules);
  // The paper's claims on a conforming execution: findings about the paper,
  // not about the implementation, so they do not change the verdict.
  const auto properties = properties::properties_of(properties::parse_claims("all"));
  TraceCertificate c = mrdfs::certify_trace(model, trace, properties);
  TraceVerdict v;
  v.source = source;
  v.verdict = !c.conforms ? "departs" : c.complete ? "conforms" : "incomplete";
  v.conforms = c.conforms && c.complete;
  v.complete = c.complete;
  v.robots = model.robots();
  v.steps_checked = c.steps_checked;
  v.events_checked = c.events_checked;
  if (c.departure) v.departure = departure_of(*c.departure, source, model.robots(), 0);
  for (const checker::ExecutionVerdict& r : c.claims) {
    v.claims[r.id] = std::string(checker::verdict_name(r.verdict));
    if (r.verdict == checker::Verdict::fails) v.explanations[r.id] = r.explanation;
  }
  return v;
}

Certificate certify(py::object robot_class, const std::vector<std::string>& instances,
                    const std::vector<std::size_t>& robots, const std::string& variant, int algorithm,
                    const std::string& orders, std::uint64_t max_runs, std::uint64_t seed, std::string name) {
  // What the CLI refuses, refused with its words (the argument named as Python spells it).
  Rules rules = rules_of(variant, algorithm);
  if (std::optional<std::string> refusal = live_refusal(rules))
    throw InputError(fmt::format("variant='{}': {}", variant, *refusal));
  const auto order_search = parse_orders(orders);
  if (!order_search)
    throw InputError("orders='" + orders +
                     "': expected all, interleavings, sample or pct:D (PCT with a bug depth D from 1 to 1000)");
  if (robots.empty()) throw InputError("robots: expected at least one number of robots");
  for (std::size_t k : robots)
    if (k < 1 || k > 254) throw InputError(fmt::format("robots: {} robots: expected 1 to 254", k));
  if (max_runs < 1) throw InputError("max_runs=0: expected at least 1 run per instance and k");
  generators::InstanceSource source = generators::InstanceSource::parse(instances);
  PythonRobots implementation(std::move(robot_class), name);

  LiveOptions options;
  options.orders = order_search->first;
  options.pct_depth = order_search->second;
  options.max_runs = max_runs;
  options.seed = seed;
  generators::Instance instance{"", 0, "", Graph::from_edges(1, {})};
  auto next = [&](std::string& instance_name, Graph& graph) {
    if (!source.next(instance)) return false;
    instance_name = instance.name;
    graph = instance.graph;
    return true;
  };
  // Runs are numbered across the whole certification, as `mrdfs certify --exec` numbers them.
  const LiveCertificate live = certify_live_instances(next, robots, rules, implementation, options);

  Certificate c;
  c.implementation = std::move(name);
  c.instances = instances;
  c.robots = robots;
  c.variant = rules.variant_name();
  c.algorithm = algorithm;
  c.orders = orders_name(options.orders, options.pct_depth);
  c.instance_count = live.instances;
  c.dropped = live.dropped;
  c.checks = live.checks;
  c.exhaustive_checks = live.exhaustive_checks;
  c.capped_checks = live.capped_checks;
  c.runs = live.runs;
  c.steps = live.steps;
  c.events = live.events;
  c.decisions = live.decisions;
  c.crashes = live.crashes;
  c.checked = live.checked();
  c.exhaustive = live.exhaustive() && !live.bad;
  c.interrupted = live.interrupted;
  c.verdict = std::string(verdict_word(live.verdict()));
  c.summary = live.summary("max_runs");
  for (std::size_t i = 0; i < kCoveredRules; ++i)
    c.coverage[std::string(covered_rule_name(static_cast<CoveredRule>(i)))] = live.coverage.decisions[i];
  c.never_reached = live.never_reached();
  if (live.bad) {
    if (live.bad->departure) {
      c.departure = departure_of(*live.bad->departure, live.bad->instance, live.bad->robots, live.bad->run);
    } else {
      c.failure = live.bad->failure;
      if (!implementation.traceback().empty()) c.traceback = implementation.traceback();
    }
  }
  return c;
}

std::vector<std::string> instance_names(const std::vector<std::string>& specs) {
  generators::InstanceSource source = generators::InstanceSource::parse(specs);
  generators::Instance instance{"", 0, "", Graph::from_edges(1, {})};
  std::vector<std::string> names;
  while (source.next(instance)) names.push_back(instance.name);
  return names;
}

}  // namespace mrdfs::python
