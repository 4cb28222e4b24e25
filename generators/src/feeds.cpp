// The instances handed to the search and to live certification (feeds.hpp).
#include "mrdfs/generators/feeds.hpp"

#include "mrdfs/generators/automorphisms.hpp"

namespace mrdfs::generators {

checker::InstanceFeed instance_feed(const std::vector<std::string>& specs) {
  return instance_feed(std::make_shared<InstanceSource>(InstanceSource::parse(specs)));
}

checker::InstanceFeed instance_feed(std::shared_ptr<InstanceSource> source) {
  return [source](checker::SweepInstance& out) {
    Instance instance{"", 0, "", Graph::from_edges(1, {})};
    if (!source->next(instance)) return false;
    out.family = std::move(instance.family);
    out.size = instance.size;
    out.name = std::move(instance.name);
    out.graph = std::move(instance.graph);
    out.automorphisms.clear();
    if (!out.graph.is_tree()) out.automorphisms = root_fixing_automorphisms(out.graph);
    return true;
  };
}

std::function<bool(std::string& name, Graph& graph)> named_graphs(InstanceSource& source) {
  auto instance = std::make_shared<Instance>(Instance{"", 0, "", Graph::from_edges(1, {})});
  return [&source, instance](std::string& name, Graph& graph) {
    if (!source.next(*instance)) return false;
    name = instance->name;
    graph = instance->graph;
    return true;
  };
}

}  // namespace mrdfs::generators
