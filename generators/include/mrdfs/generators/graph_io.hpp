// Graph files: Graphviz DOT, a plain edge list, and graph6 (docs/instances.md,
// "Graph files").
//
// Ports are the order of the edges in the file, as everywhere in the model.
// The root is given by a graph attribute `root=R` in DOT and by an optional
// first line `root R` in an edge list; it is 0 otherwise. graph6 carries
// neither root nor port order: written graph6 drops them, read graph6 gets
// root 0 and the graph port convention (neighbours in increasing label).
// Every reader throws InputError with a message naming the file, the line
// where there is one, and what was expected.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// The largest graph file read_graph_file reads: far more than a graph of
// kMaxInstanceVertices vertices takes in any of the formats.
inline constexpr std::size_t kMaxGraphFileBytes = std::size_t{64} << 20;

// Reads the graph in `path`: DOT if the name ends in .dot or .gv, graph6 if it
// ends in .g6, an edge list otherwise. Throws InputError naming path and line,
// or naming the path if it holds more than kMaxGraphFileBytes (/dev/zero).
Graph read_graph_file(const std::string& path);

// Returns the contents of the file at `path`, read up to `limit` bytes: a
// file with more is refused, so that /dev/zero or an endless FIFO ends with
// an error, not with the memory exhausted. Throws InputError naming `what`
// ("--baseline FILE") if the file cannot be read, is a directory, holds more
// than `limit` bytes, or a signal interrupts the reading (SIGINT, SIGTERM,
// caught by the long runs: the read ends rather than wait on).
std::string read_text_file(const std::string& path, std::size_t limit, const std::string& what);

// Reads a DOT `graph` whose node ids are 0..n-1; `source` names it in errors.
Graph read_dot(std::istream& in, const std::string& source);
// Reads an edge list: `u v` per line, `#` comments, optional first line `root R`.
Graph read_edge_list(std::istream& in, const std::string& source);
// Reads a file holding exactly one graph6 line; root 0, graph port convention.
Graph read_graph6(std::istream& in, const std::string& source);

// Writes g as a DOT graph with the graph attribute root=R; edges in port order.
void write_dot(std::ostream& out, const Graph& g);
// Writes g as an edge list: the line `root R`, then one line `u v` per edge.
void write_edge_list(std::ostream& out, const Graph& g);
// Writes g as one graph6 line (root and port order are not represented).
void write_graph6(std::ostream& out, const Graph& g);

// A graph without root or ports: what one graph6 line describes.
struct Graph6 {
  std::size_t vertex_count = 0;
  std::vector<Edge> edges;  // each (smaller, larger), in graph6's column order
};
// Decodes one graph6 line (without the optional ">>graph6<<" header).
// Throws InputError naming `source` if the text is not graph6.
Graph6 decode_graph6(std::string_view text, const std::string& source);

}  // namespace mrdfs::generators
