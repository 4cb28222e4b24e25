// Robots of one's own: MR-DFS as a robot's firmware would hold it, each robot
// with its own memory (per vertex: the edge it first came in by, the edge it
// last left by on a DFS move) and reading the bookkeeping device where it
// stands. Among the least-used eligible edges, which Algorithm 1 line 13 lets
// a robot choose freely, robot i takes the (i mod m)-th of the m tied edges, so
// that robots meeting at a vertex fan out by identity rather than all
// preferring the lowest port as the suite's reference robots do.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <mrdfs/certify/live.hpp>

class SpreadingRobots final : public mrdfs::Implementation {
 public:
  std::string name() const override { return "spreading robots (least-used ties split by robot id)"; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  mrdfs::Port decide(const mrdfs::Observation& observation) override;
  void end_run(std::uint64_t) override {}

 private:
  struct VertexMemory {
    mrdfs::Port entrance;                  // kNoPort at the root
    std::optional<mrdfs::Port> last_left;  // none until it leaves by a DFS move
  };
  std::vector<std::map<mrdfs::Vertex, VertexMemory>> memory_;  // by robot
};
