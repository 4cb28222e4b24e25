// Deterministic policies: each resolves the freedom of a step (announcement
// order and least-used ties) one way, and so picks one successor among those
// the enumerator lists.
//
//  - first:        robots announce in increasing id; ties go to the lowest port.
//  - random:       a seeded uniform announcement order and uniform ties
//                  (std::mt19937_64 with portable sampling, so a seed means the
//                  same run everywhere); under durations:D each traversal's
//                  duration uniform in 1..D.
//  - homogeneous:  the paper's Section V rule, "robots at a vertex spread over
//                  the eligible edges as evenly as possible", inside the
//                  least-used rule: robots announce in increasing id, and each
//                  takes, among the least-used eligible ports, the one taken by
//                  the fewest robots of this vertex in this step (then the
//                  lowest port). When all eligible edges have equal departures
//                  (every first visit on a tree: the case Section V describes)
//                  least-used alone already spreads the robots with difference
//                  at most one, and homogeneous only fixes which edges get the
//                  extra robots; when departures differ, least-used first fills
//                  the less-used edges, which Section V's rule does not
//                  mention. See docs/design.md, "Policies".
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/model/step.hpp"

namespace mrdfs {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // Puts the robots that announce at v this step (given in id order) into
  // announcement order.
  virtual void order(const Model& model, const std::uint8_t* world, Vertex v,
                     std::span<RobotId> robots) = 0;
  // Returns one of `allowed` (never empty) for robot r announcing now; `world`
  // already holds the announcements made before it in this step.
  virtual Port pick(const Model& model, const std::uint8_t* world, RobotId r,
                    std::span<const Port> allowed) = 0;
  // durations:D: returns true iff robot r, which may still be on its way
  // after this step (may_travel_on), goes on travelling rather than arriving.
  // `world` is the world before the step. By default every traversal takes
  // one time unit (first and homogeneous); random draws each duration
  // uniformly from 1..D.
  virtual bool travel_on(const Model&, const std::uint8_t* /*world*/, RobotId) { return false; }
};

// Returns the policy of that name ("first", "random", "homogeneous"), or
// nullptr if there is none. `seed` matters to "random" only.
std::unique_ptr<Policy> make_policy(std::string_view name, std::uint64_t seed = 1);

// The policy names, for help texts.
std::span<const std::string_view> policy_names();

// A portable uniform integer in [0, n): the same sequence on every platform.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

// What happened in one step, for observers (tables, traces, drawings).
struct StepRecord {
  std::uint32_t time = 0;             // the time after the step
  std::vector<Vertex> from;           // each robot's vertex before the step
  std::vector<Port> moved;            // the port each robot traversed to its end in the step (kNoPort: none)
  std::vector<Port> arrival_port;     // the port each robot arrived through (kTravelling: still on its way)
  std::vector<Arrival> arrival;       // how each arrival was classified
  StepChoices choices;                // the announcements, by vertex
  std::vector<RobotId> crashed;       // robots that crashed before the step (crash:f)
  std::uint32_t erased_slot = 0xFFFFFFFFu;  // the finished mark cleared before it (erase-finished), or none
};

// Returns the joint move of the step `record` describes, as the successor
// enumerator labels it, from `world`, the world after the step: per robot the
// port it took next (kCrashed: it crashed before the step; kTravelling: it is
// still on its way; kNoPort: it has terminated or crashed earlier).
std::vector<Port> joint_move_of(const Model& model, const StepRecord& record, const std::uint8_t* world);

// Performs one step of `world` in place, resolving every choice with the
// policy, and fills `record`. Requires a world that is not final. Never
// breaks the rules (the policy only picks among allowed ports).
void policy_step(const Model& model, std::uint8_t* world, Policy& policy, StepRecord& record);

}  // namespace mrdfs
