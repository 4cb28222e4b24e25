// Theorem 1 (Section IV-B): "The algorithm MR-DFS explores any connected graph
// with e edges, traversing each edge, in at most 2e steps."
//
// Reading encoded: every execution ends with (a) every edge traversed by some
// robot in some direction, (b) every robot terminated at the root, and
// (c) t_c <= 2e. The monitor keeps one shared bit per edge, "not traversed
// yet", cleared when a robot traverses it: joined over the histories that
// reach a state (bitwise or) a bit says "some history has not traversed it".
// Holds: every execution satisfies (a), (b) and (c).
// The scaled reading (issue 25, id theorem1-scaled): under durations:D,
// (c) is t_c <= 2eD; (a) and (b) are unchanged.
#include <fmt/format.h>

#include <cstring>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Theorem1 final : public checker::Property {
 public:
  explicit Theorem1(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override { return reading_ == TimeReading::scaled ? "theorem1-scaled" : "theorem1"; }
  bool applies(const Model& model) const override { return within(model, reading_needs(kTimeAndFaultFree, reading_)); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, reading_needs(kTimeAndFaultFree, reading_), "outside the claim's scope");
  }
  bool observes_steps() const override { return true; }
  std::size_t shared_monitor_bytes(const Model& model) const override {
    return (model.graph().edge_count() + 7) / 8;
  }

  void start(const Model& model, const std::uint8_t*, checker::Monitor monitor) const override {
    for (EdgeId edge = 0; edge < model.graph().edge_count(); ++edge)
      monitor.shared[edge / 8] = static_cast<std::uint8_t>(monitor.shared[edge / 8] | (1u << (edge % 8)));
  }

  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t*,
            checker::Monitor monitor) const override {
    const WorldLayout& L = model.layout();
    if (L.phase(before) != Phase::running) return true;
    for (std::size_t i = 0; i < model.robots(); ++i) {
      if (L.status(before, i) != RobotStatus::active || !completes_traversal(joint_move[i])) continue;
      EdgeId edge = model.graph().target(L.vertex(before, i), L.next_port(before, i)).edge;
      monitor.shared[edge / 8] = static_cast<std::uint8_t>(monitor.shared[edge / 8] & ~(1u << (edge % 8)));
    }
    return true;
  }

  void transform_monitor(const Model& model, const checker::Symmetry& symmetry, checker::ConstMonitor in,
                         checker::Monitor out) const override {
    std::memset(out.shared, 0, shared_monitor_bytes(model));
    for (EdgeId edge = 0; edge < model.graph().edge_count(); ++edge)
      if (in.shared[edge / 8] & (1u << (edge % 8))) {
        const EdgeId to = symmetry.identity_graph ? edge : symmetry.edge_to[edge];
        out.shared[to / 8] = static_cast<std::uint8_t>(out.shared[to / 8] | (1u << (to % 8)));
      }
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const override {
    return problem(model, world, monitor).empty();
  }

  std::string explain_end(const Model& model, const std::uint8_t* world,
                          checker::ConstMonitor monitor) const override {
    return problem(model, world, monitor);
  }

 private:
  TimeReading reading_;

  // Returns what is wrong with the final world, or "" if nothing.
  std::string problem(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const {
    const WorldLayout& L = model.layout();
    const Graph& g = model.graph();
    std::string out;
    for (EdgeId edge = 0; edge < g.edge_count(); ++edge)
      if (monitor.shared[edge / 8] & (1u << (edge % 8)))
        out += fmt::format("{}edge {}-{} is never traversed", out.empty() ? "" : "; ", g.edge(edge).u,
                           g.edge(edge).v);
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.vertex(world, i) != g.root())
        out += fmt::format("{}robot {} ends at {}, not at the root", out.empty() ? "" : "; ", i, L.vertex(world, i));
    const std::uint64_t bound = 2 * g.edge_count() * time_scale(model, reading_);
    if (model.exploration_time(world) > bound)
      out += fmt::format("{}t_c = {} > {}2e = {}", out.empty() ? "" : "; ", model.exploration_time(world),
                         scale_words(model, reading_), bound);
    return out;
  }
};

}  // namespace

const checker::Property& theorem1_property() {
  static const Theorem1 property(TimeReading::literal);
  return property;
}

const checker::Property& theorem1_scaled_property() {
  static const Theorem1 property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
