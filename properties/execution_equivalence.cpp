// Two rule sets, the same executions (see execution_equivalence.hpp).
#include "execution_equivalence.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs::properties {
namespace {

// What one thread keeps for one property: the model and the counterpart
// (copies, compared by value), their enumerators, and what it computed for the
// last world it saw (every successor of one search state shares it).
struct Cache {
  std::unique_ptr<Model> self, other;
  std::unique_ptr<SuccessorEnumerator> self_successors, other_successors;
  // Exact mode: the successors of the last (world, counterpart world) pair.
  std::vector<std::uint8_t> key;
  std::size_t self_count = 0;
  std::vector<Port> other_moves;           // other_count joint moves of k ports
  std::vector<std::uint8_t> other_worlds;  // other_count worlds
  std::vector<std::uint8_t> shadow;        // the counterpart's world, assembled
  // Fast mode: the last world, its projection, the two successor counts.
  std::vector<std::uint8_t> last, projected, projected_after, other_after;
  bool projectable = false;
  std::size_t fast_self_count = 0, fast_other_count = 0;

  std::size_t other_count() const { return self ? other_moves.size() / self->robots() : 0; }
};

// Returns this thread's cache for `property`, set up for `model`.
Cache& cache_for(const void* property, const Model& model, const Rules& counterpart) {
  thread_local std::unordered_map<const void*, Cache> caches;
  Cache& c = caches[property];
  const bool valid = c.self && c.self->robots() == model.robots() && c.self->rules() == model.rules() &&
                     c.other->rules() == counterpart && c.self->graph() == model.graph();
  if (!valid) {
    c = Cache{};
    c.self = std::make_unique<Model>(model.graph(), model.robots(), model.rules());
    c.other = std::make_unique<Model>(model.graph(), model.robots(), counterpart);
    c.self_successors = std::make_unique<SuccessorEnumerator>(*c.self);
    c.other_successors = std::make_unique<SuccessorEnumerator>(*c.other);
    c.shadow.resize(model.layout().bytes);
    c.projected.resize(model.layout().bytes);
    c.projected_after.resize(model.layout().bytes);
    c.other_after.resize(model.layout().bytes);
  }
  return c;
}

// Writes into `out` the world the counterpart reaches by the same joint moves
// as `from` reached `w`, where it is a function of `w`: Algorithm 2's device
// is Algorithm 1's without the "last left" edges and with one entrance mark
// per vertex (on a tree, the parent edge of every visited vertex); the compact
// device's "entered" mark is set exactly where an edge is finished or is some
// robot's original entrance (SEMANTICS.md: every arrival is one of first
// visit, bounce, return). Returns false where it is not a function of `w`
// (Algorithm 2 to 1: the "last left" edges are not kept).
bool project(const Model& from, const Model& to, const std::uint8_t* w, std::uint8_t* out) {
  const WorldLayout& L = from.layout();
  const Graph& g = from.graph();
  const Rules& a = from.rules();
  const Rules& b = to.rules();
  if (a.algorithm == Algorithm::tree && b.algorithm == Algorithm::graph) return false;
  std::memcpy(out, w, L.bytes);
  if (a.algorithm == Algorithm::graph && b.algorithm == Algorithm::tree) {
    for (std::size_t i = 0; i < L.robots; ++i)
      for (Vertex v = 0; v < L.vertices; ++v) L.last_left(out, i, v) = kNoPort;
    for (Vertex v = 0; v < L.vertices; ++v) {
      if (v == g.root()) continue;
      for (std::size_t i = 0; i < L.robots; ++i) {
        const Port e = L.entrance(w, i, v);
        if (e != kNotVisited && e != kNoEntrance) {
          L.flags(out, g.first_slot(v) + e) |= kVertexEntrance;
          break;
        }
      }
    }
  }
  if (!a.compact_device && b.compact_device) {
    for (Vertex v = 0; v < L.vertices; ++v)
      for (Port p = 0; p < g.degree(v); ++p) {
        std::uint8_t& f = L.flags(out, g.first_slot(v) + p);
        bool entered = (f & kFinished) != 0;
        for (std::size_t i = 0; i < L.robots && !entered; ++i) entered = L.entrance(w, i, v) == p;
        if (entered) f |= kEntered;
      }
  } else if (a.compact_device && !b.compact_device) {
    for (std::size_t s = 0; s < L.slots; ++s) L.flags(out, s) &= static_cast<std::uint8_t>(~kEntered);
  }
  return true;
}

// Copies the counterpart's world out of the monitor into c.shadow.
void assemble(const Model& model, checker::ConstMonitor monitor, Cache& c) {
  const WorldLayout& L = model.layout();
  std::memcpy(c.shadow.data(), monitor.shared, L.robots_offset);
  for (std::size_t i = 0; i < model.robots(); ++i)
    std::memcpy(c.shadow.data() + L.robots_offset + i * L.block_bytes, monitor.robot(i), L.block_bytes);
}

// Copies a counterpart world into the monitor.
void scatter(const Model& model, const std::uint8_t* world, checker::Monitor monitor) {
  const WorldLayout& L = model.layout();
  std::memcpy(monitor.shared, world, L.robots_offset);
  for (std::size_t i = 0; i < model.robots(); ++i)
    std::memcpy(monitor.robot(i), world + L.robots_offset + i * L.block_bytes, L.block_bytes);
}

// Exact mode: fills the successors of (before, c.shadow) unless they are cached.
void successors(const Model& model, const std::uint8_t* before, Cache& c) {
  const std::size_t bytes = model.layout().bytes;
  if (c.key.size() == 2 * bytes && std::memcmp(c.key.data(), before, bytes) == 0 &&
      std::memcmp(c.key.data() + bytes, c.shadow.data(), bytes) == 0)
    return;
  c.key.assign(before, before + bytes);
  c.key.insert(c.key.end(), c.shadow.begin(), c.shadow.end());
  c.self_count = c.self_successors->count(before);
  c.other_moves.clear();
  c.other_worlds.clear();
  c.other_successors->for_each(c.shadow.data(), [&](std::span<const Port> move, std::span<const std::uint8_t> w) {
    c.other_moves.insert(c.other_moves.end(), move.begin(), move.end());
    c.other_worlds.insert(c.other_worlds.end(), w.begin(), w.end());
  });
}

// Fast mode: the projection of `before` and both successor counts, unless cached.
void projection(const Model& model, const std::uint8_t* before, Cache& c) {
  const std::size_t bytes = model.layout().bytes;
  if (c.last.size() == bytes && std::memcmp(c.last.data(), before, bytes) == 0) return;
  c.last.assign(before, before + bytes);
  c.projectable = project(*c.self, *c.other, before, c.projected.data());
  if (!c.projectable) return;
  c.fast_self_count = c.self_successors->count(before);
  c.fast_other_count = c.other_successors->count(c.projected.data());
}

// Returns the index of joint_move among the counterpart's successors, or npos.
std::size_t position_of(const Cache& c, std::span<const Port> joint_move) {
  const std::size_t k = joint_move.size();
  for (std::size_t s = 0; s < c.other_count(); ++s)
    if (std::equal(joint_move.begin(), joint_move.end(), c.other_moves.begin() + static_cast<std::ptrdiff_t>(s * k)))
      return s;
  return std::string::npos;
}

std::string move_text(std::span<const Port> joint_move) {
  std::string out;
  for (Port p : joint_move) out += (out.empty() ? "" : ",") + (p == kNoPort ? std::string("-") : std::to_string(p));
  return "(" + out + ")";
}

}  // namespace

