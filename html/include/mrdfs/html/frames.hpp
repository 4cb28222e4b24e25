// A counterexample as the page animates it: a list of frames. A frame is one
// moment of the execution: where each robot is (at a vertex, or on an edge
// going one way), what every vertex's device holds, and which claim breaks
// there. The frames are what the trace evaluator observes while it replays
// the counterexample's trace (findings::replay_counterexample, the replay of
// `mrdfs replay`), so the page shows exactly what that replay verifies:
//  - the synchronous readings give one frame per step line (frame t: the
//    world after the announcements at time t) and one per crash or erasure
//    between two steps;
//  - `async` gives one frame for the start (every robot ready at the root)
//    and one per event: choose, arrive, crash, erase;
//  - a lasso (a prefix and a loop that repeats forever) is its frames with
//    `loop_from` set: after the last frame comes frame loop_from again, the
//    world of the last frame being that of frame loop_from - 1.
// The page draws every kind from the same data, with no code of its own for each.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/certify/trace.hpp"
#include "mrdfs/html/layout.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::html {

// How a robot got to where it is in a frame: the edge it went through, from
// which vertex, and what its arrival was (SEMANTICS.md step 2).
struct Traversal {
  EdgeId edge = 0;
  Vertex from = 0;
  std::string arrival;  // "first visit", "bounce", "return"
};

// Where a robot is in a frame.
struct RobotPlace {
  enum class Status { active, terminated, travelling, crashed };
  Status status = Status::active;
  bool on_edge = false;  // travelling, or crashed inside an edge (async)
  // At a vertex...
  Vertex vertex = 0;
  Port next_port = kNoPort;  // the port it has announced (kNoPort: none)
  // ... or on an edge, from one end towards the other.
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
  std::string label;                  // "t = 3", "step 3" (no clock), "event 17"
  std::optional<std::uint32_t> time;  // the model's time (synchronous frames of the timed readings)
  // What the frame is: "start", "step", or the event that made it: "choose",
  // "arrive", "crash", "erase".
  std::string kind;
  std::string event;                  // what happened to reach this frame, in words
  std::vector<RobotPlace> robots;
  std::vector<Device> devices;        // by vertex
  std::vector<std::string> breaks;    // the claims that break in this frame
};

// Returns the frame of `world` with no event: robots at their vertices, or
// (async) on the edges they travel through.
Frame world_frame(const Model& model, const std::uint8_t* world);

// Builds the frames of a replay: step() and event() are the replay's
// StepObserver and EventObserver.
class FrameRecorder {
 public:
  // Requires `model` to outlive the recorder. Under async the first frame is
  // the genesis world.
  explicit FrameRecorder(const Model& model);
  void step(const StepRecord& record, const std::uint8_t* world);
  void event(const Event& event, const std::uint8_t* before, const std::uint8_t* after);
  std::vector<Frame>& frames() { return frames_; }

 private:
  const Model& model_;
  std::vector<Frame> frames_;
  std::size_t steps_ = 0;
  std::size_t events_ = 0;
};

// The frames of one execution, and where its claim breaks or its loop begins.
struct ExecutionFrames {
  std::string caption;                   // what this execution is, for the page
  std::vector<Frame> frames;
  std::optional<std::size_t> break_frame;  // the first frame in which the claim breaks (none for a lasso)
  std::optional<std::size_t> loop_from;    // a lasso: after the last frame comes this one
};

// Returns the frames of a trace of `model`, replayed by replay_trace. Throws
// InputError naming `source` and the line if it does not replay.
ExecutionFrames trace_frames(const Model& model, const Trace& trace, const std::string& source);

// One refuted claim's smallest counterexample (or a confirmed prediction's
// smallest witness), ready to be drawn.
struct Animation {
  std::string claim, statement, explanation;
  std::string instance, variant, replay_command;
  std::size_t robots = 0;
  // A witness of an existential claim (erasure-nontermination: "erasure can
  // keep the algorithm from terminating"): a confirmed prediction, not a break.
  bool witness = false;
  std::vector<std::vector<std::uint32_t>> neighbours;  // by vertex, by port: the neighbour
  std::vector<std::vector<EdgeId>> port_edges;         // by vertex, by port: the edge
  GraphLayout layout;
  ExecutionFrames execution;
  // nary-symmetry ("every tie-break order gives the same exploration time"):
  // an execution of the least exploration time, drawn beside the
  // counterexample, which has the largest.
  std::optional<ExecutionFrames> compare;
  bool device_entered = false, device_vertex_entrance = false;  // which exit marks the rules use
};

// Returns the animation of a report's smallest counterexample of `claim`
// (its "smallest_counterexample" object): its trace replayed through the
// model, laid out, the claim marked as breaking at the first frame whose time
// is the counterexample's time (the last frame without a clock; a lasso
// breaks nowhere: its loop is the counterexample). Throws InputError if it
// does not replay.
Animation animate_counterexample(const nlohmann::json& claim);

// Returns the animation as the JSON the page's script reads
// (docs/html-report.md, "The data of an animation").
nlohmann::json animation_json(const Animation& animation);

// Returns the number of values the frames hold (robots and device entries
// over all frames): the page leaves out animations too large to embed.
std::size_t animation_size(const Animation& animation);

}  // namespace mrdfs::html
