// The shape shared by the claims "on a tree, every execution's t_c is at most
// (or less than) a bound of e, r and k": Theorem 2 and its strict and
// abstract forms, Theorem 3, Section V's linear bounds. Each claim file gives
// only its bound, and the same bound serves the claim's scaled reading under
// durations:D (the bound times D; claims.hpp, TimeReading).
#pragma once

#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {

class UpperBoundClaim final : public checker::Property {
 public:
  // Returns the bound for this instance, or nullopt where the claim says
  // nothing (not a tree, another k, or the bound overflows 64 bits).
  using Bound = std::optional<Rational> (*)(const Model&);

  // `strict`: the claim is t_c < bound (else t_c <= bound). `name` names the
  // bound in explanations, e.g. "Theorem 2's bound".
  constexpr UpperBoundClaim(std::string_view id, Bound bound, bool strict, std::string_view name,
                            TimeReading reading = TimeReading::literal)
      : id_(id), bound_(bound), strict_(strict), name_(name), reading_(reading) {}

  std::string_view id() const override { return id_; }
  bool applies(const Model& model) const override {
    return within(model, needs()) && (bound_(model).has_value());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, needs(), "the claim speaks of trees (of its k, where its bound fits 64 bits)");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const Rational t{model.exploration_time(world), 1};
    const Rational b = scaled_bound(model);
    return strict_ ? t < b : t <= b;
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const Rational b = scaled_bound(model);
    return fmt::format("t_c = {} {} {}{} {}/{} = {:.3f}", model.exploration_time(world), strict_ ? ">=" : ">",
                       scale_words(model, reading_), name_, b.p, b.q, b.value());
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  Rational scaled_bound(const Model& model) const {
    const Rational b = *bound_(model);
    return Rational{b.p * time_scale(model, reading_), b.q};
  }

  std::string_view id_;
  Bound bound_;
  bool strict_;
  std::string_view name_;
  TimeReading reading_;
};

}  // namespace mrdfs::properties
