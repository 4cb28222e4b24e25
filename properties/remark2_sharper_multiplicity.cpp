// Remark 2 (Section IV-C): "the bound in Lemma 3 can be improved if the
// number of robots is larger than the degree: if a robots reach a vertex with
// two outgoing edges before the first of these robot returns to that vertex,
// they will have distributed equally over the two edges until one of the two
// edges is finished by the first returning robot. At that time, 1/2 a robots
// will have entered each branch, so the total multiplicities of the edges are
// at most a and 1/2 a, which is much better than a and a-1 for large a."
//
// Reading encoded, on trees, at every vertex v with exactly two outgoing edges
// (edges to children), in every execution:
//  - "the first returning robot": the first arrival at v through one of its
//    outgoing edges (a return; it marks that edge finished). Call its time T.
//  - "a robots reach v before [it] returns": the robots that have been at v
//    in the world just before that arrival. Robots arriving at v in the same
//    step as the returning robot are not among them: SEMANTICS.md applies
//    every arrival of a step before any choice, so they already see the edge
//    finished and cannot take part in the distribution. Synchronously each
//    of the a robots chose one of the two edges when it arrived (both are
//    eligible until T). Under async "before" is an earlier event: a robot
//    that has arrived but not chosen yet counts among the a, and chooses after
//    the mark; under durations:D, a robot still on its way to v does not count.
//  - "distributed equally", odd a included: the two departure counts just
//    before T are ceil(a/2) and floor(a/2), in some order (checked at T, per
//    step or event).
//  - "the total multiplicities of the edges are at most a and a/2": at the
//    end, the numbers of distinct robots that used the two edges, sorted
//    descending, are at most a and ceil(a/2). The text names no edge, so the
//    pair is compared as a pair; robots that reach v after T are not excluded
//    by the text, and count.
// The monitor keeps one byte per vertex: 0 before T, 255 - a from T on.
// Histories that reach the same world are joined by bytewise max, which keeps
// the smallest a; the end check is monotone in a (a smaller a is harder), so a
// joined monitor violates iff some history does. Whether T has passed is
// itself a fact of the world (a finished mark at v's outgoing edges).
// Holds: no execution splits unequally at the first return, and none ends
// with a vertex's two outgoing edges used by more than a and ceil(a/2) robots.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <memory>
#include <optional>

#include "claims.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

// The two outgoing ports of v on a tree, if v has exactly two.
std::optional<std::array<Port, 2>> two_outgoing(const Graph& g, Vertex v) {
  const Port parent = g.parent_port(v);
  const std::size_t outgoing = g.degree(v) - (parent == kNoPort ? 0 : 1);
  if (outgoing != 2) return std::nullopt;
  std::array<Port, 2> ports{};
  std::size_t n = 0;
  for (Port p = 0; p < g.degree(v); ++p)
    if (p != parent) ports[n++] = p;
  return ports;
}

bool finished(const Model& model, const std::uint8_t* w, Vertex v, Port p) {
  return (model.layout().flags(w, model.graph().first_slot(v) + p) & kFinished) != 0;
}

unsigned departures(const Model& model, const std::uint8_t* w, Vertex v, Port p) {
  return model.layout().departures(w, model.graph().first_slot(v) + p);
}

unsigned half_up(unsigned a) { return (a + 1) / 2; }

// The number of robots that have been at v.
unsigned visitors(const Model& model, const std::uint8_t* w, Vertex v) {
  unsigned n = 0;
  for (std::size_t i = 0; i < model.robots(); ++i) n += model.layout().entrance(w, i, v) != kNotVisited;
  return n;
}

// Returns true iff departures d0, d1 are ceil(a/2) and floor(a/2) in some order.
bool equal_split(unsigned a, unsigned d0, unsigned d1) { return d0 + d1 == a && std::max(d0, d1) == half_up(a); }

class Remark2 final : public checker::Property {
 public:
  // `split_only`: the equal distribution alone, without the multiplicities
  // (for the tests, which show that the one half holds where the other fails).
  explicit Remark2(bool split_only = false) : split_only_(split_only) {}
  std::string_view id() const override { return split_only_ ? "remark2-split" : "remark2"; }
  bool applies(const Model& model) const override { return within(model, kFaultFree) && model.graph().is_tree(); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees");
  }
  bool observes_steps() const override { return true; }
  // "Before the first return" is an order of the events at v: its visitors'
  // arrivals, its departures and its finished marks, all v's device. Only
  // the vertices with two outgoing edges are read, and only until the first
  // return there (an outgoing edge finished, for good); a retreat or a
  // termination changes none of what is read.
  checker::EventFootprint event_footprint() const override { return checker::EventFootprint::device; }
  bool observes_device(const Model& model, const std::uint8_t* world, Vertex v) const override {
    const auto ports = two_outgoing(model.graph(), v);
    return ports && !finished(model, world, v, (*ports)[0]) && !finished(model, world, v, (*ports)[1]);
  }
  checker::MonitorJoin join() const override { return checker::MonitorJoin::byte_max; }
  std::size_t shared_monitor_bytes(const Model& model) const override { return model.graph().vertex_count(); }

