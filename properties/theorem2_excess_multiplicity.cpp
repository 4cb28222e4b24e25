// The proof of Theorem 2 (Section IV-C): "the total excess multiplicity is
// bounded by g(k,r) < C(k+r, k-1) - k", with g(k,r) <= f(k,r) =
// C(k+r, k-1) - k (Lemma 5).
//
// Reading encoded: on a tree, every execution has sum mu(e_i) <= C(k+r, k-1) - k
// (the "<=" of g <= f; the proof's strict "<" is not claimed), where mu(e_i) is
// the distinct robots that used e_i minus one.
// Holds: no execution's total excess multiplicity exceeds f(k, r).
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

// Returns f(k, r) = C(k+r, k-1) - k, or nullopt on overflow.
std::optional<std::int64_t> excess_bound(const Model& model) {
  const std::uint64_t k = model.robots(), r = model.graph().radius();
  std::optional<std::uint64_t> c = binomial(k + r, k - 1);
  if (!c || *c > static_cast<std::uint64_t>(INT64_MAX)) return std::nullopt;
  return static_cast<std::int64_t>(*c) - static_cast<std::int64_t>(k);
}

class Theorem2Excess final : public checker::Property {
 public:
  std::string_view id() const override { return "theorem2-excess"; }
  bool applies(const Model& model) const override {
    return within(model, kFaultFree) && (model.graph().is_tree() && excess_bound(model));
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees (where its bound fits 64 bits)");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const std::uint64_t excess = total_excess_multiplicity(model, tree_usage(model, world));
    return static_cast<std::int64_t>(excess) <= *excess_bound(model);
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return fmt::format("sum mu = {} > C(k+r, k-1) - k = {}",
                       total_excess_multiplicity(model, tree_usage(model, world)), *excess_bound(model));
  }
};

}  // namespace

const checker::Property& theorem2_excess_property() {
  static const Theorem2Excess property;
  return property;
}

}  // namespace mrdfs::properties
