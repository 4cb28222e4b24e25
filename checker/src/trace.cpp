// Reading, writing and replaying JSON Lines traces (see trace.hpp and
// docs/trace-format.md).
#include "mrdfs/checker/trace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs {

using nlohmann::json;

namespace {

json port_json(Port p) { return p == kNoPort ? json(nullptr) : json(p); }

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

void write_trace_header(std::ostream& out, const TraceHeader& h) {
  json edges = json::array();
  for (const Edge& e : h.graph.edges()) edges.push_back({e.u, e.v});
  json header = {
      {"format", "mrdfs-trace"},
      {"version", kTraceVersion},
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
  if (step.choices) line["choices"] = choices_json(*step.choices);
  out << line.dump() << '\n';
}

void write_trace_end(std::ostream& out, std::uint32_t exploration_time,
                     const std::vector<std::uint32_t>& finish_times) {
  out << json{{"end", {{"exploration_time", exploration_time}, {"finish_times", finish_times}}}}.dump()
      << '\n';
}

namespace {

// Reading with messages that name the file and line.
struct Reader {
  const std::string& source;
  std::size_t line = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", source, line, what));
  }
  const json& field(const json& j, const char* key, const char* expected) const {
    auto it = j.find(key);
    if (it == j.end()) fail(fmt::format("missing \"{}\" (expected {})", key, expected));
    return *it;
  }
  std::uint64_t natural(const json& j, const char* what) const {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
      fail(fmt::format("{} must be a non-negative integer, got {}", what, j.dump()));
    return j.get<std::uint64_t>();
  }
  Port port(const json& j, const char* what) const {
    if (j.is_null()) return kNoPort;
    std::uint64_t p = natural(j, what);
    if (p >= kMaxDegree) fail(fmt::format("{} {} is not a port (at most {})", what, p, kMaxDegree - 1));
    return static_cast<Port>(p);
  }
};

}  // namespace

Trace read_trace(std::istream& in, const std::string& source) {
  Reader r{source};
  Trace trace;
  std::string text;
  bool have_header = false, ended = false;
  while (std::getline(in, text)) {
    ++r.line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      r.fail(fmt::format("not valid JSON ({})", e.what()));
    }
    if (!j.is_object()) r.fail("expected a JSON object on each line");
    if (ended) r.fail("a line follows the \"end\" line");
    if (!have_header) {
      if (j.value("format", "") != "mrdfs-trace")
        r.fail("the first line must be the header, with \"format\": \"mrdfs-trace\"");
      std::uint64_t version = r.natural(r.field(j, "version", "a version number"), "\"version\"");
      if (version != kTraceVersion)
        r.fail(fmt::format("trace version {} is not supported (this mrdfs reads version {})", version,
                           kTraceVersion));
      const json& g = r.field(j, "graph", "{\"vertices\": N, \"edges\": [[u, v], ...], \"root\": R}");
      std::uint64_t n = r.natural(r.field(g, "vertices", "the number of vertices"), "\"vertices\"");
      std::vector<Edge> edges;
      const json& list = r.field(g, "edges", "a list of [u, v] pairs");
      if (!list.is_array()) r.fail("\"edges\" must be a list of [u, v] pairs");
      for (const json& e : list) {
        if (!e.is_array() || e.size() != 2) r.fail(fmt::format("edge {} is not a [u, v] pair", e.dump()));
        edges.push_back({static_cast<Vertex>(r.natural(e[0], "an edge endpoint")),
                         static_cast<Vertex>(r.natural(e[1], "an edge endpoint"))});
      }
      std::uint64_t root = g.contains("root") ? r.natural(g["root"], "\"root\"") : 0;
      try {
        trace.header.graph = Graph::from_edges(n, edges, static_cast<Vertex>(root),
                                               fmt::format("{}:{}", source, r.line));
      } catch (const InputError& e) {
        throw InputError(e.what());
      }
      trace.header.robots = r.natural(r.field(j, "robots", "the number of robots k"), "\"robots\"");
      if (trace.header.robots < 1 || trace.header.robots > kMaxRobots)
        r.fail(fmt::format("\"robots\" must be between 1 and {}", kMaxRobots));
      if (j.contains("rules")) {
        const json& rules = j["rules"];
        std::uint64_t algorithm = rules.contains("algorithm") ? r.natural(rules["algorithm"], "\"algorithm\"") : 1;
        if (algorithm != 1 && algorithm != 2) r.fail("\"algorithm\" must be 1 or 2");
        std::string variant = rules.value("variant", "canonical");
        auto parsed = parse_variant(variant, static_cast<Algorithm>(algorithm));
        if (!parsed) r.fail(fmt::format("unknown rule variant \"{}\"", variant));
        trace.header.rules = *parsed;
      }
      trace.header.policy = j.value("policy", "");
      have_header = true;
      continue;
    }
    if (j.contains("end")) {
      ended = true;
      continue;
    }
    TraceStep step;
    step.time = static_cast<std::uint32_t>(r.natural(r.field(j, "t", "the time step"), "\"t\""));
    const json& moves = r.field(j, "moves", "a list with one port (or null) per robot");
    if (!moves.is_array() || moves.size() != trace.header.robots)
      r.fail(fmt::format("\"moves\" must list exactly {} entries, one per robot", trace.header.robots));
    for (const json& m : moves) step.moves.push_back(r.port(m, "a move"));
    if (j.contains("choices")) {
      StepChoices choices;
      for (const json& c : j["choices"]) {
        VertexChoices vc;
        vc.vertex = static_cast<Vertex>(r.natural(r.field(c, "vertex", "a vertex"), "\"vertex\""));
        for (const json& o : r.field(c, "order", "the announcement order"))
          vc.order.push_back(static_cast<RobotId>(r.natural(o, "a robot in \"order\"")));
        for (const json& p : r.field(c, "ports", "the ports taken, in announcement order"))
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
    trace.steps.push_back(std::move(step));
  }
  if (!have_header) throw InputError(source + ": empty trace (expected a header line)");
  return trace;
}

namespace {

std::string moves_text(std::span<const Port> moves) {
  std::string s = "[";
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (i) s += ", ";
    s += moves[i] == kNoPort ? std::string("null") : std::to_string(moves[i]);
  }
  return s + "]";
}

}  // namespace

Replay replay_trace(const Model& model, const Trace& trace, const std::string& source) {
  const WorldLayout& L = model.layout();
  const std::size_t k = model.robots();
  Replay replay;
  World world = model.genesis();
  SuccessorEnumerator enumerator(model);
  for (const TraceStep& step : trace.steps) {
    const std::string where = fmt::format("{}: step t = {}", source, step.time);
    if (model.is_final(world.data()))
      throw InputError(where + ": every robot has already terminated, but the trace goes on");
    StepRecord record;
    record.from.resize(k);
    record.moved.resize(k);
    record.arrival_port.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      record.from[i] = L.vertex(world.data(), i);
      record.moved[i] = L.phase(world.data()) == Phase::running &&
                                L.status(world.data(), i) == RobotStatus::active
                            ? L.next_port(world.data(), i)
                            : kNoPort;
      record.arrival_port[i] =
          record.moved[i] == kNoPort ? kNoPort : model.graph().target(record.from[i], record.moved[i]).back;
    }
    World next = world;
    if (step.choices) {
      if (auto violation = perform_step(model, next.data(), *step.choices, &record.arrival))
        throw InputError(where + ": " + violation->message);
      record.choices = *step.choices;
    } else {
      if (!enumerator.find(world.data(), step.moves, next.data()))
        throw InputError(where + ": the joint move " + moves_text(step.moves) +
                         " is not one the model allows here");
      // Arrival classification does not depend on the announcement order.
      World scratch = world;
      std::vector<Port> arrival(k);
      record.arrival.resize(k);
      move_and_arrive(model, scratch.data(), arrival.data(), record.arrival.data());
    }
    record.time = L.time(next.data());
    if (record.time != step.time)
      throw InputError(fmt::format("{}: the model is at t = {} here", where, record.time));
    std::vector<Port> made(k);
    for (std::size_t i = 0; i < k; ++i)
      made[i] = L.status(next.data(), i) == RobotStatus::active ? L.next_port(next.data(), i) : kNoPort;
    if (made != step.moves)
      throw InputError(where + ": the announcements give the joint move " + moves_text(made) +
                       ", but the trace records " + moves_text(step.moves));
    world = std::move(next);
    replay.worlds.push_back(world);
    replay.records.push_back(std::move(record));
  }
  replay.complete = model.is_final(world.data());
  return replay;
}

}  // namespace mrdfs