  void transform_monitor(const Model& model, const checker::Symmetry& symmetry, checker::ConstMonitor in,
                         checker::Monitor out) const override {
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v)
      out.shared[symmetry.identity_graph ? v : symmetry.vertex_to[v]] = in.shared[v];
  }

  bool step(const Model& model, const std::uint8_t* before, std::span<const Port>, const std::uint8_t* after,
            checker::Monitor monitor) const override {
    return first_returns(model, before, after, monitor);
  }
  bool event(const Model& model, const std::uint8_t* before, const Event&, const std::uint8_t* after,
             checker::Monitor monitor) const override {
    return first_returns(model, before, after, monitor);
  }
  std::string explain_step(const Model& model, const std::uint8_t* before, std::span<const Port>,
                           const std::uint8_t* after, checker::ConstMonitor) const override {
    return explain_split(model, before, after);
  }
  std::string explain_event(const Model& model, const std::uint8_t* before, const Event&, const std::uint8_t* after,
                            checker::ConstMonitor) const override {
    return explain_split(model, before, after);
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) const override {
    return split_only_ || end_violation(model, world, monitor).empty();
  }
  std::string explain_end(const Model& model, const std::uint8_t* world,
                          checker::ConstMonitor monitor) const override {
    return end_violation(model, world, monitor);
  }

 private:
  // At each vertex whose first return happens between `before` and `after`:
  // records a and checks the split. Returns false iff some split is unequal.
  static bool first_returns(const Model& model, const std::uint8_t* before, const std::uint8_t* after,
                            checker::Monitor monitor) {
    const Graph& g = model.graph();
    bool holds = true;
    for (Vertex v = 0; v < g.vertex_count(); ++v) {
      const auto ports = two_outgoing(g, v);
      if (!ports || monitor.shared[v] != 0) continue;
      if (!finished(model, after, v, (*ports)[0]) && !finished(model, after, v, (*ports)[1])) continue;
      const unsigned d0 = departures(model, before, v, (*ports)[0]), d1 = departures(model, before, v, (*ports)[1]);
      const unsigned a = std::min(visitors(model, before, v), 254u);
      monitor.shared[v] = static_cast<std::uint8_t>(255 - a);
      if (!equal_split(a, d0, d1)) holds = false;
    }
    return holds;
  }

  static std::string explain_split(const Model& model, const std::uint8_t* before, const std::uint8_t* after) {
    const Graph& g = model.graph();
    for (Vertex v = 0; v < g.vertex_count(); ++v) {
      const auto ports = two_outgoing(g, v);
      if (!ports || finished(model, before, v, (*ports)[0]) || finished(model, before, v, (*ports)[1])) continue;
      if (!finished(model, after, v, (*ports)[0]) && !finished(model, after, v, (*ports)[1])) continue;
      const unsigned d0 = departures(model, before, v, (*ports)[0]), d1 = departures(model, before, v, (*ports)[1]);
      const unsigned a = visitors(model, before, v);
      if (equal_split(a, d0, d1)) continue;
      const std::string when =
          model.rules().timed() ? fmt::format(" (in the step to time {})", model.layout().time(after)) : "";
      return fmt::format("at vertex {}, when the first robot returns there{}, the a = {} robots that reached it "
                         "before have taken its two outgoing edges {} and {} times, not ceil(a/2) = {} and "
                         "floor(a/2) = {}",
                         v, when, a, d0, d1, half_up(a), a / 2);
    }
    return "no unequal split";
  }

  static std::string end_violation(const Model& model, const std::uint8_t* world, checker::ConstMonitor monitor) {
    const Graph& g = model.graph();
    const TreeUsage usage = tree_usage(model, world);
    for (Vertex v = 0; v < g.vertex_count(); ++v) {
      const auto ports = two_outgoing(g, v);
      if (!ports || monitor.shared[v] == 0) continue;
      const unsigned a = 255u - monitor.shared[v];
      unsigned m0 = usage.robots_at[g.target(v, (*ports)[0]).neighbour];
      unsigned m1 = usage.robots_at[g.target(v, (*ports)[1]).neighbour];
      if (m0 < m1) std::swap(m0, m1);
      if (m0 <= a && m1 <= half_up(a)) continue;
      return fmt::format("at vertex {}, a = {} robot{} reached it before the first return, but its two outgoing "
                         "edges are used by {} and {} robots (Remark 2: at most a = {} and ceil(a/2) = {})",
                         v, a, a == 1 ? "" : "s", m0, m1, a, half_up(a));
    }
    return "";
  }

  bool split_only_;
};

}  // namespace

const checker::Property& remark2_property() {
  static const Remark2 property;
  return property;
}

std::unique_ptr<checker::Property> make_remark2_split_property() { return std::make_unique<Remark2>(true); }

}  // namespace mrdfs::properties
