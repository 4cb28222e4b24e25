// The two port conventions of every generated instance (docs/generators.md,
// "Port conventions").
//
// The model takes a vertex's ports from the order of the edge list, so a
// generator fixes the ports by the order in which it lists the edges:
//  - trees: edges in breadth-first order from the root, each vertex's children
//    in increasing label, each edge written (parent, child). Port 0 of every
//    vertex but the root is its parent edge; its other ports, and all ports of
//    the root, lead to its children in increasing label.
//  - graphs: edges in lexicographic order of (smaller label, larger label), so
//    the ports of every vertex lead to its neighbours in increasing label.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Returns the tree with these edges rooted at `root`, ports in the tree
// convention. Requires that the edges form a tree on 0..vertex_count-1.
Graph rooted_tree(std::size_t vertex_count, const std::vector<Edge>& edges, Vertex root,
                  const std::string& source);

// Returns the tree in which parent[v] is the parent of v (parent[root] is not
// read), rooted at `root`, ports in the tree convention. Requires a tree.
Graph rooted_tree_from_parents(const std::vector<Vertex>& parent, Vertex root,
                               const std::string& source);

// Returns the graph with these edges rooted at `root`, ports in the graph
// convention. Throws InputError as Graph::from_edges does.
Graph graph_in_label_order(std::size_t vertex_count, std::vector<Edge> edges, Vertex root,
                           const std::string& source);

}  // namespace mrdfs::generators
