// Frames of a counterexample (see frames.hpp): each world the replay of its
// trace observes, read back into robots' places and devices, in the paper's
// terms, with the event that led there in words.
#include "mrdfs/html/frames.hpp"

#include <fmt/format.h>

#include <cmath>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/findings/reports.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::html {

namespace {

std::string arrival_name(Arrival a) {
  switch (a) {
    case Arrival::first_visit: return "first visit";
    case Arrival::bounce: return "bounce";
    case Arrival::return_: return "return";
    case Arrival::none: return "";
  }
  return "";
}

std::string status_name(RobotPlace::Status s) {
  switch (s) {
    case RobotPlace::Status::active: return "active";
    case RobotPlace::Status::terminated: return "terminated";
    case RobotPlace::Status::travelling: return "travelling";
    case RobotPlace::Status::crashed: return "crashed";
  }
  return "";
}

nlohmann::json port_json(Port p) { return p == kNoPort ? nlohmann::json(nullptr) : nlohmann::json(p); }

// Returns "edge 2-3" for the pages' captions.
std::string edge_words(const Graph& g, EdgeId e) { return fmt::format("edge {}-{}", g.edge(e).u, g.edge(e).v); }

// An execution of the least exploration time: the checker's witness of a
// claim that fails over all executions with Witness::least_time. It is no
// claim of the paper; nary-symmetry's page draws it beside the largest.
class LeastExplorationTime final : public checker::Property {
 public:
  std::string_view id() const override { return "least-exploration-time"; }
  bool applies(const Model& model) const override { return model.rules().timed(); }
  bool over_all_executions(const Model&, const checker::InstanceSummary&) const override { return false; }
  Witness over_all_witness() const override { return Witness::least_time; }
  std::string explain_over_all(const Model&, const checker::InstanceSummary& summary) const override {
    return fmt::format("an execution with the least exploration time, t_c = {}", summary.min_exploration_time);
  }
};

// Returns an execution of the least exploration time of `model`, found by
// the exhaustive search, or nullopt if the search cannot give one.
std::optional<checker::Counterexample> fastest_execution(const Model& model) {
  static const LeastExplorationTime property;
  const checker::Property* properties[] = {&property};
  const checker::SearchResult r = checker::search(model, properties);
  if (!r.complete || r.properties.empty() || !r.properties[0].counterexample) return std::nullopt;
  return r.properties[0].counterexample;
}

}  // namespace

Frame world_frame(const Model& model, const std::uint8_t* w) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  const bool async = model.rules().async;
  Frame f;
  if (model.rules().timed()) {
    f.time = L.time(w);
    f.label = fmt::format("t = {}", L.time(w));
  }
  for (std::size_t i = 0; i < model.robots(); ++i) {
    RobotPlace r;
    r.vertex = L.vertex(w, i);
    const RobotStatus status = L.status(w, i);
    const Port next = L.next_port(w, i);
    switch (status) {
      case RobotStatus::terminated: r.status = RobotPlace::Status::terminated; break;
      case RobotStatus::crashed: r.status = RobotPlace::Status::crashed; break;
      case RobotStatus::ready: r.status = RobotPlace::Status::active; break;
      case RobotStatus::active:
        r.status = async ? RobotPlace::Status::travelling : RobotPlace::Status::active;
        break;
    }
    // Under async an active robot travels through its next port, and one that
    // crashed on its way stays inside that edge.
    r.on_edge = async && next != kNoPort &&
                (status == RobotStatus::active || status == RobotStatus::crashed);
    if (r.on_edge) {
      const PortTarget& via = g.target(r.vertex, next);
      r.edge = via.edge;
      r.from = r.vertex;
      r.to = via.neighbour;
    }
    const bool announced = status == RobotStatus::active && !async && L.phase(w) != Phase::genesis;
    r.next_port = announced ? next : kNoPort;
    f.robots.push_back(r);
  }
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    Device d;
    for (Port p = 0; p < g.degree(v); ++p) {
      const std::size_t slot = g.first_slot(v) + p;
      const std::uint8_t flags = L.flags(w, slot);
      d.exits.push_back(ExitRecord{(flags & kFinished) != 0, L.departures(w, slot), (flags & kEntered) != 0,
                                   (flags & kVertexEntrance) != 0});
    }
    for (std::size_t i = 0; i < model.robots(); ++i) {
      const Port entrance = L.entrance(w, i, v);
      d.robots.push_back(RobotRecord{entrance != kNotVisited, entrance == kNotVisited || entrance == kNoEntrance
                                                                  ? kNoPort
                                                                  : entrance,
                                     L.last_left(w, i, v)});
    }
    f.devices.push_back(std::move(d));
  }
  return f;
}

