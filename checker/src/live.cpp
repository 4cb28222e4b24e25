// Live certification (see live.hpp).
#include "mrdfs/checker/live.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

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

std::string port_words(Port p) { return p == kNoPort ? "terminate" : "port " + std::to_string(p); }

}  // namespace

LiveResult certify_live(const Model& model, const std::string& instance, Implementation& impl,
                        std::uint64_t max_runs, std::uint64_t first_run, OrderSearch search,
                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const WorldLayout& L = model.layout();
  const std::size_t k = model.robots();
  const bool interleaved = model.rules().interleaved;
  const std::uint64_t max_steps = 8 * model.graph().edge_count() + 16;
  LiveResult result;
  result.instance = instance;
  result.robots = k;
  // The announcement orders chosen so far: (index, number of orders) per choice point.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> trail;
  while (true) {
    const std::uint64_t run = first_run + result.runs;
    ++result.runs;
    std::size_t position = 0;
    try {
      impl.start_run(run, k, instance);
      World w = model.genesis();
      std::vector<Port> arrival(k);
      std::vector<Arrival> kind(k);
      std::uint64_t steps = 0;
      while (!model.is_final(w.data())) {
        if (steps++ > max_steps) {
          result.failure = fmt::format("run {}: the robots have not all terminated after {} steps", run,
                                       max_steps);
          return result;
        }
        move_robots(model, w.data(), arrival.data());
        for (std::size_t i = 0; i < k; ++i)
          kind[i] = interleaved ? Arrival::none : arrive(model, w.data(), static_cast<RobotId>(i), arrival[i]);
        // Vertices in increasing order; at each, the robots that act there.
        std::vector<RobotId> active;
        for (std::size_t i = 0; i < k; ++i)
          if (L.status(w.data(), i) == RobotStatus::active) active.push_back(static_cast<RobotId>(i));
        std::stable_sort(active.begin(), active.end(), [&](RobotId a, RobotId b) {
          return L.vertex(w.data(), a) < L.vertex(w.data(), b);
        });
        for (std::size_t j = 0; j < active.size();) {
          Vertex v = L.vertex(w.data(), active[j]);
          std::size_t end = j;
          while (end < active.size() && L.vertex(w.data(), active[end]) == v) ++end;
          std::vector<RobotId> here(active.begin() + static_cast<std::ptrdiff_t>(j),
                                    active.begin() + static_cast<std::ptrdiff_t>(end));
          j = end;
          std::vector<RobotId> bouncers, order;
          for (RobotId r : here) (kind[r] == Arrival::bounce ? bouncers : order).push_back(r);
          // The world's choice: the announcement order.
          std::uint64_t orders = factorial(order.size());
          if (orders > 1) {
            if (search == OrderSearch::sample) {
              if (result.runs > 1) nth_permutation(order, uniform_below(rng, orders));
            } else {
              if (position == trail.size()) trail.push_back({0, orders});
              nth_permutation(order, trail[position++].first);
            }
          }
          std::vector<std::pair<RobotId, Port>> announced;
          auto refuse = [&](RobotId r, Port answer, std::string allowed, std::string why) {
            Departure d;
            d.time = L.time(w.data());
            d.robot = r;
            d.vertex = v;
            d.device = describe_device(model, w.data(), v);
            d.allowed = std::move(allowed);
            d.rule = why;
            d.message = fmt::format("run {} on {} (k = {}): t = {}: robot {} at vertex {} answered {}: {}", run,
                                    instance, k, d.time, r, v, port_words(answer), why);
            result.departure = std::move(d);
          };
          auto ask = [&](RobotId r) -> Port {
            ++result.decisions;
            return impl.decide(observe(model, w.data(), run, r, arrival[r], here, announced));
          };
          for (RobotId r : bouncers) {
            Port answer = ask(r);
            if (answer != arrival[r]) {
              refuse(r, answer, port_words(arrival[r]),
                     fmt::format("it came back through port {}, not the edge it last left by: a bounce goes "
                                 "straight back (Algorithm 1 lines 2-3)",
                                 arrival[r]));
              return result;
            }
          }
          for (RobotId r : order) {
            if (interleaved) kind[r] = arrive(model, w.data(), r, arrival[r]);
            Port answer = ask(r);
            if (kind[r] == Arrival::bounce) {
              if (answer != arrival[r]) {
                refuse(r, answer, port_words(arrival[r]), "a bounce goes straight back (Algorithm 1 lines 2-3)");
                return result;
              }
              continue;
            }
            if (answer != kNoPort && answer >= model.graph().degree(v)) {
              refuse(r, answer, "a port below " + std::to_string(model.graph().degree(v)),
                     "the vertex has no such port");
              return result;
            }
            if (auto refusal = check_announcement(model, w.data(), r, answer)) {
              Port allowed[256];
              std::size_t n = allowed_ports(model, w.data(), r, allowed);
              std::string list;
              for (std::size_t a = 0; a < n; ++a) list += (a ? ", " : "") + port_words(allowed[a]);
              refuse(r, answer, list, *refusal);
              return result;
            }
            announce(model, w.data(), r, answer);
            announced.push_back({r, answer});
          }
        }
        ++result.steps;
      }
      impl.end_run(run);
    } catch (const ImplementationFailure& failure) {
      result.failure = fmt::format("run {} on {} (k = {}): {}", run, instance, k, failure.what());
      return result;
    }
    if (search == OrderSearch::sample) {
      if (result.runs >= max_runs) break;
      continue;
    }
    // Next announcement order: the last choice point that has one left.
    while (!trail.empty() && trail.back().first + 1 == trail.back().second) trail.pop_back();
    if (trail.empty()) {
      result.exhaustive = true;
      break;
    }
    if (result.runs >= max_runs) break;
    ++trail.back().first;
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
