// Replaying a Lemma 3 schedule through the model, to tell a real
// counterexample from one that only the abstraction allows.
//
// A schedule in which all robots reach v together is put at the root of a
// spider: leg c is a path whose length is the time from the first entry into
// edge c to the first return through it (in units of two steps, a leg of
// length L takes 2L steps there and back). On a path no robot has a choice
// below the root, and robots that follow one another into a leg meet the first
// one on its way back and return with it, so the spider returns exactly what a
// synchronised schedule asks for. The model's successor enumerator then lists
// every legal joint move; at each step the one is kept in which every robot at
// the root takes the schedule's edge (or terminates where the schedule leaves
// v). If no successor matches, the schedule is not a behaviour of this tree
// under the model's rules; if all match, the model's departure counts at the
// root are compared with the schedule's counts.
#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/graph.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/model/world.hpp"
#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {

Lemma3Replay replay_on_spider(const Lemma3Schedule& schedule, ChoiceRule rule) {
  Lemma3Replay replay;
  const unsigned j = schedule.robots, d = schedule.edges;
  MRDFS_INVARIANT(!schedule.arrival.empty(), "a schedule has robots");
  const unsigned offset = schedule.arrival[0];
  for (unsigned a : schedule.arrival)
    if (a != offset) {
      replay.message = "the robots reach v at different times; only a common arrival replays on a spider";
      return replay;
    }

  // Leg lengths from first entry and first return through each edge.
  std::vector<unsigned> first_entry(d, ~0u), first_return(d, ~0u);
  unsigned last_time = 0;
  for (const Lemma3Announcement& a : schedule.announcements) {
    last_time = std::max(last_time, a.time);
    if (a.edge == 0) continue;
    first_entry[a.edge - 1] = std::min(first_entry[a.edge - 1], a.time);
    first_return[a.edge - 1] = std::min(first_return[a.edge - 1], a.return_time);
  }
  std::vector<Edge> edges;
  Vertex next = 1;
  for (unsigned c = 0; c < d; ++c) {
    const unsigned length = first_entry[c] == ~0u ? 1 : first_return[c] - first_entry[c];
    replay.legs.push_back(length);
    Vertex previous = 0;
    for (unsigned i = 0; i < length; ++i) {
      edges.push_back({previous, next});
      previous = next++;
    }
  }
  const Graph graph = Graph::from_edges(next, edges, 0, "lemma 3 spider");
  std::vector<Port> leg_port(d);
  {
    EdgeId id = 0;
    for (unsigned c = 0; c < d; ++c) {
      leg_port[c] = graph.port_of(id, 0);
      id += replay.legs[c];
    }
  }
  Rules rules;
  rules.no_preference = rule == ChoiceRule::no_preference;
  const Model model(graph, j, rules);
  const WorldLayout& layout = model.layout();

  // expected[robot][model step] = edge (0 = leaves v, i.e. terminates at the root).
  std::vector<std::map<std::uint32_t, unsigned>> expected(j);
  for (const Lemma3Announcement& a : schedule.announcements) expected[a.robot][2 * (a.time - offset)] = a.edge;

  World world = model.genesis();
  SuccessorEnumerator enumerator(model);
  const std::uint32_t limit = 2 * (last_time - offset) + 4;
  std::uint32_t steps = 0;
  while (!model.is_final(world.data())) {
    if (steps++ > limit) {
      replay.message = fmt::format("the model is still running after step {}", limit);
      return replay;
    }
    bool found = false;
    std::string mismatch;
    World chosen;
    enumerator.for_each(world.data(), [&](std::span<const Port> joint, std::span<const std::uint8_t> successor) {
      if (found) return;
      const std::uint8_t* w = successor.data();
      const std::uint32_t t = layout.time(w);
      for (unsigned i = 0; i < j; ++i) {
        const bool active = layout.status(w, i) == RobotStatus::active;
        const bool at_root = layout.vertex(w, i) == 0 && (active || layout.finish_time(w, i) == t);
        auto it = expected[i].find(t);
        const bool scheduled = it != expected[i].end();
        if (at_root != scheduled) {
          mismatch = fmt::format("step {}: robot {} is {}at the root but the schedule says it {}", t, i,
                                 at_root ? "" : "not ", scheduled ? "announces there" : "does not");
          return;
        }
        if (!scheduled) continue;
        const Port want = it->second == 0 ? kNoPort : leg_port[it->second - 1];
        if (joint[i] != want) {
          mismatch = fmt::format("step {}: robot {} cannot take the schedule's edge {} here", t, i, it->second);
          return;
        }
      }
      found = true;
      chosen.assign(successor.begin(), successor.end());
    });
    if (!found) {
      replay.message = mismatch.empty() ? "no successor" : mismatch;
      return replay;
    }
    world = std::move(chosen);
  }
  for (unsigned c = 0; c < d; ++c)
    replay.counts.push_back(layout.departures(world.data(), graph.first_slot(0) + leg_port[c]));
  replay.realised = replay.counts == schedule.counts;
  replay.message = fmt::format("spider legs {}: every step matched; model counts {} vs schedule {}",
                               fmt::join(replay.legs, ","), fmt::join(replay.counts, ","),
                               fmt::join(schedule.counts, ","));
  return replay;
}

}  // namespace mrdfs::proofs
