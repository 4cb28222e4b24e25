// graph6, the format of nauty's geng (Brendan McKay, "Description of graph6,
// sparse6 and digraph6 encodings", users.cecs.anu.edu.au/~bdm/data/formats.txt).
//
// A line is N(n) followed by R(x): N(n) is one byte n+63 for n <= 62, else 126
// and three bytes (n <= 258047), else 126, 126 and six bytes, each byte holding
// 6 bits plus 63, most significant first. R(x) is the upper triangle of the
// adjacency matrix column by column, x(0,1), x(0,2), x(1,2), x(0,3), ...,
// packed 6 bits a byte, most significant first, padded with zeros.
#include <algorithm>
#include <istream>
#include <ostream>
#include <string>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/generators/limits.hpp"
#include "mrdfs/generators/port_conventions.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

constexpr int kOffset = 63;

std::string encode_vertex_count(std::size_t n) {
  std::string text;
  auto put_bits = [&text](std::size_t value, int bytes) {
    for (int i = bytes - 1; i >= 0; --i)
      text.push_back(static_cast<char>(((value >> (6 * i)) & 0x3F) + kOffset));
  };
  if (n <= 62) {
    put_bits(n, 1);
  } else if (n <= 258047) {
    text.push_back('~');
    put_bits(n, 3);
  } else {
    text.append("~~");
    put_bits(n, 6);
  }
  return text;
}

}  // namespace

void write_graph6(std::ostream& out, const Graph& g) {
  const std::size_t n = g.vertex_count();
  std::vector<bool> upper(n * (n - 1) / 2, false);
  for (const Edge& e : g.edges()) {
    const std::size_t i = std::min(e.u, e.v), j = std::max(e.u, e.v);
    upper[j * (j - 1) / 2 + i] = true;  // column j starts after 0+1+...+(j-1) bits
  }
  std::string text = encode_vertex_count(n);
  for (std::size_t start = 0; start < upper.size(); start += 6) {
    int byte = 0;
    for (std::size_t b = 0; b < 6; ++b)
      byte = (byte << 1) | ((start + b < upper.size() && upper[start + b]) ? 1 : 0);
    text.push_back(static_cast<char>(byte + kOffset));
  }
  out << text << '\n';
}

Graph6 decode_graph6(std::string_view text, const std::string& source) {
  if (text.starts_with(">>graph6<<")) text.remove_prefix(10);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  for (char c : text)
    if (c < kOffset || c > 126)
      throw InputError(source + ": not graph6: byte '" + std::string(1, c) +
                       "' is outside '?'..'~' (expected printable graph6 text)");
  std::size_t position = 0;
  auto take = [&](int bytes) {
    if (text.size() < position + static_cast<std::size_t>(bytes))
      throw InputError(source + ": not graph6: the text ends inside the vertex count");
    std::size_t value = 0;
    for (int i = 0; i < bytes; ++i) value = (value << 6) | static_cast<std::size_t>(text[position++] - kOffset);
    return value;
  };
  if (text.empty()) throw InputError(source + ": not graph6: the line is empty");
  std::size_t n = 0;
  if (text[0] != '~') {
    n = take(1);
  } else if (text.size() > 1 && text[1] != '~') {
    ++position;
    n = take(3);
  } else {
    position += 2;
    n = take(6);
  }
  if (n > kMaxInstanceVertices)
    throw InputError(source + ": graph6 graph has " + std::to_string(n) +
                     " vertices (expected at most " + std::to_string(kMaxInstanceVertices) + ")");
  const std::size_t bits = n * (n > 0 ? n - 1 : 0) / 2;
  const std::size_t expected_bytes = (bits + 5) / 6;
  if (text.size() - position != expected_bytes)
    throw InputError(source + ": not graph6: " + std::to_string(text.size() - position) +
                     " bytes of adjacency for " + std::to_string(n) + " vertices (expected " +
                     std::to_string(expected_bytes) + ")");
  Graph6 graph{n, {}};
  std::size_t bit = 0;
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t i = 0; i < j; ++i, ++bit) {
      const int byte = text[position + bit / 6] - kOffset;
      if ((byte >> (5 - bit % 6)) & 1) graph.edges.push_back(Edge{static_cast<Vertex>(i), static_cast<Vertex>(j)});
    }
  return graph;
}

Graph read_graph6(std::istream& in, const std::string& source) {
  std::string line, extra;
  if (!std::getline(in, line)) throw InputError(source + ":1: expected a graph6 line, the file is empty");
  for (std::size_t number = 2; std::getline(in, extra); ++number)
    if (!extra.empty())
      throw InputError(source + ":" + std::to_string(number) +
                       ": expected one graph6 graph per file, found a second one");
  Graph6 graph = decode_graph6(line, source + ":1");
  return graph_in_label_order(graph.vertex_count, std::move(graph.edges), 0, source);
}

}  // namespace mrdfs::generators
