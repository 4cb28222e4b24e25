// Unit tests of the graph files: DOT and edge-list round trips keep the root
// and every port; graph6 matches nauty's encoding; bad files are rejected with
// a message naming the file, the line where there is one, and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {
namespace {

using ::testing::HasSubstr;

// A spread of graphs: every rooted graph on 4 vertices, trees, grids, random graphs.
std::vector<Graph> sample_graphs() {
  std::vector<Graph> graphs;
  InstanceSource source = InstanceSource::parse({"graphs:n=1..4", "trees:e=5", "grid:w=3,h=3",
                                                 "random-graph:n=9,edges=14,seed=1..3", "nary:N=3,r=2"});
  for (Instance instance; source.next(instance);) graphs.push_back(instance.graph);
  // Ports that follow neither convention: the order of the list is all that counts.
  graphs.push_back(Graph::from_edges(4, {{2, 3}, {1, 0}, {3, 0}, {1, 2}}, 2));
  return graphs;
}

void expect_same_ports(const Graph& a, const Graph& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  ASSERT_EQ(a.root(), b.root());
  for (Vertex v = 0; v < a.vertex_count(); ++v) {
    ASSERT_EQ(a.degree(v), b.degree(v));
    for (Port p = 0; p < a.degree(v); ++p) EXPECT_EQ(a.target(v, p).neighbour, b.target(v, p).neighbour);
  }
}

TEST(GraphFiles, DotRoundTripKeepsRootAndPorts) {
  for (const Graph& g : sample_graphs()) {
    std::stringstream text;
    write_dot(text, g);
    const Graph back = read_dot(text, "round-trip.dot");
    EXPECT_EQ(back, g) << text.str();
    expect_same_ports(back, g);
  }
}

TEST(GraphFiles, EdgeListRoundTripKeepsRootAndPorts) {
  for (const Graph& g : sample_graphs()) {
    std::stringstream text;
    write_edge_list(text, g);
    const Graph back = read_edge_list(text, "round-trip.edges");
    EXPECT_EQ(back, g) << text.str();
    expect_same_ports(back, g);
  }
}

TEST(GraphFiles, WrittenFormsArePinned) {
  const Graph g = Graph::from_edges(3, {{0, 1}, {2, 1}}, 1);
  std::ostringstream edges, dot;
  write_edge_list(edges, g);
  EXPECT_EQ(edges.str(), "root 1\n0 1\n2 1\n");
  write_dot(dot, g);
  EXPECT_EQ(dot.str(), "graph G {\nroot=1;\n0;\n1;\n2;\n0--1 ;\n2--1 ;\n}\n");
}

TEST(GraphFiles, DotTakesPortsFromChainsAndTheRootFromAGraphAttribute) {
  std::istringstream text(
      "// a comment\ngraph example {\n  graph [root=2];\n  node [shape=circle];\n  0 -- 1 -- 2;\n  2 -- 0 [label=x];\n}\n");
  const Graph g = read_dot(text, "chain.dot");
  EXPECT_EQ(g.root(), 2u);
  ASSERT_EQ(g.edge_count(), 3u);
  EXPECT_EQ(g.edge(0).u, 0u);
  EXPECT_EQ(g.edge(1).u, 1u);
  EXPECT_EQ(g.edge(2).u, 2u);
  EXPECT_EQ(g.target(2, 0).neighbour, 1u);  // 1--2 comes before 2--0
  EXPECT_EQ(g.target(2, 1).neighbour, 0u);
}

TEST(GraphFiles, Graph6MatchesNautysEncoding) {
  std::ostringstream text;
  write_graph6(text, complete_graph(4));
  write_graph6(text, path(2));
  write_graph6(text, Graph::from_edges(1, {}));
  EXPECT_EQ(text.str(), "C~\nBg\n@\n");
  // geng's two connected graphs on 3 vertices.
  const Graph6 bw = decode_graph6("BW", "geng");
  EXPECT_EQ(bw.vertex_count, 3u);
  ASSERT_EQ(bw.edges.size(), 2u);
  EXPECT_EQ(bw.edges[0].u, 0u);
  EXPECT_EQ(bw.edges[0].v, 2u);
  EXPECT_EQ(bw.edges[1].u, 1u);
  EXPECT_EQ(bw.edges[1].v, 2u);
  EXPECT_EQ(decode_graph6("Bw", "geng").edges.size(), 3u);
}

TEST(GraphFiles, Graph6RoundTripsBeyondSixtyTwoVertices) {
  const Graph g = path(70);  // 71 vertices: the four-byte vertex count
  std::stringstream text;
  write_graph6(text, g);
  EXPECT_EQ(text.str().substr(0, 4), "~?@F");
  const Graph back = read_graph6(text, "long.g6");
  EXPECT_EQ(back.vertex_count(), 71u);
  EXPECT_EQ(back, g);  // a path from 0 is in label order in both conventions
}

class GraphFileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string error_of(const std::string& path) {
    try {
      read_graph_file(path);
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
  }
};

TEST_F(GraphFileTest, ChoosesTheReaderByTheFileNamesEnding) {
  const Graph triangle = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}, 1);
  EXPECT_EQ(read_graph_file(write("t.dot", "graph { root=1; 0 -- 1; 1 -- 2; 2 -- 0 }")), triangle);
  EXPECT_EQ(read_graph_file(write("t.gv", "graph { root=1; 0 -- 1; 1 -- 2; 2 -- 0 }")), triangle);
  EXPECT_EQ(read_graph_file(write("t.edges", "# a triangle\nroot 1\n0 1\n\n1 2  # second\n2 0\n")), triangle);
  EXPECT_EQ(read_graph_file(write("t.g6", "Bw\n")).edge_count(), 3u);
  // file: specs read the same files; a tree's size is its edges, a graph's its vertices.
  InstanceSource source = InstanceSource::parse({"file:" + write("s.edges", "0 1\n0 2\n0 3\n")});
  Instance instance;
  ASSERT_TRUE(source.next(instance));
  EXPECT_EQ(instance.family, "file");
  EXPECT_EQ(instance.size, 3u);
  EXPECT_EQ(instance.graph, star(3));
}

