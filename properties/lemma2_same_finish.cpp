// Lemma 2 (Section IV-B): "In the MR-DFS algorithm, all robots finish their
// exploration at the same time step."
//
// Reading encoded: in the final world of every execution, every robot's
// finishing time (the step in which it terminated at the root) is the same.
// Holds: no execution ends with two robots of different finishing times.
// The scaled reading (issue 25, id lemma2-scaled): "the same time step" is a
// difference below one step; under durations:D a step stretches to D time
// units, so the finishing times must differ by less than D.
#include <fmt/format.h>

#include <algorithm>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Lemma2 final : public checker::Property {
 public:
  explicit Lemma2(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override { return reading_ == TimeReading::scaled ? "lemma2-scaled" : "lemma2"; }
  bool applies(const Model& model) const override { return within(model, needs()); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, needs(), "outside the claim's scope");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return spread(model, world) < time_scale(model, reading_);
  }

  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const WorldLayout& L = model.layout();
    std::string times;
    for (std::size_t i = 0; i < model.robots(); ++i)
      times += fmt::format("{}robot {} at {}", i ? ", " : "", i, L.finish_time(world, i));
    if (reading_ == TimeReading::scaled)
      return fmt::format("the robots finish {} time units apart, not less than D = {}: {}", spread(model, world),
                         model.rules().longest_traversal(), times);
    return "the robots finish at different times: " + times;
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  // The largest difference of two robots' finishing times.
  static std::uint32_t spread(const Model& model, const std::uint8_t* world) {
    const WorldLayout& L = model.layout();
    std::uint32_t low = L.finish_time(world, 0), high = low;
    for (std::size_t i = 1; i < model.robots(); ++i) {
      low = std::min(low, L.finish_time(world, i));
      high = std::max(high, L.finish_time(world, i));
    }
    return high - low;
  }
  TimeReading reading_;
};

}  // namespace

const checker::Property& lemma2_property() {
  static const Lemma2 property(TimeReading::literal);
  return property;
}

const checker::Property& lemma2_scaled_property() {
  static const Lemma2 property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
