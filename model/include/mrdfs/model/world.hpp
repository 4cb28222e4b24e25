// The world state of MR-DFS between two steps, as one flat byte string.
//
// The checker stores millions of worlds, so a world is a fixed-length array of
// bytes whose layout depends only on the instance (n vertices, e edges, k robots):
//
//   header   8 bytes       time (u32), phase (u8: 0 = genesis, 1 = running), crashes so far (u8),
//                          erasures so far (u8; 0 under erase-finished:inf), async: 1 iff the last
//                          event was an erasure (one erasure per point), else 0
//   ports    4e bytes      per port slot (2e slots, see Graph::first_slot): flags (u8), departures (u8)
//   robots   k * (12 + 2n) per robot: vertex (u32), next port (u8), status (u8), time travelled
//                          (u8: durations:D, the time units of its current traversal done so far;
//                          else 0), 1 zero byte, finish time (u32); then per vertex: original
//                          entrance (u8), last left (u8)
//
// "Genesis" is time 0 before the robots at root announce (SEMANTICS.md, step 4);
// every execution starts there. A robot's per-vertex pair is the part of the
// device at v that concerns robot i (SEMANTICS.md, "The bookkeeping device"); it
// is stored with the robot so that a permutation of robots is a permutation of
// whole blocks, which lets the checker canonicalise by sorting blocks.
// Equal worlds have equal bytes (padding is always zero), so memcmp and a hash of
// the bytes are exact.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "mrdfs/model/graph.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs {

// Port flag bits.
inline constexpr std::uint8_t kFinished = 1;        // x is finished at v
inline constexpr std::uint8_t kEntered = 2;         // compact device: a robot entered v through x
inline constexpr std::uint8_t kVertexEntrance = 4;  // Algorithm 2: x is v's original entrance edge

// Original-entrance byte values besides a port number.
inline constexpr Port kNotVisited = 0xFF;  // robot has never been at v
inline constexpr Port kNoEntrance = 0xFE;  // robot has been at v and entered no edge (root)

// active: the robot has chosen its next edge (synchronous: it traverses it in
// the next step; async: it is travelling through it). ready (async only): it
// stands at a vertex and must choose. crashed (crash:f): it stopped forever
// where it was, at its vertex, or on the edge through next_port (async).
enum class RobotStatus : std::uint8_t { active = 0, terminated = 1, ready = 2, crashed = 3 };
enum class Phase : std::uint8_t { genesis = 0, running = 1 };

inline constexpr std::size_t kMaxRobots = 254;

// Byte offsets of one instance's worlds; all accessors are inline and unchecked.
struct WorldLayout {
  std::uint32_t vertices = 0;
  std::uint32_t slots = 0;
  std::uint32_t robots = 0;
  std::uint32_t robots_offset = 0;
  std::uint32_t block_bytes = 0;
  std::uint32_t bytes = 0;

  static constexpr std::uint32_t kHeaderBytes = 8;
  static constexpr std::uint32_t kRobotRecordBytes = 12;

  WorldLayout() = default;
  WorldLayout(std::size_t vertex_count, std::size_t slot_count, std::size_t robot_count);

  static std::uint32_t load32(const std::uint8_t* p) {
    std::uint32_t x;
    std::memcpy(&x, p, 4);
    return x;
  }
  static void store32(std::uint8_t* p, std::uint32_t x) { std::memcpy(p, &x, 4); }

  std::uint32_t time(const std::uint8_t* w) const { return load32(w); }
  void set_time(std::uint8_t* w, std::uint32_t t) const { store32(w, t); }
  Phase phase(const std::uint8_t* w) const { return static_cast<Phase>(w[4]); }
  void set_phase(std::uint8_t* w, Phase p) const { w[4] = static_cast<std::uint8_t>(p); }
  // The fault budgets used so far (crash:f, erase-finished:m).
  std::uint8_t crashes(const std::uint8_t* w) const { return w[5]; }
  void set_crashes(std::uint8_t* w, std::uint8_t n) const { w[5] = n; }
  std::uint8_t erasures(const std::uint8_t* w) const { return w[6]; }
  void set_erasures(std::uint8_t* w, std::uint8_t n) const { w[6] = n; }
  // Async: the last event was an erasure, so the adversary must wait for a robot's event.
  bool just_erased(const std::uint8_t* w) const { return w[7] != 0; }
  void set_just_erased(std::uint8_t* w, bool b) const { w[7] = b ? 1 : 0; }

  std::uint8_t& flags(std::uint8_t* w, std::size_t slot) const { return w[kHeaderBytes + 2 * slot]; }
  std::uint8_t flags(const std::uint8_t* w, std::size_t slot) const { return w[kHeaderBytes + 2 * slot]; }
  std::uint8_t& departures(std::uint8_t* w, std::size_t slot) const {
    return w[kHeaderBytes + 2 * slot + 1];
  }
  std::uint8_t departures(const std::uint8_t* w, std::size_t slot) const {
    return w[kHeaderBytes + 2 * slot + 1];
  }

