// Fuzzes the DOT reader (generators/src/dot.cpp, Boost's read_graphviz): it
// returns a graph or throws InputError, and a graph it returns reads back the
// same after write_dot.
#include "fuzz.hpp"
#include "mrdfs/generators/graph_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  return fuzz::round_trip(fuzz::text(data, size), generators::read_dot, generators::write_dot,
                          [](const Graph& a, const Graph& b) { return a == b; });
}
