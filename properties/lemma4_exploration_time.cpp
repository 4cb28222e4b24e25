// Lemma 4 (Section IV-C): "The time that the MR-DFS algorithm takes to
// explore a tree with e edges by k robots is
//   t_c = (1/k) (2e + 2 sum_{e_i} mu(e_i))",
// where mu(e_i), the excess multiplicity, is "the number of additional robots
// after the first that use that edge".
//
// Reading encoded: on a tree, every execution satisfies the equation exactly,
// k * t_c = 2e + 2 * sum mu, with mu(e_i) = (distinct robots that used e_i) - 1.
// The proof adds up the work of all robots, so the equation needs every robot
// to walk until t_c (Lemma 2) and every edge use to be out and back (Lemma 1).
// Holds: the equation is exact in every execution.
#include <fmt/format.h>

#include "claims.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

class Lemma4 final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma4"; }
  bool applies(const Model& model) const override {
    return within(model, kTimeAndFaultFree) && (model.graph().is_tree());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kTimeAndFaultFree, "the claim speaks of trees");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const std::uint64_t excess = total_excess_multiplicity(model, tree_usage(model, world));
    return model.robots() * std::uint64_t{model.exploration_time(world)} ==
           2 * model.graph().edge_count() + 2 * excess;
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const std::uint64_t excess = total_excess_multiplicity(model, tree_usage(model, world));
    return fmt::format("k t_c = {} * {} = {}, but 2e + 2 sum mu = 2*{} + 2*{} = {}", model.robots(),
                       model.exploration_time(world), model.robots() * model.exploration_time(world),
                       model.graph().edge_count(), excess, 2 * model.graph().edge_count() + 2 * excess);
  }
};

}  // namespace

const checker::Property& lemma4_property() {
  static const Lemma4 property;
  return property;
}

}  // namespace mrdfs::properties
