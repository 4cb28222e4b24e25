// One step of MR-DFS (SEMANTICS.md, "One step"): move, arrive, choose.
//
// These are the rules themselves, written once and shared by the successor
// enumerator, the deterministic policies, trace replay and certification.
// Each function works in place on a world of the model's layout.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrdfs/model/world.hpp"

namespace mrdfs {

// A joint-move entry for a robot that crashes before the step (crash:f): it
// takes no edge, now or ever.
inline constexpr Port kCrashed = 0xFD;
// durations:D: a joint-move entry (and an arrival port) for a robot that is
// still on its way at the end of the step: it neither arrives nor chooses.
inline constexpr Port kTravelling = 0xFC;

// Returns true iff the joint-move entry p says that the robot traversed its
// edge to the end in the step (it had one: a port was chosen before it):
// neither a crash before the step nor a traversal still under way.
inline bool completes_traversal(Port p) { return p != kCrashed && p != kTravelling; }

// How a robot's arrival at a vertex is classified (SEMANTICS.md step 2).
enum class Arrival : std::uint8_t {
  none,         // the robot did not move (it has terminated)
  first_visit,  // Alg. 1 lines 6-7: the edge becomes its original entrance edge
  bounce,       // Alg. 1 lines 2-3: mark finished, go straight back
  return_,      // Alg. 1 lines 9-10: back by the edge it last left by, mark finished
};

// What an announcement does (SEMANTICS.md step 3).
enum class Choice : std::uint8_t {
  explore,    // an eligible edge with the fewest departures (Alg. 1 line 13)
  retreat,    // no eligible edge: the original entrance edge (Alg. 1 line 15)
  terminate,  // no eligible edge, at root: the robot terminates
};

// Moves robot i (active) through its next port to the neighbour and returns
// the port it arrives by there (step 1 for one robot; async: the travel of an
// arrive event).
Port move_robot(const Model& model, std::uint8_t* world, RobotId i);

// durations:D: returns true iff active robot i may still be on its way after
// the next step (its traversal has taken less than D - 1 time units so far);
// otherwise the next step ends its traversal. False under every other reading.
bool may_travel_on(const Model& model, const std::uint8_t* world, RobotId i);

// Step 1. Requires a world that is not final. Moves every active robot through
// its next port, advances time by one (not without a clock: Rules::timed(); a
// genesis world only becomes running, at time 0, and its robots do not move) and writes each robot's arrival port
// (kNoPort for a robot that did not traverse an edge) into arrival_ports[0..k).
// durations:D: a robot with travel_on[i] != 0 (requires may_travel_on) goes on
// travelling instead (one time unit more, arrival port kTravelling); without
// travel_on every traversal ends now.
void move_robots(const Model& model, std::uint8_t* world, Port* arrival_ports,
                 const std::uint8_t* travel_on = nullptr);

// Step 2 for robot i, standing at the vertex it arrived at through port x
// (kNoPort: the time-0 start at root; kTravelling: it is still on its way, and
// nothing happens). Updates the device; a bounce also sets the robot's next
// port. Returns the classification.
Arrival arrive(const Model& model, std::uint8_t* world, RobotId i, Port x);

// Steps 1 and 2 for every robot: move_robots, then arrive for each robot in
// id order (arrivals are order-free under every rule, interleaved included:
// only the choices between them depend on the order). Fills arrival_ports and
// arrivals (k entries each).
void move_and_arrive(const Model& model, std::uint8_t* world, Port* arrival_ports, Arrival* arrivals);

// durations:D: given the joint moves of an execution (kTravelling where a
// robot is still on its way), returns per step and robot the duration of the
// traversal the robot begins there (its entry is a port: a choice or a
// bounce's way back), from 1 to D; 0 where it begins none, or where the
// traversal has not ended by the last joint move (or the robot crashed on
// its way).
std::vector<std::vector<std::uint8_t>> traversal_durations(std::span<const std::vector<Port>> joint_moves);

// Returns true iff robot i, after the arrival `kind`, must announce.
inline bool announces(Arrival kind) { return kind == Arrival::first_visit || kind == Arrival::return_; }

// Returns the edge robot i takes at its vertex v when none is eligible: its
// original entrance edge (Algorithm 2: v's original entrance edge), or kNoPort
// at root, meaning it terminates.
Port retreat_port(const Model& model, const std::uint8_t* world, RobotId i);

// Writes into out the ports robot i may announce now at its vertex: the
// eligible ports with the fewest departures (every eligible port under
// no-preference), or, if none is eligible, the single retreat port (kNoPort at
// root). Returns how many; at least one. `out` must hold degree(v)+1 ports.
std::size_t allowed_ports(const Model& model, const std::uint8_t* world, RobotId i, Port* out);

// Returns the kind of the announcement of port p by robot i at its vertex.
Choice choice_kind(const Model& model, const std::uint8_t* world, RobotId i, Port p);

// Applies robot i's announcement of port p (explore: departures +1 and "last
// left" := p; retreat: "last left" := p; terminate: finishing time := now).
// Requires p to be an allowed port; throws ModelLimit if a departure counter
// would exceed 255.
void announce(const Model& model, std::uint8_t* world, RobotId i, Port p);

// Returns nullopt if robot i may announce port p now (p among allowed_ports),
// else a sentence naming the rule it breaks and the paper's line.
std::optional<std::string> check_announcement(const Model& model, const std::uint8_t* world,
                                              RobotId i, Port p);

// The announcements made at one vertex in one step: robots in announcement
// order and the port each took (kNoPort = terminated). Under `interleaved`
// the order also lists the robots that bounced (their port is the bounce edge).
struct VertexChoices {
  Vertex vertex = 0;
  std::vector<RobotId> order;
  std::vector<Port> ports;
};

// All announcements of one step, by vertex (any vertex order).
using StepChoices = std::vector<VertexChoices>;

// Why a step was refused: which robot, where, and which rule it broke.
struct StepViolation {
  RobotId robot = 0;
  Vertex vertex = 0;
  std::string message;  // a full sentence naming the rule and the paper's line
};

// Performs one whole step of `world`, in place, with the given announcements,
// checking each against the rules. Requires a world that is not final.
// Returns a violation (and leaves `world` unspecified) if a robot that must
// announce is missing or listed twice, or takes a port the rules do not allow,
// or (durations:D) travel_on keeps a robot on its way that may not be.
// If `arrivals` is given it receives each robot's arrival classification.
std::optional<StepViolation> perform_step(const Model& model, std::uint8_t* world,
                                          const StepChoices& choices,
                                          std::vector<Arrival>* arrivals = nullptr,
                                          const std::uint8_t* travel_on = nullptr);

}  // namespace mrdfs
