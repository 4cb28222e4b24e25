// Live certification (see live.hpp).
#include "mrdfs/checker/live.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "mrdfs/checker/execution.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"

namespace mrdfs {

namespace {

Observation observe(const Model& m, const std::uint8_t* w, std::uint64_t run, RobotId robot, Port arrival,
                    const std::vector<RobotId>& here, const std::vector<std::pair<RobotId, Port>>& announced) {
  const WorldLayout& L = m.layout();
  const Graph& g = m.graph();
  Observation o;
  o.run = run;
  o.time = L.time(w);
  o.robot = robot;
  o.vertex = L.vertex(w, robot);
  o.root = o.vertex == g.root();
  o.arrival_port = arrival;
  for (Port p = 0; p < g.degree(o.vertex); ++p) {
    std::size_t slot = g.first_slot(o.vertex) + p;
    o.ports.push_back({(L.flags(w, slot) & kFinished) != 0, L.departures(w, slot)});
  }
  for (std::size_t i = 0; i < m.robots(); ++i) {
    Port e = L.entrance(w, i, o.vertex);
    if (e != kNotVisited) o.visitors.push_back({static_cast<RobotId>(i), e, L.last_left(w, i, o.vertex)});
  }
  o.here = here;
  o.announced = announced;
  return o;
}

std::uint64_t factorial(std::size_t m) {
  std::uint64_t f = 1;
  for (std::size_t i = 2; i <= m; ++i) f *= i;
  return f;
}

// The index-th permutation of `items` (factorial number system).
void nth_permutation(std::vector<RobotId>& items, std::uint64_t index) {
  std::vector<RobotId> pool = items;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::uint64_t f = factorial(pool.size() - 1);
    std::size_t pick = static_cast<std::size_t>(index / f);
    index %= f;
    items[i] = pool[pick];
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(pick));
  }
}

// Adds one conforming run's verdicts to the tallies.
void tally(LiveResult& result, std::uint64_t run, const std::vector<checker::ExecutionVerdict>& verdicts) {
  for (std::size_t p = 0; p < verdicts.size(); ++p) {
    ClaimTally& tally = result.claims[p];
    if (verdicts[p].verdict != checker::Verdict::holds && verdicts[p].verdict != checker::Verdict::fails) continue;
    ++tally.runs;
    if (verdicts[p].verdict == checker::Verdict::fails && tally.fails++ == 0)
      tally.first_failure = fmt::format("run {}: {}", run, verdicts[p].explanation);
  }
}

// The choices made so far in a run (position: the option taken, and how many
// there were), for trying every run depth first.
using Trail = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

// After a conforming run: moves `trail` to the next run to try, or returns
// true when there is none (every run tried: exhaustive) or max_runs is reached.
bool last_run(Trail& trail, LiveResult& result, OrderSearch search, std::uint64_t max_runs) {
  if (search == OrderSearch::sample) return result.runs >= max_runs;
  // The last choice point that has an option left.
  while (!trail.empty() && trail.back().first + 1 == trail.back().second) trail.pop_back();
  if (trail.empty()) {
    result.exhaustive = true;
    return true;
  }
  if (result.runs >= max_runs) {
    result.capped = true;
    return true;
  }
  ++trail.back().first;
  return false;
}

// The events the world may schedule next in an asynchronous run: each robot
// that can act (ready: its choose, whose port the implementation decides;
// travelling: its arrival), in id order, then each live robot's crash while
// the budget lasts. The ports of a choose are the implementation's.
std::vector<Event> schedulable(const Model& m, const std::uint8_t* w) {
  const WorldLayout& L = m.layout();
  std::vector<Event> events;
  for (std::size_t i = 0; i < L.robots; ++i) {
    const RobotStatus s = L.status(w, i);
    if (s == RobotStatus::ready) events.push_back(Event{EventKind::choose, static_cast<RobotId>(i), kNoPort, 0});
    if (s == RobotStatus::active) events.push_back(Event{EventKind::arrive, static_cast<RobotId>(i), kNoPort, 0});
  }
  if (crash_budget(m, w) > 0)
    for (std::size_t i = 0; i < L.robots; ++i)
      if (m.live(w, i)) events.push_back(Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0});
  return events;
}

