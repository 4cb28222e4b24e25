// The rules of one MR-DFS step, written once (see step.hpp and SEMANTICS.md).
//
// Algorithm 1 (graphs) keeps, per robot and vertex, the original entrance edge
// and the edge last left by; Algorithm 2 (trees) keeps one original entrance
// edge per vertex. Both keep per exit a finished mark and a departure count.
#include "mrdfs/model/step.hpp"

#include <algorithm>
#include <string>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

namespace {

std::size_t slot_of(const Graph& g, Vertex v, Port p) { return g.first_slot(v) + p; }

// Algorithm 2: the port of v marked as v's original entrance (kNoPort if none).
Port vertex_entrance(const Model& model, const std::uint8_t* w, Vertex v) {
  const Graph& g = model.graph();
  for (Port p = 0; p < g.degree(v); ++p)
    if (model.layout().flags(w, slot_of(g, v, p)) & kVertexEntrance) return p;
  return kNoPort;
}

}  // namespace

Port move_robot(const Model& model, std::uint8_t* w, RobotId i) {
  const WorldLayout& L = model.layout();
  const PortTarget& t = model.graph().target(L.vertex(w, i), L.next_port(w, i));
  L.set_vertex(w, i, t.neighbour);
  L.set_next_port(w, i, kNoPort);
  return t.back;
}

bool may_travel_on(const Model& model, const std::uint8_t* w, RobotId i) {
  const WorldLayout& L = model.layout();
  // The seeded fault durations-overrun lets a traversal take D + 1 time units.
  const unsigned longest = model.rules().durations + (model.rules().mutation == Mutation::durations_overrun ? 1u : 0u);
  return model.rules().durations != 0 && L.phase(w) == Phase::running && L.status(w, i) == RobotStatus::active &&
         L.travelled(w, i) + 1u < longest;
}

void move_robots(const Model& model, std::uint8_t* w, Port* arrival_ports, const std::uint8_t* travel_on) {
  const WorldLayout& L = model.layout();
  if (L.phase(w) == Phase::genesis) {
    L.set_phase(w, Phase::running);
    for (std::size_t i = 0; i < L.robots; ++i) arrival_ports[i] = kNoPort;
    return;
  }
  // Without a clock (erase-finished) the time stays 0: it is no part of the state.
  if (model.rules().timed()) L.set_time(w, L.time(w) + 1);
  for (std::size_t i = 0; i < L.robots; ++i) {
    const RobotId r = static_cast<RobotId>(i);
    if (L.status(w, i) != RobotStatus::active) {
      arrival_ports[i] = kNoPort;
    } else if (travel_on != nullptr && travel_on[i] != 0) {
      // durations:D: one more time unit on the way (SEMANTICS.md: "a robot on
      // its way is neither choosing nor arriving").
      MRDFS_INVARIANT(may_travel_on(model, w, r), "a robot travels on past D time units");
      L.set_travelled(w, i, static_cast<std::uint8_t>(L.travelled(w, i) + 1));
      arrival_ports[i] = kTravelling;
    } else {
      L.set_travelled(w, i, 0);
      arrival_ports[i] = move_robot(model, w, r);
    }
  }
}

Arrival arrive(const Model& model, std::uint8_t* w, RobotId i, Port x) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  if (L.status(w, i) != RobotStatus::active || x == kTravelling) return Arrival::none;
  Vertex v = L.vertex(w, i);
  Port& entrance = L.entrance(w, i, v);
  if (x == kNoPort) {  // time 0 at root (SEMANTICS.md step 4)
    entrance = kNoEntrance;
    return Arrival::first_visit;
  }
  std::uint8_t& flags = L.flags(w, slot_of(g, v, x));
  if (model.rules().compact_device) flags |= kEntered;

  if (model.rules().algorithm == Algorithm::tree) {
    // Algorithm 2, lines 3-8. "Not visited by any robot before": no port of v
    // carries the entrance mark yet (v != root; root counts as visited).
    bool robot_was_here = entrance != kNotVisited;
    if (v != g.root() && vertex_entrance(model, w, v) == kNoPort) flags |= kVertexEntrance;
    if (robot_was_here) {
      flags |= kFinished;
      return Arrival::return_;
    }
    entrance = x;
    return Arrival::first_visit;
  }

  // Algorithm 1, lines 2-10.
  if (entrance == kNotVisited) {
    entrance = x;
    return Arrival::first_visit;
  }
  Port& last_left = L.last_left(w, i, v);
  const Mutation mutation = model.rules().mutation;
  if (x != last_left) {
    if (mutation != Mutation::bounce_not_finished) flags |= kFinished;
    if (model.rules().literal_bounce) last_left = x;
    L.set_next_port(w, i, x);
    return Arrival::bounce;
  }
  if (mutation != Mutation::return_not_finished) flags |= kFinished;
  return Arrival::return_;
}

