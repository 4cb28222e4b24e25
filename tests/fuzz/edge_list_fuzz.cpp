// Fuzzes the edge-list reader (generators/src/edge_list.cpp): it returns a
// graph or throws InputError, and a graph it returns reads back the same
// after write_edge_list.
#include <sstream>

#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  std::istringstream in(fuzz::text(data, size));
  Graph g = Graph::from_edges(1, {});
  try {
    g = generators::read_edge_list(in, "fuzz.edges");
  } catch (const InputError&) {
    return 0;
  }
  std::ostringstream out;
  generators::write_edge_list(out, g);
  std::istringstream again(out.str());
  fuzz::require(fuzz::same_graph(generators::read_edge_list(again, "written.edges"), g),
                "write_edge_list does not read back");
  return 0;
}
