// The shape shared by the claims "two rule sets give the same executions":
// alg1-equals-alg2 (Algorithm 1 and Algorithm 2 on trees) and compact-device
// (the compact device and the canonical one).
//
// Reading encoded: the executions of the model (its rules) and of the
// counterpart (the same graph and robots under the counterpart rules) are the
// same sequences of joint moves. Checked per step by induction: the monitor
// carries the counterpart's world reached by the same joint moves (its shared
// part in the shared monitor bytes, robot i's block in robot i's bytes, so it
// is renamed with the robots). At every step, the model and the counterpart
// must offer the same number of successors, and the joint move the model takes
// must be one the counterpart allows. Both sets being equal at every reachable
// pair of worlds, the execution sets are equal. Counting the successors costs
// their number, which grows exponentially with k: the claims apply up to
// kMaxEquivalenceRobots robots. Every step also copies whole worlds (the
// counterpart's, and each successor), so the claims apply up to
// kMaxEquivalenceEdges edges: on one long execution (a certified trace of a
// 10^4-edge path) they would make its evaluation quadratic.
#pragma once

#include <optional>
#include <string_view>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs::properties {

inline constexpr std::size_t kMaxEquivalenceRobots = 6;
inline constexpr std::size_t kMaxEquivalenceEdges = 1000;

class ExecutionEquivalence final : public checker::Property {
 public:
  // Returns the counterpart rules for this instance, or nullopt where the
  // claim says nothing.
  using Counterpart = std::optional<Rules> (*)(const Model&);

  constexpr ExecutionEquivalence(std::string_view id, Counterpart counterpart)
      : id_(id), counterpart_(counterpart) {}

  std::string_view id() const override { return id_; }
  bool applies(const Model& model) const override {
    return model.robots() <= kMaxEquivalenceRobots && model.graph().edge_count() <= kMaxEquivalenceEdges &&
           counterpart_(model).has_value();
  }
  bool observes_steps() const override { return true; }
  std::size_t shared_monitor_bytes(const Model& model) const override { return model.layout().robots_offset; }
  std::size_t robot_monitor_bytes(const Model& model) const override { return model.layout().block_bytes; }
  void start(const Model& model, const std::uint8_t* genesis, checker::Monitor monitor) const override;
  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
            const std::uint8_t* after, checker::Monitor monitor) const override;
  std::string explain_step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
                           const std::uint8_t* after, checker::ConstMonitor monitor) const override;

 private:
  std::string_view id_;
  Counterpart counterpart_;
};

}  // namespace mrdfs::properties
