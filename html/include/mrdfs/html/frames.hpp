// A counterexample as the page animates it: a list of frames. A frame is one
// moment of the execution: where each robot is (at a vertex, or on an edge
// going one way), what every vertex's device holds, and which claim breaks
// there. The synchronous model gives one frame per time step; an execution
// that goes event by event (`async`) gives one per event, and a lasso (a
// prefix and a loop that repeats) is its frames with `loop_from` set: the page
// draws every kind from the same data, with no code of its own for each.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/trace.hpp"
#include "mrdfs/html/layout.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::html {

// How a robot got to where it is in a frame: the edge it went through, from
// which vertex, and what its arrival was (SEMANTICS.md step 2).
struct Traversal {
  EdgeId edge = 0;
  Vertex from = 0;
  std::string arrival;  // "first visit", "bounce", "return"; empty while on the edge
};

// Where a robot is in a frame.
struct RobotPlace {
  enum class Status { active, terminated, travelling, crashed };
  Status status = Status::active;
  // At a vertex (every status but travelling)...
  Vertex vertex = 0;
  Port next_port = kNoPort;  // the port it has announced (kNoPort: none)
  // ... or on an edge, from one end towards the other (travelling).
  EdgeId edge = 0;
  Vertex from = 0, to = 0;
  std::optional<Traversal> arrived;  // the traversal that ended in this frame
};

// The part of a vertex's device about one exit (SEMANTICS.md, "The bookkeeping device").
struct ExitRecord {
  bool finished = false;
  std::uint32_t departures = 0;
  bool entered = false;           // compact device: a robot entered through it
  bool vertex_entrance = false;   // Algorithm 2: the vertex's original entrance edge
};

// The part of a vertex's device about one robot.
struct RobotRecord {
  bool visited = false;
  Port entrance = kNoPort;   // its original entrance edge (kNoPort: none, or never here)
  Port last_left = kNoPort;  // the edge it last left by on a DFS move (kNoPort: never)
};

struct Device {
  std::vector<ExitRecord> exits;    // by port
  std::vector<RobotRecord> robots;  // by robot
};

struct Frame {
  std::string label;                  // "t = 3", or "event 17"
  std::optional<std::uint32_t> time;  // the model's time (synchronous frames)
  std::string event;                  // what happened to reach this frame, in words
  std::vector<RobotPlace> robots;
  std::vector<Device> devices;        // by vertex
  std::vector<std::string> breaks;    // the claims that break in this frame
};

// Returns one frame per world of a synchronous replay: frame t is the world
// after the announcements at time t (replay.worlds[t]).
std::vector<Frame> synchronous_frames(const Model& model, std::span<const StepRecord> records,
                                      std::span<const World> worlds);

// Returns the frame of `world` with no event (robots at vertices).
Frame world_frame(const Model& model, const std::uint8_t* world);

// One refuted claim's smallest counterexample, ready to be drawn.
struct Animation {
  std::string claim, statement, explanation;
  std::string instance, variant, replay_command;
  std::size_t robots = 0;
  std::vector<std::vector<std::uint32_t>> neighbours;  // by vertex, by port: the neighbour
  std::vector<std::vector<EdgeId>> port_edges;         // by vertex, by port: the edge
  GraphLayout layout;
  std::vector<Frame> frames;
  std::size_t break_frame = 0;               // the first frame in which the claim breaks
  std::optional<std::size_t> loop_from;      // a lasso: after the last frame comes this one
  bool device_entered = false, device_vertex_entrance = false;  // which exit marks the rules use
};

// Returns the animation of a report's smallest counterexample of `claim`
// (its "smallest_counterexample" object): replayed through the model
// (findings::replay_counterexample), laid out, the claim marked as breaking
// at the first frame whose time is the counterexample's time. Throws
// InputError if it does not replay.
Animation animate_counterexample(const nlohmann::json& claim);

// Returns the animation as the JSON the page's script reads
// (docs/html-report.md, "The data of an animation").
nlohmann::json animation_json(const Animation& animation);

// Returns the number of values the frames hold (robots and device entries
// over all frames): the page leaves out animations too large to embed.
std::size_t animation_size(const Animation& animation);

}  // namespace mrdfs::html
