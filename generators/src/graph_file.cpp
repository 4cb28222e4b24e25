// Opening a graph file and choosing its reader by the file name's ending.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

Graph read_graph_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the graph file (" + std::strerror(errno) + ")");
  if (path.ends_with(".dot") || path.ends_with(".gv")) return read_dot(in, path);
  if (path.ends_with(".g6")) return read_graph6(in, path);
  return read_edge_list(in, path);
}

}  // namespace mrdfs::generators
