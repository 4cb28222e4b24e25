// Reading and writing JSON Lines traces (see trace.hpp and
// docs/trace-format.md). Replay is in trace_evaluator.cpp.
#include "mrdfs/certify/trace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

using nlohmann::json;

namespace {

json port_json(Port p) { return p == kNoPort ? json(nullptr) : p == kTravelling ? json("travel") : json(p); }

json choices_json(const StepChoices& choices) {
  json out = json::array();
  for (const VertexChoices& vc : choices) {
    json ports = json::array();
    for (Port p : vc.ports) ports.push_back(port_json(p));
    out.push_back({{"vertex", vc.vertex}, {"order", vc.order}, {"ports", ports}});
  }
  return out;
}

}  // namespace

int trace_version_for(const Rules& rules) {
  return rules.async || rules.crash > 0 || rules.erase_finished > 0 || rules.durations > 0 ? 2 : 1;
}

void write_trace_header(std::ostream& out, const TraceHeader& h) {
  json edges = json::array();
  for (const Edge& e : h.graph.edges()) edges.push_back({e.u, e.v});
  json header = {
      {"format", "mrdfs-trace"},
      {"version", trace_version_for(h.rules)},
      {"graph", {{"vertices", h.graph.vertex_count()}, {"edges", edges}, {"root", h.graph.root()}}},
      {"robots", h.robots},
      {"rules",
       {{"algorithm", static_cast<int>(h.rules.algorithm)}, {"variant", h.rules.variant_name()}}},
  };
  if (!h.policy.empty()) header["policy"] = h.policy;
  out << header.dump() << '\n';
}

void write_trace_step(std::ostream& out, const TraceStep& step) {
  json moves = json::array();
  for (Port p : step.moves) moves.push_back(port_json(p));
  json line = {{"t", step.time}, {"moves", moves}};
  if (!step.durations.empty()) {
    json durations = json::array();
    for (std::uint8_t d : step.durations) durations.push_back(d == 0 ? json(nullptr) : json(d));
    line["durations"] = durations;
  }
  if (step.choices) line["choices"] = choices_json(*step.choices);
  out << line.dump() << '\n';
}

void write_trace_end(std::ostream& out, std::uint32_t exploration_time,
                     const std::vector<std::uint32_t>& finish_times) {
  out << json{{"end", {{"exploration_time", exploration_time}, {"finish_times", finish_times}}}}.dump()
      << '\n';
}

void write_trace_event(std::ostream& out, const Event& e) {
  json line = {{"kind", event_kind_name(e.kind)}};
  switch (e.kind) {
    case EventKind::choose:
      line["robot"] = e.robot;
      line["port"] = port_json(e.port);
      break;
    case EventKind::arrive:
    case EventKind::crash: line["robot"] = e.robot; break;
    case EventKind::erase:
      line["vertex"] = e.vertex;
      line["port"] = e.port;
      break;
  }
  out << line.dump() << '\n';
}

Event erasure_of_slot(const Graph& g, std::uint32_t slot) {
  MRDFS_INVARIANT(slot < g.slot_count(), "an erased slot is a port slot");
  Vertex v = 0;
  while (g.first_slot(v + 1) <= slot) ++v;
  return Event{EventKind::erase, 0, static_cast<Port>(slot - g.first_slot(v)), v};
}

void write_trace_loop(std::ostream& out) { out << json{{"loop", true}}.dump() << '\n'; }

void write_trace_work_end(std::ostream& out, const std::vector<std::uint64_t>& work) {
  out << json{{"end", {{"work", work}}}}.dump() << '\n';
}