std::vector<std::vector<std::uint8_t>> traversal_durations(std::span<const std::vector<Port>> joint_moves) {
  std::vector<std::vector<std::uint8_t>> out(joint_moves.size());
  for (std::size_t t = 0; t < joint_moves.size(); ++t) {
    out[t].assign(joint_moves[t].size(), 0);
    for (std::size_t i = 0; i < joint_moves[t].size(); ++i) {
      const Port p = joint_moves[t][i];
      if (p == kTravelling || p >= kMaxDegree) continue;  // no traversal begins: a mark, not a port
      std::size_t end = t + 1;
      while (end < joint_moves.size() && joint_moves[end][i] == kTravelling) ++end;
      if (end < joint_moves.size() && joint_moves[end][i] != kCrashed)
        out[t][i] = static_cast<std::uint8_t>(std::min<std::size_t>(end - t, 0xFF));
    }
  }
  return out;
}

void move_and_arrive(const Model& model, std::uint8_t* w, Port* arrival_ports, Arrival* arrivals) {
  move_robots(model, w, arrival_ports);
  for (std::size_t i = 0; i < model.robots(); ++i)
    arrivals[i] = arrive(model, w, static_cast<RobotId>(i), arrival_ports[i]);
}

Port retreat_port(const Model& model, const std::uint8_t* w, RobotId i) {
  const WorldLayout& L = model.layout();
  Vertex v = L.vertex(w, i);
  const Mutation mutation = model.rules().mutation;
  if (v == model.graph().root() && mutation == Mutation::never_terminate && model.graph().degree(v) > 0) return 0;
  if (v == model.graph().root() || mutation == Mutation::terminate_anywhere) return kNoPort;
  if (model.rules().algorithm == Algorithm::tree) return vertex_entrance(model, w, v);
  return L.entrance(w, i, v);
}

std::size_t allowed_ports(const Model& model, const std::uint8_t* w, RobotId i, Port* out) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  Vertex v = L.vertex(w, i);
  std::size_t n = 0;
  const Mutation mutation = model.rules().mutation;
  const bool any = model.rules().no_preference || mutation == Mutation::no_least_used;
  const bool most = mutation == Mutation::most_used;
  int best = -1;
  for (Port p = 0; p < g.degree(v); ++p) {
    if (!model.eligible_for(w, v, p, i)) continue;
    if (any) {
      out[n++] = p;
      continue;
    }
    // Score: fewer departures is better (more, under the most-used fault).
    int d = L.departures(w, slot_of(g, v, p));
    int score = most ? d : 0x100 - d;
    if (score > best) {
      best = score;
      n = 0;
    }
    if (score == best) out[n++] = p;
  }
  if (n == 0) out[n++] = retreat_port(model, w, i);
  return n;
}

Choice choice_kind(const Model& model, const std::uint8_t* w, RobotId i, Port p) {
  if (p == kNoPort) return Choice::terminate;
  return p == retreat_port(model, w, i) ? Choice::retreat : Choice::explore;
}

namespace {

// Whether p at v may ever be eligible again: not the original entrance edge of
// any robot (entrances are never erased; finished marks may be, under
// erase-finished). Under others-entrances-eligible every port may be.
bool may_become_eligible(const Model& model, const std::uint8_t* w, Vertex v, Port p) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  if (model.rules().mutation == Mutation::others_entrances_eligible && model.rules().algorithm == Algorithm::graph)
    return true;
  const std::uint8_t f = L.flags(w, g.first_slot(v) + p);
  if (model.rules().algorithm == Algorithm::tree) return (f & kVertexEntrance) == 0;
  if (model.rules().compact_device) return (f & kEntered) == 0;
  for (std::size_t r = 0; r < L.robots; ++r)
    if (L.entrance(w, r, v) == p) return false;
  return true;
}

// Under erase-finished:inf a run may go on for ever, and the departure
// counters with it. The rules compare departures(v, .) only among the edges
// eligible at v, so subtracting one constant from every edge that may become
// eligible at v again changes no choice: the model keeps their minimum at 0,
// and a run that repeats its moves repeats its worlds (a cycle, not an
// overflow).
void shift_departures(const Model& model, std::uint8_t* w, Vertex v) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  unsigned low = 0x100;
  for (Port q = 0; q < g.degree(v); ++q)
    if (may_become_eligible(model, w, v, q)) low = std::min<unsigned>(low, L.departures(w, g.first_slot(v) + q));
  if (low == 0 || low == 0x100) return;
  for (Port q = 0; q < g.degree(v); ++q)
    if (may_become_eligible(model, w, v, q))
      L.departures(w, g.first_slot(v) + q) = static_cast<std::uint8_t>(L.departures(w, g.first_slot(v) + q) - low);
}

}  // namespace