std::string ExecutionEquivalence::not_applicable_reason(const Model& model) const {
  if (model.robots() > kMaxEquivalenceRobots)
    return fmt::format("k > {}: counting the successors in exact mode grows exponentially with k", kMaxEquivalenceRobots);
  if (!model.rules().timed() || model.rules().crash != 0)
    return "the claim compares synchronous executions without faults";
  return "the counterpart does not exist here (Algorithm 2 runs on trees only)";
}

void ExecutionEquivalence::start(const Model& model, const std::uint8_t*, checker::Monitor monitor) const {
  if (!monitor.exact) return;
  Cache& c = cache_for(this, model, *counterpart_(model));
  scatter(model, c.other->genesis().data(), monitor);
}

bool ExecutionEquivalence::step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
                                const std::uint8_t* after, checker::Monitor monitor) const {
  Cache& c = cache_for(this, model, *counterpart_(model));
  if (!monitor.exact) {
    // The induction on projections: the counterpart allows as many joint
    // moves from the projection of `before`, this one among them, and it
    // leads to the projection of `after`. A failure here is confirmed (or
    // not) by the search in exact mode.
    projection(model, before, c);
    if (!c.projectable || c.fast_self_count != c.fast_other_count) return false;
    if (!c.other_successors->find(c.projected.data(), joint_move, c.other_after.data())) return false;
    project(*c.self, *c.other, after, c.projected_after.data());
    return std::memcmp(c.other_after.data(), c.projected_after.data(), model.layout().bytes) == 0;
  }
  assemble(model, monitor, c);
  successors(model, before, c);
  const std::size_t s = position_of(c, joint_move);
  if (s == std::string::npos || c.self_count != c.other_count()) return false;
  scatter(model, c.other_worlds.data() + s * model.layout().bytes, monitor);
  return true;
}

std::string ExecutionEquivalence::explain_step(const Model& model, const std::uint8_t* before,
                                               std::span<const Port> joint_move, const std::uint8_t*,
                                               checker::ConstMonitor monitor) const {
  const Rules other = *counterpart_(model);
  Cache& c = cache_for(this, model, other);
  assemble(model, monitor, c);
  successors(model, before, c);
  const std::string self_name = model.rules().variant_name(), other_name = other.variant_name();
  const std::string self_alg = fmt::format("Algorithm {} {}", static_cast<int>(model.rules().algorithm), self_name);
  const std::string other_alg = fmt::format("Algorithm {} {}", static_cast<int>(other.algorithm), other_name);
  if (position_of(c, joint_move) == std::string::npos)
    return fmt::format("at time {} {} allows the joint move {}, {} does not", model.layout().time(before), self_alg,
                       move_text(joint_move), other_alg);
  return fmt::format("at time {} {} allows {} joint moves, {} allows {}", model.layout().time(before), self_alg,
                     c.self_count, other_alg, c.other_count());
}

}  // namespace mrdfs::properties
