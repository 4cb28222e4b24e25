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
// The scaled reading (issue 25, id lemma4-scaled): under durations:D the
// equation multiplied by D can only bound the time from above (traversals of
// one time unit are allowed too), and it is the upper bound Theorem 2 uses:
// k t_c <= D (2e + 2 sum mu).
#include <fmt/format.h>

#include "claims.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

class Lemma4 final : public checker::Property {
 public:
  explicit Lemma4(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override { return reading_ == TimeReading::scaled ? "lemma4-scaled" : "lemma4"; }
  bool applies(const Model& model) const override {
    return within(model, needs()) && (model.graph().is_tree());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, needs(), "the claim speaks of trees");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const std::uint64_t excess = total_excess_multiplicity(model, tree_usage(model, world));
    const std::uint64_t kt = model.robots() * std::uint64_t{model.exploration_time(world)};
    const std::uint64_t work = 2 * model.graph().edge_count() + 2 * excess;
    return reading_ == TimeReading::scaled ? kt <= time_scale(model, reading_) * work : kt == work;
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const std::uint64_t excess = total_excess_multiplicity(model, tree_usage(model, world));
    const std::uint64_t work = 2 * model.graph().edge_count() + 2 * excess;
    if (reading_ == TimeReading::scaled)
      return fmt::format("k t_c = {} * {} = {} > {}(2e + 2 sum mu) = {} * (2*{} + 2*{}) = {}", model.robots(),
                         model.exploration_time(world), model.robots() * model.exploration_time(world),
                         scale_words(model, reading_), time_scale(model, reading_), model.graph().edge_count(), excess,
                         time_scale(model, reading_) * work);
    return fmt::format("k t_c = {} * {} = {}, but 2e + 2 sum mu = 2*{} + 2*{} = {}", model.robots(),
                       model.exploration_time(world), model.robots() * model.exploration_time(world),
                       model.graph().edge_count(), excess, work);
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  TimeReading reading_;
};

}  // namespace

const checker::Property& lemma4_property() {
  static const Lemma4 property(TimeReading::literal);
  return property;
}

const checker::Property& lemma4_scaled_property() {
  static const Lemma4 property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
