// Live certification: the suite plays the world (graph, devices, clock) and
// asks an implementation, robot by robot, where each robot goes, given only
// what a robot can observe there. Every answer is checked against the moves
// the model allows at that moment, and every announcement order the world can
// choose is tried, by re-running from the start with the next order (a
// stateless search: the implementation's memory is its own and is never
// copied). docs/certify-protocol.md describes the same exchange as JSON Lines.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/referee.hpp"

namespace mrdfs {

// What robot `robot` observes when it must decide at `vertex` at time `time`.
struct Observation {
  std::uint64_t run = 0;
  std::uint32_t time = 0;
  RobotId robot = 0;
  Vertex vertex = 0;
  bool root = false;
  Port arrival_port = kNoPort;  // the port it came in by (kNoPort: the start at root)
  struct PortState {
    bool finished;
    std::uint8_t departures;
  };
  std::vector<PortState> ports;  // the device: one entry per port of the vertex
  struct Visitor {
    RobotId robot;
    Port entrance;   // kNoEntrance at the root
    Port last_left;  // kNoPort if it never left by a DFS move
  };
  std::vector<Visitor> visitors;                   // the device: robots that have been here
  std::vector<RobotId> here;                       // robots deciding at this vertex this step
  std::vector<std::pair<RobotId, Port>> announced; // announcements already made here this step
};

// An implementation failed in a way that is not a wrong move: it crashed,
// timed out, or broke the protocol (an answer that is not one, or a line
// nobody asked for).
class ImplementationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An MR-DFS implementation to certify (in-process, or a subprocess speaking
// docs/certify-protocol.md).
class Implementation {
 public:
  virtual ~Implementation() = default;
  virtual std::string name() const = 0;
  // Starts a run with k robots: every robot's memory is reset.
  virtual void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) = 0;
  // Returns the port the observing robot takes (kNoPort: it terminates).
  // Throws ImplementationFailure if the implementation cannot answer.
  virtual Port decide(const Observation& observation) = 0;
  // Ends the run.
  virtual void end_run(std::uint64_t run) = 0;
  // Throws ImplementationFailure if the implementation has written an answer
  // nobody asked for; with `wait`, after giving it a moment to write one. The
  // certification asks this at the end of every run, and (waiting) before it
  // reports a departure, which a late extra answer would explain.
  virtual void check_unasked(bool /*wait*/) {}
};

// One claim of the paper over the conforming runs of one instance and k.
struct ClaimTally {
  std::string id;
  std::uint64_t runs = 0;    // conforming runs on which it was decided (held or failed)
  std::uint64_t fails = 0;   // of those, the runs on which it failed
  std::string first_failure; // "run R: why", for the first failing run
};

struct LiveResult {
  std::string instance;
  std::size_t robots = 0;
  bool conforms = false;      // every decision of every run was allowed, and every run terminated
  bool exhaustive = false;    // every announcement order was tried (not cut by max_runs)
  bool capped = false;        // runs stopped at max_runs with announcement orders left (OrderSearch::all)
  std::uint64_t runs = 0, steps = 0, decisions = 0;
  std::uint64_t events = 0;            // async: the events refereed (steps stays 0)
  std::uint64_t run = 0;               // the run that departed or failed
  std::optional<Departure> departure;  // the first wrong move
  std::string failure;                 // a crash, time-out, protocol error, or no termination
  std::vector<ClaimTally> claims;      // each property given, over the conforming runs
};

// How the world picks announcement orders (under async: event orders, the
// interleavings) across runs.
enum class OrderSearch : std::uint8_t {
  all,     // every combination of orders, depth first, until max_runs runs
  sample,  // the first run in increasing robot id, then seeded random orders
};

// Certifies `implementation` on one instance: runs it under announcement
// orders chosen by `search` (at most max_runs runs), refereeing every
// decision. Under async the suite chooses the interleaving instead: at each
// point which robot's event comes next (and, under crash:f, which robot
// crashes), and asks a robot to decide only when its choose event is
// scheduled, or when it bounces in on an arrive event (it must answer the
// way back); `search` then ranges over event orders (erase-finished is not
// certified live: its runs need not end). Every decision is refereed
// (referee.hpp: the same checks, culprit and device as a trace), and it
// evaluates `properties` on every run that conforms (checker::ExecutionMonitor,
// as for a trace), storing no world of the run but the current one and the
// one before. `first_run` numbers the runs. Throws nothing for a misbehaving
// implementation: that is the result.
LiveResult certify_live(const Model& model, const std::string& instance, Implementation& implementation,
                        std::uint64_t max_runs, std::uint64_t first_run = 1,
                        OrderSearch search = OrderSearch::all, std::uint64_t seed = 1,
                        std::span<const checker::Property* const> properties = {});

// The reference robots: MR-DFS written from the robot's point of view (own
// memory of entrance and last-left edges; the device for finished marks,
// departures and others' entrances), breaking ties by the lowest port.
// Certified in the tests; a template for users' own implementations.
class ReferenceImplementation final : public Implementation {
 public:
  std::string name() const override { return "reference robots (lowest port among ties)"; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  Port decide(const Observation& observation) override;
  void end_run(std::uint64_t) override {}

 private:
  struct Memory {
    std::vector<std::pair<Vertex, Port>> entrance;   // vertex -> original entrance
    std::vector<std::pair<Vertex, Port>> last_left;  // vertex -> edge last left by on a DFS move
  };
  std::vector<Memory> robots_;
};

}  // namespace mrdfs