void announce(const Model& model, std::uint8_t* w, RobotId i, Port p) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  Vertex v = L.vertex(w, i);
  switch (choice_kind(model, w, i, p)) {
    case Choice::terminate:
      L.set_status(w, i, RobotStatus::terminated);
      L.set_finish_time(w, i, L.time(w));
      L.set_next_port(w, i, kNoPort);
      return;
    case Choice::explore: {
      std::uint8_t& d = L.departures(w, slot_of(g, v, p));
      if (d == 0xFF)
        throw ModelLimit("departure counter of port " + std::to_string(p) + " at vertex " +
                         std::to_string(v) + " would exceed 255");
      ++d;
      if (model.rules().erase_finished == Rules::kUnboundedErasures) shift_departures(model, w, v);
      break;
    }
    case Choice::retreat:
      // The seeded fault retreat-forgets: having come back to v (it left v
      // before), the robot clears its record of v as it retreats for good.
      if (model.rules().mutation == Mutation::retreat_forgets && model.rules().algorithm == Algorithm::graph &&
          v != g.root() && L.last_left(w, i, v) != kNoPort) {
        L.entrance(w, i, v) = kNotVisited;
        L.last_left(w, i, v) = kNoPort;
        L.set_next_port(w, i, p);
        return;
      }
      break;
  }
  if (model.rules().algorithm == Algorithm::graph) L.last_left(w, i, v) = p;
  L.set_next_port(w, i, p);
}

namespace {

std::string departures_text(unsigned n) {
  return std::to_string(n) + (n == 1 ? " departure" : " departures");
}

const char* was_were(std::size_t n) { return n == 1 ? " was" : " were"; }

std::string port_list(const Model& model, const std::uint8_t* w, Vertex v, const Port* ports,
                      std::size_t n) {
  std::string s;
  for (std::size_t j = 0; j < n; ++j) {
    if (!s.empty()) s += ", ";
    if (ports[j] == kNoPort) {
      s += "terminate";
      continue;
    }
    s += "port " + std::to_string(ports[j]);
    if (model.eligible(w, v, ports[j]))
      s += " (" + departures_text(model.layout().departures(w, model.graph().first_slot(v) + ports[j])) +
           ")";
  }
  return s;
}

// Explains why robot i may not announce p (p is not among allowed[0..n)).
std::string explain_refusal(const Model& model, const std::uint8_t* w, RobotId i, Port p,
                            const Port* allowed, std::size_t n) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  Vertex v = L.vertex(w, i);
  std::string who = "robot " + std::to_string(i) + " at vertex " + std::to_string(v) + " at t = " +
                    std::to_string(L.time(w));
  const char* line13 = model.rules().algorithm == Algorithm::tree ? "Algorithm 2 line 10"
                                                                  : "Algorithm 1 line 13";
  const char* line15 = model.rules().algorithm == Algorithm::tree ? "Algorithm 2 line 12"
                                                                  : "Algorithm 1 line 15";
  if (p != kNoPort && p >= g.degree(v))
    return who + " took port " + std::to_string(p) + ", but the vertex has only " +
           std::to_string(g.degree(v)) + " ports";
  // allowed[0] is kNoPort when the robot must terminate: test that before reading its flags.
  bool some_eligible = allowed[0] != kNoPort && model.eligible(w, v, allowed[0]);
  if (p == kNoPort) {
    if (some_eligible)
      return who + " terminated while " + port_list(model, w, v, allowed, n) + was_were(n) +
             " eligible: " + line13;
    return who + " terminated away from the root; it must return by its original entrance edge (" +
           line15 + ")";
  }
  if (!some_eligible)
    return who + " took port " + std::to_string(p) + ", but no edge is eligible there, so it must " +
           (allowed[0] == kNoPort ? std::string("terminate at the root")
                                  : "return by its original entrance edge, port " +
                                        std::to_string(allowed[0])) +
           " (" + line15 + ")";
  if (!model.eligible(w, v, p)) {
    std::uint8_t f = L.flags(w, g.first_slot(v) + p);
    std::string why = (f & kFinished) ? "it is finished at v" : "it is an original entrance edge to v";
    return who + " took port " + std::to_string(p) + ", which is not eligible (" + why + ") while " +
           port_list(model, w, v, allowed, n) + was_were(n) + ": eligibility, " + line13;
  }
  return who + " took port " + std::to_string(p) + " with " +
         departures_text(L.departures(w, g.first_slot(v) + p)) + " while " +
         port_list(model, w, v, allowed, n) + was_were(n) + " eligible: least-used rule, " + line13;
}

}  // namespace

