// The named families of instances (docs/generators.md, "Families").
//
// Trees are rooted at vertex 0 and follow the tree port convention, graphs the
// graph port convention (port_conventions.hpp). The random families take a
// seed for std::mt19937_64 and sample only through random.hpp, so a seed names
// the same instance on every platform. Parameters out of a family's range are
// rejected by the instance language before these functions are called; here
// they are preconditions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Returns the path with `edges` edges, rooted at one end.
Graph path(std::size_t edges);
// Returns the star with `leaves` leaves, rooted at the centre.
Graph star(std::size_t leaves);
// Returns `legs` paths of `length` edges each, joined at the root.
Graph spider(std::size_t legs, std::size_t length);
// Returns a path of `spine` edges from the root with `legs` leaves hung on
// each of its spine+1 vertices (spine + (spine+1)·legs edges).
Graph caterpillar(std::size_t spine, std::size_t legs);
// Returns the full N-ary tree of radius r: every vertex at depth < r has
// exactly `children` children, every leaf is at depth r.
Graph full_nary_tree(std::size_t children, std::size_t radius);
// Returns the cycle on `vertices` >= 3 vertices 0-1-...-(n-1)-0, rooted at 0.
Graph cycle(std::size_t vertices);
// Returns the complete graph on `vertices` vertices, rooted at 0.
Graph complete_graph(std::size_t vertices);
// Returns the width × height grid, vertex (x, y) = y·width + x, rooted at the
// corner 0.
Graph grid(std::size_t width, std::size_t height);

// Returns a random "long" tree (the paper's Section V): `branches` branches
// leave the root; each further edge picks a branch uniformly and extends it at
// its tip (its first deepest vertex) with probability 7/8, else hangs off a
// uniform vertex of the branch (of degree < 254). The radius is close to
// edges / branches. Requires 1 <= branches <= min(edges, 254).
Graph long_tree(std::size_t edges, std::size_t branches, std::uint64_t seed);
// Returns a random "wide" tree (the paper's Section V): a path of `radius`
// edges from the root, then each further edge hangs off a uniform vertex of
// depth < radius (and degree < 254). Its radius is exactly min(radius, edges).
// Requires radius >= 1 and edges <= wide_tree_capacity(radius).
Graph wide_tree(std::size_t edges, std::size_t radius, std::uint64_t seed);
// Returns the most edges a wide tree of this radius can have within degree 254.
std::size_t wide_tree_capacity(std::size_t radius);
// Returns a uniformly random labelled tree on edges+1 vertices (a uniform
// Prüfer sequence), rooted at 0.
Graph random_labelled_tree(std::size_t edges, std::uint64_t seed);
// Returns a random connected graph: a random labelled tree on `vertices`
// vertices plus edges-(vertices-1) further edges, uniform among the non-edges,
// rooted at 0. Requires vertices-1 <= edges <= vertices·(vertices-1)/2 and
// vertices <= 255.
Graph random_connected_graph(std::size_t vertices, std::size_t edges, std::uint64_t seed);

}  // namespace mrdfs::generators
