// Replaying a report's counterexample (see counterexample.hpp). The replay is
// the checker's replay_trace, so a page shows exactly what `mrdfs replay`
// would verify.
#include "mrdfs/findings/counterexample.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mrdfs/checker/draw.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::findings {

namespace {

// Returns a non-negative integer of a JSON value, or throws InputError naming `what`.
std::size_t natural(const nlohmann::json& j, const std::string& what) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<long long>() >= 0))
    throw InputError(fmt::format("{}: expected a non-negative integer, got {}", what, j.dump()));
  return j.get<std::size_t>();
}

Rules counterexample_rules(const nlohmann::json& cx, const std::string& source) {
  std::optional<Rules> rules = parse_variant(cx.at("variant").get<std::string>());
  if (!rules) throw InputError(source + ": unknown variant " + cx.at("variant").dump());
  return *rules;
}

Model counterexample_model(const nlohmann::json& cx, const std::string& source) {
  return Model(counterexample_graph(cx, source), natural(cx.at("robots"), source + ": \"robots\""),
               counterexample_rules(cx, source));
}

std::string source_of(const nlohmann::json& cx, const std::string& claim) {
  return fmt::format("counterexample of {} on {}", claim, cx.at("instance").get<std::string>());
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

ReplayedCounterexample replay_counterexample(const nlohmann::json& cx, const std::string& claim) {
  const std::string source = source_of(cx, claim);
  ReplayedCounterexample out{counterexample_model(cx, source), {}, {}, {}};
  Trace trace;
  const nlohmann::json& moves = cx.at("joint_moves");
  for (std::size_t t = 0; t < moves.size(); ++t) {
    TraceStep step;
    step.time = static_cast<std::uint32_t>(t);
    if (!moves[t].is_array() || moves[t].size() != out.model.robots())
      throw InputError(fmt::format("{}: joint move {} is not a list of {} ports", source, t, out.model.robots()));
    for (const nlohmann::json& p : moves[t]) {
      // The marks of the readings beyond the synchronous model (report-format.md).
      if (p == "travel" || p == "crash") {
        step.moves.push_back(p == "travel" ? kTravelling : kCrashed);
        continue;
      }
      const std::size_t port = p.is_null() ? kNoPort : natural(p, source + ": a port");
      if (!p.is_null() && port >= kMaxDegree)
        throw InputError(fmt::format("{}: joint move {}: port {} is not below {}", source, t, port, kMaxDegree));
      step.moves.push_back(static_cast<Port>(port));
    }
    trace.steps.push_back(std::move(step));
  }
  out.replay = replay_trace(out.model, trace, source, [&](const StepRecord& record, const std::uint8_t* world) {
    out.records.push_back(record);
    out.worlds.emplace_back(world, world + out.model.layout().bytes);
  });
  return out;
}

std::string counterexample_dot(const nlohmann::json& cx, const std::string& claim) {
  ReplayedCounterexample r = replay_counterexample(cx, claim);
  const World last = r.worlds.empty() ? r.model.genesis() : r.worlds.back();
  std::ostringstream out;
  write_world_dot(out, r.model, last.data(),
                  fmt::format("{} fails on {}, k = {}, {}, t = {}", claim, cx.at("instance").get<std::string>(),
                              cx.at("robots").get<std::size_t>(), cx.at("variant").get<std::string>(),
                              cx.at("time").get<std::uint32_t>()));
  return out.str();
}

}  // namespace mrdfs::findings
