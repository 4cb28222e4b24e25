// A report's counterexample as a trace, replayed (see counterexample.hpp).
// The trace is the checker's write_counterexample_trace, read back by
// read_trace, and the replay is replay_trace: nothing of the trace format or
// of the rules is repeated here, only the report's fields are read.
#include "mrdfs/findings/counterexample.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::findings {

namespace {

// Returns a non-negative integer of a JSON value, at most `most`, or throws
// InputError naming `what`.
std::size_t natural(const nlohmann::json& j, const std::string& what, std::size_t most = SIZE_MAX) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<long long>() >= 0))
    throw InputError(fmt::format("{}: expected a non-negative integer, got {}", what, j.dump()));
  const std::size_t value = j.get<std::size_t>();
  if (value > most) throw InputError(fmt::format("{}: expected at most {}, got {}", what, most, value));
  return value;
}

const nlohmann::json& list(const nlohmann::json& cx, const char* key, const std::string& source) {
  const nlohmann::json& j = cx.at(key);
  if (!j.is_array()) throw InputError(fmt::format("{}: \"{}\" is not a list", source, key));
  return j;
}

Rules counterexample_rules(const nlohmann::json& cx, const std::string& source) {
  std::optional<Rules> rules;
  if (cx.contains("variant") && cx["variant"].is_string()) rules = parse_variant(cx["variant"].get<std::string>());
  if (!rules) throw InputError(source + ": unknown variant " + cx.value("variant", nlohmann::json()).dump());
  return *rules;
}

std::string source_of(const nlohmann::json& cx, const std::string& claim) {
  return fmt::format("counterexample of {} on {}", claim, cx.at("instance").get<std::string>());
}

Event event_of(const nlohmann::json& e, const Model& model, const std::string& where) {
  if (!e.is_object() || !e.contains("kind") || !e["kind"].is_string())
    throw InputError(where + ": expected an event {\"kind\": ..., \"robot\": ...}");
  Event event;
  const std::string kind = e["kind"].get<std::string>();
  if (kind == "choose") event.kind = EventKind::choose;
  else if (kind == "arrive") event.kind = EventKind::arrive;
  else if (kind == "crash") event.kind = EventKind::crash;
  else if (kind == "erase") event.kind = EventKind::erase;
  else throw InputError(fmt::format("{}: \"kind\" must be choose, arrive, crash or erase, got \"{}\"", where, kind));
  if (e.contains("robot")) event.robot = static_cast<RobotId>(natural(e["robot"], where + ": \"robot\"", model.robots() - 1));
  if (e.contains("port") && !e["port"].is_null())
    event.port = static_cast<Port>(natural(e["port"], where + ": \"port\"", kMaxDegree - 1));
  if (e.contains("vertex"))
    event.vertex = static_cast<Vertex>(natural(e["vertex"], where + ": \"vertex\"", model.graph().vertex_count() - 1));
  if (event.kind == EventKind::erase && (!e.contains("vertex") || event.port == kNoPort))
    throw InputError(where + ": an erase event names the \"vertex\" and the \"port\" of the mark it clears");
  return event;
}

// Returns where a counterexample breaks, for titles: "t = 12", "after 22
// events", "a lasso looping from step 5".
std::string where_it_breaks(const Model& model, const checker::Counterexample& cx) {
  if (cx.loop_start)
    return fmt::format("a lasso looping from {} {}", model.rules().async ? "event" : "step", *cx.loop_start);
  if (model.rules().async) return fmt::format("after {} events", cx.events.size());
  return fmt::format("t = {}", cx.time);
}

}  // namespace

Graph counterexample_graph(const nlohmann::json& cx, const std::string& source) {
  if (!cx.contains("graph")) return generators::single_instance(cx.at("instance").get<std::string>());
  const nlohmann::json& g = cx["graph"];
  const std::string where = source + ": \"graph\"";
  if (!g.is_object() || !g.contains("vertices") || !g.contains("edges") || !g["edges"].is_array())
    throw InputError(where + ": expected {\"vertices\": N, \"edges\": [[u, v], ...], \"root\": R}");
  std::vector<Edge> edges;
  for (const nlohmann::json& e : g["edges"]) {
    if (!e.is_array() || e.size() != 2) throw InputError(fmt::format("{}: edge {} is not a [u, v] pair", where, e.dump()));
    edges.push_back({static_cast<Vertex>(natural(e[0], where)), static_cast<Vertex>(natural(e[1], where))});
  }
  const std::size_t root = g.contains("root") ? natural(g["root"], where) : 0;
  return Graph::from_edges(natural(g["vertices"], where), std::move(edges), static_cast<Vertex>(root), where);
}

std::string edges_text(const Graph& g) {
  std::string out;
  for (const Edge& e : g.edges()) out += fmt::format("{}{}-{}", out.empty() ? "" : ", ", e.u, e.v);
  return fmt::format("{} vertices, root {}, edges {}", g.vertex_count(), g.root(), out);
}

