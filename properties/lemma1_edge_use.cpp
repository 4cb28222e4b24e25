// Lemma 1 (Section IV-B): "In the MR-DFS algorithm, each edge is used by each
// robot at most once in either direction."
//
// Reading encoded: for every robot i and every directed edge u->v, robot i
// traverses u->v at most once during the execution (bounces and retreats are
// traversals too). The monitor keeps, per robot, one bit per directed edge
// (per port slot of the graph: slot first_slot(u)+p is "leave u by port p").
// Holds: no step of any execution sends a robot a second time along a
// directed edge it has traversed before.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Lemma1 final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma1"; }
  bool applies(const Model&) const override { return true; }
  bool observes_steps() const override { return true; }
  std::size_t robot_monitor_bytes(const Model& model) const override {
    return (model.graph().slot_count() + 7) / 8;
  }

  bool step(const Model& model, const std::uint8_t* before, std::span<const Port>, const std::uint8_t*,
            checker::Monitor monitor) const override {
    const WorldLayout& L = model.layout();
    if (L.phase(before) != Phase::running) return true;  // genesis: nobody moves
    bool holds = true;
    for (std::size_t i = 0; i < model.robots(); ++i) {
      if (L.status(before, i) != RobotStatus::active) continue;
      const std::size_t slot = model.graph().first_slot(L.vertex(before, i)) + L.next_port(before, i);
      std::uint8_t& byte = monitor.robot(i)[slot / 8];
      const std::uint8_t bit = static_cast<std::uint8_t>(1u << (slot % 8));
      if (byte & bit) holds = false;
      byte = static_cast<std::uint8_t>(byte | bit);
    }
    return holds;
  }

  std::string explain_step(const Model& model, const std::uint8_t* before, std::span<const Port>,
                           const std::uint8_t* after, checker::ConstMonitor monitor) const override {
    const WorldLayout& L = model.layout();
    std::string repeated;
    for (std::size_t i = 0; i < model.robots(); ++i) {
      if (L.status(before, i) != RobotStatus::active) continue;
      const Vertex u = L.vertex(before, i);
      const std::size_t slot = model.graph().first_slot(u) + L.next_port(before, i);
      if (!(monitor.robot(i)[slot / 8] & (1u << (slot % 8)))) continue;
      const Vertex v = model.graph().target(u, L.next_port(before, i)).neighbour;
      repeated += fmt::format("{}robot {} traverses {}->{} a second time", repeated.empty() ? "" : ", ", i, u, v);
    }
    return fmt::format("{} (in the step to time {})", repeated, L.time(after));
  }
};

}  // namespace

const checker::Property& lemma1_property() {
  static const Lemma1 property;
  return property;
}

}  // namespace mrdfs::properties
