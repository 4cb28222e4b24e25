// Canonical representatives under robot symmetry and automorphisms (see
// canonical.hpp). The automorphism part lives in automorphisms.cpp.
#include "canonical.hpp"

#include <algorithm>
#include <numeric>

#include "automorphisms.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

void Property::transform_monitor(const Model& model, const Symmetry&, ConstMonitor in, Monitor out) const {
  const std::size_t shared = in.exact ? exact_shared_monitor_bytes(model) : shared_monitor_bytes(model);
  const std::size_t robot = in.exact ? exact_robot_monitor_bytes(model) : robot_monitor_bytes(model);
  if (shared) std::memcpy(out.shared, in.shared, shared);
  if (robot)
    for (std::size_t i = 0; i < model.robots(); ++i) std::memcpy(out.robot(i), in.robot(i), robot);
}

Symmetry identity_symmetry(const Model& model) {
  const Graph& g = model.graph();
  Symmetry s;
  s.robot_from.resize(model.robots());
  std::iota(s.robot_from.begin(), s.robot_from.end(), std::uint8_t{0});
  s.vertex_to.resize(g.vertex_count());
  std::iota(s.vertex_to.begin(), s.vertex_to.end(), Vertex{0});
  s.slot_to.resize(g.slot_count());
  std::iota(s.slot_to.begin(), s.slot_to.end(), std::uint32_t{0});
  s.edge_to.resize(g.edge_count());
  std::iota(s.edge_to.begin(), s.edge_to.end(), EdgeId{0});
  return s;
}

Symmetry compose(const Symmetry& outer, const Symmetry& inner) {
  Symmetry s;
  s.robot_from.resize(inner.robot_from.size());
  for (std::size_t j = 0; j < s.robot_from.size(); ++j) s.robot_from[j] = inner.robot_from[outer.robot_from[j]];
  if (outer.identity_graph || inner.identity_graph) {
    const Symmetry& graph = outer.identity_graph ? inner : outer;
    s.identity_graph = graph.identity_graph;
    s.vertex_to = graph.vertex_to;
    s.slot_to = graph.slot_to;
    s.edge_to = graph.edge_to;
    return s;
  }
  s.identity_graph = false;
  s.vertex_to.resize(inner.vertex_to.size());
  for (std::size_t v = 0; v < s.vertex_to.size(); ++v) s.vertex_to[v] = outer.vertex_to[inner.vertex_to[v]];
  s.slot_to.resize(inner.slot_to.size());
  for (std::size_t x = 0; x < s.slot_to.size(); ++x) s.slot_to[x] = outer.slot_to[inner.slot_to[x]];
  s.edge_to.resize(inner.edge_to.size());
  for (std::size_t x = 0; x < s.edge_to.size(); ++x) s.edge_to[x] = outer.edge_to[inner.edge_to[x]];
  return s;
}

Symmetry inverse(const Symmetry& symmetry) {
  Symmetry s = symmetry;
  for (std::size_t j = 0; j < symmetry.robot_from.size(); ++j)
    s.robot_from[symmetry.robot_from[j]] = static_cast<std::uint8_t>(j);
  for (std::size_t v = 0; v < symmetry.vertex_to.size(); ++v) s.vertex_to[symmetry.vertex_to[v]] = static_cast<Vertex>(v);
  for (std::size_t x = 0; x < symmetry.slot_to.size(); ++x)
    s.slot_to[symmetry.slot_to[x]] = static_cast<std::uint32_t>(x);
  for (std::size_t x = 0; x < symmetry.edge_to.size(); ++x) s.edge_to[symmetry.edge_to[x]] = static_cast<EdgeId>(x);
  return s;
}

namespace {

// Maps port p of vertex v (kNoPort and the other marks stay) to its port at the image of v.
inline Port map_port(const Graph& g, const Symmetry& s, Vertex v, Port p) {
  if (p >= g.degree(v)) return p;
  return static_cast<Port>(s.slot_to[g.first_slot(v) + p] - g.first_slot(s.vertex_to[v]));
}

}  // namespace

