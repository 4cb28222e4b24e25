// The Graphviz layout of an instance (see layout.hpp). libgvc lays out the
// DOT text and renders it as JSON ("json0": positions, no drawing
// operations); the page's SVG is drawn from the positions, so that robots can
// be moved along the edges' paths.
#include "mrdfs/html/layout.hpp"

#include <fmt/format.h>
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::html {

namespace {

// Points per inch of Graphviz's coordinates, and the page's margin around them.
constexpr double kMargin = 24;
constexpr double kVertexInches = 0.42;

// Returns the points of a Graphviz "pos" attribute ("x,y x,y ...", with
// optional "e,x,y" / "s,x,y" arrow ends, which are skipped).
std::vector<Point> parse_points(const std::string& text) {
  std::vector<Point> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    if (token.rfind("e,", 0) == 0 || token.rfind("s,", 0) == 0) continue;
    const std::size_t comma = token.find(',');
    MRDFS_INVARIANT(comma != std::string::npos, "Graphviz wrote a position without a comma");
    out.push_back(Point{std::strtod(token.c_str(), nullptr), std::strtod(token.c_str() + comma + 1, nullptr)});
  }
  return out;
}

// Returns the one Graphviz context of the process, and the lock that every
// use of it holds: Graphviz is not thread-safe, and its text layout plugin
// (2.42) keeps a cache across contexts that reads freed memory once a
// context has been freed, so the context lives as long as the process.
std::pair<GVC_t*, std::unique_lock<std::mutex>> graphviz() {
  static std::mutex mutex;
  std::unique_lock<std::mutex> lock(mutex);
  static GVC_t* const context = gvContext();
  return {context, std::move(lock)};
}

}  // namespace

std::string layout_dot(const Graph& graph) {
  std::string dot = fmt::format(
      "graph instance {{\n  graph [nodesep=0.6, ranksep=0.7];\n"
      "  node [shape=circle, fixedsize=true, width={0}, height={0}, label=\"\"];\n",
      kVertexInches);
  for (Vertex v = 0; v < graph.vertex_count(); ++v) dot += fmt::format("  {};\n", v);
  for (EdgeId id = 0; id < graph.edge_count(); ++id) {
    Edge e = graph.edge(id);
    const bool level = graph.depth(e.u) == graph.depth(e.v);
    if (graph.depth(e.v) < graph.depth(e.u)) std::swap(e.u, e.v);
    dot += fmt::format("  {} -- {}{};\n", e.u, e.v, level ? " [constraint=false]" : "");
  }
  return dot + "}\n";
}

GraphLayout layout_graph(const Graph& graph) {
  const std::string dot = layout_dot(graph);
  auto [gvc, lock] = graphviz();
  std::unique_ptr<Agraph_t, int (*)(Agraph_t*)> g(agmemread(dot.c_str()), agclose);
  MRDFS_INVARIANT(g != nullptr, "Graphviz could not read the DOT text it was given");
  // A tree reads best in ranks from the root (dot); a graph with cycles as a
  // spring model with straight edges (neato), where dot would bend the edges
  // between vertices of one rank around the others.
  const char* engine = graph.is_tree() ? "dot" : "neato";
  if (gvLayout(gvc, g.get(), engine) != 0)
    throw InputError(fmt::format("Graphviz: cannot lay out the instance with `{}` (is the graphviz package installed?)",
                                 engine));
  char* data = nullptr;
  unsigned int length = 0;
  const int rendered = gvRenderData(gvc, g.get(), "json0", &data, &length);
  gvFreeLayout(gvc, g.get());
  if (rendered != 0 || data == nullptr)
    throw InputError("Graphviz: cannot render the layout as json0 (is the graphviz package installed?)");
  const nlohmann::json j = nlohmann::json::parse(std::string(data, length));
  gvFreeRenderData(data);

  // "bb" is "llx,lly,urx,ury": the lower left and upper right corners.
  std::string corners = j.at("bb").get<std::string>();
  const std::size_t second = corners.find(',', corners.find(',') + 1);
  MRDFS_INVARIANT(second != std::string::npos, "Graphviz wrote a bounding box without two corners");
  corners[second] = ' ';
  const std::vector<Point> box = parse_points(corners);
  MRDFS_INVARIANT(box.size() == 2, "Graphviz wrote a bounding box without two corners");
  GraphLayout layout;
  layout.width = box[1].x - box[0].x + 2 * kMargin;
  layout.height = box[1].y - box[0].y + 2 * kMargin;
  layout.vertex_radius = kVertexInches * 72 / 2;
  // Graphviz's y grows upwards, the page's downwards.
  auto page_point = [&](Point p) { return Point{p.x - box[0].x + kMargin, box[1].y - p.y + kMargin}; };
  layout.vertices.resize(graph.vertex_count());
  for (const nlohmann::json& node : j.at("objects")) {
    const Vertex v = static_cast<Vertex>(std::stoul(node.at("name").get<std::string>()));
    const std::vector<Point> at = parse_points(node.at("pos").get<std::string>());
    MRDFS_INVARIANT(v < graph.vertex_count() && at.size() == 1, "Graphviz wrote an unknown vertex");
    layout.vertices[v] = page_point(at[0]);
  }
  // Edges come back grouped by node, not in the order written; the graph is
  // simple, so an edge is known by its two endpoints.
  std::map<std::pair<Vertex, Vertex>, EdgeId> by_ends;
  for (EdgeId id = 0; id < graph.edge_count(); ++id) {
    const Edge& e = graph.edge(id);
    by_ends[{std::min(e.u, e.v), std::max(e.u, e.v)}] = id;
  }
  layout.edges.resize(graph.edge_count());
  const nlohmann::json edges = j.value("edges", nlohmann::json::array());
  MRDFS_INVARIANT(edges.size() == graph.edge_count(), "Graphviz dropped an edge");
  for (const nlohmann::json& e : edges) {
    // "tail" and "head" are the _gvid of the nodes, which are written in vertex order.
    const Vertex tail = e.at("tail").get<Vertex>(), head = e.at("head").get<Vertex>();
    auto found = by_ends.find({std::min(tail, head), std::max(tail, head)});
    MRDFS_INVARIANT(found != by_ends.end(), "Graphviz returned an edge the graph does not have");
    EdgeDrawing& d = layout.edges[found->second];
    d.tail = tail;
    d.head = head;
    const std::vector<Point> spline = parse_points(e.at("pos").get<std::string>());
    MRDFS_INVARIANT(spline.size() >= 4 && spline.size() % 3 == 1, "Graphviz wrote an edge that is not a B-spline");
    // Graphviz's spline runs between the circles' boundaries; the path runs
    // from centre to centre, so that a robot travels the whole way.
    const Point from = layout.vertices[d.tail], to = layout.vertices[d.head], start = page_point(spline[0]);
    d.path = fmt::format("M{:.1f},{:.1f} L{:.1f},{:.1f}", from.x, from.y, start.x, start.y);
    for (std::size_t i = 1; i < spline.size(); i += 3) {
      Point a = page_point(spline[i]), b = page_point(spline[i + 1]), c = page_point(spline[i + 2]);
      d.path += fmt::format(" C{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}", a.x, a.y, b.x, b.y, c.x, c.y);
    }
    d.path += fmt::format(" L{:.1f},{:.1f}", to.x, to.y);
  }
  return layout;
}

}  // namespace mrdfs::html
