// Asynchronous events and faults (see events.hpp and SEMANTICS.md, "Beyond
// the synchronous model"). Every rule of MR-DFS comes from step.cpp; this file
// only says who acts when.
#include "mrdfs/model/events.hpp"

#include <algorithm>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/policy.hpp"

namespace mrdfs {

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::choose: return "choose";
    case EventKind::arrive: return "arrive";
    case EventKind::crash: return "crash";
    case EventKind::erase: return "erase";
  }
  MRDFS_UNREACHABLE("unknown event kind");
}

std::size_t crash_budget(const Model& model, const std::uint8_t* w) {
  const std::uint8_t used = model.layout().crashes(w);
  return model.rules().crash > used ? model.rules().crash - used : 0;
}

bool erasure_possible(const Model& model, const std::uint8_t* w) {
  const Rules& rules = model.rules();
  const WorldLayout& L = model.layout();
  if (rules.erase_finished == 0 || L.phase(w) != Phase::running) return false;
  if (rules.erase_finished != Rules::kUnboundedErasures && L.erasures(w) >= rules.erase_finished) return false;
  if (rules.async && L.just_erased(w)) return false;
  bool someone_live = false;
  for (std::size_t i = 0; i < L.robots && !someone_live; ++i) someone_live = model.live(w, i);
  if (!someone_live) return false;
  for (std::size_t s = 0; s < L.slots; ++s)
    if (L.flags(w, s) & kFinished) return true;
  return false;
}

void choose_event(const Model& model, std::uint8_t* w, RobotId i, Port p) {
  const WorldLayout& L = model.layout();
  announce(model, w, i, p);
  if (L.status(w, i) != RobotStatus::terminated) L.set_status(w, i, RobotStatus::active);
}

Arrival arrive_event(const Model& model, std::uint8_t* w, RobotId i) {
  const WorldLayout& L = model.layout();
  MRDFS_INVARIANT(L.status(w, i) == RobotStatus::active && L.next_port(w, i) != kNoPort,
                  "arrive_event: the robot is not travelling");
  Arrival kind = arrive(model, w, i, move_robot(model, w, i));
  // A bounce has set the way back as the next port: the robot travels on
  // (under the seeded fault bounce-chooses it stands and chooses instead).
  if (kind != Arrival::bounce) {
    L.set_status(w, i, RobotStatus::ready);
  } else if (model.rules().mutation == Mutation::bounce_chooses) {
    L.set_next_port(w, i, kNoPort);
    L.set_status(w, i, RobotStatus::ready);
  }
  return kind;
}

void crash_robot(const Model& model, std::uint8_t* w, RobotId i) {
  const WorldLayout& L = model.layout();
  MRDFS_INVARIANT(model.live(w, i) && crash_budget(model, w) > 0, "crash of a robot that cannot crash");
  // A robot crashing on an edge keeps next_port: it stopped inside that edge.
  if (L.status(w, i) == RobotStatus::ready) L.set_next_port(w, i, kNoPort);
  // The seeded fault crash-marks-finished: the edge it set out on is left
  // marked finished at its vertex, as if it had come back through it.
  if (model.rules().mutation == Mutation::crash_marks_finished && L.next_port(w, i) != kNoPort)
    L.flags(w, model.graph().first_slot(L.vertex(w, i)) + L.next_port(w, i)) |= kFinished;
  L.set_status(w, i, RobotStatus::crashed);
  L.set_crashes(w, static_cast<std::uint8_t>(L.crashes(w) + 1));
}

void erase_mark(const Model& model, std::uint8_t* w, Vertex v, Port p) {
  const WorldLayout& L = model.layout();
  std::uint8_t& flags = L.flags(w, model.graph().first_slot(v) + p);
  MRDFS_INVARIANT((flags & kFinished) != 0, "erasure of a mark that is not set");
  if (model.rules().mutation != Mutation::erasure_ignored) flags = static_cast<std::uint8_t>(flags & ~kFinished);
  if (model.rules().erase_finished != Rules::kUnboundedErasures)
    L.set_erasures(w, static_cast<std::uint8_t>(L.erasures(w) + 1));
}

