// Erasure and non-termination (Section VI): "Destroying or manipulating the
// marks on the bookkeeping devices can prevent the exploration from success:
// erasure of finished marks can keep the algorithm from terminating."
//
// Reading encoded: an existential claim. Under erase-finished:m (an adversary
// clearing at most m finished marks, or any number: inf), some fair run never
// terminates: a reachable cycle on which every live robot acts, reported as a
// lasso (a prefix, then a loop repeated forever). A sweep over instances and
// budgets m confirms the prediction with its smallest witness (instance, then
// m), or reports that none exists up to the bounds checked.
// Holds (on an instance): such a lasso exists.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class ErasureNontermination final : public checker::Property {
 public:
  std::string_view id() const override { return "erasure-nontermination"; }
  bool applies(const Model& model) const override { return model.rules().erase_finished > 0; }
  std::string not_applicable_reason(const Model&) const override {
    return "the prediction is about erase-finished:m, and the reading has no erasures";
  }
  checker::Quantifier quantifier() const override { return checker::Quantifier::existential; }
  Witness over_all_witness() const override { return Witness::lasso; }
  bool over_all_executions(const Model&, const checker::InstanceSummary& summary) const override {
    return summary.nonterminating;
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary&) const override {
    return fmt::format("under {} the erasures keep a fair run from terminating: it repeats its loop forever",
                       model.rules().variant_name());
  }
};

}  // namespace

const checker::Property& erasure_nontermination_property() {
  static const ErasureNontermination property;
  return property;
}

}  // namespace mrdfs::properties
