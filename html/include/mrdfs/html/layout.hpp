// Where an instance is drawn, computed when the page is written. A tree is
// laid out by Graphviz's `dot` (through libgvc, in process) with the root at
// the top and every edge running from the endpoint nearer the root, as the
// paper draws trees; a planar graph with cycles is drawn crossing-free with
// straight edges (Boost.Graph: Boyer-Myrvold's planarity test and Chrobak and
// Payne's straight-line drawing), the root at the top; any other graph by
// Graphviz's `neato` (straight edges).
#pragma once

#include <string>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::html {

// A point in the page's SVG coordinates (y grows downwards).
struct Point {
  double x = 0, y = 0;
};

struct EdgeDrawing {
  Vertex tail = 0, head = 0;  // the path runs from tail to head
  std::string path;           // an SVG path ("M x,y C ...")
};

struct GraphLayout {
  std::string engine;                 // "dot", "chrobak-payne" or "neato"
  double width = 0, height = 0;       // the SVG's view box, margins included
  double vertex_radius = 0;
  std::vector<Point> vertices;        // by vertex
  std::vector<EdgeDrawing> edges;     // by edge id
};

// Returns the layout of `graph`. Throws InputError if Graphviz cannot lay
// it out (no `dot` layout plugin installed).
GraphLayout layout_graph(const Graph& graph);

// Returns the DOT text a Graphviz layout is computed from (for tests and docs).
std::string layout_dot(const Graph& graph);

}  // namespace mrdfs::html
