// The automorphism reduction (see automorphisms.hpp).
#include "automorphisms.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

namespace {

// The role of a stored port value at a vertex: its canonical role, or the
// value itself for the marks (kNoPort, kNotVisited, kNoEntrance).
inline std::uint8_t role(const std::vector<std::uint8_t>& roles, Port p) {
  return p < roles.size() ? roles[p] : p;
}

}  // namespace

Automorphisms::Automorphisms(const Model& model, std::span<const std::vector<Vertex>> generators)
    : model_(model) {
  const Graph& g = model.graph();
  const std::size_t n = g.vertex_count();
  tree_ = g.is_tree();
  if (!tree_) {
    for (const std::vector<Vertex>& map : generators) {
      MRDFS_INVARIANT(map.size() == n && map[g.root()] == g.root(), "an automorphism generator must fix the root");
      bool identity = true;
      for (Vertex v = 0; v < n; ++v) identity = identity && map[v] == v;
      if (!identity) generators_.push_back(from_vertex_map(map));
    }
    return;
  }
  // Shapes of rooted subtrees, bottom up (deepest vertices first).
  std::vector<Vertex> by_depth(n);
  std::iota(by_depth.begin(), by_depth.end(), Vertex{0});
  std::stable_sort(by_depth.begin(), by_depth.end(), [&](Vertex a, Vertex b) { return g.depth(a) > g.depth(b); });
  std::vector<std::vector<std::pair<std::uint32_t, Port>>> children(n);  // (shape, port)
  std::vector<std::uint32_t> shape(n);
  std::map<std::vector<std::uint32_t>, std::uint32_t> shapes;
  for (Vertex v : by_depth) {
    std::vector<std::uint32_t> code;
    for (Port p = 0; p < g.degree(v); ++p)
      if (p != g.parent_port(v)) children[v].push_back({shape[g.target(v, p).neighbour], p});
    std::sort(children[v].begin(), children[v].end());
    for (auto& [s, p] : children[v]) code.push_back(s);
    shape[v] = shapes.emplace(code, static_cast<std::uint32_t>(shapes.size())).first->second;
  }
  // Canonical roles and the canonical preorder.
  port_of_role_.assign(n, {});
  role_of_port_.assign(n, {});
  for (Vertex v = 0; v < n; ++v) {
    role_of_port_[v].assign(g.degree(v), 0);
    port_of_role_[v].push_back(g.parent_port(v));  // kNoPort at root
    for (auto& [s, p] : children[v]) {
      role_of_port_[v][p] = static_cast<std::uint8_t>(port_of_role_[v].size());
      port_of_role_[v].push_back(p);
    }
  }
  position_.assign(n, 0);
  size_.assign(n, 1);
  std::vector<Vertex> stack{g.root()};
  while (!stack.empty()) {
    Vertex v = stack.back();
    stack.pop_back();
    position_[v] = static_cast<std::uint32_t>(preorder_.size());
    preorder_.push_back(v);
    for (std::size_t c = children[v].size(); c-- > 0;) stack.push_back(g.target(v, children[v][c].second).neighbour);
  }
  for (Vertex v : by_depth)
    if (v != g.root()) size_[g.target(v, g.parent_port(v)).neighbour] += size_[v];
  // Interchangeable children: equal shapes, bottom up.
  for (Vertex v : by_depth) {
    const auto& ch = children[v];
    for (std::size_t a = 0; a < ch.size();) {
      std::size_t b = a;
      while (b < ch.size() && ch[b].first == ch[a].first) ++b;
      if (b - a >= 2) {
        Class cls{v, {}, {}};
        for (std::size_t c = a; c < b; ++c) {
          cls.children.push_back(g.target(v, ch[c].second).neighbour);
          cls.ports.push_back(ch[c].second);
        }
        classes_.push_back(std::move(cls));
      }
      a = b;
    }
  }
}

Symmetry Automorphisms::from_vertex_map(const std::vector<Vertex>& vertex_to) const {
  const Graph& g = model_.graph();
  Symmetry s = identity_symmetry(model_);
  s.identity_graph = false;
  s.vertex_to = vertex_to;
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    for (Port p = 0; p < g.degree(v); ++p) {
      const Vertex w = g.target(v, p).neighbour;
      bool found = false;
      for (Port q = 0; q < g.degree(vertex_to[v]) && !found; ++q)
        if (g.target(vertex_to[v], q).neighbour == vertex_to[w]) {
          s.slot_to[g.first_slot(v) + p] = static_cast<std::uint32_t>(g.first_slot(vertex_to[v]) + q);
          s.edge_to[g.target(v, p).edge] = g.target(vertex_to[v], q).edge;
          found = true;
        }
      MRDFS_INVARIANT(found, "an automorphism generator does not map an edge onto an edge");
    }
  return s;
}

