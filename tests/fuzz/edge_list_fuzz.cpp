// Fuzzes the edge-list reader (generators/src/edge_list.cpp): it returns a
// graph or throws InputError, and a graph it returns reads back the same
// after write_edge_list.
#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  return fuzz::round_trip(fuzz::text(data, size), generators::read_edge_list, generators::write_edge_list,
                          [](const Graph& a, const Graph& b) { return a == b; });
}