std::optional<std::string> check_event(const Model& model, const std::uint8_t* w, const Event& e) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  if (e.kind != EventKind::erase && e.robot >= L.robots)
    return "robot " + std::to_string(e.robot) + " does not exist (k = " + std::to_string(L.robots) + ")";
  const std::string who = "robot " + std::to_string(e.robot);
  auto status_words = [&](std::size_t i) -> std::string {
    switch (L.status(w, i)) {
      case RobotStatus::ready: return "it is ready at vertex " + std::to_string(L.vertex(w, i)) + " and must choose";
      case RobotStatus::active: return "it is travelling from vertex " + std::to_string(L.vertex(w, i)) + " through port " + std::to_string(L.next_port(w, i));
      case RobotStatus::terminated: return "it has terminated";
      case RobotStatus::crashed: return "it has crashed";
    }
    return "";
  };
  switch (e.kind) {
    case EventKind::choose:
      if (L.status(w, e.robot) != RobotStatus::ready)
        return who + " cannot choose now: " + status_words(e.robot);
      if (e.port != kNoPort && e.port >= g.degree(L.vertex(w, e.robot)))
        return who + " at vertex " + std::to_string(L.vertex(w, e.robot)) + " took port " + std::to_string(e.port) +
               ", but the vertex has only " + std::to_string(g.degree(L.vertex(w, e.robot))) + " ports";
      return check_announcement(model, w, e.robot, e.port);
    case EventKind::arrive:
      if (L.status(w, e.robot) != RobotStatus::active)
        return who + " cannot arrive now: " + status_words(e.robot);
      return std::nullopt;
    case EventKind::crash:
      if (crash_budget(model, w) == 0)
        return who + " cannot crash: crash:" + std::to_string(model.rules().crash) + " allows " +
               std::to_string(model.rules().crash) + " crashes and " + std::to_string(L.crashes(w)) +
               " have happened";
      if (!model.live(w, e.robot)) return who + " cannot crash: " + status_words(e.robot);
      return std::nullopt;
    case EventKind::erase:
      if (!erasure_possible(model, w))
        return "no erasure is possible here (" +
               std::string(model.rules().erase_finished == 0 ? "the reading has no erase-finished"
                           : L.just_erased(w) ? "one erasure per point: a robot must act first"
                                               : "the budget is used up, or no robot is left to act") +
               ")";
      if (e.vertex >= g.vertex_count() || e.port >= g.degree(e.vertex))
        return "erasure at vertex " + std::to_string(e.vertex) + ", port " + std::to_string(e.port) +
               ": there is no such port";
      if (!(L.flags(w, g.first_slot(e.vertex) + e.port) & kFinished))
        return "erasure at vertex " + std::to_string(e.vertex) + ", port " + std::to_string(e.port) +
               ": that port is not marked finished";
      return std::nullopt;
  }
  MRDFS_UNREACHABLE("unknown event kind");
}

void apply_event(const Model& model, std::uint8_t* w, const Event& e) {
  const WorldLayout& L = model.layout();
  switch (e.kind) {
    case EventKind::choose: choose_event(model, w, e.robot, e.port); break;
    case EventKind::arrive: arrive_event(model, w, e.robot); break;
    case EventKind::crash: crash_robot(model, w, e.robot); break;
    case EventKind::erase:
      erase_mark(model, w, e.vertex, e.port);
      L.set_just_erased(w, true);
      return;
  }
  L.set_just_erased(w, false);
}

namespace {

// Returns the length of robot i's chain of original entrance edges from v to
// the root (n if it does not reach it: a seeded fault that forgets visits).
std::uint32_t entrance_depth(const Model& model, const std::uint8_t* w, std::size_t i, Vertex v) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  std::uint32_t depth = 0;
  while (v != g.root() && depth < L.vertices) {
    const Port p = L.entrance(w, i, v);
    if (p >= g.degree(v)) return L.vertices;
    v = g.target(v, p).neighbour;
    ++depth;
  }
  return depth;
}

}  // namespace