namespace {

// Reading with messages that name the file and line. Every field is checked
// for its type and range before it is used: a value that does not fit (a
// robot id past k, a vertex past 2^32) is an error, never truncated.
struct Reader {
  const std::string& source;
  std::size_t line = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", source, line, what));
  }
  // A short rendering of a JSON value for messages (never the whole of a long line).
  static std::string shown(const json& j) {
    std::string text = j.is_array()    ? fmt::format("a list of {}", j.size())
                       : j.is_object() ? std::string("an object")
                                       : j.dump();
    return text.size() > 40 ? text.substr(0, 37) + "..." : text;
  }
  const json& field(const json& j, const char* key, const char* expected) const {
    if (!j.is_object()) fail(fmt::format("expected an object with \"{}\" ({}), got {}", key, expected, shown(j)));
    auto it = j.find(key);
    if (it == j.end()) fail(fmt::format("missing \"{}\" (expected {})", key, expected));
    return *it;
  }
  const json& list(const json& j, const char* what) const {
    if (!j.is_array()) fail(fmt::format("{} must be a list, got {}", what, shown(j)));
    return j;
  }
  std::string text(const json& j, const char* key, const char* fallback) const {
    auto it = j.find(key);
    if (it == j.end()) return fallback;
    if (!it->is_string()) fail(fmt::format("\"{}\" must be a string, got {}", key, shown(*it)));
    return it->get<std::string>();
  }
  std::uint64_t natural(const json& j, const char* what, std::uint64_t most = UINT64_MAX) const {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
      fail(fmt::format("{} must be a non-negative integer, got {}", what, shown(j)));
    const std::uint64_t value = j.get<std::uint64_t>();
    if (value > most) fail(fmt::format("{} must be at most {}, got {}", what, most, value));
    return value;
  }
  Port port(const json& j, const char* what) const {
    if (j.is_null()) return kNoPort;
    return static_cast<Port>(natural(j, what, kMaxDegree - 1));
  }
};

// durations:D: a traversal begun at step t with duration d has "travel" on
// the d - 1 step lines after t and ends on line t + d (a null duration: it
// does not end within the trace); a robot is on its way only during a
// traversal it began; a crash line ends it without an arrival.
void check_durations(const Trace& trace, const std::string& source) {
  const std::size_t k = trace.header.robots;
  std::vector<std::size_t> begun(k, 0);       // the step index where the current traversal began
  std::vector<std::uint8_t> duration(k, 0);   // its recorded duration (0: null)
  std::vector<bool> travelling(k, false);
  std::size_t next_event = 0;
  for (std::size_t s = 0; s < trace.steps.size(); ++s) {
    for (; next_event < trace.events.size() && trace.events[next_event].steps_before <= s; ++next_event)
      if (trace.events[next_event].event.kind == EventKind::crash) travelling[trace.events[next_event].event.robot] = false;
    const TraceStep& step = trace.steps[s];
    auto fail = [&](const std::string& what) {
      throw InputError(fmt::format("{}:{}: {}", source, step.line, what));
    };
    for (std::size_t i = 0; i < k; ++i) {
      const Port p = step.moves[i];
      if (travelling[i]) {
        const std::size_t elapsed = s - begun[i];
        if (p == kTravelling) {
          if (duration[i] != 0 && elapsed >= duration[i])
            fail(fmt::format("robot {} is still on its way at t = {}, but the traversal it began at t = {} takes {} "
                             "time unit{}",
                             i, step.time, trace.steps[begun[i]].time, duration[i], duration[i] == 1 ? "" : "s"));
        } else {
          if (duration[i] == 0)
            fail(fmt::format("robot {}'s traversal begun at t = {} ends at t = {}, but its duration is null (null is "
                             "for a traversal that does not end within the trace)",
                             i, trace.steps[begun[i]].time, step.time));
          if (elapsed != duration[i])
            fail(fmt::format("robot {}'s traversal begun at t = {} takes {} time unit{}, but it ends at t = {}", i,
                             trace.steps[begun[i]].time, duration[i], duration[i] == 1 ? "" : "s", step.time));
          travelling[i] = false;
        }
      } else if (p == kTravelling) {
        fail(fmt::format("robot {} is on its way at t = {} (\"travel\"), but it began no traversal before", i,
                         step.time));
      }
      const bool begins = p != kTravelling && p != kNoPort;
      if (!begins && p != kTravelling && step.durations[i] != 0)
        fail(fmt::format("robot {} begins no traversal at t = {}, but \"durations\" gives it {}", i, step.time,
                         step.durations[i]));
      if (begins) {
        travelling[i] = true;
        begun[i] = s;
        duration[i] = step.durations[i];
      } else if (p == kTravelling && step.durations[i] != 0) {
        fail(fmt::format("robot {} is on its way at t = {}; \"durations\" is null for it there (the duration is "
                         "recorded where the traversal begins)",
                         i, step.time));
      }
    }
  }
}