// certify_live under async: the world chooses the interleaving.
LiveResult certify_events(const Model& model, const std::string& instance, Implementation& impl,
                          std::uint64_t max_runs, std::uint64_t first_run, OrderSearch search, std::uint64_t seed,
                          std::span<const checker::Property* const> properties) {
  std::mt19937_64 rng(seed);
  const std::size_t k = model.robots();
  const WorldLayout& L = model.layout();
  const std::uint64_t max_events = 16 * model.graph().edge_count() * k + 64;
  LiveResult result;
  result.instance = instance;
  result.robots = k;
  for (const checker::Property* property : properties) result.claims.push_back({std::string(property->id()), 0, 0, {}});
  // The events chosen so far: (index, number of schedulable events) per choice point.
  Trail trail;
  World before;
  while (true) {
    const std::uint64_t run = first_run + result.runs;
    ++result.runs;
    result.run = run;
    std::size_t position = 0;
    try {
      impl.start_run(run, k, instance);
      Referee referee(model);
      checker::ExecutionMonitor monitor(model, properties, referee.world());
      const bool observes = monitor.observes_steps();
      auto ask = [&](RobotId r, Port arrival) {
        ++result.decisions;
        const std::uint8_t* w = referee.world();
        Observation o = observe(model, w, run, r, arrival, {r}, {});
        o.time = static_cast<std::uint32_t>(referee.events());
        return impl.decide(o);
      };
      // The port each ready robot arrived by (kNoPort: the start at root).
      std::vector<Port> arrived(k, kNoPort);
      while (!model.is_final(referee.world())) {
        if (referee.events() >= max_events) {
          result.failure = fmt::format("run {} on {} (k = {}): the robots have not all terminated after {} events",
                                       run, instance, k, max_events);
          return result;
        }
        const std::vector<Event> options = schedulable(model, referee.world());
        std::size_t pick = 0;
        if (options.size() > 1) {
          if (search == OrderSearch::sample) {
            if (result.runs > 1) pick = static_cast<std::size_t>(uniform_below(rng, options.size()));
          } else {
            if (position == trail.size()) trail.push_back({0, options.size()});
            pick = static_cast<std::size_t>(trail[position++].first);
          }
        }
        Event e = options[pick];
        if (e.kind == EventKind::choose) e.port = ask(e.robot, arrived[e.robot]);
        if (observes) before.assign(referee.world(), referee.world() + L.bytes);
        if (std::optional<Departure> departure = referee.event(e)) {
          impl.check_unasked(true);
          result.departure = std::move(departure);
          return result;
        }
        ++result.events;
        if (observes) monitor.event(before.data(), e, referee.world());
        if (e.kind == EventKind::arrive) {
          arrived[e.robot] = referee.event_arrival_port();
          if (referee.event_arrival() == Arrival::bounce) {
            // The bounce is part of the arrival: the robot is asked now and must go straight back.
            const Port answer = ask(e.robot, referee.event_arrival_port());
            if (answer != referee.event_arrival_port()) {
              impl.check_unasked(true);
              const Vertex v = L.vertex(referee.world(), e.robot);
              result.departure = Departure{
                  static_cast<std::uint32_t>(referee.events()), e.robot, v,
                  describe_device(model, referee.world(), v), port_words(referee.event_arrival_port()) + " (straight back)",
                  "a bounce goes straight back through the edge it came by (Algorithm 1 lines 2-3)",
                  fmt::format("robot {} bounced in at vertex {} through port {} (not the edge it last left by) and "
                              "must go straight back through it, but {}",
                              e.robot, v, referee.event_arrival_port(),
                              answer == kNoPort ? std::string("terminated") : "took port " + std::to_string(answer))};
              return result;
            }
          }
        }
      }
      impl.end_run(run);
      impl.check_unasked(false);
      tally(result, run, monitor.finish(referee.world(), true, referee.events()));
    } catch (const ImplementationFailure& failure) {
      result.failure = fmt::format("run {} on {} (k = {}): {}", run, instance, k, failure.what());
      return result;
    }
    if (last_run(trail, result, search, max_runs)) break;
  }
  result.conforms = true;
  return result;
}

}  // namespace

