// Theorem 3 (Section IV-C): "The MR-DFS algorithm with two robots explores a
// tree with e edges and radius r in time at most e + r."
//
// Reading encoded: on a tree with k = 2, every execution's t_c <= e + r
// (mrdfs::theorem3_bound). The competitive-ratio half of the theorem is about
// all algorithms and is not a property of executions.
// Holds: no execution exceeds e + r. Not applicable for k != 2 or a non-tree.
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {
namespace {

class Theorem3 final : public checker::Property {
 public:
  std::string_view id() const override { return "theorem3"; }
  bool applies(const Model& model) const override { return model.graph().is_tree() && model.robots() == 2; }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return model.exploration_time(world) <= theorem3_bound(model.graph().edge_count(), model.graph().radius());
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return fmt::format("t_c = {} > e + r = {}", model.exploration_time(world),
                       theorem3_bound(model.graph().edge_count(), model.graph().radius()));
  }
};

}  // namespace

const checker::Property& theorem3_property() {
  static const Theorem3 property;
  return property;
}

}  // namespace mrdfs::properties
