// Graphviz DOT through Boost.Graph (read_graphviz, write_graphviz).
//
// A DOT file for the model is an undirected `graph` whose node ids are the
// vertex numbers 0..n-1; the root is the graph attribute `root` (`root=2;` or
// `graph [root=2];`), 0 if absent. Boost's parser keeps the edges in file order,
// so the ports are the order of the edge statements (`0 -- 1 -- 2` lists 0--1
// then 1--2). Boost's syntax errors carry no line number; they are passed on
// with the token Boost names.
#include <boost/graph/graphviz.hpp>
#include <istream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/generators/limits.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

using ParsedGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                          boost::property<boost::vertex_name_t, std::string>>;

// Returns the vertex number a DOT id names, or throws saying what was expected.
std::size_t vertex_number(const std::string& id, const std::string& what, const std::string& source) {
  const bool digits = !id.empty() && id.size() <= 7 &&
                      id.find_first_not_of("0123456789") == std::string::npos &&
                      (id.size() == 1 || id[0] != '0');
  const std::size_t value = digits ? std::stoul(id) : 0;
  if (!digits || value >= kMaxInstanceVertices)
    throw InputError(source + ": " + what + " '" + id +
                     "' is not a vertex number (expected 0, 1, 2, ... below " +
                     std::to_string(kMaxInstanceVertices) + ", without leading zeros)");
  return value;
}

// The deepest nesting of braces (subgraphs) read: Boost's parser descends
// recursively, one call per level, and 30,000 levels overflow the stack.
constexpr std::size_t kMaxDotNesting = 256;

// Throws InputError naming the line if braces nest deeper than
// kMaxDotNesting, outside strings ("..." and <...> HTML strings) and
// comments (C and C++ style, and lines starting with '#').
void check_nesting(const std::string& text, const std::string& source) {
  std::size_t depth = 0, line = 1, html = 0;
  bool quoted = false, line_start = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool at_start = line_start;
    line_start = c == '\n' || (line_start && (c == ' ' || c == '\t'));
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '\\' && i + 1 < text.size()) {
        if (text[++i] == '\n') ++line;
      } else if (c == '"') {
        quoted = false;
      }
    } else if (html > 0) {
      if (c == '<') ++html;
      if (c == '>') --html;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '<') {
      html = 1;
    } else if (c == '#' && at_start) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i < text.size() && !(text[i] == '*' && i + 1 < text.size() && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
    } else if (c == '{') {
      if (++depth > kMaxDotNesting)
        throw InputError(source + ":" + std::to_string(line) + ": braces nested more than " +
                         std::to_string(kMaxDotNesting) + " deep (expected a graph, not a tower of subgraphs)");
    } else if (c == '}' && depth > 0) {
      --depth;
    }
  }
}

std::string without_trailing_newline(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace

Graph read_dot(std::istream& in, const std::string& source) {
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  check_nesting(text, source);
  ParsedGraph parsed;
  std::string root_attribute;
  boost::dynamic_properties properties(boost::ignore_other_properties);
  properties.property("node_id", boost::get(boost::vertex_name, parsed));
  properties.property("root", boost::ref_property_map<ParsedGraph*, std::string>(root_attribute));
  try {
    if (!boost::read_graphviz(text, parsed, properties, "node_id"))
      throw InputError(source + ": not valid DOT (expected an undirected `graph { ... }`)");
  } catch (const boost::directed_graph_error&) {
    throw InputError(source + ": a directed `digraph` (expected an undirected `graph` with `--` edges)");
  } catch (const boost::graph_exception& error) {
    throw InputError(source + ": not valid DOT: " + without_trailing_newline(error.what()) +
                     " (expected an undirected `graph { 0 -- 1; ... }`)");
  }

  // Boost numbers its vertices in its own order; map each to the number its id names.
  const std::size_t boost_vertices = boost::num_vertices(parsed);
  std::vector<Vertex> number(boost_vertices);
  std::vector<bool> named;
  for (std::size_t b = 0; b < boost_vertices; ++b) {
    const std::string& id = boost::get(boost::vertex_name, parsed, b);
    const std::size_t v = vertex_number(id, "node id", source);
    if (v >= named.size()) named.resize(v + 1, false);
    named[v] = true;
    number[b] = static_cast<Vertex>(v);
  }
  for (std::size_t v = 0; v < named.size(); ++v)
    if (!named[v])
      throw InputError(source + ": there is no node " + std::to_string(v) +
                       " (expected the node ids to be exactly 0.." + std::to_string(named.size() - 1) + ")");
  std::vector<Edge> edges;
  edges.reserve(boost::num_edges(parsed));
  for (auto [it, end] = boost::edges(parsed); it != end; ++it)
    edges.push_back(Edge{number[boost::source(*it, parsed)], number[boost::target(*it, parsed)]});
  const Vertex root = root_attribute.empty()
                          ? 0
                          : static_cast<Vertex>(vertex_number(root_attribute, "root", source));
  return Graph::from_edges(named.empty() ? 0 : named.size(), std::move(edges), root, source);
}

void write_dot(std::ostream& out, const Graph& g) {
  const Vertex root = g.root();
  boost::default_writer no_attributes;
  boost::write_graphviz(out, g.boost_graph(), no_attributes, no_attributes,
                        [root](std::ostream& os) { os << "root=" << root << ";\n"; });
}

}  // namespace mrdfs::generators
