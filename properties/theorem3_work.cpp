// Theorem 3 in work form. The paper's proof: "For two robots (k = 2) Lemma 3
// implies that the subtree used by both robots does not branch, so it is a
// path with length at most r. Thus, sum mu(e_i) <= r", and Lemma 4 turns the
// excess multiplicity into time. Without a clock the statement is about work:
// the two robots together do 2e + 2 sum mu(e_i) <= 2(e + r) traversals.
//
// Reading encoded: on a tree with k = 2, every execution ends with total
// excess multiplicity (edges used by both robots) at most r, read off the
// final world (tree_usage.hpp).
// Holds: no execution ends with more than r edges used by both robots.
#include <fmt/format.h>

#include "claims.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

class Theorem3Work final : public checker::Property {
 public:
  std::string_view id() const override { return "theorem3-work"; }
  bool applies(const Model& model) const override {
    return within(model, kFaultFree) && model.graph().is_tree() && model.robots() == 2;
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees and k = 2");
  }
  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return total_excess_multiplicity(model, tree_usage(model, world)) <= model.graph().radius();
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return fmt::format("sum mu(e_i) = {} edges are used by both robots, more than r = {}",
                       total_excess_multiplicity(model, tree_usage(model, world)), model.graph().radius());
  }
};

}  // namespace

const checker::Property& theorem3_work_property() {
  static const Theorem3Work property;
  return property;
}

}  // namespace mrdfs::properties
