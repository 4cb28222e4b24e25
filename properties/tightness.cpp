// The tightness table's measures (see tightness.hpp).
#include "mrdfs/properties/tightness.hpp"

#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/optimum.hpp"

namespace mrdfs::properties {

std::vector<checker::TightnessMeasure> tightness_measures() {
  using Reference = std::optional<Rational>;
  return {
      {"opt",
       [](const Model& m) -> Reference {
         if (!m.graph().is_tree() || m.graph().edge_count() > kMaxOptimumEdges) return std::nullopt;
         return Rational{offline_optimum(m.graph(), m.robots()).steps, 1};
       }},
      {"lower-bound",
       [](const Model& m) -> Reference {
         if (!m.graph().is_tree()) return std::nullopt;
         return lower_bound(m.graph().edge_count(), m.graph().radius(), m.robots(), true);
       }},
      {"theorem2",
       [](const Model& m) -> Reference {
         if (!m.graph().is_tree()) return std::nullopt;
         return theorem2_bound(m.graph().edge_count(), m.graph().radius(), m.robots());
       }},
      {"e+r",
       [](const Model& m) -> Reference {
         if (!m.graph().is_tree() || m.robots() != 2) return std::nullopt;
         return Rational{theorem3_bound(m.graph().edge_count(), m.graph().radius()), 1};
       }},
  };
}

}  // namespace mrdfs::properties
