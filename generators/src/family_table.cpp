// The family table of the instance language and the parser that reads a spec
// against it (see family_table.hpp). To add a family: add a builder to
// families.hpp and a row here; the parser, the help and the streams follow.
#include "family_table.hpp"

#include <limits>
#include <string>

#include "instance_streams.hpp"
#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/limits.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

constexpr std::uint64_t kAnySeed = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kMaxVertices = kMaxInstanceVertices;
constexpr std::uint64_t kMaxTreeEdges = kMaxInstanceVertices - 1;

ParameterInfo required(std::string_view name, std::string_view meaning, std::uint64_t min,
                       std::uint64_t max) {
  return ParameterInfo{name, meaning, min, max, std::nullopt, false};
}

ParameterInfo defaulted(std::string_view name, std::string_view meaning, std::uint64_t min,
                        std::uint64_t max, std::uint64_t value) {
  return ParameterInfo{name, meaning, min, max, Range{value, value}, false};
}

ParameterInfo seed() {
  return ParameterInfo{"seed", "seed of std::mt19937_64", 0, kAnySeed, Range{1, 1}, true};
}

std::size_t at(Values values, std::size_t i) { return static_cast<std::size_t>(values[i]); }

// Returns the vertices of the full N-ary tree of radius r, or kMaxVertices+1 if more.
std::uint64_t nary_vertices(std::uint64_t children, std::uint64_t radius) {
  std::uint64_t total = 1, level = 1;
  for (std::uint64_t d = 1; d <= radius; ++d) {
    level *= children;
    total += level;
    if (total > kMaxVertices) return kMaxVertices + 1;
  }
  return total;
}

std::string too_many_vertices(std::uint64_t vertices) {
  return "the instance has " +
         (vertices > kMaxVertices ? "more than " + std::to_string(kMaxVertices)
                                  : std::to_string(vertices)) +
         " vertices (expected at most " + std::to_string(kMaxVertices) + ")";
}

std::string fine() { return {}; }

