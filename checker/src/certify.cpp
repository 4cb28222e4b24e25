// Trace certification (see certify.hpp).
//
// Membership is decided by the successor enumerator: a step conforms iff its
// joint move is among those listed. The explanation of a departure is found
// robot by robot, in the order the rules apply: a robot that has terminated
// must not move; a bounce must go straight back (Algorithm 1 lines 2-3); where
// no edge is eligible the robot must take its original entrance edge, or
// terminate at the root (line 15); otherwise it must take an eligible edge
// (line 12) and, together with the other robots announcing there, the edges
// taken must be reachable by announcing one after another under the
// least-used rule (line 13): an edge taken up to c' departures needs every
// other eligible edge at c' - 1 or more.
#include "mrdfs/checker/certify.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mrdfs/checker/execution.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs {

std::string describe_device(const Model& model, const std::uint8_t* w, Vertex v) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  std::string s = fmt::format("device at vertex {}:", v);
  for (Port p = 0; p < g.degree(v); ++p) {
    std::size_t slot = g.first_slot(v) + p;
    s += fmt::format(" port {} (to {}): {}{} departure{}", p, g.target(v, p).neighbour,
                     (L.flags(w, slot) & kFinished) ? "finished, " : "", L.departures(w, slot),
                     L.departures(w, slot) == 1 ? "" : "s");
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.entrance(w, i, v) == p) s += fmt::format(", original entrance of robot {}", i);
    s += ";";
  }
  std::string visitors;
  for (std::size_t i = 0; i < model.robots(); ++i) {
    Port e = L.entrance(w, i, v);
    if (e == kNotVisited) continue;
    Port left = L.last_left(w, i, v);
    visitors += fmt::format(" robot {} (entered by {}, last left by {})", i,
                            e == kNoEntrance ? std::string("none: root") : "port " + std::to_string(e),
                            left == kNoPort ? std::string("none yet") : "port " + std::to_string(left));
  }
  s += visitors.empty() ? " no robot has been here" : " robots that have been here:" + visitors;
  return s;
}

namespace {

std::string port_text(Port p) { return p == kNoPort ? "terminate" : "port " + std::to_string(p); }

std::string line(const Model& m, int graph_line, int tree_line) {
  return m.rules().algorithm == Algorithm::tree ? fmt::format("Algorithm 2 line {}", tree_line)
                                                : fmt::format("Algorithm 1 line {}", graph_line);
}

// Explains why `moves` is not allowed from `pre`; `post` is `pre` after moving
// and arriving (non-interleaved), `arrival` each robot's classification.
Departure explain(const Model& m, const std::uint8_t* pre, const std::uint8_t* post,
                  const std::vector<Arrival>& arrival, const std::vector<Port>& arrival_port,
                  std::span<const Port> moves) {
  const WorldLayout& L = m.layout();
  const Graph& g = m.graph();
  const std::size_t k = m.robots();
  Departure d;
  d.time = L.time(post);
  auto finish = [&](std::size_t i, std::string allowed, std::string rule, std::string what) {
    d.robot = static_cast<RobotId>(i);
    d.vertex = L.vertex(post, i);
    d.device = describe_device(m, post, d.vertex);
    d.allowed = std::move(allowed);
    d.rule = std::move(rule);
    d.message = fmt::format("t = {}: robot {} at vertex {} {}: {}", d.time, i, d.vertex, what, d.rule);
    return d;
  };
  for (std::size_t i = 0; i < k; ++i) {
    Vertex v = L.vertex(post, i);
    if (L.status(pre, i) != RobotStatus::active) {
      if (moves[i] != kNoPort)
        return finish(i, "no move", "a robot that has terminated never moves again (SEMANTICS.md)",
                      "had terminated but took " + port_text(moves[i]));
      continue;
    }
    if (moves[i] != kNoPort && moves[i] >= g.degree(v))
      return finish(i, "a port below " + std::to_string(g.degree(v)), "the vertex has no such port",
                    "took " + port_text(moves[i]));
    if (arrival[i] == Arrival::bounce) {
      if (moves[i] != arrival_port[i])
        return finish(i, port_text(arrival_port[i]),
                      "a bounce goes straight back through the edge it came by (Algorithm 1 lines 2-3)",
                      fmt::format("came back through port {}, not the edge it last left by, and took {}",
                                  arrival_port[i], port_text(moves[i])));
      continue;
    }
    Port allowed[256];
    allowed_ports(m, post, static_cast<RobotId>(i), allowed);
    bool some_eligible = allowed[0] != kNoPort && m.eligible(post, v, allowed[0]);
    if (!some_eligible) {
      if (moves[i] != allowed[0])
        return finish(i, port_text(allowed[0]),
                      allowed[0] == kNoPort
                          ? std::string("at the root with no eligible edge a robot terminates (SEMANTICS.md step 3)")
                          : fmt::format("with no eligible edge a robot returns by its original entrance edge ({})",
                                        line(m, 15, 12)),
                      "found no eligible edge but took " + port_text(moves[i]));
      continue;
    }
    if (moves[i] == kNoPort || !m.eligible(post, v, moves[i])) {
      std::string eligible;
      for (Port p = 0; p < g.degree(v); ++p)
        if (m.eligible(post, v, p)) eligible += (eligible.empty() ? "" : ", ") + std::to_string(p);
      return finish(i, "an eligible edge: port " + eligible,
                    fmt::format("a robot takes an edge that is neither finished nor anyone's original "
                                "entrance edge while there is one ({})",
                                line(m, 12, 9)),
                    "took " + port_text(moves[i]) + (moves[i] == kNoPort ? "" : ", which is not eligible"));
    }
  }
  // Every robot took an individually possible edge: the least-used rule must
  // fail for the edges taken together at some vertex. The robot blamed is the
  // last (highest id) of those that took the over-used edge: in any order, one
  // of them announced it when it was no longer least used.
  for (std::size_t i = k; i-- > 0;) {
    if (L.status(pre, i) != RobotStatus::active || !announces(arrival[i])) continue;
    Vertex v = L.vertex(post, i);
    Port p = moves[i];
    if (!m.eligible(post, v, p)) continue;
    auto final_departures = [&](Port q) {
      unsigned c = L.departures(post, g.first_slot(v) + q);
      for (std::size_t j = 0; j < k; ++j)
        if (L.status(pre, j) == RobotStatus::active && announces(arrival[j]) && L.vertex(post, j) == v &&
            moves[j] == q)
          ++c;
      return c;
    };
    unsigned cp = final_departures(p);
    for (Port q = 0; q < g.degree(v); ++q) {
      if (q == p || !m.eligible(post, v, q)) continue;
      unsigned cq = final_departures(q);
      if (cq + 1 < cp) {
        unsigned before = L.departures(post, g.first_slot(v) + p);
        return finish(i, fmt::format("port {} (it ends this step at {} departures)", q, cq),
                      fmt::format("least-used rule, {}", line(m, 13, 10)),
                      fmt::format("took port {} (the robots here took it from {} to {} departures) while "
                                  "port {} was eligible and ends at {}",
                                  p, before, cp, q, cq));
      }
    }
  }
  d.time = L.time(post);
  d.message = fmt::format("t = {}: the joint move is not one the model allows", d.time);
  d.rule = "SEMANTICS.md";
  return d;
}

}  // namespace

