// The layout of an instance (see layout.hpp). Trees: libgvc lays out the
// DOT text with `dot` and renders it as JSON ("json0": positions, no drawing
// operations). Planar graphs with cycles: Boost.Graph's Boyer-Myrvold test
// gives a planar embedding, which is made biconnected and then maximal
// planar (a triangulation), and Chrobak and Payne's algorithm ("A linear-time
// algorithm for drawing a planar graph on a grid", 1995) draws it straight
// line on a (2n-4) x (n-2) grid from a canonical ordering; the added edges
// are dropped, so the instance's own edges never cross. The grid's narrow
// angles are then spread by a spring model that never lets an edge cross
// another (relax, below), which also lifts the root to the top. The rest:
// Graphviz's `neato`.
// The page's SVG is drawn from the positions, so that robots can be moved
// along the edges' paths.
#include "mrdfs/html/layout.hpp"

#include <fmt/format.h>
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <nlohmann/json.hpp>
#include <sstream>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boyer_myrvold_planar_test.hpp>
// GCC 12 at -O2 warns, inside Boost 1.74's header, that an iterator it sets
// before every use "may be used uninitialized" (a false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/chrobak_payne_drawing.hpp>
#pragma GCC diagnostic pop
#include <boost/graph/make_biconnected_planar.hpp>
#include <boost/graph/make_maximal_planar.hpp>
#include <boost/graph/planar_canonical_ordering.hpp>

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

