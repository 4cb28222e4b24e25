// The tightness table's measures (see tightness.hpp).
#include "mrdfs/properties/tightness.hpp"

#include <algorithm>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/optimum.hpp"

namespace mrdfs::properties {

std::vector<checker::TightnessMeasure> tightness_measures(std::span<const Rules> variants) {
  using Reference = std::optional<Rational>;
  std::vector<checker::TightnessMeasure> measures{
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
  if (std::any_of(variants.begin(), variants.end(), [](const Rules& r) { return r.durations != 0; }))
    measures.push_back({"sync", [](const Model& m) -> Reference {
                          if (m.rules().durations == 0) return std::nullopt;
                          Rules sync = m.rules();
                          sync.durations = 0;
                          const checker::SearchResult r = checker::search(Model(m.graph(), m.robots(), sync), {});
                          if (!r.complete || r.summary.final_states == 0 || r.summary.max_exploration_time == 0)
                            return std::nullopt;
                          return Rational{r.summary.max_exploration_time, 1};
                        }});
  return measures;
}

}  // namespace mrdfs::properties