std::vector<FamilyInfo> make_table() {
  std::vector<FamilyInfo> table;
  table.push_back(FamilyInfo{
      "trees", "every rooted unlabelled tree with e edges, once up to isomorphism (OEIS A000081)",
      "edges", {required("e", "edges", 0, kMaxDegree)}, {},
      {"trees:e=1..8", "trees:e=5,index=17"}, open_trees});
  table.push_back(FamilyInfo{
      "graphs",
      "every rooted connected graph on n vertices, once up to isomorphism fixing the root "
      "(OEIS A126100), from nauty's geng",
      "vertices",
      {required("n", "vertices", 1, 10),
       ParameterInfo{"edges", "keep those with this many edges", 0, 45, Range{0, 45}, false}},
      {{"bipartite", "keep the bipartite graphs"},
       {"nonbipartite", "keep the graphs that are not bipartite"},
       {"nontree", "keep the graphs that are not trees"}},
      {"graphs:n=2..6,nonbipartite", "graphs:n=5,edges=7", "graphs:n=4..5,nontree"},
      open_graphs});
  table.push_back(FamilyInfo{
      "path", "the path with n edges, rooted at one end", "edges",
      {required("n", "edges", 0, kMaxTreeEdges)}, {}, {"path:n=5"}, open_family,
      nullptr, [](Values v) { return v[0]; },
      [](Values v) { return path(at(v, 0)); }});
  table.push_back(FamilyInfo{
      "star", "the star with n leaves, rooted at the centre", "edges",
      {required("n", "leaves", 0, kMaxDegree)}, {}, {"star:n=4"}, open_family,
      nullptr, [](Values v) { return v[0]; },
      [](Values v) { return star(at(v, 0)); }});
  table.push_back(FamilyInfo{
      "spider", "legs paths of length edges each, joined at the root", "edges",
      {required("legs", "paths at the root", 1, kMaxDegree),
       required("length", "edges per path", 1, kMaxTreeEdges)},
      {}, {"spider:legs=3,length=4"}, open_family,
      [](Values v) {
        const std::uint64_t vertices = v[0] * v[1] + 1;
        return vertices > kMaxVertices ? too_many_vertices(vertices) : fine();
      },
      [](Values v) { return v[0] * v[1]; },
      [](Values v) { return spider(at(v, 0), at(v, 1)); }});
  table.push_back(FamilyInfo{
      "caterpillar",
      "a path of spine edges from the root with legs leaves on each of its vertices", "edges",
      {required("spine", "edges of the spine", 0, kMaxTreeEdges),
       required("legs", "leaves per spine vertex", 0, kMaxDegree - 2)},
      {}, {"caterpillar:spine=4,legs=2"}, open_family,
      [](Values v) {
        const std::uint64_t vertices = (v[0] + 1) * (v[1] + 1);
        return vertices > kMaxVertices ? too_many_vertices(vertices) : fine();
      },
      [](Values v) { return v[0] + (v[0] + 1) * v[1]; },
      [](Values v) { return caterpillar(at(v, 0), at(v, 1)); }});
  table.push_back(FamilyInfo{
      "nary", "the full N-ary tree of radius r (the paper's \"N-ary trees\")", "edges",
      {required("N", "children of every inner vertex", 1, kMaxDegree - 1),
       required("r", "radius", 0, kMaxTreeEdges)},
      {}, {"nary:N=2,r=3"}, open_family,
      [](Values v) {
        const std::uint64_t vertices = nary_vertices(v[0], v[1]);
        return vertices > kMaxVertices ? too_many_vertices(vertices) : fine();
      },
      [](Values v) { return nary_vertices(v[0], v[1]) - 1; },
      [](Values v) { return full_nary_tree(at(v, 0), at(v, 1)); }});
  table.push_back(FamilyInfo{
      "cycle", "the cycle on n vertices, rooted at 0", "vertices",
      {required("n", "vertices", 3, kMaxVertices)}, {}, {"cycle:n=6"}, open_family,
      nullptr, [](Values v) { return v[0]; },
      [](Values v) { return cycle(at(v, 0)); }});
  table.push_back(FamilyInfo{
      "complete", "the complete graph on n vertices, rooted at 0", "vertices",
      {required("n", "vertices", 1, kMaxDegree + 1)}, {}, {"complete:n=4"}, open_family,
      nullptr, [](Values v) { return v[0]; },
      [](Values v) { return complete_graph(at(v, 0)); }});
  table.push_back(FamilyInfo{
      "grid", "the w x h grid graph, rooted at a corner", "vertices",
      {required("w", "vertices per row", 1, kMaxVertices),
       required("h", "rows", 1, kMaxVertices)},
      {}, {"grid:w=3,h=2"}, open_family,
      [](Values v) { return v[0] * v[1] > kMaxVertices ? too_many_vertices(v[0] * v[1]) : fine(); },
      [](Values v) { return v[0] * v[1]; },
      [](Values v) { return grid(at(v, 0), at(v, 1)); }});
  table.push_back(FamilyInfo{
      "long",
      "random long tree (the paper's Section V): few branches from the root, radius close to "
      "e / branches",
      "edges",
      {required("e", "edges", 1, kMaxTreeEdges),
       defaulted("branches", "branches at the root", 1, kMaxDegree, 3), seed()},
      {}, {"long:e=40,seed=1..100", "long:e=60,branches=2,seed=7"}, open_family,
      [](Values v) {
        return v[1] > v[0] ? "branches=" + std::to_string(v[1]) + " is more than e=" +
                                 std::to_string(v[0]) + " (expected branches <= e)"
                           : fine();
      },
      [](Values v) { return v[0]; },
      [](Values v) { return long_tree(at(v, 0), at(v, 1), v[2]); }});
  table.push_back(FamilyInfo{
      "wide",
      "random wide tree (the paper's Section V): radius exactly min(radius, e), many branches",
      "edges",
      {required("e", "edges", 1, kMaxTreeEdges),
       defaulted("radius", "radius", 1, kMaxTreeEdges, 3), seed()},
      {}, {"wide:e=40,seed=1..100", "wide:e=100,radius=2,seed=3"}, open_family,
      [](Values v) {
        const std::size_t capacity = wide_tree_capacity(at(v, 1));
        return v[0] > capacity ? "e=" + std::to_string(v[0]) + " edges do not fit radius " +
                                     std::to_string(v[1]) + " within degree " + std::to_string(kMaxDegree) + " (expected e <= " +
                                     std::to_string(capacity) + ")"
                               : fine();
      },
      [](Values v) { return v[0]; },
      [](Values v) { return wide_tree(at(v, 0), at(v, 1), v[2]); }});
  table.push_back(FamilyInfo{
      "random-tree", "uniformly random labelled tree with e edges (Prüfer sequence), rooted at 0",
      "edges", {required("e", "edges", 0, kMaxTreeEdges), seed()}, {},
      {"random-tree:e=30,seed=1..20"}, open_family, nullptr,
      [](Values v) { return v[0]; },
      [](Values v) { return random_labelled_tree(at(v, 0), v[1]); }});
  table.push_back(FamilyInfo{
      "random-graph",
      "random connected graph: a random labelled tree on n vertices plus uniform extra edges, "
      "rooted at 0",
      "vertices",
      {required("n", "vertices", 1, kMaxDegree + 1),
       required("edges", "edges in all", 0, (kMaxDegree + 1) * kMaxDegree / 2), seed()},
      {}, {"random-graph:n=8,edges=12,seed=1..10"}, open_family,
      [](Values v) {
        const std::uint64_t least = v[0] - 1, most = v[0] * (v[0] - 1) / 2;
        return v[1] < least || v[1] > most
                   ? "edges=" + std::to_string(v[1]) + " is impossible for a connected graph on " +
                         std::to_string(v[0]) + " vertices (expected edges in " +
                         std::to_string(least) + ".." + std::to_string(most) + ")"
                   : fine();
      },
      [](Values v) { return v[0]; },
      [](Values v) { return random_connected_graph(at(v, 0), at(v, 1), v[2]); }});
  table.push_back(FamilyInfo{
      "file",
      "the graph in a file: DOT (.dot, .gv), graph6 (.g6) or an edge list (anything else); "
      "the rest of the spec is the path",
      "edges if a tree, else vertices", {}, {}, {"file:graph.dot", "file:cycle.edges"}, open_file});
  return table;
}