  std::uint8_t* block(std::uint8_t* w, std::size_t robot) const {
    return w + robots_offset + robot * block_bytes;
  }
  const std::uint8_t* block(const std::uint8_t* w, std::size_t robot) const {
    return w + robots_offset + robot * block_bytes;
  }
  Vertex vertex(const std::uint8_t* w, std::size_t robot) const { return load32(block(w, robot)); }
  void set_vertex(std::uint8_t* w, std::size_t robot, Vertex v) const { store32(block(w, robot), v); }
  Port next_port(const std::uint8_t* w, std::size_t robot) const { return block(w, robot)[4]; }
  void set_next_port(std::uint8_t* w, std::size_t robot, Port p) const { block(w, robot)[4] = p; }
  RobotStatus status(const std::uint8_t* w, std::size_t robot) const {
    return static_cast<RobotStatus>(block(w, robot)[5]);
  }
  void set_status(std::uint8_t* w, std::size_t robot, RobotStatus s) const {
    block(w, robot)[5] = static_cast<std::uint8_t>(s);
  }
  // durations:D: the time units of robot i's current traversal done so far
  // (0 while it stands at a vertex or has just set out), always below D.
  std::uint8_t travelled(const std::uint8_t* w, std::size_t robot) const { return block(w, robot)[6]; }
  void set_travelled(std::uint8_t* w, std::size_t robot, std::uint8_t t) const { block(w, robot)[6] = t; }
  std::uint32_t finish_time(const std::uint8_t* w, std::size_t robot) const {
    return load32(block(w, robot) + 8);
  }
  void set_finish_time(std::uint8_t* w, std::size_t robot, std::uint32_t t) const {
    store32(block(w, robot) + 8, t);
  }
  // Robot i's original entrance edge to v (kNotVisited, kNoEntrance or a port).
  Port& entrance(std::uint8_t* w, std::size_t robot, Vertex v) const {
    return block(w, robot)[kRobotRecordBytes + 2 * v];
  }
  Port entrance(const std::uint8_t* w, std::size_t robot, Vertex v) const {
    return block(w, robot)[kRobotRecordBytes + 2 * v];
  }
  // The edge by which robot i last left v on a DFS move (kNoPort if never).
  Port& last_left(std::uint8_t* w, std::size_t robot, Vertex v) const {
    return block(w, robot)[kRobotRecordBytes + 2 * v + 1];
  }
  Port last_left(const std::uint8_t* w, std::size_t robot, Vertex v) const {
    return block(w, robot)[kRobotRecordBytes + 2 * v + 1];
  }
};

// An owned world: exactly layout.bytes bytes.
using World = std::vector<std::uint8_t>;

// An instance of the model: graph, root, k robots and rules. Immutable.
class Model {
 public:
  // Requires nothing; throws InputError if robots < 1 or > 254, if
  // Algorithm 2 is asked for on a graph that is not a tree, if crash:f has
  // f >= robots (at least one robot survives), or if durations:D meets a
  // reading without a clock or a vertex of degree 253 (port 252 is its
  // joint-move mark kTravelling).
  Model(Graph graph, std::size_t robots, Rules rules = {});

  const Graph& graph() const { return graph_; }
  std::size_t robots() const { return layout_.robots; }
  const Rules& rules() const { return rules_; }
  const WorldLayout& layout() const { return layout_; }

  // Returns the genesis world: time 0, all robots at root, before announcing.
  // Under async every robot is ready at root, its time-0 arrival applied
  // (SEMANTICS.md: "At the start all k robots are ready at root").
  World genesis() const;

  // Returns true iff every robot has terminated or crashed (no robot can act;
  // with no erasure left to make, the world has no successor).
  bool is_final(const std::uint8_t* world) const;

  // Returns the exploration time t_c of a final world (the last finishing
  // time of a robot that terminated; 0 without a clock).
  std::uint32_t exploration_time(const std::uint8_t* world) const;

  // Returns true iff robot i can still act: it has neither terminated nor crashed.
  bool live(const std::uint8_t* world, std::size_t robot) const {
    RobotStatus s = layout_.status(world, robot);
    return s == RobotStatus::active || s == RobotStatus::ready;
  }

  // Returns true iff port p is eligible at v: not finished at v and not the
  // original entrance edge of any robot to v (SEMANTICS.md; per the rules'
  // device: Algorithm 2 has one entrance per vertex, the compact device reads
  // its "entered" mark).
  bool eligible(const std::uint8_t* world, Vertex v, Port p) const;

  // Returns true iff port p is eligible at v for robot i: eligible(), except
  // under the seeded fault others-entrances-eligible, where only robot i's own
  // original entrance is excluded.
  bool eligible_for(const std::uint8_t* world, Vertex v, Port p, std::size_t robot) const;

 private:
  Graph graph_;
  Rules rules_;
  WorldLayout layout_;
};

}  // namespace mrdfs