TraceCertificate certify_trace(const Model& model, const Trace& trace) {
  const WorldLayout& L = model.layout();
  const std::size_t k = model.robots();
  TraceCertificate c;
  World world = model.genesis();
  SuccessorEnumerator enumerator(model);
  for (const TraceStep& step : trace.steps) {
    if (model.is_final(world.data())) {
      Departure d;
      d.time = step.time;
      d.rule = "a robot that has terminated never moves again (SEMANTICS.md)";
      d.message = fmt::format("t = {}: every robot has terminated, but the trace goes on", step.time);
      c.departure = d;
      return c;
    }
    World next = world;
    const bool found = enumerator.find(world.data(), step.moves, next.data());
    if (found && step.choices) {
      World checked = world;
      if (auto violation = perform_step(model, checked.data(), *step.choices)) {
        Departure d;
        d.time = step.time;
        d.robot = violation->robot;
        d.vertex = violation->vertex;
        d.rule = "the recorded announcements";
        d.message = fmt::format("t = {}: the joint move is allowed, but the recorded announcements are "
                                "not: {}",
                                step.time, violation->message);
        c.departure = d;
        return c;
      }
    }
    if (!found) {
      World post = world;
      std::vector<Port> arrival_port(k);
      std::vector<Arrival> arrival(k);
      move_and_arrive(model, post.data(), arrival_port.data(), arrival.data());
      c.departure = explain(model, world.data(), post.data(), arrival, arrival_port, step.moves);
      if (L.time(post.data()) != step.time) c.departure->message += fmt::format(" (trace says t = {})", step.time);
      return c;
    }
    world = std::move(next);
    c.worlds.push_back(world);
    ++c.steps_checked;
  }
  c.conforms = true;
  c.complete = model.is_final(world.data());
  return c;
}

std::vector<ClaimOnExecution> check_claims_on_execution(const Model& model, const Trace& trace,
                                                        const TraceCertificate& certificate,
                                                        std::span<const checker::Property* const> properties) {
  std::vector<std::vector<Port>> moves;
  for (std::size_t s = 0; s < certificate.worlds.size(); ++s) moves.push_back(trace.steps[s].moves);
  const World genesis = model.genesis();
  std::vector<ClaimOnExecution> out;
  for (checker::ExecutionVerdict& v :
       checker::check_execution(model, properties, genesis.data(), certificate.worlds, moves, certificate.complete))
    out.push_back(ClaimOnExecution{std::move(v.id), v.verdict, std::move(v.explanation)});
  return out;
}

}  // namespace mrdfs
