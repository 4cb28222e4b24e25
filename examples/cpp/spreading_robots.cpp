// The decisions of SpreadingRobots (spreading_robots.hpp), line by line of
// Algorithm 1 of Brass et al.
#include "spreading_robots.hpp"

void SpreadingRobots::start_run(std::uint64_t, std::size_t robots, const std::string&) {
  memory_.assign(robots, {});
}

mrdfs::Port SpreadingRobots::decide(const mrdfs::Observation& o) {
  auto& mine = memory_.at(o.robot);
  auto here = mine.find(o.vertex);
  if (here == mine.end()) {
    // First visit (lines 6-7): remember the edge it came in by.
    here = mine.emplace(o.vertex, VertexMemory{o.arrival_port, std::nullopt}).first;
  } else if (here->second.last_left != o.arrival_port) {
    // Back by another edge than the one it last left by: a bounce (lines 2-3).
    return o.arrival_port;
  }
  // Eligible: not finished and nobody's original entrance (line 12); of
  // those, the least-used ones (line 13).
  std::vector<mrdfs::Port> least_used;
  for (mrdfs::Port p = 0; p < o.ports.size(); ++p) {
    if (o.ports[p].finished) continue;
    bool someones_entrance = false;
    for (const auto& visitor : o.visitors) someones_entrance = someones_entrance || visitor.entrance == p;
    if (someones_entrance) continue;
    if (!least_used.empty() && o.ports[p].departures > o.ports[least_used.front()].departures) continue;
    if (!least_used.empty() && o.ports[p].departures < o.ports[least_used.front()].departures) least_used.clear();
    least_used.push_back(p);
  }
  mrdfs::Port choice;
  if (!least_used.empty())
    choice = least_used[o.robot % least_used.size()];
  else if (o.root)
    return mrdfs::kNoPort;  // nothing left at the root: terminate (line 15)
  else
    choice = here->second.entrance;  // retreat by the original entrance (line 15)
  here->second.last_left = choice;
  return choice;
}