std::uint32_t map_slot(const Symmetry& symmetry, std::uint32_t slot) {
  return slot == kNoSlot || symmetry.identity_graph ? slot : symmetry.slot_to[slot];
}

std::vector<Port> map_joint_move(const Model& model, const Symmetry& s, const std::uint8_t* after,
                                 std::span<const Port> joint_move) {
  const WorldLayout& L = model.layout();
  std::vector<Port> out(joint_move.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    const std::size_t i = s.robot_from[j];
    out[j] = s.identity_graph ? joint_move[i] : map_port(model.graph(), s, L.vertex(after, i), joint_move[i]);
  }
  return out;
}

Event map_event(const Model& model, const Symmetry& s, const std::uint8_t* from, const Event& event) {
  Event e = event;
  if (event.kind != EventKind::erase) {
    for (std::size_t j = 0; j < s.robot_from.size(); ++j)
      if (s.robot_from[j] == event.robot) e.robot = static_cast<RobotId>(j);
    if (!s.identity_graph && event.kind == EventKind::choose)
      e.port = map_port(model.graph(), s, model.layout().vertex(from, event.robot), event.port);
  } else if (!s.identity_graph) {
    e.vertex = s.vertex_to[event.vertex];
    e.port = map_port(model.graph(), s, event.vertex, event.port);
  }
  return e;
}

// Returns true iff block a orders before block b: words compared as
// integers, a total order that is equality exactly when the bytes are equal
// (any such order gives a canonical representative; it need not be memcmp's).
inline bool block_less(const std::uint8_t* a, const std::uint8_t* b, std::size_t bytes) {
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    if (x != y) return x < y;
  }
  for (; i < bytes; ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
}

Canonicalizer::Canonicalizer(const Model& model, const StateLayout& layout, std::span<const Property* const> properties,
                             bool robot_symmetry, bool automorphisms, std::span<const std::vector<Vertex>> generators)
    : model_(model),
      layout_(layout),
      properties_(properties),
      robot_symmetry_(robot_symmetry && model.robots() > 1),
      last_(identity_symmetry(model)),
      order_(model.robots()),
      scratch_(layout.bytes),
      scratch2_(layout.bytes) {
  if (automorphisms) graphs_ = std::make_unique<Automorphisms>(model, generators);
  if (graphs_ && graphs_->trivial()) graphs_.reset();
  active_ = robot_symmetry_ || graphs_ != nullptr;
}

Canonicalizer::~Canonicalizer() = default;

