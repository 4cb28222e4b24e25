// The shape shared by the claims "two rule sets give the same executions":
// alg1-equals-alg2 (Algorithm 1 and Algorithm 2 on trees) and compact-device
// (the compact device and the canonical one).
//
// Reading encoded: the executions of the model (its rules) and of the
// counterpart (the same graph and robots under the counterpart rules) are the
// same sequences of joint moves. Checked per step by induction on a pair of
// worlds reached by the same joint moves: at every step, the model and the
// counterpart must offer the same number of successors, and the joint move the
// model takes must be one the counterpart allows. Both sets being equal at
// every reachable pair of worlds, the execution sets are equal.
//
// In the fast search the counterpart's world is not kept: it is computed from
// the model's world (a projection: Algorithm 2's device is Algorithm 1's
// without the "last left" edges, the compact device's marks are the finished
// edges and the original entrances), and each step must take the projection
// of `before` to the projection of `after`. If that holds at every reachable
// world, the claim holds (the projection is then the counterpart's world, by
// induction); the claim's monitor adds nothing to a state. Where it fails (or
// no projection exists: Algorithm 2 to 1), exact mode decides: its monitor
// carries the counterpart's world (its shared part in the shared monitor
// bytes, robot i's block in robot i's bytes, so it is renamed with the
// robots). Counting successors in exact mode costs their number, which grows
// exponentially with k: the claims apply up to kMaxEquivalenceRobots robots.
// Every step also copies whole worlds (the counterpart's, and each successor),
// so the claims apply up to kMaxEquivalenceEdges edges: on one long execution
// (a certified trace of a 10^4-edge path) they would make its evaluation
// quadratic.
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
           model.rules().timed() && model.rules().crash == 0 &&
           counterpart_(model).has_value();
  }
  std::string not_applicable_reason(const Model& model) const override;
  bool observes_steps() const override { return true; }
  std::size_t exact_shared_monitor_bytes(const Model& model) const override { return model.layout().robots_offset; }
  std::size_t exact_robot_monitor_bytes(const Model& model) const override { return model.layout().block_bytes; }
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
