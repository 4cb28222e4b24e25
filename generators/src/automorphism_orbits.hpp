// The orbits of a graph's automorphism group, from nauty (McKay and Piperno,
// "Practical graph isomorphism, II", J. Symbolic Computation 60, 2014).
// Private to the generators; the only place that includes nauty.h, whose
// macros (TRUE, FALSE, MAX, ...) must not leak into other files.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Returns the smallest vertex of each orbit of the automorphism group of the
// graph on 0..vertex_count-1 with these edges, in increasing order: one root
// for each isomorphism class of (graph, root).
std::vector<Vertex> orbit_representatives(std::size_t vertex_count, std::span<const Edge> edges);

}  // namespace mrdfs::generators