// The header line: the format and version, the graph with its ports and root,
// k, the rules (declared, or `undeclared`), the policy.
void read_header(const Reader& r, const json& j, const Rules& undeclared, Trace& trace) {
  const std::string& source = r.source;
  if (r.text(j, "format", "") != "mrdfs-trace")
    r.fail("the first line must be the header, with \"format\": \"mrdfs-trace\"");
  std::uint64_t version = r.natural(r.field(j, "version", "a version number"), "\"version\"");
  if (version != 1 && version != 2)
    r.fail(fmt::format("trace version {} is not supported (this mrdfs reads versions 1 and 2)", version));
  trace.version = static_cast<int>(version);
  const json& g = r.field(j, "graph", "{\"vertices\": N, \"edges\": [[u, v], ...], \"root\": R}");
  const std::uint64_t n = r.natural(r.field(g, "vertices", "the number of vertices"), "\"vertices\"");
  std::vector<Edge> edges;
  const json& list = r.list(r.field(g, "edges", "a list of [u, v] pairs"), "\"edges\"");
  // A connected graph on n vertices has at least n - 1 edges; saying so
  // now spares building a graph of a billion vertices to find it out.
  if (n > list.size() + 1)
    r.fail(fmt::format("the graph is disconnected: {} vertices need at least {} edges, \"edges\" lists {}", n,
                       n - 1, list.size()));
  for (const json& e : list) {
    if (!e.is_array() || e.size() != 2)
      r.fail(fmt::format("edge {} is not a [u, v] pair, got {}", edges.size() + 1, Reader::shown(e)));
    const std::uint64_t u = r.natural(e[0], "an edge endpoint"), v = r.natural(e[1], "an edge endpoint");
    if (u >= n || v >= n)
      r.fail(fmt::format("edge [{}, {}]: endpoint is not a vertex (expected 0..{})", u, v, n - 1));
    edges.push_back({static_cast<Vertex>(u), static_cast<Vertex>(v)});
  }
  const std::uint64_t root = g.contains("root") ? r.natural(g["root"], "\"root\"") : 0;
  if (n > 0 && root >= n) r.fail(fmt::format("root {} is not a vertex (expected 0..{})", root, n - 1));
  trace.header.graph = Graph::from_edges(n, edges, static_cast<Vertex>(root), fmt::format("{}:{}", source, r.line));
  trace.header.rules = undeclared;
  if (undeclared.algorithm == Algorithm::tree && !trace.header.graph.is_tree())
    r.fail("Algorithm 2 (asked for) is for trees only, and this graph is not a tree");
  trace.header.robots = r.natural(r.field(j, "robots", "the number of robots k"), "\"robots\"");
  if (trace.header.robots < 1 || trace.header.robots > kMaxRobots)
    r.fail(fmt::format("\"robots\" must be between 1 and {}", kMaxRobots));
  if (j.contains("rules")) {
    const json& rules = j["rules"];
    if (!rules.is_object()) r.fail("\"rules\" must be an object {\"algorithm\": 1 or 2, \"variant\": NAME}");
    std::uint64_t algorithm = rules.contains("algorithm") ? r.natural(rules["algorithm"], "\"algorithm\"") : 1;
    if (algorithm != 1 && algorithm != 2) r.fail("\"algorithm\" must be 1 or 2");
    std::string variant = r.text(rules, "variant", "canonical");
    std::string why;
    auto parsed = parse_variant(variant, static_cast<Algorithm>(algorithm), &why);
    if (!parsed) r.fail(fmt::format("unknown rule variant \"{}\"{}", variant, why.empty() ? "" : " (" + why + ")"));
    trace.header.rules = *parsed;
    trace.header.rules_declared = true;
    if (parsed->algorithm == Algorithm::tree && !trace.header.graph.is_tree())
      r.fail("\"algorithm\": 2 is for trees only, and this graph is not a tree");
  }
  trace.header.policy = r.text(j, "policy", "");
  if (trace.version == 1 && trace.header.rules.async)
    r.fail(fmt::format("under {} a run is a sequence of events, which needs \"version\": 2",
                       trace.header.rules.variant_name()));
}

