// Remark 1 (Section IV-B): "An important consequence of Theorem 1 is that the
// MR-DFS algorithm explores any graph completely, and is never worse than
// classical single-robot DFS."
//
// Reading encoded: classical single-robot DFS traverses every edge twice, so
// it takes 2e steps; every execution of MR-DFS must (a) visit every vertex
// (some robot has been there) and (b) take t_c <= 2e.
// Holds: every execution satisfies (a) and (b).
// The scaled reading (issue 25, id remark1-scaled): under durations:D single-
// robot DFS takes up to 2eD, and (b) is t_c <= 2eD.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

class Remark1 final : public checker::Property {
 public:
  explicit Remark1(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override { return reading_ == TimeReading::scaled ? "remark1-scaled" : "remark1"; }
  bool applies(const Model& model) const override { return within(model, reading_needs(kTimeAndFaultFree, reading_)); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, reading_needs(kTimeAndFaultFree, reading_), "outside the claim's scope");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return problem(model, world).empty();
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return problem(model, world);
  }

 private:
  TimeReading reading_;

  std::string problem(const Model& model, const std::uint8_t* world) const {
    const WorldLayout& L = model.layout();
    std::string out;
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v) {
      bool visited = false;
      for (std::size_t i = 0; i < model.robots() && !visited; ++i) visited = L.entrance(world, i, v) != kNotVisited;
      if (!visited) out += fmt::format("{}vertex {} is never visited", out.empty() ? "" : "; ", v);
    }
    const std::uint64_t dfs_time = 2 * model.graph().edge_count() * time_scale(model, reading_);
    if (model.exploration_time(world) > dfs_time)
      out += fmt::format("{}t_c = {} is worse than single-robot DFS, {}2e = {}", out.empty() ? "" : "; ",
                         model.exploration_time(world), scale_words(model, reading_), dfs_time);
    return out;
  }
};

}  // namespace

const checker::Property& remark1_property() {
  static const Remark1 property(TimeReading::literal);
  return property;
}

const checker::Property& remark1_scaled_property() {
  static const Remark1 property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
