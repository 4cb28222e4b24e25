// Drawing a world as Graphviz DOT: the graph, where the robots stand, which
// exits are finished, and how often each exit was left by.
#pragma once

#include <iosfwd>
#include <string>

#include "mrdfs/model/world.hpp"

namespace mrdfs {

// Writes `world` as an undirected DOT graph titled `title`. The root is a
// double circle; a vertex with robots is filled and lists them; an edge end
// finished at its vertex carries an "F" label there, and the departures at
// each end are shown as a number; edges never left by are dotted.
void write_world_dot(std::ostream& out, const Model& model, const std::uint8_t* world,
                     const std::string& title);

}  // namespace mrdfs