// The end line: the exploration time and finishing times under a clock, each
// robot's work without one.
TraceEnd read_end(const Reader& r, const json& j, const Trace& trace) {
  const std::size_t k = trace.header.robots;
  const Rules& rules = trace.header.rules;
  if (trace.loop)
    r.fail(fmt::format("a lasso never ends: the loop marker of line {} and an end line exclude each other",
                       trace.loop->line));
  const json& e = j["end"];
  TraceEnd end;
  end.line = r.line;
  if (rules.timed()) {
    end.exploration_time = static_cast<std::uint32_t>(r.natural(
        r.field(e, "exploration_time", "the exploration time t_c"), "\"exploration_time\"", UINT32_MAX));
    const json& finish = r.list(r.field(e, "finish_times", "one finishing time per robot"), "\"finish_times\"");
    if (finish.size() != k)
      r.fail(fmt::format("\"finish_times\" must list exactly {} entries, one per robot", k));
    for (const json& f : finish)
      end.finish_times.push_back(static_cast<std::uint32_t>(r.natural(f, "a finishing time", UINT32_MAX)));
  } else {
    // No clock: the end line gives each robot's work instead.
    const std::string expected = "one number of edge traversals per robot (" + rules.variant_name() +
                                 " has no clock)";
    const json& work = r.list(r.field(e, "work", expected.c_str()), "\"work\"");
    if (work.size() != k) r.fail(fmt::format("\"work\" must list exactly {} entries, one per robot", k));
    for (const json& w : work) end.work.push_back(r.natural(w, "a robot's work"));
  }
  return end;
}

// The loop marker of a lasso (version 2, readings without a clock).
TraceLoop read_loop_marker(const Reader& r, const json& j, const Trace& trace) {
  const Rules& rules = trace.header.rules;
  if (trace.version < 2) r.fail("a loop marker needs \"version\": 2");
  if (j.size() != 1) r.fail("the loop marker is {\"loop\": true} and nothing else");
  if (!j["loop"].is_boolean() || !j["loop"].get<bool>())
    r.fail(fmt::format("the loop marker is {{\"loop\": true}}, got \"loop\": {}", Reader::shown(j["loop"])));
  if (trace.loop) r.fail(fmt::format("a second loop marker (the first is on line {})", trace.loop->line));
  if (rules.timed())
    r.fail(fmt::format("a lasso needs a reading without a clock (async or erase-finished): under {} time "
                       "grows with every step, so no run returns to a world it was in",
                       rules.variant_name()));
  return TraceLoop{trace.steps.size(), trace.events.size(), r.line};
}

