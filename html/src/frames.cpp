// Frames of a counterexample (see frames.hpp): each world of the replay read
// back into robots' places and devices, in the paper's terms.
#include "mrdfs/html/frames.hpp"

#include <fmt/format.h>

#include <cmath>

#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/findings/reports.hpp"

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

}  // namespace

Frame world_frame(const Model& model, const std::uint8_t* w) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  Frame f;
  f.time = L.time(w);
  f.label = fmt::format("t = {}", L.time(w));
  for (std::size_t i = 0; i < model.robots(); ++i) {
    RobotPlace r;
    r.vertex = L.vertex(w, i);
    const bool done = L.status(w, i) == RobotStatus::terminated;
    r.status = done ? RobotPlace::Status::terminated : RobotPlace::Status::active;
    r.next_port = done || L.phase(w) == Phase::genesis ? kNoPort : L.next_port(w, i);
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

std::vector<Frame> synchronous_frames(const Model& model, std::span<const StepRecord> records,
                                      std::span<const World> worlds) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  std::vector<Frame> frames;
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    const std::uint8_t* w = worlds[t].data();
    const StepRecord& record = records[t];
    Frame f = world_frame(model, w);
    std::string event;
    auto add = [&](const std::string& s) { event += (event.empty() ? "" : "; ") + s; };
    for (std::size_t i = 0; i < model.robots(); ++i) {
      RobotPlace& r = f.robots[i];
      if (record.moved[i] != kNoPort) {
        const PortTarget& via = g.target(record.from[i], record.moved[i]);
        r.arrived = Traversal{via.edge, record.from[i], arrival_name(record.arrival[i])};
        add(fmt::format("r{} {} \u2192 {} ({})", i, record.from[i], r.vertex, r.arrived->arrival));
      }
      if (r.status == RobotPlace::Status::terminated && L.finish_time(w, i) == t)
        add(fmt::format("r{} terminates at the root", i));
    }
    if (t == 0)
      event = model.robots() == 1 ? fmt::format("the robot starts at the root {} and announces", g.root())
                                  : fmt::format("all {} robots start at the root {} and announce", model.robots(), g.root());
    f.event = event;
    frames.push_back(std::move(f));
  }
  return frames;
}

Animation animate_counterexample(const nlohmann::json& claim) {
  const nlohmann::json& cx = claim.at("smallest_counterexample");
  Animation a;
  a.claim = claim.at("id").get<std::string>();
  a.statement = claim.at("statement").get<std::string>();
  a.explanation = cx.at("explanation").get<std::string>();
  a.instance = cx.at("instance").get<std::string>();
  a.variant = cx.at("variant").get<std::string>();
  a.replay_command = findings::replay_command(cx, a.claim);
  const findings::ReplayedCounterexample replayed = findings::replay_counterexample(cx, a.claim);
  const Model& model = replayed.model;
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
  a.frames = synchronous_frames(model, replayed.records, replayed.worlds);
  if (a.frames.empty()) {
    const World genesis = model.genesis();
    a.frames.push_back(world_frame(model, genesis.data()));
  }
  const std::uint32_t time = cx.at("time").get<std::uint32_t>();
  a.break_frame = a.frames.size() - 1;
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    if (a.frames[i].time == time) {
      a.break_frame = i;
      break;
    }
  a.frames[a.break_frame].breaks.push_back(a.claim);
  a.device_entered = model.rules().compact_device;
  a.device_vertex_entrance = model.rules().algorithm == Algorithm::tree;
  return a;
}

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

  nlohmann::json frames = nlohmann::json::array();
  for (const Frame& f : a.frames) {
    nlohmann::json robots = nlohmann::json::array();
    for (const RobotPlace& r : f.robots) {
      nlohmann::json rj = {{"status", status_name(r.status)}};
      if (r.status == RobotPlace::Status::travelling) {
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
    frames.push_back({{"label", f.label},
                      {"time", f.time ? nlohmann::json(*f.time) : nlohmann::json(nullptr)},
                      {"event", f.event},
                      {"robots", robots},
                      {"devices", devices},
                      {"breaks", f.breaks}});
  }
  return {{"claim", a.claim},
          {"statement", a.statement},
          {"explanation", a.explanation},
          {"instance", a.instance},
          {"variant", a.variant},
          {"robots", a.robots},
          {"replay", a.replay_command},
          {"graph", {{"vertices", a.neighbours.size()}, {"ports", ports}, {"edges", edges}}},
          {"layout", {{"width", a.layout.width}, {"height", a.layout.height}, {"radius", a.layout.vertex_radius},
                      {"vertices", vertices}}},
          {"marks", {{"entered", a.device_entered}, {"vertex_entrance", a.device_vertex_entrance}}},
          {"frames", frames},
          {"break_frame", a.break_frame},
          {"loop_from", a.loop_from ? nlohmann::json(*a.loop_from) : nlohmann::json(nullptr)}};
}

std::size_t animation_size(const Animation& a) {
  std::size_t n = 0;
  for (const Frame& f : a.frames) {
    n += f.robots.size();
    for (const Device& d : f.devices) n += d.exits.size() + d.robots.size();
  }
  return n;
}

}  // namespace mrdfs::html
