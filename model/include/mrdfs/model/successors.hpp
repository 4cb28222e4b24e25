// The successor enumerator: every world one step after a given world.
//
// SEMANTICS.md leaves two things free in every step at every vertex: the
// announcement order of the robots choosing there, and the choice among the
// equally least-used eligible edges. This enumerator lists every combination,
// deduplicated by joint move (two combinations that send every robot through
// the same edge are the same successor). Choices at different vertices are
// independent, so the distinct joint moves are the product over vertices of
// the distinct local assignments.
//
// Local assignments are found in one of two ways:
//  - `literal`: by trying every announcement order and every tie in turn,
//    keeping each distinct outcome once (any rules; cost grows as m! * ties);
//  - `fast` (the default): by counting. Under the least-used rule, announcing
//    m robots one after another raises the least-used ports like water filling
//    a vessel: every port below a level L is raised to L and `rest` of the ports
//    then at L get one more, so the reachable increment vectors are exactly
//    the choices of those `rest` ports, and every assignment of the m
//    (distinguishable) robots to the resulting multiset of ports is reached by
//    some announcement order. Under no-preference every robot takes any
//    eligible port. Interleaved rules always use `literal`.
// The two are cross-checked in tests/model/successors_test.cpp.
//
// Steady state is allocation-free: all buffers belong to the enumerator and
// only grow.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

enum class Enumeration : std::uint8_t { fast, literal };

class SuccessorEnumerator {
 public:
  // Requires model to outlive the enumerator.
  explicit SuccessorEnumerator(const Model& model, Enumeration how = Enumeration::fast);

  // Calls visit(joint_move, successor) once per distinct joint move from
  // `world` (none if it is final). joint_move[i] is the port robot i takes in
  // the next step (kNoPort: it has terminated). Both spans are valid only
  // during the call. Returns the number of successors.
  template <class Visit>
  std::size_t for_each(const std::uint8_t* world, Visit&& visit);

  // Copies into `out` the successor of `world` whose joint move is
  // `joint_move` and returns true, or returns false if the model allows no
  // such joint move. `out` must hold layout().bytes bytes.
  bool find(const std::uint8_t* world, std::span<const Port> joint_move, std::uint8_t* out);

  const Model& model() const { return model_; }

 private:
  struct Group {
    Vertex vertex;
    std::uint32_t first_robot;    // index into group_robots_
    std::uint32_t robot_count;
    std::uint32_t first_option;   // index into options_ (robot_count ports each)
    std::uint32_t option_count;
  };

  // Moves and arrives into post_, groups the announcing robots by vertex and
  // fills each group's distinct local assignments. Returns false if final.
  bool prepare(const std::uint8_t* world);
  void fast_options(Group& group);
  void no_preference_options(Group& group);
  void literal_options(const std::uint8_t* world, Group& group);
  void literal_recurse(Group& group, std::size_t depth);
  void water_fill_assign(Group& group, std::size_t robot_index);
  void add_option(Group& group, const Port* ports);
  // Writes the successor for the current odometer position into out_.
  void build(const std::uint8_t* world);

  const Model& model_;
  Enumeration how_;
  std::size_t k_;
  std::vector<std::uint8_t> post_;   // after move and arrival, before choices
  std::vector<std::uint8_t> out_;    // the successor handed to visit
  std::vector<Port> joint_move_;
  std::vector<Port> arrival_port_;
  std::vector<Arrival> arrival_;
  std::vector<Group> groups_;
  std::vector<RobotId> group_robots_;
  std::vector<Port> options_;
  std::vector<std::uint32_t> odometer_;
  // Fast path scratch.
  std::vector<Port> eligible_;
  std::size_t eligible_count_ = 0;
  std::vector<std::uint8_t> level_;       // final departures per eligible port
  std::vector<std::uint8_t> remaining_;   // increments still to hand out per eligible port
  std::vector<Port> assignment_;
  std::vector<std::uint8_t> subset_;
  // Literal path scratch: one world per recursion depth.
  std::vector<std::uint8_t> stack_;
  std::vector<std::uint8_t> used_;
  std::vector<Port> allowed_;
};

template <class Visit>
std::size_t SuccessorEnumerator::for_each(const std::uint8_t* world, Visit&& visit) {
  if (!prepare(world)) return 0;
  std::size_t count = 0;
  const std::size_t groups = groups_.size();
  std::fill(odometer_.begin(), odometer_.begin() + static_cast<std::ptrdiff_t>(groups), 0u);
  while (true) {
    build(world);
    ++count;
    visit(std::span<const Port>(joint_move_.data(), k_),
          std::span<const std::uint8_t>(out_.data(), out_.size()));
    std::size_t g = 0;
    for (; g < groups; ++g) {
      if (++odometer_[g] < groups_[g].option_count) break;
      odometer_[g] = 0;
    }
    if (g == groups) break;
  }
  return count;
}

}  // namespace mrdfs