std::string value_syntax(const ParameterInfo& p) {
  const std::string name(p.name);
  return name + "=N or " + name + "=A..B";
}

std::string item_list(const FamilyInfo& family) {
  std::string list;
  for (const ParameterInfo& p : family.parameters) list += std::string(p.name) + "=..., ";
  for (const FlagInfo& f : family.flags) list += std::string(f.name) + ", ";
  return list + "index=I";
}

}  // namespace

const std::vector<FamilyInfo>& family_table() {
  static const std::vector<FamilyInfo> table = make_table();
  return table;
}

ParsedSpec parse_spec(std::string_view text) {
  const SpecSyntax syntax = split_spec(text);
  ParsedSpec spec;
  spec.text = syntax.text;
  for (const FamilyInfo& family : family_table())
    if (family.name == syntax.family) spec.family = &family;
  if (spec.family == nullptr) {
    std::string names;
    for (const FamilyInfo& family : family_table())
      names += (names.empty() ? "" : ", ") + std::string(family.name);
    spec_error(spec.text, "unknown family '" + syntax.family + "'", "one of " + names);
  }
  const FamilyInfo& family = *spec.family;
  if (family.name == "file") {
    spec.path = syntax.rest;
    if (spec.path.empty()) spec_error(spec.text, "the file path is missing", "file:PATH");
    return spec;
  }

  std::vector<std::optional<Range>> given(family.parameters.size());
  spec.flags.assign(family.flags.size(), false);
  for (const SpecItem& item : syntax.items) {
    if (item.key == "index") {
      if (spec.index) spec_error(spec.text, "index is given twice", "index=I at most once");
      if (!item.value) spec_error(spec.text, "'index' needs a value", "index=I, I from 0");
      spec.index = parse_number(spec.text, *item.value, "index=I, I a position from 0");
      continue;
    }
    bool known = false;
    for (std::size_t i = 0; i < family.parameters.size(); ++i) {
      const ParameterInfo& p = family.parameters[i];
      if (item.key != p.name) continue;
      known = true;
      if (given[i]) spec_error(spec.text, item.key + " is given twice", "each parameter at most once");
      if (!item.value) spec_error(spec.text, "'" + item.key + "' needs a value", value_syntax(p));
      const Range range = parse_range(spec.text, *item.value, value_syntax(p));
      for (std::uint64_t end : {range.first, range.last})
        if (end < p.min || end > p.max)
          spec_error(spec.text, item.key + "=" + std::to_string(end) + " is out of range",
                     item.key + " in " + std::to_string(p.min) + ".." + std::to_string(p.max));
      given[i] = range;
    }
    for (std::size_t i = 0; i < family.flags.size(); ++i) {
      if (item.key != family.flags[i].name) continue;
      known = true;
      if (item.value)
        spec_error(spec.text, "'" + item.key + "' is a flag and takes no value", item.key);
      spec.flags[i] = true;
    }
    if (!known)
      spec_error(spec.text, "'" + item.key + "' is not a parameter of " + std::string(family.name),
                 item_list(family));
  }
  for (std::size_t i = 0; i < family.parameters.size(); ++i) {
    const ParameterInfo& p = family.parameters[i];
    if (!given[i] && !p.default_range)
      spec_error(spec.text, std::string(p.name) + " is missing", value_syntax(p));
    spec.values.push_back(given[i] ? *given[i] : *p.default_range);
  }
  return spec;
}

}  // namespace mrdfs::generators
