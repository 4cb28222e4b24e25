// Fuzzes the DOT reader (generators/src/dot.cpp, Boost's read_graphviz): it
// returns a graph or throws InputError, and a graph it returns reads back the
// same after write_dot.
#include <sstream>

#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  std::istringstream in(fuzz::text(data, size));
  Graph g = Graph::from_edges(1, {});
  try {
    g = generators::read_dot(in, "fuzz.dot");
  } catch (const InputError&) {
    return 0;
  }
  std::ostringstream out;
  generators::write_dot(out, g);
  std::istringstream again(out.str());
  fuzz::require(fuzz::same_graph(generators::read_dot(again, "written.dot"), g), "write_dot does not read back");
  return 0;
}
