// Remark 1 in work form: the paper's measure is time, which needs a clock;
// what bounds time under any timing is work, "the number of edge traversals
// of each robot" (SEMANTICS.md, "async"). Remark 1 (MR-DFS "is never worse
// than classical single-robot DFS", which takes 2e) then reads: no robot
// traverses more than 2e edges. Lemma 1 implies it; this checks it on its own.
//
// Reading encoded: every robot's work (its completed traversals: each moving
// step, or each arrive event, a bounce's way back included) is at most 2e.
// The monitor keeps one byte per robot, a saturating counter; joined over the
// histories that reach a state (bytewise max) it is the most work any history
// has done, so the bound is broken iff some history breaks it. The claim
// applies while 2e + 1 fits the byte (e <= 127).
// Holds: no step or event of any execution takes a robot's work past 2e.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

constexpr std::size_t kMaxEdges = 127;

class Remark1Work final : public checker::Property {
 public:
  std::string_view id() const override { return "remark1-work"; }
  bool applies(const Model& model) const override {
    return within(model, kNoErasure) && model.graph().edge_count() <= kMaxEdges;
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kNoErasure,
                          fmt::format("the work counter holds 2e + 1 for e <= {} edges", kMaxEdges));
  }
  bool observes_steps() const override { return true; }
  // Robot i's own arrivals, counted in its own monitor byte.
  checker::EventFootprint event_footprint() const override { return checker::EventFootprint::robot; }
  checker::MonitorJoin join() const override { return checker::MonitorJoin::byte_max; }
  std::size_t robot_monitor_bytes(const Model&) const override { return 1; }

  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t*,
            checker::Monitor monitor) const override {
    const WorldLayout& L = model.layout();
    if (L.phase(before) != Phase::running) return true;
    bool holds = true;
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.status(before, i) == RobotStatus::active && completes_traversal(joint_move[i]))
        holds = work(model, i, monitor) && holds;
    return holds;
  }
  bool event(const Model& model, const std::uint8_t*, const Event& e, const std::uint8_t*,
             checker::Monitor monitor) const override {
    return e.kind != EventKind::arrive || work(model, e.robot, monitor);
  }
  std::string explain_step(const Model& model, const std::uint8_t*, std::span<const Port>, const std::uint8_t*,
                           checker::ConstMonitor monitor) const override {
    return explain(model, monitor);
  }
  std::string explain_event(const Model& model, const std::uint8_t*, const Event&, const std::uint8_t*,
                            checker::ConstMonitor monitor) const override {
    return explain(model, monitor);
  }

 private:
  static bool work(const Model& model, std::size_t i, checker::Monitor monitor) {
    std::uint8_t& w = monitor.robot(i)[0];
    w = static_cast<std::uint8_t>(w + 1);
    return w <= 2 * model.graph().edge_count();
  }
  static std::string explain(const Model& model, checker::ConstMonitor monitor) {
    std::string who;
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (monitor.robot(i)[0] + 1u > 2 * model.graph().edge_count())
        who += fmt::format("{}robot {}", who.empty() ? "" : ", ", i);
    return fmt::format("{} traverses its edge number {}, more than 2e = {}", who, 2 * model.graph().edge_count() + 1,
                       2 * model.graph().edge_count());
  }
};

}  // namespace

const checker::Property& remark1_work_property() {
  static const Remark1Work property;
  return property;
}

}  // namespace mrdfs::properties