// An event line (version 2): under async any event, under the synchronous
// readings a crash or an erasure between two steps. Exact: a field its kind
// does not take is refused.
TraceEvent read_event(const Reader& r, const json& j, const Trace& trace) {
  const std::size_t k = trace.header.robots;
  const Rules& rules = trace.header.rules;
  if (trace.version < 2) r.fail("event lines (\"kind\") need \"version\": 2");
  const std::string kind = r.text(j, "kind", "");
  TraceEvent te;
  te.line = r.line;
  te.steps_before = trace.steps.size();
  Event& e = te.event;
  if (kind == "choose") e.kind = EventKind::choose;
  else if (kind == "arrive") e.kind = EventKind::arrive;
  else if (kind == "crash") e.kind = EventKind::crash;
  else if (kind == "erase") e.kind = EventKind::erase;
  else r.fail(fmt::format("\"kind\" must be choose, arrive, crash or erase, got {}", Reader::shown(j["kind"])));
  // Events are exact: a field the kind does not take is refused, never ignored.
  const std::vector<std::string> fields = e.kind == EventKind::choose  ? std::vector<std::string>{"robot", "port"}
                                          : e.kind == EventKind::erase ? std::vector<std::string>{"vertex", "port"}
                                                                       : std::vector<std::string>{"robot"};
  for (const auto& [key, value] : j.items())
    if (key != "kind" && std::find(fields.begin(), fields.end(), key) == fields.end()) {
      if ((key == "robot" && e.kind == EventKind::erase) || (key == "port" && e.kind != EventKind::choose &&
                                                             e.kind != EventKind::erase))
        continue;  // named by the checks below, with their own words
      std::string takes;
      for (std::size_t f = 0; f < fields.size(); ++f)
        takes += (f == 0 ? "" : f + 1 == fields.size() ? " and " : ", ") + fields[f];
      r.fail(fmt::format("unknown field \"{}\" in a{} {} event (it takes kind, {})", key,
                         kind == "arrive" || kind == "erase" ? "n" : "", kind, takes));
    }
  if (!rules.async && (e.kind == EventKind::choose || e.kind == EventKind::arrive))
    r.fail(fmt::format("{} events are for the async reading; under {} a step is one line with \"t\" and "
                       "\"moves\", and only crash and erase events come between steps",
                       kind, rules.variant_name()));
  if (e.kind == EventKind::erase) {
    if (j.contains("robot")) r.fail("an erase event is the adversary's: it names no robot");
    e.vertex = static_cast<Vertex>(r.natural(r.field(j, "vertex", "the vertex whose finished mark is cleared"),
                                             "\"vertex\"", trace.header.graph.vertex_count() - 1));
    e.port = static_cast<Port>(
        r.natural(r.field(j, "port", "the port whose finished mark is cleared"), "\"port\"", kMaxDegree - 1));
  } else {
    e.robot = static_cast<RobotId>(r.natural(r.field(j, "robot", "the robot that acts"), "\"robot\"", k - 1));
    if (e.kind == EventKind::choose)
      e.port = r.port(r.field(j, "port", "the port taken, or null to terminate"), "\"port\"");
    else if (j.contains("port"))
      r.fail(fmt::format("a{} {} event takes no port", kind == "arrive" ? "n" : "", kind));
  }
  return te;
}

