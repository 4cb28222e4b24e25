// Termination (SEMANTICS.md, "Terms the claims use here"): "every run ends
// with every robot that has not crashed terminated". The paper's Section VI
// expects it of the fault-free algorithm under any timing ("the algorithm
// itself makes no assumption on synchronization") and when robots are lost,
// and predicts that "erasure of finished marks can keep the algorithm from
// terminating".
//
// Reading encoded: no fair run is infinite. In a timed space every run ends
// or the search stops at its step limit (incomplete, never "holds"); in an
// untimed one (async, erase-finished) an infinite run is a reachable cycle on
// which every live robot acts (a robot may take any finite time, not forever),
// reported as a lasso. A final state has no live robot by definition (every
// robot terminated or crashed), and a live robot can always act, so there is
// no other way not to terminate.
// Holds: the state space has no fair cycle.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Termination final : public checker::Property {
 public:
  std::string_view id() const override { return "termination"; }
  bool applies(const Model&) const override { return true; }
  Witness over_all_witness() const override { return Witness::lasso; }
  bool over_all_executions(const Model&, const checker::InstanceSummary& summary) const override {
    return !summary.nonterminating;
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary&) const override {
    return fmt::format("a run never terminates: after its prefix it repeats its loop forever, every live robot "
                       "acting in it ({})",
                       model.rules().variant_name());
  }
};

}  // namespace

const checker::Property& termination_property() {
  static const Termination property;
  return property;
}

}  // namespace mrdfs::properties