std::optional<std::string> check_announcement(const Model& model, const std::uint8_t* world,
                                              RobotId i, Port p) {
  Port allowed[256];
  std::size_t n = allowed_ports(model, world, i, allowed);
  if (std::find(allowed, allowed + n, p) != allowed + n) return std::nullopt;
  return explain_refusal(model, world, i, p, allowed, n);
}

std::optional<StepViolation> perform_step(const Model& model, std::uint8_t* out,
                                          const StepChoices& choices,
                                          std::vector<Arrival>* arrivals, const std::uint8_t* travel_on) {
  const WorldLayout& L = model.layout();
  const std::size_t k = L.robots;
  std::vector<Port> arrival(k);
  if (travel_on != nullptr)
    for (std::size_t i = 0; i < k; ++i)
      if (travel_on[i] != 0 && !may_travel_on(model, out, static_cast<RobotId>(i)))
        return StepViolation{static_cast<RobotId>(i), L.vertex(out, i),
                             "robot " + std::to_string(i) + " is still on its way at t = " +
                                 std::to_string(L.time(out) + 1) + ", but " +
                                 (L.status(out, i) != RobotStatus::active || L.phase(out) != Phase::running
                                      ? std::string("it is not travelling")
                                      : "its traversal has taken " + std::to_string(L.travelled(out, i) + 1) +
                                            " time units, and durations:" +
                                            std::to_string(model.rules().durations) + " allows at most " +
                                            std::to_string(model.rules().longest_traversal())) +
                                 " (SEMANTICS.md, \"durations:D\")"};
  move_robots(model, out, arrival.data(), travel_on);
  const bool interleaved = model.rules().interleaved;

  std::vector<Arrival> kind(k, Arrival::none);
  if (!interleaved)
    for (std::size_t i = 0; i < k; ++i) kind[i] = arrive(model, out, static_cast<RobotId>(i), arrival[i]);

  // Who must appear in the announcements: choosers (or, interleaved, every
  // robot that moved).
  std::vector<std::uint8_t> pending(k, 0);
  for (std::size_t i = 0; i < k; ++i) {
    bool moved = L.status(out, i) == RobotStatus::active && arrival[i] != kTravelling;
    pending[i] = interleaved ? moved : announces(kind[i]);
  }
  for (const VertexChoices& vc : choices) {
    if (vc.order.size() != vc.ports.size())
      return StepViolation{0, vc.vertex, "the announcements at vertex " + std::to_string(vc.vertex) +
                                             " list " + std::to_string(vc.order.size()) +
                                             " robots but " + std::to_string(vc.ports.size()) +
                                             " ports"};
    for (std::size_t j = 0; j < vc.order.size(); ++j) {
      RobotId i = vc.order[j];
      Port p = vc.ports[j];
      if (i >= k) return StepViolation{i, vc.vertex, "robot " + std::to_string(i) + " does not exist"};
      if (L.vertex(out, i) != vc.vertex || !pending[i])
        return StepViolation{i, vc.vertex,
                             "robot " + std::to_string(i) + " announces at vertex " +
                                 std::to_string(vc.vertex) + " at t = " + std::to_string(L.time(out)) +
                                 ", but it " +
                                 (L.vertex(out, i) != vc.vertex
                                      ? "stands at vertex " + std::to_string(L.vertex(out, i))
                                      : std::string("does not announce there now (it bounced, "
                                                    "terminated, or already announced)")) };
      pending[i] = 0;
      if (interleaved) kind[i] = arrive(model, out, i, arrival[i]);
      if (kind[i] == Arrival::bounce) {
        if (p != L.next_port(out, i))
          return StepViolation{i, vc.vertex,
                               "robot " + std::to_string(i) + " at vertex " + std::to_string(vc.vertex) +
                                   " at t = " + std::to_string(L.time(out)) + " bounced in through port " +
                                   std::to_string(L.next_port(out, i)) + " and must go straight back " +
                                   "through it, but took " +
                                   (p == kNoPort ? std::string("none") : "port " + std::to_string(p)) +
                                   " (Algorithm 1 line 3)"};
        continue;
      }
      if (auto refusal = check_announcement(model, out, i, p))
        return StepViolation{i, vc.vertex, *refusal};
      announce(model, out, i, p);
    }
  }
  for (std::size_t i = 0; i < k; ++i)
    if (pending[i])
      return StepViolation{static_cast<RobotId>(i), L.vertex(out, i),
                           "robot " + std::to_string(i) + " at vertex " +
                               std::to_string(L.vertex(out, i)) + " at t = " +
                               std::to_string(L.time(out)) + " must announce but no announcement lists it"};
  if (arrivals) *arrivals = kind;
  return std::nullopt;
}

}  // namespace mrdfs
