// DOT drawings of worlds (see draw.hpp).
#include "mrdfs/checker/draw.hpp"

#include <fmt/format.h>

#include <ostream>

namespace mrdfs {

void write_world_dot(std::ostream& out, const Model& model, const std::uint8_t* w,
                     const std::string& title) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  out << "graph mrdfs {\n";
  out << fmt::format(
      "  label=\"{}\\nedge ends: departures from that vertex, F = finished there; r* = terminated\";\n"
      "  labelloc=t;\n  node [shape=circle, fontname=Helvetica];\n",
      title);
  out << "  edge [fontname=Helvetica, fontsize=10];\n";
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    std::string robots;
    for (std::size_t i = 0; i < model.robots(); ++i) {
      if (L.vertex(w, i) != v) continue;
      if (!robots.empty()) robots += ",";
      robots += "r" + std::to_string(i);
      if (L.status(w, i) == RobotStatus::terminated) robots += "*";
    }
    std::string attributes = fmt::format("label=\"{}{}\"", v, robots.empty() ? "" : "\\n" + robots);
    if (v == g.root()) attributes += ", shape=doublecircle";
    if (!robots.empty()) attributes += ", style=filled, fillcolor=\"#ffd27f\"";
    out << fmt::format("  {} [{}];\n", v, attributes);
  }
  for (EdgeId id = 0; id < g.edge_count(); ++id) {
    const Edge& e = g.edge(id);
    auto end_label = [&](Vertex v) {
      std::size_t slot = g.first_slot(v) + g.port_of(id, v);
      std::string s = std::to_string(L.departures(w, slot));
      if (L.flags(w, slot) & kFinished) s += " F";
      return s;
    };
    std::size_t su = g.first_slot(e.u) + g.port_of(id, e.u), sv = g.first_slot(e.v) + g.port_of(id, e.v);
    bool used = L.departures(w, su) + L.departures(w, sv) > 0 || (L.flags(w, su) | L.flags(w, sv)) != 0;
    out << fmt::format("  {} -- {} [taillabel=\"{}\", headlabel=\"{}\"{}];\n", e.u, e.v, end_label(e.u),
                       end_label(e.v), used ? "" : ", style=dotted");
  }
  out << "}\n";
}

}  // namespace mrdfs