TEST_F(GraphFileTest, BadDotNamesTheFileAndWhatWasWrong) {
  const std::string broken = write("broken.dot", "graph {\n 0 -- 1;\n 1 -- ;\n}\n");
  EXPECT_THAT(error_of(broken), HasSubstr(broken + ": not valid DOT: "));
  EXPECT_THAT(error_of(broken), HasSubstr("token is \"<semicolon> ';'\""));
  EXPECT_THAT(error_of(write("directed.dot", "digraph { 0 -> 1 }")),
              HasSubstr("directed.dot: a directed `digraph` (expected an undirected `graph`"));
  EXPECT_THAT(error_of(write("names.dot", "graph { a -- b }")),
              HasSubstr("names.dot: node id 'a' is not a vertex number (expected 0, 1, 2, ..."));
  EXPECT_THAT(error_of(write("gap.dot", "graph { 0 -- 2 }")),
              HasSubstr("gap.dot: there is no node 1 (expected the node ids to be exactly 0..2)"));
  EXPECT_THAT(error_of(write("loop.dot", "graph { 0 -- 1; 1 -- 1 }")), HasSubstr("loop.dot: edge 2 (1 1): self-loop"));
  EXPECT_THAT(error_of(write("root.dot", "graph { root=x; 0 -- 1 }")),
              HasSubstr("root.dot: root 'x' is not a vertex number"));
}

// Issue 20, defect 9: 30,000 nested braces overflowed the stack in Boost's
// recursive parser; /dev/zero was read until memory ran out.
TEST_F(GraphFileTest, DeepNestingAndEndlessFilesAreRefused) {
  const std::string deep = write("deep.dot", "graph {\n" + std::string(30000, '{') + "0 -- 1" + std::string(30000, '}') + "}");
  EXPECT_THAT(error_of(deep), HasSubstr(deep + ":2: braces nested more than 256 deep"));
  // 256 levels, and braces in strings and comments, are read.
  const std::string shallow = write("shallow.dot", "graph { label=\"{{{\";\n# {{{\n /* {{{ */ // {{{\n" +
                                                       std::string(255, '{') + " 0 -- 1 " + std::string(255, '}') + "}");
  EXPECT_THAT(error_of(shallow), HasSubstr("Wanted left brace"));  // Boost's own word on anonymous braces
  EXPECT_EQ(read_graph_file(write("sub.dot", "graph { label=\"}\"; subgraph { subgraph { 0 -- 1 } } 1 -- 2 }")).edge_count(), 2u);
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: more than 64 MiB (is it the file meant?)");
  EXPECT_THAT(error_of(::testing::TempDir()), HasSubstr(": is a directory, not a file"));
  EXPECT_THAT([] {
    try {
      read_text_file("/dev/zero", 1000, "--baseline zero");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("--baseline zero: more than 1000 bytes"));
}

TEST_F(GraphFileTest, BadEdgeListsNameTheLine) {
  EXPECT_EQ(error_of(write("word.edges", "0 1\n1 x\n")),
            write("word.edges", "0 1\n1 x\n") +
                ":2: 'x' is not a vertex number (expected 'u v' (two vertex numbers) or, first, 'root R')");
  EXPECT_THAT(error_of(write("three.edges", "# c\n0 1 2\n")),
              HasSubstr("three.edges:2: 3 words (expected 'u v' (two vertex numbers) or, first, 'root R')"));
  EXPECT_THAT(error_of(write("late.edges", "0 1\nroot 1\n")),
              HasSubstr("late.edges:2: 'root R' may only be the first line"));
  EXPECT_THAT(error_of(write("loop.edges", "0 1\n1 1\n")), HasSubstr("loop.edges:2: self-loop 1 1"));
  EXPECT_THAT(error_of(write("twice.edges", "0 1\n1 2\n2 1\n")), HasSubstr("twice.edges:3: repeated edge 2 1"));
  EXPECT_THAT(error_of(write("huge.edges", "0 4000000000\n")), HasSubstr("huge.edges:1: vertex 4000000000 is too large"));
  EXPECT_THAT(error_of(write("apart.edges", "0 1\n2 3\n")), HasSubstr("apart.edges: the graph is disconnected"));
  // One edge to vertex 999999 once built a graph of a million vertices before it said
  // so (slow under the fuzzer's sanitizers); the count of edges says it at once.
  EXPECT_THAT(error_of(write("sparse.edges", "0 999999\n")),
              HasSubstr("sparse.edges: the graph is disconnected: the vertices are 0..999999 (the largest number "
                        "used), which needs at least 999999 edges, and the file has 1"));
  EXPECT_THAT(error_of(write("noroot.edges", "root 5\n0 1\n")), HasSubstr("noroot.edges: root 5 is not a vertex"));
  EXPECT_THAT(error_of(::testing::TempDir() + "/missing.edges"), HasSubstr("missing.edges: cannot read the file (No such file or directory)"));
  EXPECT_THAT(error_of(write("bad.g6", "B!\n")), HasSubstr("bad.g6:1: not graph6: byte '!'"));
  EXPECT_THAT(error_of(write("short.g6", "C~~\n")), HasSubstr("short.g6:1: not graph6: 2 bytes of adjacency for 4 vertices (expected 1)"));
}

}  // namespace
}  // namespace mrdfs::generators
