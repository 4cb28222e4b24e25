// The module's calls (see calls.hpp): arguments checked and named as the
// Python caller wrote them, the checker called, its results copied out.
//
// Checker functions called (the surface to adapt when certification
// changes): certify_live and the Implementation interface (live.hpp, through
// PythonRobots); certify_trace and check_claims_on_execution (certify.hpp);
// read_trace (trace.hpp); simulate_run, replay_run and policy_problem
// (simulation.hpp), which `mrdfs simulate` and `mrdfs replay` call too.
#include "calls.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/live.hpp"
#include "mrdfs/certify/simulation.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/generators/feeds.hpp"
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

// Each robot's vertex, or none while it travels (async).
std::vector<std::optional<Vertex>> positions_of(const Model& model, const std::uint8_t* world) {
  const WorldLayout& L = model.layout();
  std::vector<std::optional<Vertex>> at(model.robots());
  for (std::size_t i = 0; i < model.robots(); ++i) {
    const bool travelling = model.rules().async && L.next_port(world, i) != kNoPort &&
                            (L.status(world, i) == RobotStatus::active || L.status(world, i) == RobotStatus::crashed);
    if (!travelling) at[i] = L.vertex(world, i);
  }
  return at;
}

// The fields of an execution that come from the model and the run.
Execution execution_of(const Model& model, const RunRecord& run) {
  Execution x;
  x.robots = model.robots();
  for (const Edge& e : model.graph().edges()) x.edges.emplace_back(e.u, e.v);
  x.root = model.graph().root();
  x.variant = model.rules().variant_name();
  x.algorithm = static_cast<int>(model.rules().algorithm);
  x.policy = run.policy;
  x.timed = model.rules().timed();
  x.complete = run.complete;
  x.lasso = run.lasso;
  if (x.timed) {
    x.finish_times = run.summary.finish_times;
    if (run.complete) x.exploration_time = run.summary.exploration_time;
  }
  x.multiplicity = run.multiplicity;
  x.moves = run.moves;
  x.steps = run.steps;
  x.events = run.events;
  x.work = run.work;
  for (RobotStatus s : run.status)
    x.status.push_back(s == RobotStatus::terminated ? "terminated" : s == RobotStatus::crashed ? "crashed" : "live");
  return x;
}

// Observers that record the positions: after each step line (synchronous)
// or each event (async, after the start).
struct Positions {
  const Model& model;
  std::vector<std::vector<std::optional<Vertex>>> at;

  explicit Positions(const Model& m) : model(m) {
    if (!m.rules().async) return;
    const World genesis = m.genesis();
    at.push_back(positions_of(m, genesis.data()));
  }
  StepObserver steps() {
    return [this](const StepRecord&, const std::uint8_t* w) { at.push_back(positions_of(model, w)); };
  }
  EventObserver events() {
    return [this](const Event&, const std::uint8_t*, const std::uint8_t* after) {
      if (model.rules().async) at.push_back(positions_of(model, after));
    };
  }
};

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
  if (std::optional<std::string> problem = policy_problem(rules, policy_name))
    throw InputError(fmt::format("policy='{}': {}", policy_name, *problem));
  Model model(generators::single_instance(instance), robots, rules);
  std::ostringstream trace;
  Positions positions(model);
  const RunRecord run = simulate_run(model, SimulationOptions{policy_name, seed, max_steps}, &trace, positions.steps(),
                                     positions.events());
  Execution x = execution_of(model, run);
  x.instance = instance;
  x.positions = std::move(positions.at);
  x.trace = trace.str();
  return x;
}

Execution replay(const std::string& text, const std::string& source) {
  Trace trace = read_trace_text(text, source);
  Model model(trace.header.graph, trace.header.robots, trace.header.rules);
  Positions positions(model);
  const RunRecord run = replay_run(model, trace, source, positions.steps(), positions.events());
  Execution x = execution_of(model, run);
  x.instance = source;
  x.positions = std::move(positions.at);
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
  // Runs are numbered across the whole certification, as `mrdfs certify --exec` numbers them.
  const LiveCertificate live = certify_live_instances(generators::named_graphs(source), robots, rules, implementation, options);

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
