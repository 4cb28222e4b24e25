// The automorphisms of an instance that fix its root, from nauty: the
// checker's automorphism reduction maps states along them (the checker itself
// does not depend on nauty; the command passes the generators in).
#pragma once

#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Returns generators of the group of automorphisms of `graph` that fix its
// root, each as a vertex map (v -> map[v]); empty if the group is trivial.
std::vector<std::vector<Vertex>> root_fixing_automorphisms(const Graph& graph);

}  // namespace mrdfs::generators