// A step line: t, the joint move, durations under durations:D, and the
// announcements made at t if recorded; t follows the step before it.
TraceStep read_step(const Reader& r, const json& j, const Trace& trace) {
  const std::size_t k = trace.header.robots;
  const Rules& rules = trace.header.rules;
  if (!j.contains("t") && trace.version >= 2)
    r.fail("expected a step line (\"t\"), an event line (\"kind\"), a loop marker ({\"loop\": true}) or "
           "the end line (\"end\")");
  if (rules.async)
    r.fail(fmt::format("under {} every line after the header is an event ({{\"robot\": R, \"kind\": ...}}); "
                       "step lines (\"t\") are for the synchronous readings",
                       rules.variant_name()));
  TraceStep step;
  step.line = r.line;
  step.time = static_cast<std::uint32_t>(r.natural(r.field(j, "t", "the time step"), "\"t\"", UINT32_MAX));
  const json& moves = r.field(j, "moves", "a list with one port (or null) per robot");
  if (!moves.is_array() || moves.size() != k)
    r.fail(fmt::format("\"moves\" must list exactly {} entries, one per robot", k));
  for (const json& m : moves) {
    if (m.is_string() && m.get<std::string>() == "travel") {
      if (rules.durations == 0)
        r.fail(fmt::format("\"travel\" (a robot still on its way) needs the reading durations:D, not {}",
                           rules.variant_name()));
      step.moves.push_back(kTravelling);
      continue;
    }
    step.moves.push_back(r.port(m, "a move"));
  }
  if (j.contains("durations")) {
    if (rules.durations == 0)
      r.fail(fmt::format("\"durations\" need the reading durations:D, not {}", rules.variant_name()));
    const json& list = r.list(j["durations"], "\"durations\"");
    if (list.size() != k)
      r.fail(fmt::format("\"durations\" must list exactly {} entries, one per robot", k));
    for (const json& d : list) {
      const std::uint64_t n = d.is_null() ? 0 : r.natural(d, "a duration in \"durations\" (1 to D, or null)", rules.durations);
      if (!d.is_null() && n == 0) r.fail("a duration in \"durations\" is at least 1 (null: none, or unknown)");
      step.durations.push_back(static_cast<std::uint8_t>(n));
    }
  } else if (rules.durations != 0) {
    r.fail(fmt::format("under {} a step line records \"durations\": per robot the duration (1 to {}) of the "
                       "traversal it begins at t, or null",
                       rules.variant_name(), rules.longest_traversal()));
  }
  if (j.contains("choices")) {
    StepChoices choices;
    for (const json& c : r.list(j["choices"], "\"choices\"")) {
      VertexChoices vc;
      vc.vertex = static_cast<Vertex>(
          r.natural(r.field(c, "vertex", "a vertex"), "\"vertex\"", trace.header.graph.vertex_count() - 1));
      for (const json& o : r.list(r.field(c, "order", "the announcement order"), "\"order\""))
        vc.order.push_back(static_cast<RobotId>(r.natural(o, "a robot in \"order\"", k - 1)));
      for (const json& p : r.list(r.field(c, "ports", "the ports taken, in announcement order"), "\"ports\""))
        vc.ports.push_back(r.port(p, "a port in \"ports\""));
      if (vc.order.size() != vc.ports.size())
        r.fail(fmt::format("at vertex {}: \"order\" and \"ports\" differ in length", vc.vertex));
      choices.push_back(std::move(vc));
    }
    step.choices = std::move(choices);
  }
  if (!trace.steps.empty() && step.time != trace.steps.back().time + 1)
    r.fail(fmt::format("step t = {} follows t = {} (expected t = {})", step.time,
                       trace.steps.back().time, trace.steps.back().time + 1));
  if (trace.steps.empty() && step.time != 0) r.fail("the first step must be t = 0");
  return step;
}

}  // namespace

// Reads the trace line by line: the header first, then each line by what it
// is (the end, the loop marker, an event, a step); then the checks of the
// whole (a lasso's loop is not empty, durations add up).
Trace read_trace(std::istream& in, const std::string& source, const Rules& undeclared) {
  Reader r{source};
  Trace trace;
  std::string text;
  bool have_header = false;
  while (std::getline(in, text)) {
    ++r.line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for a number past any double
      r.fail(fmt::format("not valid JSON ({})", e.what()));
    }
    if (!j.is_object()) r.fail("expected a JSON object on each line");
    if (trace.end) r.fail("a line follows the \"end\" line");
    if (!have_header) {
      read_header(r, j, undeclared, trace);
      have_header = true;
    } else if (j.contains("end")) {
      trace.end = read_end(r, j, trace);
    } else if (j.contains("loop")) {
      trace.loop = read_loop_marker(r, j, trace);
    } else if (j.contains("kind")) {
      trace.events.push_back(read_event(r, j, trace));
    } else {
      trace.steps.push_back(read_step(r, j, trace));
    }
  }
  if (in.bad()) throw InputError(source + ": cannot be read to the end");
  if (!have_header) throw InputError(source + ": empty trace (expected a header line)");
  if (trace.loop && trace.loop->steps == trace.steps.size() && trace.loop->events == trace.events.size())
    throw InputError(fmt::format("{}:{}: the loop after the marker is empty (a lasso's loop has at least one line)",
                                 source, trace.loop->line));
  if (trace.header.rules.durations != 0) check_durations(trace, source);
  return trace;
}

}  // namespace mrdfs
