// Lemma 1 (Section IV-B): "In the MR-DFS algorithm, each edge is used by each
// robot at most once in either direction."
//
// Reading encoded: for every robot i and every directed edge u->v, robot i
// traverses u->v at most once during the execution (bounces and retreats are
// traversals too). The monitor keeps, per robot, one bit per directed edge
// (per port slot of the graph: slot first_slot(u)+p is "leave u by port p").
// Joined over the histories that reach a state (bitwise or), a bit says "on
// some history robot i has traversed it", so a second traversal is found iff
// some history makes one. Under async the traversal is the arrive event (a
// robot that crashes on an edge has not traversed it).
// Holds: no step (or event) of any execution sends a robot a second time along
// a directed edge it has traversed before.
#include <fmt/format.h>

#include <cstring>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Lemma1 final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma1"; }
  bool applies(const Model& model) const override { return within(model, kNoErasure); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kNoErasure, "outside the claim's scope");
  }
  bool observes_steps() const override { return true; }
  // Robot i's own arrivals, in its own monitor part.
  checker::EventFootprint event_footprint() const override { return checker::EventFootprint::robot; }
  std::size_t robot_monitor_bytes(const Model& model) const override {
    return (model.graph().slot_count() + 7) / 8;
  }

  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t*,
            checker::Monitor monitor) const override {
    const WorldLayout& L = model.layout();
    if (L.phase(before) != Phase::running) return true;  // genesis: nobody moves
    bool holds = true;
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.status(before, i) == RobotStatus::active && completes_traversal(joint_move[i]))
        holds = traverse(model, before, i, monitor) && holds;
    return holds;
  }

  bool event(const Model& model, const std::uint8_t* before, const Event& e, const std::uint8_t*,
             checker::Monitor monitor) const override {
    return e.kind != EventKind::arrive || traverse(model, before, e.robot, monitor);
  }

  std::string explain_event(const Model& model, const std::uint8_t* before, const Event& e, const std::uint8_t*,
                            checker::ConstMonitor) const override {
    const WorldLayout& L = model.layout();
    const Vertex u = L.vertex(before, e.robot);
    const Vertex v = model.graph().target(u, L.next_port(before, e.robot)).neighbour;
    return fmt::format("robot {} traverses {}->{} a second time", e.robot, u, v);
  }

  void transform_monitor(const Model& model, const checker::Symmetry& symmetry, checker::ConstMonitor in,
                         checker::Monitor out) const override {
    const std::size_t slots = model.graph().slot_count();
    for (std::size_t i = 0; i < model.robots(); ++i) {
      std::memset(out.robot(i), 0, (slots + 7) / 8);
      for (std::size_t s = 0; s < slots; ++s)
        if (in.robot(i)[s / 8] & (1u << (s % 8))) {
          const std::size_t to = symmetry.identity_graph ? s : symmetry.slot_to[s];
          out.robot(i)[to / 8] = static_cast<std::uint8_t>(out.robot(i)[to / 8] | (1u << (to % 8)));
        }
    }
  }

  std::string explain_step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
                           const std::uint8_t* after, checker::ConstMonitor monitor) const override {
    const WorldLayout& L = model.layout();
    std::string repeated;
    for (std::size_t i = 0; i < model.robots(); ++i) {
      if (L.status(before, i) != RobotStatus::active) continue;
      if (i < joint_move.size() && !completes_traversal(joint_move[i])) continue;
      const Vertex u = L.vertex(before, i);
      const std::size_t slot = model.graph().first_slot(u) + L.next_port(before, i);
      if (!(monitor.robot(i)[slot / 8] & (1u << (slot % 8)))) continue;
      const Vertex v = model.graph().target(u, L.next_port(before, i)).neighbour;
      repeated += fmt::format("{}robot {} traverses {}->{} a second time", repeated.empty() ? "" : ", ", i, u, v);
    }
    return fmt::format("{} (in the step to time {})", repeated, L.time(after));
  }

 private:
  // Records robot i's traversal of its next edge; false if it traversed it before.
  static bool traverse(const Model& model, const std::uint8_t* before, std::size_t i, checker::Monitor monitor) {
    const WorldLayout& L = model.layout();
    const std::size_t slot = model.graph().first_slot(L.vertex(before, i)) + L.next_port(before, i);
    std::uint8_t& byte = monitor.robot(i)[slot / 8];
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << (slot % 8));
    const bool first = (byte & bit) == 0;
    byte = static_cast<std::uint8_t>(byte | bit);
    return first;
  }
};

}  // namespace

const checker::Property& lemma1_property() {
  static const Lemma1 property;
  return property;
}

}  // namespace mrdfs::properties
