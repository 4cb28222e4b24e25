// The shape shared by `success` and `crash-tolerance`: success as SEMANTICS.md
// defines it ("every vertex is visited (a robot arrives there, or it is the
// root), every edge has been traversed from end to end by some robot, and
// every robot that has not crashed terminates at root").
//
// Reading encoded: at the end of every execution, (a) every vertex but the
// root has some robot's original entrance set (a robot that arrives at a
// vertex for the first time sets it, and every other arrival comes after one),
// (b) every edge has been traversed end to end: the monitor keeps one shared
// bit per edge, "not traversed yet", cleared when a traversal completes (a
// synchronous step, or an arrive event; a robot crashing on an edge has not
// completed it); joined over histories (bitwise or) a bit says "some history
// has not", (c) every robot that has not crashed has terminated at the root.
// Executions that never end are termination's concern.
#pragma once

#include <string_view>

#include "mrdfs/checker/property.hpp"

namespace mrdfs::properties {

class Success final : public checker::Property {
 public:
  // `crashes_only`: the claim applies only where robots may crash (crash-tolerance).
  constexpr Success(std::string_view id, bool crashes_only) : id_(id), crashes_only_(crashes_only) {}

  std::string_view id() const override { return id_; }
  bool applies(const Model& model) const override;
  std::string not_applicable_reason(const Model& model) const override;
  bool observes_steps() const override { return true; }
  // An arrival clears its edge's bit (the set of edges traversed is the same
  // in every order of the same events).
  checker::EventFootprint event_footprint() const override { return checker::EventFootprint::robot; }
  std::size_t shared_monitor_bytes(const Model& model) const override;
  void start(const Model& model, const std::uint8_t* genesis, checker::Monitor monitor) const override;
  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
            const std::uint8_t* after, checker::Monitor monitor) const override;
  bool event(const Model& model, const std::uint8_t* before, const Event& event, const std::uint8_t* after,
             checker::Monitor monitor) const override;
  void transform_monitor(const Model& model, const checker::Symmetry& symmetry, checker::ConstMonitor in,
                         checker::Monitor out) const override;
  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const override;
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const override;

 private:
  std::string_view id_;
  bool crashes_only_;
};

}  // namespace mrdfs::properties