namespace {

using PlanarGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                          boost::property<boost::vertex_index_t, int>,
                                          boost::property<boost::edge_index_t, int>>;
using Embedding = std::vector<std::vector<boost::graph_traits<PlanarGraph>::edge_descriptor>>;
using VertexIndex = boost::property_map<PlanarGraph, boost::vertex_index_t>::type;
using EmbeddingMap = boost::iterator_property_map<Embedding::iterator, VertexIndex>;

// Numbers the edges 0, 1, ... (the planarity functions index them).
void index_edges(PlanarGraph& g) {
  int next = 0;
  for (auto [e, end] = boost::edges(g); e != end; ++e) boost::put(boost::edge_index, g, *e, next++);
}

// Returns a planar embedding of g, or nullopt if g is not planar.
std::optional<Embedding> planar_embedding(PlanarGraph& g) {
  index_edges(g);
  Embedding embedding(boost::num_vertices(g));
  if (!boost::boyer_myrvold_planarity_test(boost::boyer_myrvold_params::graph = g,
                                           boost::boyer_myrvold_params::embedding =
                                               EmbeddingMap(embedding.begin(), boost::get(boost::vertex_index, g))))
    return std::nullopt;
  return embedding;
}

// Returns the vertices' points of a crossing-free straight-line drawing of
// `graph`, in grid units (x grows right, y down, the root at the top), or
// nullopt if it is not planar. Requires at least 3 vertices.
std::optional<std::vector<Point>> planar_points(const Graph& graph) {
  // The root is vertex 0 here: the canonical ordering starts from vertex 0,
  // which Chrobak-Payne puts at a corner of the base line, drawn at the top.
  const Vertex root = graph.root();
  auto renamed = [root](Vertex v) { return v == root ? 0 : v == 0 ? root : v; };
  PlanarGraph g(graph.vertex_count());
  for (const Edge& e : graph.edges()) boost::add_edge(renamed(e.u), renamed(e.v), g);
  std::optional<Embedding> embedding = planar_embedding(g);
  if (!embedding) return std::nullopt;
  // Chrobak-Payne draws a triangulation: add edges until every face is a
  // triangle, re-embedding after each stage, as Boost's example does.
  const VertexIndex index = boost::get(boost::vertex_index, g);
  boost::make_biconnected_planar(g, EmbeddingMap(embedding->begin(), index));
  embedding = planar_embedding(g);
  MRDFS_INVARIANT(embedding.has_value(), "a planar graph made biconnected is planar");
  boost::make_maximal_planar(g, EmbeddingMap(embedding->begin(), index));
  embedding = planar_embedding(g);
  MRDFS_INVARIANT(embedding.has_value(), "a planar graph made maximal planar is planar");
  std::vector<boost::graph_traits<PlanarGraph>::vertex_descriptor> ordering;
  boost::planar_canonical_ordering(g, EmbeddingMap(embedding->begin(), index), std::back_inserter(ordering));
  struct GridPoint {
    std::size_t x, y;
  };
  std::vector<GridPoint> grid(graph.vertex_count());
  boost::chrobak_payne_straight_line_drawing(
      g, EmbeddingMap(embedding->begin(), index), ordering.begin(), ordering.end(),
      boost::iterator_property_map<std::vector<GridPoint>::iterator, VertexIndex>(grid.begin(), index));
  // Chrobak-Payne's y grows upwards from the base line; the page's grows
  // downwards, so the base line, the root on it, is at the top.
  std::vector<Point> points;
  for (Vertex v = 0; v < graph.vertex_count(); ++v)
    points.push_back(Point{static_cast<double>(grid[renamed(v)].x), static_cast<double>(grid[renamed(v)].y)});
  return points;
}

// Returns true iff the segments ab and cd cross at a point inside both.
bool segments_cross(Point a, Point b, Point c, Point d) {
  auto side = [](Point p, Point q, Point r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Returns true iff an edge at v crosses an edge without a common end.
bool crosses_at(const Graph& g, const std::vector<Point>& at, Vertex v) {
  for (Port p = 0; p < g.degree(v); ++p) {
    const Vertex w = g.target(v, p).neighbour;
    for (const Edge& e : g.edges())
      if (e.u != v && e.v != v && e.u != w && e.v != w && segments_cross(at[v], at[w], at[e.u], at[e.v])) return true;
  }
  return false;
}

// Moves the vertices of a crossing-free straight-line drawing by a spring
// model (Fruchterman and Reingold's forces between vertices and along edges,
// and Bertault's between a vertex and the edges it is not on), accepting a
// move only if it creates no crossing, so that the drawing stays planar
// (Bertault, "A force-directed algorithm that preserves edge crossing
// properties", 2000). It spreads Chrobak-Payne's grid, whose angles at the
// corners are narrow, into edges of about `length`, and pulls the root up.
void relax(const Graph& g, std::vector<Point>& at, double length) {
  constexpr int kRounds = 300;
  const std::size_t n = at.size();
  for (int round = 0; round < kRounds; ++round) {
    const double temperature = length * (0.3 * (1.0 - static_cast<double>(round) / kRounds) + 0.01);
    for (Vertex v = 0; v < n; ++v) {
      double fx = 0, fy = 0;
      auto push = [&](double dx, double dy, double strength) {
        const double d = std::max(std::hypot(dx, dy), 1e-3);
        fx += dx / d * strength;
        fy += dy / d * strength;
      };
      for (Vertex u = 0; u < n; ++u)
        if (u != v) {
          const double dx = at[v].x - at[u].x, dy = at[v].y - at[u].y;
          push(dx, dy, length * length / std::max(std::hypot(dx, dy), 1e-3));
        }
      for (Port p = 0; p < g.degree(v); ++p) {
        const Point w = at[g.target(v, p).neighbour];
        const double dx = w.x - at[v].x, dy = w.y - at[v].y, d = std::hypot(dx, dy);
        push(dx, dy, d * d / length);
      }
      for (const Edge& e : g.edges()) {
        if (e.u == v || e.v == v) continue;
        const Point a = at[e.u], b = at[e.v];
        const double ex = b.x - a.x, ey = b.y - a.y, len2 = std::max(ex * ex + ey * ey, 1e-6);
        const double s = std::clamp(((at[v].x - a.x) * ex + (at[v].y - a.y) * ey) / len2, 0.0, 1.0);
        const double dx = at[v].x - (a.x + s * ex), dy = at[v].y - (a.y + s * ey), d = std::hypot(dx, dy);
        if (d < length) push(dx, dy, (length - d) * (length - d) / d);
      }
      // The root rises above the rest (it is on the outer face: nothing stops it).
      if (v == g.root()) fy -= 2 * length;
      const double norm = std::hypot(fx, fy);
      if (norm < 1e-9) continue;
      const Point old = at[v];
      for (double step = std::min(norm, temperature); step > 0.05; step /= 2) {
        at[v] = Point{old.x + fx / norm * step, old.y + fy / norm * step};
        if (!crosses_at(g, at, v)) break;
        at[v] = old;
      }
    }
  }
}

// The page's layout from a crossing-free drawing in grid units: relaxed and
// moved into the view box; straight edges from the endpoint nearer the root.
GraphLayout straight_layout(const Graph& graph, std::vector<Point> at) {
  constexpr double kLength = 92;  // an edge's length in points, about
  for (Point& p : at) p = Point{p.x * kLength, p.y * kLength};
  relax(graph, at, kLength);
  double left = 1e18, top = 1e18, right = -1e18, bottom = -1e18;
  for (const Point& p : at)
    left = std::min(left, p.x), right = std::max(right, p.x), top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  GraphLayout layout;
  layout.engine = "chrobak-payne";
  layout.vertex_radius = kVertexInches * 72 / 2;
  const double margin = kMargin + layout.vertex_radius;
  for (const Point& p : at) layout.vertices.push_back(Point{margin + p.x - left, margin + p.y - top});
  layout.width = 2 * margin + right - left;
  layout.height = 2 * margin + bottom - top;
  for (EdgeId id = 0; id < graph.edge_count(); ++id) {
    Edge e = graph.edge(id);
    if (graph.depth(e.v) < graph.depth(e.u)) std::swap(e.u, e.v);
    const Point from = layout.vertices[e.u], to = layout.vertices[e.v];
    layout.edges.push_back(EdgeDrawing{e.u, e.v, fmt::format("M{:.1f},{:.1f} L{:.1f},{:.1f}", from.x, from.y, to.x, to.y)});
  }
  return layout;
}

// The Graphviz layout of `graph`: `dot` for trees, `neato` for the rest.
GraphLayout graphviz_layout(const Graph& graph) {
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
  layout.engine = engine;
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

}  // namespace

GraphLayout layout_graph(const Graph& graph) {
  if (!graph.is_tree() && graph.vertex_count() >= 3)
    if (std::optional<std::vector<Point>> points = planar_points(graph)) return straight_layout(graph, *points);
  return graphviz_layout(graph);
}

}  // namespace mrdfs::html