checker::Counterexample parse_counterexample(const nlohmann::json& cx, const Model& model, const std::string& source) {
  checker::Counterexample out;
  out.time = static_cast<std::uint32_t>(natural(cx.at("time"), source + ": \"time\"", UINT32_MAX));
  if (cx.contains("explanation") && cx["explanation"].is_string()) out.explanation = cx["explanation"].get<std::string>();
  const nlohmann::json& moves = list(cx, "joint_moves", source);
  for (std::size_t t = 0; t < moves.size(); ++t) {
    const std::string where = fmt::format("{}: joint move {}", source, t);
    if (!moves[t].is_array() || moves[t].size() != model.robots())
      throw InputError(fmt::format("{} is not a list of {} ports", where, model.robots()));
    std::vector<Port>& move = out.joint_moves.emplace_back();
    for (const nlohmann::json& p : moves[t]) {
      if (p.is_null())
        move.push_back(kNoPort);
      else if (p.is_string() && p.get<std::string>() == "crash")
        move.push_back(kCrashed);
      else if (p.is_string() && p.get<std::string>() == "travel")  // durations:D: still on its way
        move.push_back(kTravelling);
      else
        move.push_back(static_cast<Port>(natural(p, where + ": a port", kMaxDegree - 1)));
    }
  }
  if (cx.contains("erasures")) {
    const nlohmann::json& erasures = list(cx, "erasures", source);
    if (erasures.size() != moves.size())
      throw InputError(fmt::format("{}: \"erasures\" lists {} entries for {} joint moves", source, erasures.size(),
                                   moves.size()));
    for (const nlohmann::json& slot : erasures)
      out.erasures.push_back(slot.is_null() ? kNoSlot
                                            : static_cast<std::uint32_t>(natural(slot, source + ": an erased slot",
                                                                                 model.graph().slot_count() - 1)));
  }
  if (cx.contains("events")) {
    const nlohmann::json& events = list(cx, "events", source);
    for (std::size_t i = 0; i < events.size(); ++i)
      out.events.push_back(event_of(events[i], model, fmt::format("{}: event {}", source, i)));
  }
  if (cx.contains("loop_start")) {
    const std::size_t lines = model.rules().async ? out.events.size() : out.joint_moves.size();
    if (lines == 0) throw InputError(source + ": a lasso (\"loop_start\") with no moves or events");
    out.loop_start = natural(cx["loop_start"], source + ": \"loop_start\"", lines - 1);
  }
  return out;
}

CounterexampleTrace counterexample_trace(Model model, const checker::Counterexample& cx, const std::string& instance,
                                         std::string source) {
  std::ostringstream text;
  try {
    write_counterexample_trace(text, model, cx, "mrdfs verify: counterexample to " + instance);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  std::istringstream in(text.str());
  Trace trace = read_trace(in, source);
  return CounterexampleTrace{std::move(model), std::move(source), text.str(), std::move(trace)};
}

CounterexampleTrace counterexample_trace(const nlohmann::json& cx, const std::string& claim) {
  const std::string source = source_of(cx, claim);
  Model model(counterexample_graph(cx, source), natural(cx.at("robots"), source + ": \"robots\"", kMaxRobots),
              counterexample_rules(cx, source));
  const checker::Counterexample parsed = parse_counterexample(cx, model, source);
  return counterexample_trace(std::move(model), parsed, cx.at("instance").get<std::string>(), source);
}

Replay replay_counterexample(const CounterexampleTrace& t, const StepObserver& observe,
                             const EventObserver& observe_event) {
  return replay_trace(t.model, t.trace, t.source, observe, observe_event);
}

std::string execution_text(const Trace& trace) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
  std::size_t event = 0;
  auto loop_here = [&](std::size_t steps) {
    if (trace.loop && trace.loop->steps == steps && trace.loop->events == event) add("loop:");
  };
  auto events_until = [&](std::size_t steps) {
    for (; event < trace.events.size() && trace.events[event].steps_before <= steps; ++event) {
      loop_here(steps);
      const Event& e = trace.events[event].event;
      switch (e.kind) {
        case EventKind::choose:
          add(e.port == kNoPort ? fmt::format("r{} terminates", e.robot) : fmt::format("r{} takes {}", e.robot, e.port));
          break;
        case EventKind::arrive: add(fmt::format("r{} arrives", e.robot)); break;
        case EventKind::crash: add(fmt::format("r{} crashes", e.robot)); break;
        case EventKind::erase: add(fmt::format("erase port {} at {}", e.port, e.vertex)); break;
      }
    }
  };
  for (std::size_t s = 0; s < trace.steps.size(); ++s) {
    events_until(s);
    loop_here(s);
    std::string ports;
    for (Port p : trace.steps[s].moves) ports += (ports.empty() ? "" : ",") + (p == kNoPort ? std::string("-") : std::to_string(p));
    add(fmt::format("{}:({})", trace.steps[s].time, ports));
  }
  events_until(trace.steps.size());
  return out;
}

std::string counterexample_dot(const nlohmann::json& cx, const std::string& claim) {
  const CounterexampleTrace t = counterexample_trace(cx, claim);
  const Replay replay = replay_counterexample(t);
  const checker::Counterexample parsed = parse_counterexample(cx, t.model, t.source);
  std::ostringstream out;
  write_world_dot(out, t.model, replay.last.data(),
                  fmt::format("{} fails on {}, k = {}, {}, {}", claim, cx.at("instance").get<std::string>(),
                              t.model.robots(), t.model.rules().variant_name(), where_it_breaks(t.model, parsed)));
  return out.str();
}

}  // namespace mrdfs::findings
