// Lemma 2 (Section IV-B): "In the MR-DFS algorithm, all robots finish their
// exploration at the same time step."
//
// Reading encoded: in the final world of every execution, every robot's
// finishing time (the step in which it terminated at the root) is the same.
// Holds: no execution ends with two robots of different finishing times.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Lemma2 final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma2"; }
  bool applies(const Model& model) const override { return within(model, kTimeAndFaultFree); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kTimeAndFaultFree, "outside the claim's scope");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const WorldLayout& L = model.layout();
    for (std::size_t i = 1; i < model.robots(); ++i)
      if (L.finish_time(world, i) != L.finish_time(world, 0)) return false;
    return true;
  }

  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    const WorldLayout& L = model.layout();
    std::string times;
    for (std::size_t i = 0; i < model.robots(); ++i)
      times += fmt::format("{}robot {} at {}", i ? ", " : "", i, L.finish_time(world, i));
    return "the robots finish at different times: " + times;
  }
};

}  // namespace

const checker::Property& lemma2_property() {
  static const Lemma2 property;
  return property;
}

}  // namespace mrdfs::properties
