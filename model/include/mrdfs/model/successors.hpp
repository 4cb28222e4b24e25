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
// Under durations:D every robot whose traversal has taken less than D - 1 time
// units may go on travelling in the step or arrive (SEMANTICS.md: each
// traversal takes 1..D, every choice enumerated): every subset of those robots
// that travels on is listed (kTravelling in the joint move), each with every
// joint move of the others. Deciding at each step whether a traversal ends,
// instead of fixing its duration when it begins, lists the same executions
// (one per choice of durations) and keeps the robot's time travelled, not its
// time remaining, in the world, so that worlds merge until a duration matters.
//
// Under crash:f and erase-finished:m the faults come before a step
// (SEMANTICS.md): every set of crashes within the budget and every erasure (or
// none) is listed, each followed by every joint move of the step. A robot
// that crashes before the step has kCrashed in the joint move; the erasure of
// the successor being visited is `erased_slot()`. The fault-free successors
// come first.
//
// Steady state is allocation-free: all buffers belong to the enumerator and
// only grow.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mrdfs/model/events.hpp"
#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

enum class Enumeration : std::uint8_t { fast, literal };

class SuccessorEnumerator {
 public:
  // Requires model to outlive the enumerator.
  explicit SuccessorEnumerator(const Model& model, Enumeration how = Enumeration::fast);

  // Calls visit(joint_move, successor) once per distinct joint move (and
  // faults) from `world` (none if it is final). joint_move[i] is the port
  // robot i takes in the next step (kNoPort: it has terminated or crashed
  // earlier; kCrashed: it crashes now; kTravelling: it is still on its way).
  // Both spans are valid only during the call. Returns the number of
  // successors. Requires a synchronous model.
  template <class Visit>
  std::size_t for_each(const std::uint8_t* world, Visit&& visit);

  // During a visit: the slot whose finished mark was erased before this
  // successor's step (kNoSlot: none).
  std::uint32_t erased_slot() const { return faults_.erased_slot; }

  // Copies into `out` the successor of `world` whose joint move is
  // `joint_move` (with the erasure `erased_slot`, kNoSlot for none) and
  // returns true, or returns false if the model allows no such joint move.
  // `out` must hold layout().bytes bytes.
  bool find(const std::uint8_t* world, std::span<const Port> joint_move, std::uint8_t* out,
            std::uint32_t erased_slot = kNoSlot);

  // Returns the number of successors of `world` without building them (as
  // for_each would count them).
  std::size_t count(const std::uint8_t* world);

  const Model& model() const { return model_; }

 private:
  // The successors of one step from `world`, with no faults before it.
  template <class Visit>
  std::size_t for_each_step(const std::uint8_t* world, Visit& visit);
  // Returns true iff some fault may happen before the next step of `world`.
  bool faults_possible(const std::uint8_t* world) const;

  struct Group {
    Vertex vertex;
    std::uint32_t first_robot;    // index into group_robots_
    std::uint32_t robot_count;
    std::uint32_t first_option;   // index into options_ (robot_count ports each)
    std::uint32_t option_count;
  };

  // Moves and arrives into post_ (the robots of travel_on_ going on
  // travelling), groups the announcing robots by vertex and fills each
  // group's distinct local assignments. Returns false if final.
  bool prepare(const std::uint8_t* world);
  // durations:D: lists in travellers_ the robots that may travel on from `world`.
  void find_travellers(const std::uint8_t* world);
  // Sets travel_on_ to the subset `mask` of travellers_.
  void set_travel_on(std::uint64_t mask);
  void fast_options(Group& group);
  void no_preference_options(Group& group);
  void literal_options(const std::uint8_t* world, Group& group);
  void literal_recurse(Group& group, std::size_t depth);
  void water_fill_assign(Group& group, std::size_t robot_index);
  void add_option(Group& group, const Port* ports);
  // Writes the successor for the current odometer position into out_.
  void build(const std::uint8_t* world);
  // After prepare: sets the odometer to the options that give `joint_move`;
  // false if some group has no such option.
  bool select(std::span<const Port> joint_move);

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
  // Faults: the world after them, the faults of the successor being visited.
  std::vector<std::uint8_t> faulted_;
  StepFaults faults_;
  std::vector<RobotId> live_;
  // durations:D: the robots that may travel on, and those that do in the
  // successors being built (per robot, 0 or 1).
  std::vector<RobotId> travellers_;
  std::vector<std::uint8_t> travel_on_;
  // The world prepare() last prepared (with its travel_on_), and its result.
  std::vector<std::uint8_t> prepared_;
  std::vector<std::uint8_t> prepared_travel_on_;
  bool prepared_valid_ = false;
  bool prepared_result_ = false;
};

template <class Visit>
std::size_t SuccessorEnumerator::for_each(const std::uint8_t* world, Visit&& visit) {
  faults_ = StepFaults{};
  if (!faults_possible(world)) return for_each_step(world, visit);
  const WorldLayout& L = model_.layout();
  live_.clear();
  for (std::size_t i = 0; i < k_; ++i)
    if (model_.live(world, i)) live_.push_back(static_cast<RobotId>(i));
  const std::size_t budget = crash_budget(model_, world);
  const bool erasing = erasure_possible(model_, world);
  std::size_t count = 0;
  // Every crash set within the budget (as a bit mask over the live robots), and
  // for each, no erasure or one of every finished mark.
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << live_.size()); ++mask) {
    if (static_cast<std::size_t>(__builtin_popcountll(mask)) > budget) continue;
    for (std::uint32_t slot = kNoSlot;; slot = slot == kNoSlot ? 0 : slot + 1) {
      if (slot != kNoSlot && (!erasing || slot >= L.slots)) break;
      if (slot != kNoSlot && !(L.flags(world, slot) & kFinished)) continue;
      faults_.crashed.clear();
      for (std::size_t b = 0; b < live_.size(); ++b)
        if (mask >> b & 1) faults_.crashed.push_back(live_[b]);
      faults_.erased_slot = slot;
      std::copy(world, world + L.bytes, faulted_.begin());
      apply_faults(model_, faulted_.data(), faults_);
      auto mark = [&](std::span<const Port> move, std::span<const std::uint8_t> successor) {
        for (RobotId r : faults_.crashed) joint_move_[r] = kCrashed;
        (void)move;  // joint_move_ itself, with the crashes marked
        visit(std::span<const Port>(joint_move_.data(), k_), successor);
      };
      if (model_.is_final(faulted_.data())) {
        // The crashes stopped the last robots that could act: the step moves nobody.
        std::copy(faulted_.begin(), faulted_.end(), out_.begin());
        move_robots(model_, out_.data(), arrival_port_.data());
        std::fill(joint_move_.begin(), joint_move_.end(), kNoPort);
        ++count;
        mark(joint_move_, out_);
      } else {
        count += for_each_step(faulted_.data(), mark);
      }
    }
  }
  faults_ = StepFaults{};
  return count;
}

template <class Visit>
std::size_t SuccessorEnumerator::for_each_step(const std::uint8_t* world, Visit& visit) {
  find_travellers(world);
  std::size_t count = 0;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << travellers_.size()); ++mask) {
    set_travel_on(mask);
    if (!prepare(world)) return 0;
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
  }
  return count;
}

}  // namespace mrdfs
