// The instances of the instance language handed to the libraries that use
// them: the search's sweeps (checker::InstanceFeed, with each graph's
// root-fixing automorphisms) and live certification (a name and a graph).
// Here because generators/ knows the instances and their automorphisms, and
// checker/ and certify/ know neither the instance language nor nauty.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Returns a feed of the instances of the specs, in stream order, for the
// checker's sweeps; throws InputError on a bad spec.
checker::InstanceFeed instance_feed(const std::vector<std::string>& specs);

// Returns a feed of the instances of a source parsed already (so that a
// `file:` is read once: it may be a pipe); the feed shares the source.
checker::InstanceFeed instance_feed(std::shared_ptr<InstanceSource> source);

// Returns the instances of `source` as names and graphs, in stream order
// (certify's InstanceStream); `source` must outlive the stream.
std::function<bool(std::string& name, Graph& graph)> named_graphs(InstanceSource& source);

}  // namespace mrdfs::generators