FrameRecorder::FrameRecorder(const Model& model) : model_(model) {
  if (!model.rules().async) return;
  const World genesis = model.genesis();
  Frame f = world_frame(model, genesis.data());
  f.kind = "start";
  f.label = "event 0";
  f.event = model.robots() == 1 ? fmt::format("the robot stands at the root {}, ready to choose", model.graph().root())
                                : fmt::format("all {} robots stand at the root {}, ready to choose", model.robots(),
                                              model.graph().root());
  frames_.push_back(std::move(f));
}

void FrameRecorder::step(const StepRecord& record, const std::uint8_t* w) {
  const Graph& g = model_.graph();
  const std::size_t t = steps_++;
  Frame f = world_frame(model_, w);
  f.kind = "step";
  if (!f.time) f.label = fmt::format("step {}", t);
  std::string event;
  auto add = [&](const std::string& s) { event += (event.empty() ? "" : "; ") + s; };
  for (std::size_t i = 0; i < model_.robots(); ++i) {
    RobotPlace& r = f.robots[i];
    if (record.moved[i] != kNoPort) {
      const PortTarget& via = g.target(record.from[i], record.moved[i]);
      r.arrived = Traversal{via.edge, record.from[i], arrival_name(record.arrival[i])};
      add(fmt::format("r{} {} \u2192 {} ({})", i, record.from[i], r.vertex, r.arrived->arrival));
    }
    const bool ended_now = r.status == RobotPlace::Status::terminated &&
                           (frames_.empty() || frames_.back().robots[i].status != RobotPlace::Status::terminated);
    if (ended_now && t > 0) add(fmt::format("r{} terminates at the root", i));
  }
  if (t == 0)
    event = model_.robots() == 1 ? fmt::format("the robot starts at the root {} and announces", g.root())
                                 : fmt::format("all {} robots start at the root {} and announce", model_.robots(),
                                               g.root());
  f.event = event.empty() ? "nobody moves" : event;
  frames_.push_back(std::move(f));
}

void FrameRecorder::event(const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
  const Graph& g = model_.graph();
  const WorldLayout& L = model_.layout();
  Frame f = world_frame(model_, after);
  f.kind = event_kind_name(e.kind);
  ++events_;
  if (model_.rules().async) {
    f.label = fmt::format("event {}", events_);
  } else {
    // A fault between two steps: after the announcements of the last step line.
    const std::string previous = frames_.empty() ? std::string("start") : frames_.back().label;
    f.label = fmt::format("{} \u00b7 {}", previous.substr(0, previous.find(" \u00b7 ")), f.kind);
  }
  const Vertex at = L.vertex(before, e.robot);
  switch (e.kind) {
    case EventKind::choose:
      if (e.port == kNoPort) {
        f.event = fmt::format("r{} chooses at the root {}: no edge is eligible, it terminates", e.robot, at);
      } else {
        const PortTarget& via = g.target(at, e.port);
        f.event = fmt::format("r{} chooses port {} at {} and sets out towards {} ({})", e.robot, e.port, at,
                              via.neighbour, edge_words(g, via.edge));
      }
      break;
    case EventKind::arrive: {
      const Port through = L.next_port(before, e.robot);
      const PortTarget& via = g.target(at, through);
      const bool bounced = L.status(after, e.robot) == RobotStatus::active;
      const bool first = L.entrance(before, e.robot, via.neighbour) == kNotVisited;
      const std::string arrival = bounced ? "bounce" : first ? "first visit" : "return";
      f.robots[e.robot].arrived = Traversal{via.edge, at, arrival};
      f.event = bounced ? fmt::format("r{} arrives at {} from {}: a bounce, the edge is finished there and it "
                                      "goes straight back",
                                      e.robot, via.neighbour, at)
                        : fmt::format("r{} arrives at {} from {} ({})", e.robot, via.neighbour, at, arrival);
      break;
    }
    case EventKind::crash: {
      const RobotPlace& r = f.robots[e.robot];
      f.event = r.on_edge ? fmt::format("r{} crashes inside {} on its way from {} to {}: it stops there forever",
                                        e.robot, edge_words(g, r.edge), r.from, r.to)
                          : fmt::format("r{} crashes at {}: it stops there forever", e.robot, at);
      break;
    }
    case EventKind::erase: {
      const PortTarget& via = g.target(e.vertex, e.port);
      f.event = fmt::format("the adversary clears the finished mark of port {} at {} ({})", e.port, e.vertex,
                            edge_words(g, via.edge));
      break;
    }
  }
  frames_.push_back(std::move(f));
}

