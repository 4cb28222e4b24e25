// Lemma 5 (Section IV-C): "The function f(k,r) defined by f(k,1) = C(k,2) and
// the recursion f(k,r) = C(k,2) + sum_{i=2..k} f(i,r-1) is
// f(k,r) = C(k+r, k-1) - k."
//
// Reading encoded: arithmetic, no execution involved. For each instance (a
// tree with k robots and radius r >= 1), f(k', r') by the recursion equals
// C(k'+r', k'-1) - k' for every k' <= k and r' <= r, so a sweep checks the
// identity on every (k, r) its instances reach. `mrdfs prove lemma5` proves it
// for all r by induction (docs/proofs.md); this claim is its numeric check.
// Holds: every pair agrees. Not applicable on graphs, r = 0, or on overflow.
#include <fmt/format.h>

#include <map>
#include <tuple>
#include <vector>

#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {
namespace {

// Returns the first (k', r') with k' <= k, r' <= r (k' first) where the
// recursion and the closed form differ, or nullopt if none does. The model's
// own recursion is computed once, level by level (O(k^2 r): a trace of a path
// of 10^4 edges has r = 10^4); any other (the tests' broken ones) pair by pair.
std::optional<std::pair<std::uint64_t, std::uint64_t>> first_difference(Lemma5Recursion recursion, std::uint64_t k,
                                                                         std::uint64_t r) {
  auto differs = [](std::uint64_t kk, std::uint64_t rr, std::optional<std::uint64_t> f) {
    std::optional<std::uint64_t> c = binomial(kk + rr, kk - 1);
    return !f || !c || *f + kk != *c;
  };
  if (recursion != &lemma5_recursion) {
    for (std::uint64_t kk = 1; kk <= k; ++kk)
      for (std::uint64_t rr = 1; rr <= r; ++rr)
        if (differs(kk, rr, recursion(kk, rr))) return std::pair{kk, rr};
    return std::nullopt;
  }
  std::vector<std::uint64_t> first_radius(k + 1, 0);  // per k', the first r' that differs (0: none yet)
  lemma5_recursion_levels(k, r, [&](std::uint64_t rr, std::span<const std::optional<std::uint64_t>> f) {
    for (std::uint64_t kk = 1; kk <= k; ++kk)
      if (first_radius[kk] == 0 && differs(kk, rr, f[kk])) first_radius[kk] = rr;
  });
  for (std::uint64_t kk = 1; kk <= k; ++kk)
    if (first_radius[kk] != 0) return std::pair{kk, first_radius[kk]};
  return std::nullopt;
}

class Lemma5 final : public checker::Property {
 public:
  explicit Lemma5(Lemma5Recursion recursion) : recursion_(recursion) {}

  std::string_view id() const override { return "lemma5"; }
  bool applies(const Model& model) const override {
    const std::uint64_t k = model.robots(), r = model.graph().radius();
    return model.graph().is_tree() && r >= 1 && binomial(k + r, k - 1) && lemma5_recursion(k, r);
  }

  bool over_all_executions(const Model& model, const checker::InstanceSummary&) const override {
    // A sweep asks for the same few (k, r) on every instance; each thread
    // remembers the pairs it has checked (O(k^3 r^2) work each) and their answer.
    thread_local std::map<std::tuple<Lemma5Recursion, std::uint64_t, std::uint64_t>, bool> checked;
    const auto key = std::tuple{recursion_, std::uint64_t{model.robots()}, std::uint64_t{model.graph().radius()}};
    auto it = checked.find(key);
    if (it == checked.end())
      it = checked.emplace(key, !first_difference(recursion_, std::get<1>(key), std::get<2>(key))).first;
    return it->second;
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary&) const override {
    auto [k, r] = *first_difference(recursion_, model.robots(), model.graph().radius());
    std::optional<std::uint64_t> f = recursion_(k, r), c = binomial(k + r, k - 1);
    return fmt::format("f({}, {}) = {} by the recursion, but C(k+r, k-1) - k = {}", k, r,
                       f ? std::to_string(*f) : "overflow", c ? std::to_string(*c - k) : "overflow");
  }

 private:
  Lemma5Recursion recursion_;
};

}  // namespace

const checker::Property& lemma5_property() {
  static const Lemma5 property(&lemma5_recursion);
  return property;
}

std::unique_ptr<checker::Property> make_lemma5_property(Lemma5Recursion recursion) {
  return std::make_unique<Lemma5>(recursion);
}

}  // namespace mrdfs::properties