std::uint32_t progress(const Model& model, const std::uint8_t* w) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  const bool graph_algorithm = model.rules().algorithm == Algorithm::graph;
  std::uint32_t departures = 0;
  for (std::size_t s = 0; s < L.slots; ++s) departures += L.departures(w, s);
  std::uint32_t measure = 4 * departures + 5 * L.crashes(w) + L.erasures(w) + 2 * L.robots * L.vertices;
  for (std::size_t i = 0; i < L.robots; ++i) {
    const RobotStatus status = L.status(w, i);
    const Vertex at = L.vertex(w, i);
    const Port next = L.next_port(w, i);
    Vertex anchor = at;
    std::uint32_t leg = 3;  // ready, or about to choose (a synchronous genesis)
    if (status == RobotStatus::terminated) {
      leg = 4;
    } else if ((status == RobotStatus::active || status == RobotStatus::crashed) && next != kNoPort) {
      if (at != g.root() && next == retreat_port(model, w, static_cast<RobotId>(i))) {
        leg = 4;  // retreating through its original entrance edge
      } else if (graph_algorithm && next != L.last_left(w, i, at)) {
        leg = 1;  // a bounce sent it back to the vertex it came from
        anchor = g.target(at, next).neighbour;
      } else {
        leg = 0;  // out on an exploration
      }
    }
    if (status == RobotStatus::crashed) leg = 0;
    measure += leg;
    measure -= 2 * entrance_depth(model, w, i, anchor);
  }
  return measure;
}

void apply_faults(const Model& model, std::uint8_t* w, const StepFaults& faults) {
  for (RobotId i : faults.crashed) crash_robot(model, w, i);
  if (faults.erased_slot != kNoSlot) {
    const Graph& g = model.graph();
    Vertex v = 0;
    while (g.first_slot(v + 1) <= faults.erased_slot) ++v;
    erase_mark(model, w, v, static_cast<Port>(faults.erased_slot - g.first_slot(v)));
  }
}

EventEnumerator::EventEnumerator(const Model& model) : model_(model), out_(model.layout().bytes) {
  MRDFS_INVARIANT(model.rules().async, "the event enumerator is for asynchronous rules");
  std::size_t max_degree = 0;
  for (Vertex v = 0; v < model.graph().vertex_count(); ++v) max_degree = std::max(max_degree, model.graph().degree(v));
  allowed_.resize(max_degree + 1);
}

bool EventEnumerator::find(const std::uint8_t* world, const Event& event, std::uint8_t* out) {
  if (check_event(model_, world, event)) return false;
  std::copy(world, world + model_.layout().bytes, out);
  apply_event(model_, out, event);
  return true;
}

Event random_event(const Model& model, std::uint8_t* w, std::mt19937_64& rng) {
  std::vector<Event> events;
  EventEnumerator enumerator(model);
  enumerator.for_each(w, [&](const Event& e, std::span<const std::uint8_t>) { events.push_back(e); });
  MRDFS_INVARIANT(!events.empty(), "random_event on a final world");
  const Event e = events[uniform_below(rng, events.size())];
  apply_event(model, w, e);
  return e;
}

StepFaults random_faults(const Model& model, const std::uint8_t* w, std::mt19937_64& rng) {
  StepFaults faults;
  const WorldLayout& L = model.layout();
  if (L.phase(w) != Phase::running) return faults;
  std::size_t budget = crash_budget(model, w);
  for (std::size_t i = 0; i < L.robots && budget > 0; ++i)
    if (model.live(w, i) && uniform_below(rng, 4 * L.robots) == 0) {
      faults.crashed.push_back(static_cast<RobotId>(i));
      --budget;
    }
  if (erasure_possible(model, w) && uniform_below(rng, 4) == 0) {
    std::vector<std::uint32_t> finished;
    for (std::uint32_t s = 0; s < L.slots; ++s)
      if (L.flags(w, s) & kFinished) finished.push_back(s);
    faults.erased_slot = finished[uniform_below(rng, finished.size())];
  }
  return faults;
}

}  // namespace mrdfs