ExecutionFrames trace_frames(const Model& model, const Trace& trace, const std::string& source) {
  FrameRecorder recorder(model);
  replay_trace(
      model, trace, source, [&](const StepRecord& record, const std::uint8_t* w) { recorder.step(record, w); },
      [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) { recorder.event(e, before, after); });
  ExecutionFrames out;
  out.frames = std::move(recorder.frames());
  if (out.frames.empty()) {
    const World genesis = model.genesis();
    out.frames.push_back(world_frame(model, genesis.data()));
    out.frames.back().kind = "start";
    out.frames.back().label = "start";
  }
  if (trace.loop) {
    // Every step and event line before the marker made one frame (and async
    // starts with the genesis frame): the loop's first line makes this one.
    const std::size_t from = (model.rules().async ? 1 : 0) + trace.loop->steps + trace.loop->events;
    MRDFS_INVARIANT(from < out.frames.size(), "a lasso's loop has at least one line");
    out.loop_from = from;
  }
  return out;
}

Animation animate_counterexample(const nlohmann::json& claim) {
  const nlohmann::json& cx = claim.at("smallest_counterexample");
  Animation a;
  a.claim = claim.at("id").get<std::string>();
  a.statement = claim.at("statement").get<std::string>();
  a.witness = claim.value("quantifier", "universal") == "existential";
  a.explanation = cx.at("explanation").get<std::string>();
  a.instance = cx.at("instance").get<std::string>();
  a.variant = cx.at("variant").get<std::string>();
  a.replay_command = findings::replay_command(cx, a.claim);
  const findings::CounterexampleTrace trace = findings::counterexample_trace(cx, a.claim);
  const Model& model = trace.model;
  const Graph& g = model.graph();
  a.robots = model.robots();
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    a.neighbours.emplace_back();
    a.port_edges.emplace_back();
    for (Port p = 0; p < g.degree(v); ++p) {
      a.neighbours.back().push_back(g.target(v, p).neighbour);
      a.port_edges.back().push_back(g.target(v, p).edge);
    }
  }
  a.layout = layout_graph(g);
  a.execution = trace_frames(model, trace.trace, trace.source);
  std::vector<Frame>& frames = a.execution.frames;
  if (!a.execution.loop_from) {
    // The violating world: the step frame of the counterexample's time under
    // a clock; otherwise the end of the run, where the search stopped.
    const std::uint32_t time = cx.at("time").get<std::uint32_t>();
    std::size_t at = frames.size() - 1;
    if (model.rules().timed())
      for (std::size_t i = 0; i < frames.size(); ++i)
        if (frames[i].time == time) {
          at = i;
          break;
        }
    a.execution.break_frame = at;
    frames[at].breaks.push_back(a.claim);
  }
  a.execution.caption = a.witness ? "the smallest witness" : "the smallest counterexample";
  if (a.claim == "nary-symmetry" && model.rules().timed()) {
    // The claim compares executions: the counterexample is one of the
    // largest exploration time; beside it, one of the least.
    if (const std::optional<checker::Counterexample> fastest = fastest_execution(model)) {
      const findings::CounterexampleTrace other =
          findings::counterexample_trace(model, *fastest, a.instance, trace.source + " (least exploration time)");
      a.compare = trace_frames(model, other.trace, other.source);
      a.compare->caption = fmt::format("an execution of the least exploration time, t_c = {}", fastest->time);
      a.execution.caption = fmt::format("the counterexample: an execution of the largest, t_c = {}",
                                        cx.at("time").get<std::uint32_t>());
    }
  }
  a.device_entered = model.rules().compact_device;
  a.device_vertex_entrance = model.rules().algorithm == Algorithm::tree;
  return a;
}

