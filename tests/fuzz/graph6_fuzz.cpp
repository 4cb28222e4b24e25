// Fuzzes the graph6 reader (generators/src/graph6.cpp): decode_graph6 and
// read_graph6 return or throw InputError, and a graph read reads back the
// same after write_graph6 (graph6 keeps neither root nor ports, so the
// round trip compares what it keeps: the vertices and the edge set).
#include <algorithm>
#include <span>
#include <vector>
#include <sstream>

#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

namespace {

std::vector<std::pair<mrdfs::Vertex, mrdfs::Vertex>> edge_set(std::span<const mrdfs::Edge> edges) {
  std::vector<std::pair<mrdfs::Vertex, mrdfs::Vertex>> out;
  for (const mrdfs::Edge& e : edges) out.push_back(std::minmax(e.u, e.v));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  const std::string text = fuzz::text(data, size);
  try {
    generators::Graph6 decoded = generators::decode_graph6(text, "fuzz");
    fuzz::require(decoded.edges.size() <= decoded.vertex_count * decoded.vertex_count, "more edges than pairs");
  } catch (const InputError&) {
  }
  std::istringstream in(text);
  Graph g = Graph::from_edges(1, {});
  try {
    g = generators::read_graph6(in, "fuzz.g6");
  } catch (const InputError&) {
    return 0;
  }
  std::ostringstream out;
  generators::write_graph6(out, g);
  std::istringstream again(out.str());
  Graph back = generators::read_graph6(again, "written.g6");
  fuzz::require(back.vertex_count() == g.vertex_count() &&
                    edge_set(back.edges()) == edge_set(g.edges()),
                "write_graph6 does not read back");
  return 0;
}