LiveResult certify_live(const Model& model, const std::string& instance, Implementation& impl,
                        std::uint64_t max_runs, std::uint64_t first_run, OrderSearch search,
                        std::uint64_t seed, std::span<const checker::Property* const> properties) {
  if (model.rules().async) return certify_events(model, instance, impl, max_runs, first_run, search, seed, properties);
  std::mt19937_64 rng(seed);
  const std::size_t k = model.robots();
  const std::uint64_t max_steps = 8 * model.graph().edge_count() + 16;
  LiveResult result;
  result.instance = instance;
  result.robots = k;
  for (const checker::Property* property : properties) result.claims.push_back({std::string(property->id()), 0, 0, {}});
  // The announcement orders chosen so far: (index, number of orders) per choice point.
  Trail trail;
  while (true) {
    const std::uint64_t run = first_run + result.runs;
    ++result.runs;
    result.run = run;
    std::size_t position = 0;
    try {
      impl.start_run(run, k, instance);
      Referee referee(model);
      checker::ExecutionMonitor monitor(model, properties, referee.world());
      const bool observes_steps = monitor.observes_steps();
      while (!referee.final()) {
        if (referee.steps() > max_steps) {
          result.failure = fmt::format("run {} on {} (k = {}): the robots have not all terminated after {} steps",
                                       run, instance, k, max_steps);
          return result;
        }
        referee.begin_step();
        for (const Referee::Group& g : referee.groups()) {
          std::vector<RobotId> here = g.bouncers;
          here.insert(here.end(), g.announcers.begin(), g.announcers.end());
          std::sort(here.begin(), here.end());
          std::vector<std::pair<RobotId, Port>> announced;
          // Robots that bounced are asked first; the others in the order the world chooses.
          std::vector<RobotId> order = g.announcers;
          std::uint64_t orders = factorial(order.size());
          if (orders > 1) {
            if (search == OrderSearch::sample) {
              if (result.runs > 1) nth_permutation(order, uniform_below(rng, orders));
            } else {
              if (position == trail.size()) trail.push_back({0, orders});
              nth_permutation(order, trail[position++].first);
            }
          }
          std::vector<RobotId> sequence = g.bouncers;
          sequence.insert(sequence.end(), order.begin(), order.end());
          for (RobotId r : sequence) {
            referee.turn(r);
            ++result.decisions;
            const Port answer = impl.decide(
                observe(model, referee.world(), run, r, referee.arrival_port(r), here, announced));
            if (std::optional<Departure> departure = referee.take(r, answer)) {
              // A late answer nobody asked for explains a wrong one: that is a protocol error.
              impl.check_unasked(true);
              result.departure = std::move(departure);
              return result;
            }
            if (referee.arrival(r) != Arrival::bounce) announced.push_back({r, answer});
          }
        }
        referee.end_step();
        ++result.steps;
        if (observes_steps) monitor.step(referee.previous(), referee.joint_move(), referee.world());
      }
      impl.end_run(run);
      impl.check_unasked(false);
      tally(result, run, monitor.finish(referee.world(), true, referee.steps()));
    } catch (const ImplementationFailure& failure) {
      result.failure = fmt::format("run {} on {} (k = {}): {}", run, instance, k, failure.what());
      return result;
    }
    if (last_run(trail, result, search, max_runs)) break;
  }
  result.conforms = true;
  return result;
}

void ReferenceImplementation::start_run(std::uint64_t, std::size_t robots, const std::string&) {
  robots_.assign(robots, Memory{});
}

Port ReferenceImplementation::decide(const Observation& o) {
  Memory& me = robots_.at(o.robot);
  auto find = [](std::vector<std::pair<Vertex, Port>>& list, Vertex v) -> Port* {
    for (auto& [u, p] : list)
      if (u == v) return &p;
    return nullptr;
  };
  Port* entrance = find(me.entrance, o.vertex);
  if (entrance == nullptr) {  // first visit (Algorithm 1 lines 6-7)
    me.entrance.push_back({o.vertex, o.arrival_port == kNoPort ? kNoEntrance : o.arrival_port});
    entrance = &me.entrance.back().second;
  } else {
    Port* left = find(me.last_left, o.vertex);
    if (left == nullptr || *left != o.arrival_port) return o.arrival_port;  // bounce (lines 2-3)
  }
  // Eligible: not finished and nobody's original entrance (line 12); fewest departures (line 13).
  Port best = kNoPort;
  for (Port p = 0; p < o.ports.size(); ++p) {
    if (o.ports[p].finished) continue;
    bool someones_entrance = std::any_of(o.visitors.begin(), o.visitors.end(),
                                         [&](const Observation::Visitor& v) { return v.entrance == p; });
    if (someones_entrance) continue;
    if (best == kNoPort || o.ports[p].departures < o.ports[best].departures) best = p;
  }
  if (best == kNoPort) best = o.root ? kNoPort : *entrance;  // line 15, or terminate at root
  if (best != kNoPort) {
    Port* left = find(me.last_left, o.vertex);
    if (left)
      *left = best;
    else
      me.last_left.push_back({o.vertex, best});
  }
  return best;
}

}  // namespace mrdfs