namespace {

nlohmann::json frames_json(const Animation& a, const std::vector<Frame>& frames) {
  nlohmann::json out = nlohmann::json::array();
  for (const Frame& f : frames) {
    nlohmann::json robots = nlohmann::json::array();
    for (const RobotPlace& r : f.robots) {
      nlohmann::json rj = {{"status", status_name(r.status)}};
      if (r.on_edge) {
        rj["edge"] = r.edge;
        rj["from"] = r.from;
        rj["to"] = r.to;
      } else {
        rj["vertex"] = r.vertex;
        rj["next_port"] = port_json(r.next_port);
      }
      if (r.arrived)
        rj["arrived"] = {{"edge", r.arrived->edge}, {"from", r.arrived->from}, {"arrival", r.arrived->arrival}};
      robots.push_back(rj);
    }
    nlohmann::json devices = nlohmann::json::array();
    for (const Device& d : f.devices) {
      nlohmann::json exits = nlohmann::json::array();
      for (const ExitRecord& x : d.exits) {
        nlohmann::json xj = {{"finished", x.finished}, {"departures", x.departures}};
        if (a.device_entered) xj["entered"] = x.entered;
        if (a.device_vertex_entrance) xj["vertex_entrance"] = x.vertex_entrance;
        exits.push_back(xj);
      }
      nlohmann::json rs = nlohmann::json::array();
      for (const RobotRecord& r : d.robots)
        rs.push_back({{"visited", r.visited}, {"entrance", port_json(r.entrance)}, {"last_left", port_json(r.last_left)}});
      devices.push_back({{"exits", exits}, {"robots", rs}});
    }
    out.push_back({{"label", f.label},
                   {"time", f.time ? nlohmann::json(*f.time) : nlohmann::json(nullptr)},
                   {"kind", f.kind},
                   {"event", f.event},
                   {"robots", robots},
                   {"devices", devices},
                   {"breaks", f.breaks}});
  }
  return out;
}

nlohmann::json optional_index(const std::optional<std::size_t>& i) { return i ? nlohmann::json(*i) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json animation_json(const Animation& a) {
  nlohmann::json ports = nlohmann::json::array();
  for (std::size_t v = 0; v < a.neighbours.size(); ++v) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t p = 0; p < a.neighbours[v].size(); ++p)
      list.push_back({{"to", a.neighbours[v][p]}, {"edge", a.port_edges[v][p]}});
    ports.push_back(list);
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const EdgeDrawing& e : a.layout.edges) edges.push_back({{"tail", e.tail}, {"head", e.head}});
  nlohmann::json vertices = nlohmann::json::array();
  for (const Point& p : a.layout.vertices) vertices.push_back({std::round(p.x * 10) / 10, std::round(p.y * 10) / 10});
  nlohmann::json j = {
      {"claim", a.claim},
      {"statement", a.statement},
      {"explanation", a.explanation},
      {"witness", a.witness},
      {"instance", a.instance},
      {"variant", a.variant},
      {"robots", a.robots},
      {"replay", a.replay_command},
      {"graph", {{"vertices", a.neighbours.size()}, {"ports", ports}, {"edges", edges}}},
      {"layout",
       {{"width", a.layout.width}, {"height", a.layout.height}, {"radius", a.layout.vertex_radius},
        {"vertices", vertices}}},
      {"marks", {{"entered", a.device_entered}, {"vertex_entrance", a.device_vertex_entrance}}},
      {"caption", a.execution.caption},
      {"frames", frames_json(a, a.execution.frames)},
      {"break_frame", optional_index(a.execution.break_frame)},
      {"loop_from", optional_index(a.execution.loop_from)},
      {"compare", nullptr}};
  if (a.compare)
    j["compare"] = {{"caption", a.compare->caption},
                    {"frames", frames_json(a, a.compare->frames)},
                    {"break_frame", optional_index(a.compare->break_frame)},
                    {"loop_from", optional_index(a.compare->loop_from)}};
  return j;
}

std::size_t animation_size(const Animation& a) {
  std::size_t n = 0;
  auto count = [&](const ExecutionFrames& e) {
    for (const Frame& f : e.frames) {
      n += f.robots.size();
      for (const Device& d : f.devices) n += d.exits.size() + d.robots.size();
    }
  };
  count(a.execution);
  if (a.compare) count(*a.compare);
  return n;
}

}  // namespace mrdfs::html
