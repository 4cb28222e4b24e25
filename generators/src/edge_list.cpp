// The plain edge list: one edge `u v` per line, in port order; `#` starts a
// comment; blank lines are ignored; the first line that is not blank may be
// `root R` (root 0 otherwise). The vertices are 0..m, m the largest number used.
#include <algorithm>
#include <charconv>
#include <istream>
#include <iterator>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/generators/limits.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

constexpr const char* kExpectedLine = "expected 'u v' (two vertex numbers) or, first, 'root R'";

// Returns the vertex number in `word`, or throws naming the line.
Vertex parse_vertex(const std::string& word, const std::string& where) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size())
    throw InputError(where + ": '" + word + "' is not a vertex number (" + kExpectedLine + ")");
  if (value >= kMaxInstanceVertices)
    throw InputError(where + ": vertex " + word + " is too large (expected a number below " +
                     std::to_string(kMaxInstanceVertices) + ")");
  return static_cast<Vertex>(value);
}

}  // namespace

Graph read_edge_list(std::istream& in, const std::string& source) {
  std::vector<Edge> edges;
  std::set<std::pair<Vertex, Vertex>> seen;
  std::optional<Vertex> root;
  std::size_t vertex_count = 1;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string where = source + ":" + std::to_string(number);
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<std::string> word{std::istream_iterator<std::string>(words),
                                  std::istream_iterator<std::string>()};
    if (word.empty()) continue;
    if (word[0] == "root") {
      if (word.size() != 2) throw InputError(where + ": expected 'root R' (one vertex number)");
      if (root || !edges.empty())
        throw InputError(where + ": 'root R' may only be the first line (a root was " +
                         (root ? "already given" : "not given before the edges") + ")");
      root = parse_vertex(word[1], where);
      continue;
    }
    if (word.size() != 2)
      throw InputError(where + ": " + std::to_string(word.size()) + " words (" + kExpectedLine + ")");
    const Edge e{parse_vertex(word[0], where), parse_vertex(word[1], where)};
    // Graph::from_edges rejects these too, but only a reader knows the line.
    if (e.u == e.v)
      throw InputError(where + ": self-loop " + word[0] + " " + word[1] +
                       " (expected an edge between two different vertices)");
    if (!seen.insert(std::minmax(e.u, e.v)).second)
      throw InputError(where + ": repeated edge " + word[0] + " " + word[1] +
                       " (expected each edge once: the model needs a simple graph)");
    vertex_count = std::max<std::size_t>({vertex_count, e.u + 1u, e.v + 1u});
    edges.push_back(e);
  }
  if (in.bad()) throw InputError(source + ": read error");
  // A connected graph on n vertices has at least n - 1 edges: saying so now
  // spares building a graph of a million vertices to find it out.
  if (vertex_count > edges.size() + 1)
    throw InputError(source + ": the graph is disconnected: the vertices are 0.." + std::to_string(vertex_count - 1) +
                     " (the largest number used), which needs at least " + std::to_string(vertex_count - 1) +
                     " edges, and the file has " + std::to_string(edges.size()));
  return Graph::from_edges(vertex_count, std::move(edges), root.value_or(0), source);
}

void write_edge_list(std::ostream& out, const Graph& g) {
  out << "root " << g.root() << '\n';
  for (const Edge& e : g.edges()) out << e.u << ' ' << e.v << '\n';
}

}  // namespace mrdfs::generators
