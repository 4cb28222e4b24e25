// Success (see success.hpp): "exploration ... is guaranteed to succeed on any
// graph" (Section VI), in SEMANTICS.md's terms, under every reading.
// Holds: every execution that ends, ends with (a), (b) and (c).
#include "success.hpp"

#include <fmt/format.h>

#include <cstring>

#include "claims.hpp"

namespace mrdfs::properties {

bool Success::applies(const Model& model) const { return !crashes_only_ || model.rules().crash > 0; }

std::string Success::not_applicable_reason(const Model&) const {
  return "crash-tolerance is success when robots may crash: the reading has no crash:f (success is the claim)";
}

std::size_t Success::shared_monitor_bytes(const Model& model) const { return (model.graph().edge_count() + 7) / 8; }

void Success::start(const Model& model, const std::uint8_t*, checker::Monitor monitor) const {
  for (EdgeId edge = 0; edge < model.graph().edge_count(); ++edge)
    monitor.shared[edge / 8] = static_cast<std::uint8_t>(monitor.shared[edge / 8] | (1u << (edge % 8)));
}

namespace {

void traversed(const Model& model, const std::uint8_t* before, std::size_t i, checker::Monitor monitor) {
  const WorldLayout& L = model.layout();
  const EdgeId edge = model.graph().target(L.vertex(before, i), L.next_port(before, i)).edge;
  monitor.shared[edge / 8] = static_cast<std::uint8_t>(monitor.shared[edge / 8] & ~(1u << (edge % 8)));
}

}  // namespace

bool Success::step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
                   const std::uint8_t*, checker::Monitor monitor) const {
  const WorldLayout& L = model.layout();
  if (L.phase(before) != Phase::running) return true;
  for (std::size_t i = 0; i < model.robots(); ++i)
    if (L.status(before, i) == RobotStatus::active && completes_traversal(joint_move[i])) traversed(model, before, i, monitor);
  return true;
}

bool Success::event(const Model& model, const std::uint8_t* before, const Event& e, const std::uint8_t*,
                    checker::Monitor monitor) const {
  if (e.kind == EventKind::arrive) traversed(model, before, e.robot, monitor);
  return true;
}

void Success::transform_monitor(const Model& model, const checker::Symmetry& symmetry, checker::ConstMonitor in,
                                checker::Monitor out) const {
  std::memset(out.shared, 0, shared_monitor_bytes(model));
  for (EdgeId edge = 0; edge < model.graph().edge_count(); ++edge)
    if (in.shared[edge / 8] & (1u << (edge % 8))) {
      const EdgeId to = symmetry.identity_graph ? edge : symmetry.edge_to[edge];
      out.shared[to / 8] = static_cast<std::uint8_t>(out.shared[to / 8] | (1u << (to % 8)));
    }
}

bool Success::at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const {
  return explain_end(model, world, monitor).empty();
}

std::string Success::explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  std::string out;
  auto add = [&](const std::string& what) { out += (out.empty() ? "" : "; ") + what; };
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    if (v == g.root()) continue;
    bool visited = false;
    for (std::size_t i = 0; i < model.robots() && !visited; ++i) visited = L.entrance(world, i, v) != kNotVisited;
    if (!visited) add(fmt::format("vertex {} is never visited", v));
  }
  for (EdgeId edge = 0; edge < g.edge_count(); ++edge)
    if (monitor.shared[edge / 8] & (1u << (edge % 8)))
      add(fmt::format("edge {}-{} is never traversed end to end", g.edge(edge).u, g.edge(edge).v));
  for (std::size_t i = 0; i < model.robots(); ++i) {
    if (L.status(world, i) == RobotStatus::crashed) continue;
    if (L.status(world, i) != RobotStatus::terminated || L.vertex(world, i) != g.root())
      add(fmt::format("robot {} has not crashed but ends at vertex {}, {}", i, L.vertex(world, i),
                      L.status(world, i) == RobotStatus::terminated ? "terminated away from the root" : "not terminated"));
  }
  return out;
}

const checker::Property& success_property() {
  static const Success property("success", false);
  return property;
}

}  // namespace mrdfs::properties
