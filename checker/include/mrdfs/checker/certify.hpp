// Certification of a trace written by another implementation: is every joint
// move one the reference model allows from the current world? At the first
// departure, the explanation names the step, the robot, the vertex, the
// device's contents, the moves the model allowed and the rule broken.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/trace.hpp"

namespace mrdfs {

// The first step at which an implementation departs from the model.
struct Departure {
  std::uint32_t time = 0;   // the time of the announcements that departed
  RobotId robot = 0;
  Vertex vertex = 0;
  std::string device;       // the device at `vertex` before the announcements, in words
  std::string allowed;      // what the model allowed that robot there, in words
  std::string rule;         // the rule broken, with the paper's line
  std::string message;      // one sentence a user can act on
};

struct TraceCertificate {
  bool conforms = false;    // every step checked is allowed by the model
  bool complete = false;    // the trace ends with every robot terminated
  std::size_t steps_checked = 0;
  std::optional<Departure> departure;
  std::vector<World> worlds;  // worlds[T]: after the announcements at time T (conforming prefix)
};

// Returns the device at v in world w, in words (finished marks, departures,
// each robot's original entrance and last-left edge).
std::string describe_device(const Model& model, const std::uint8_t* world, Vertex v);

// Checks every step of `trace` against `model` (the trace's recorded choices,
// if any, are checked too). Never throws for a departing trace: the departure
// is the result.
TraceCertificate certify_trace(const Model& model, const Trace& trace);

// One claim evaluated on one execution.
struct ClaimOnExecution {
  std::string id;
  checker::Verdict verdict = checker::Verdict::unknown;  // unknown: the execution is incomplete
  std::string explanation;                               // why it fails
};

// Evaluates each property on the one execution that `certificate` checked
// (its worlds; `trace` gives the joint moves) with checker::check_execution:
// per step and, if the execution is complete, at its end and over the
// one-execution summary (execution.hpp).
std::vector<ClaimOnExecution> check_claims_on_execution(const Model& model, const Trace& trace,
                                                        const TraceCertificate& certificate,
                                                        std::span<const checker::Property* const> properties);

}  // namespace mrdfs