void Automorphisms::write_key(const std::uint8_t* state, const Class& cls, std::size_t member) {
  const WorldLayout& L = model_.layout();
  const Graph& g = model_.graph();
  const std::size_t k = L.robots;
  const Vertex u = cls.parent, c = cls.children[member];
  const Port q = cls.ports[member];
  const std::size_t uslot = g.first_slot(u) + q;
  keys_.push_back(L.flags(state, uslot));
  keys_.push_back(L.departures(state, uslot));
  for (std::size_t j = 0; j < k; ++j) {
    keys_.push_back(L.entrance(state, j, u) == q);
    keys_.push_back(L.last_left(state, j, u) == q);
    keys_.push_back(L.vertex(state, j) == u && L.next_port(state, j) == q);
    keys_.push_back(L.vertex(state, j) == u && L.next_port(state, j) == q ? L.travelled(state, j) : 0);
  }
  const std::uint32_t begin = position_[c], end = begin + size_[c];
  for (std::uint32_t t = begin; t < end; ++t) {
    const Vertex w = preorder_[t];
    for (Port p : port_of_role_[w]) {
      if (p == kNoPort) continue;
      keys_.push_back(L.flags(state, g.first_slot(w) + p));
      keys_.push_back(L.departures(state, g.first_slot(w) + p));
    }
    for (std::size_t j = 0; j < k; ++j) {
      keys_.push_back(role(role_of_port_[w], L.entrance(state, j, w)));
      keys_.push_back(role(role_of_port_[w], L.last_left(state, j, w)));
    }
  }
  for (std::size_t j = 0; j < k; ++j) {
    const Vertex v = L.vertex(state, j);
    const bool inside = position_[v] >= begin && position_[v] < end;
    const std::uint32_t at = inside ? position_[v] - begin : 0xFFFFu;
    keys_.push_back(static_cast<std::uint8_t>(at));
    keys_.push_back(static_cast<std::uint8_t>(at >> 8));
    keys_.push_back(inside ? role(role_of_port_[v], L.next_port(state, j)) : 0);
    keys_.push_back(inside ? L.travelled(state, j) : 0);  // durations:D: how far along its edge
  }
}

Symmetry Automorphisms::exchange(const Class& cls, const std::vector<std::size_t>& perm) const {
  const Graph& g = model_.graph();
  Symmetry s = identity_symmetry(model_);
  s.identity_graph = false;
  for (std::size_t i = 0; i < perm.size(); ++i) {
    const Vertex from_root = cls.children[perm[i]], to_root = cls.children[i];
    const std::uint32_t from = position_[from_root], to = position_[to_root];
    // The edge from the parent.
    const std::size_t uslot_from = g.first_slot(cls.parent) + cls.ports[perm[i]];
    const std::size_t uslot_to = g.first_slot(cls.parent) + cls.ports[i];
    s.slot_to[uslot_from] = static_cast<std::uint32_t>(uslot_to);
    s.edge_to[g.target(cls.parent, cls.ports[perm[i]]).edge] = g.target(cls.parent, cls.ports[i]).edge;
    for (std::uint32_t t = 0; t < size_[from_root]; ++t) {
      const Vertex w = preorder_[from + t], w2 = preorder_[to + t];
      s.vertex_to[w] = w2;
      for (std::size_t r = 0; r < port_of_role_[w].size(); ++r) {
        const Port p = port_of_role_[w][r], p2 = port_of_role_[w2][r];
        s.slot_to[g.first_slot(w) + p] = static_cast<std::uint32_t>(g.first_slot(w2) + p2);
        if (r > 0) s.edge_to[g.target(w, p).edge] = g.target(w2, p2).edge;
      }
    }
  }
  return s;
}

void Automorphisms::canonicalize(Canonicalizer& c, const std::uint8_t* from, std::uint8_t* to, Symmetry* applied) {
  const std::size_t bytes = c.layout_.bytes, identity = c.layout_.identity_bytes;
  if (a_.size() != bytes) {
    a_.resize(bytes);
    b_.resize(bytes);
    c_.resize(bytes);
  }
  Symmetry total;
  if (applied) total = identity_symmetry(model_);
  std::memcpy(a_.data(), from, bytes);
  // Sorts the robots of a_ (or of `src` into a_), and records the renaming.
  auto robots = [&](std::vector<std::uint8_t>& src, const Symmetry* before) {
    Symmetry step;
    if (c.robot_symmetry_) {
      c.sort_robots(src.data(), b_.data());
      std::swap(a_, b_);
      if (applied) {
        Symmetry sorted;
        sorted.robot_from = c.last_.robot_from;
        step = before ? compose(sorted, *before) : sorted;
      }
    } else {
      if (&src != &a_) std::swap(a_, src);
      if (applied && before) step = *before;
    }
    return step;
  };
  auto robot_sort = [&] {
    Symmetry step = robots(a_, nullptr);
    if (applied && c.robot_symmetry_) total = compose(step, total);
  };
  robot_sort();
  if (tree_) {
    std::vector<std::size_t> perm;
    for (int round = 0; round < 4; ++round) {
      bool changed = false;
      for (const Class& cls : classes_) {
        keys_.clear();
        for (std::size_t m = 0; m < cls.children.size(); ++m) write_key(a_.data(), cls, m);
        const std::size_t key = keys_.size() / cls.children.size();
        perm.resize(cls.children.size());
        std::iota(perm.begin(), perm.end(), std::size_t{0});
        std::stable_sort(perm.begin(), perm.end(), [&](std::size_t x, std::size_t y) {
          return std::memcmp(keys_.data() + x * key, keys_.data() + y * key, key) < 0;
        });
        bool moved = false;
        for (std::size_t i = 0; i < perm.size() && !moved; ++i) moved = perm[i] != i;
        if (!moved) continue;
        Symmetry s = exchange(cls, perm);
        c.apply(s, a_.data(), b_.data());
        std::swap(a_, b_);
        if (applied) total = compose(s, total);
        changed = true;
      }
      if (!changed) break;
      robot_sort();
    }
  } else {
    for (int round = 0; round < 8; ++round) {
      bool improved = false;
      for (const Symmetry& gen : generators_) {
        c.apply(gen, a_.data(), c_.data());
        kept_ = a_;  // the current image, kept if the new one is not smaller
        Symmetry step = robots(c_, &gen);
        if (std::memcmp(a_.data(), kept_.data(), identity) < 0) {
          if (applied) total = compose(step, total);
          improved = true;
        } else {
          a_.swap(kept_);
        }
      }
      if (!improved) break;
    }
  }
  std::memcpy(to, a_.data(), bytes);
  if (applied) *applied = total;
}

}  // namespace mrdfs::checker
