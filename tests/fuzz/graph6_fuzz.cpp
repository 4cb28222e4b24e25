// Fuzzes the graph6 reader (generators/src/graph6.cpp): decode_graph6 and
// read_graph6 return or throw InputError, and a graph read reads back the
// same after write_graph6 (graph6 keeps neither root nor ports, so the round
// trip compares what it keeps: the vertices and the edge set).
#include <algorithm>
#include <span>
#include <vector>

#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"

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
  return fuzz::round_trip(text, generators::read_graph6, generators::write_graph6, [](const Graph& a, const Graph& b) {
    return a.vertex_count() == b.vertex_count() && edge_set(a.edges()) == edge_set(b.edges());
  });
}
