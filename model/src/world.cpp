// The world layout and the queries every rule shares (see world.hpp).
#include "mrdfs/model/world.hpp"

#include <algorithm>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

WorldLayout::WorldLayout(std::size_t vertex_count, std::size_t slot_count, std::size_t robot_count)
    : vertices(static_cast<std::uint32_t>(vertex_count)),
      slots(static_cast<std::uint32_t>(slot_count)),
      robots(static_cast<std::uint32_t>(robot_count)) {
  robots_offset = kHeaderBytes + 2 * slots;
  block_bytes = kRobotRecordBytes + 2 * vertices;
  std::uint64_t total = std::uint64_t{robots_offset} + std::uint64_t{block_bytes} * robots;
  if (total > 0x7FFFFFFFu) throw ModelLimit("instance too large: a world would need more than 2 GiB");
  bytes = static_cast<std::uint32_t>(total);
}

Model::Model(Graph graph, std::size_t robots, Rules rules)
    : graph_(std::move(graph)), rules_(rules) {
  if (robots < 1) throw InputError("the number of robots k must be at least 1 (got " +
                                   std::to_string(robots) + ")");
  if (robots > kMaxRobots)
    throw ModelLimit("the number of robots k must be at most " + std::to_string(kMaxRobots) +
                     " (got " + std::to_string(robots) + ")");
  if (rules_.algorithm == Algorithm::tree && !graph_.is_tree())
    throw InputError("Algorithm 2 runs on trees only, and this graph has " +
                     std::to_string(graph_.vertex_count()) + " vertices and " +
                     std::to_string(graph_.edge_count()) + " edges");
  if (rules_.crash >= robots)
    throw InputError("crash:" + std::to_string(rules_.crash) + " lets " + std::to_string(rules_.crash) +
                     " robots crash, but k = " + std::to_string(robots) +
                     ": at least one must survive (crash:f needs f <= k - 1)");
  if (rules_.async && rules_.interleaved)
    throw InputError("async with interleaved: interleaved orders one synchronous step, and async has no steps");
  if (rules_.durations != 0 && !rules_.timed())
    throw InputError("durations:" + std::to_string(rules_.durations) + " times traversals with a clock, and " +
                     (rules_.async ? "async" : "erase-finished") + " has none");
  if (rules_.durations != 0)
    for (Vertex v = 0; v < graph_.vertex_count(); ++v)
      if (graph_.degree(v) >= kMaxDegree)
        throw InputError("durations:D needs degrees below " + std::to_string(kMaxDegree) + ", and vertex " +
                         std::to_string(v) + " has degree " + std::to_string(graph_.degree(v)));
  layout_ = WorldLayout(graph_.vertex_count(), graph_.slot_count(), robots);
}

World Model::genesis() const {
  World w(layout_.bytes, 0);
  layout_.set_phase(w.data(), Phase::genesis);
  for (std::size_t i = 0; i < layout_.robots; ++i) {
    layout_.set_vertex(w.data(), i, graph_.root());
    layout_.set_next_port(w.data(), i, kNoPort);
    for (Vertex v = 0; v < layout_.vertices; ++v) {
      layout_.entrance(w.data(), i, v) = kNotVisited;
      layout_.last_left(w.data(), i, v) = kNoPort;
    }
    if (rules_.async) {
      // The time-0 arrival at root (SEMANTICS.md step 4), then ready to choose.
      layout_.entrance(w.data(), i, graph_.root()) = kNoEntrance;
      layout_.set_status(w.data(), i, RobotStatus::ready);
    }
  }
  if (rules_.async) layout_.set_phase(w.data(), Phase::running);
  return w;
}

bool Model::is_final(const std::uint8_t* world) const {
  for (std::size_t i = 0; i < layout_.robots; ++i)
    if (live(world, i)) return false;
  return layout_.phase(world) == Phase::running;
}

std::uint32_t Model::exploration_time(const std::uint8_t* world) const {
  std::uint32_t t = 0;
  for (std::size_t i = 0; i < layout_.robots; ++i) t = std::max(t, layout_.finish_time(world, i));
  return t;
}

bool Model::eligible(const std::uint8_t* world, Vertex v, Port p) const {
  std::size_t slot = graph_.first_slot(v) + p;
  std::uint8_t f = layout_.flags(world, slot);
  if (f & kFinished) return false;
  if (rules_.algorithm == Algorithm::tree) return (f & kVertexEntrance) == 0;
  if (rules_.compact_device) return (f & kEntered) == 0;
  for (std::size_t i = 0; i < layout_.robots; ++i)
    if (layout_.entrance(world, i, v) == p) return false;
  return true;
}

}  // namespace mrdfs

namespace mrdfs {

bool Model::eligible_for(const std::uint8_t* world, Vertex v, Port p, std::size_t robot) const {
  if (rules_.mutation != Mutation::others_entrances_eligible || rules_.algorithm == Algorithm::tree)
    return eligible(world, v, p);
  std::uint8_t f = layout_.flags(world, graph_.first_slot(v) + p);
  return (f & kFinished) == 0 && layout_.entrance(world, robot, v) != p;
}

}  // namespace mrdfs