void Canonicalizer::apply(const Symmetry& s, const std::uint8_t* from, std::uint8_t* to) {
  const WorldLayout& L = model_.layout();
  const Graph& g = model_.graph();
  const std::size_t k = layout_.robots;
  std::uint8_t* mid = scratch2_.data();
  const std::uint8_t* src = from;
  if (!s.identity_graph) {
    // The graph part: devices, robot positions and memories, monitors.
    std::memcpy(mid, from, layout_.bytes);
    for (std::size_t x = 0; x < L.slots; ++x) {
      mid[WorldLayout::kHeaderBytes + 2 * s.slot_to[x]] = from[WorldLayout::kHeaderBytes + 2 * x];
      mid[WorldLayout::kHeaderBytes + 2 * s.slot_to[x] + 1] = from[WorldLayout::kHeaderBytes + 2 * x + 1];
    }
    for (std::size_t i = 0; i < k; ++i) {
      const Vertex v = L.vertex(from, i);
      L.set_vertex(mid, i, s.vertex_to[v]);
      L.set_next_port(mid, i, map_port(g, s, v, L.next_port(from, i)));
      for (Vertex u = 0; u < L.vertices; ++u) {
        L.entrance(mid, i, s.vertex_to[u]) = map_port(g, s, u, L.entrance(from, i, u));
        L.last_left(mid, i, s.vertex_to[u]) = map_port(g, s, u, L.last_left(from, i, u));
      }
    }
    for (std::size_t p = 0; p < properties_.size(); ++p) {
      const StateLayout::Slot& slot = layout_.slots[p];
      if (!slot.applies || (slot.shared_bytes == 0 && slot.robot_bytes == 0)) continue;
      const bool exact = slot.in_identity && layout_.monitor(from, p, true).exact;
      properties_[p]->transform_monitor(model_, s, layout_.monitor(from, p, exact), layout_.monitor(mid, p, exact));
    }
    src = mid;
  }
  // The robots: block j of `to` is block robot_from[j] of `src`, monitors alike.
  std::memcpy(to, src, layout_.bytes);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = s.robot_from[j];
    if (i == j) continue;
    std::memcpy(to + layout_.robots_offset + j * layout_.block_bytes, src + layout_.robots_offset + i * layout_.block_bytes,
                layout_.block_bytes);
    if (layout_.id_robot_stride)
      std::memcpy(to + layout_.id_robot_offset + j * layout_.id_robot_stride,
                  src + layout_.id_robot_offset + i * layout_.id_robot_stride, layout_.id_robot_stride);
    if (layout_.join_robot_stride)
      std::memcpy(to + layout_.join_robot_offset + j * layout_.join_robot_stride,
                  src + layout_.join_robot_offset + i * layout_.join_robot_stride, layout_.join_robot_stride);
  }
}

void Canonicalizer::sort_robots(const std::uint8_t* from, std::uint8_t* to) {
  const std::size_t k = layout_.robots;
  const std::size_t block = layout_.block_bytes, stride = layout_.id_robot_stride;
  const std::uint8_t* blocks = from + layout_.robots_offset;
  const std::uint8_t* monitors = from + layout_.id_robot_offset;
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint8_t* x = blocks + a * block;
    const std::uint8_t* y = blocks + b * block;
    if (block_less(x, y, block)) return true;
    if (block_less(y, x, block)) return false;
    return stride != 0 && block_less(monitors + a * stride, monitors + b * stride, stride);
  };
  for (std::uint32_t i = 0; i < k; ++i) order_[i] = i;
  bool sorted = true;
  for (std::uint32_t i = 1; i < k && sorted; ++i)
    if (less(i, i - 1)) sorted = false;
  if (!sorted) {
    // Insertion sort: k is small.
    for (std::size_t i = 1; i < k; ++i) {
      std::uint32_t x = order_[i];
      std::size_t j = i;
      while (j > 0 && less(x, order_[j - 1])) {
        order_[j] = order_[j - 1];
        --j;
      }
      order_[j] = x;
    }
  }
  for (std::size_t j = 0; j < k; ++j) last_.robot_from[j] = static_cast<std::uint8_t>(order_[j]);
  if (sorted) {
    std::memcpy(to, from, layout_.bytes);
    return;
  }
  Symmetry robots_only;
  robots_only.robot_from = last_.robot_from;
  apply(robots_only, from, to);
}

void Canonicalizer::canonicalize(const std::uint8_t* from, std::uint8_t* to) {
  if (!graphs_) {
    if (!robot_symmetry_) {
      std::memcpy(to, from, layout_.bytes);
      std::iota(last_.robot_from.begin(), last_.robot_from.end(), std::uint8_t{0});
      return;
    }
    sort_robots(from, to);
    return;
  }
  graphs_->canonicalize(*this, from, to, tracking_ ? &last_ : nullptr);
}

void Canonicalizer::canonicalize_tracked(const std::uint8_t* from, std::uint8_t* to, Symmetry& applied) {
  tracking_ = true;
  canonicalize(from, to);
  tracking_ = false;
  if (!graphs_) {
    Symmetry robots;
    robots.robot_from = last_.robot_from;
    applied = robots;
  } else {
    applied = last_;
  }
}

}  // namespace mrdfs::checker
