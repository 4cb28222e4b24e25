// Canonical representatives of states under the search's reductions.
//
// robot-symmetry: robots are interchangeable, so a state is replaced by the
// one whose robot blocks (world block plus identity monitor bytes) are sorted.
// automorphisms: the root-fixing automorphisms of the instance map a state to
// an equivalent one (vertices, their ports and the port numbers stored in the
// devices and in the robots' memories are renamed together); the state is
// replaced by one of its images, found by sorting interchangeable sibling
// subtrees of a tree by their contents, or by descending along the group's
// generators on other graphs, alternating with the robot sort.
//
// The representative need not be unique for the counts to stay exact: any
// function that maps a state into its own orbit keeps, for every orbit, the
// sum of the counts of the states stored for it equal to the number of
// concrete histories into the orbit (docs/checker.md, "Reductions"). A
// complete canonical form only merges more. The symmetry applied is returned,
// so that a counterexample found on representatives can be mapped back to a
// concrete execution.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "state.hpp"

namespace mrdfs::checker {

class Automorphisms;

class Canonicalizer {
 public:
  // `automorphisms`: use the root-fixing automorphisms of model's graph; on a
  // tree they are found from its shape, elsewhere `generators` generate them
  // (each maps vertex v to generators[g][v]; none: no automorphism reduction
  // on that graph). Requires layout, properties and model to outlive it.
  Canonicalizer(const Model& model, const StateLayout& layout, std::span<const Property* const> properties,
                bool robot_symmetry, bool automorphisms, std::span<const std::vector<Vertex>> generators);
  ~Canonicalizer();
  Canonicalizer(const Canonicalizer&) = delete;
  Canonicalizer& operator=(const Canonicalizer&) = delete;

  // Writes into `to` (layout.bytes) the representative of state `from`, its
  // join monitors mapped alike. `from` and `to` do not overlap.
  void canonicalize(const std::uint8_t* from, std::uint8_t* to);

  // The same, and `applied` receives the symmetry applied: to = applied(from).
  // (Slower: for reading counterexamples back.)
  void canonicalize_tracked(const std::uint8_t* from, std::uint8_t* to, Symmetry& applied);

  // Returns true iff some reduction is on.
  bool active() const { return active_; }

  // Applies `symmetry` to the state `from`, writing `to` (a full state).
  void apply(const Symmetry& symmetry, const std::uint8_t* from, std::uint8_t* to);

 private:
  friend class Automorphisms;
  void sort_robots(const std::uint8_t* from, std::uint8_t* to);

  const Model& model_;
  const StateLayout& layout_;
  std::span<const Property* const> properties_;
  bool robot_symmetry_;
  bool active_;
  std::unique_ptr<Automorphisms> graphs_;  // the automorphism machinery, if any
  Symmetry last_;    // robot_from: the last robot sort; with automorphisms and tracking: all
  bool tracking_ = false;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> scratch_, scratch2_;
};

// Returns the composition: first `inner`, then `outer`.
Symmetry compose(const Symmetry& outer, const Symmetry& inner);

// Returns the inverse of `symmetry`.
Symmetry inverse(const Symmetry& symmetry);

// Maps a joint move from the state X to the joint move from symmetry(X).
// The ports of a joint move are announced where the robots stand after the
// step: `after_world` is X's successor by that joint move.
std::vector<Port> map_joint_move(const Model& model, const Symmetry& symmetry, const std::uint8_t* after_world,
                                 std::span<const Port> joint_move);

// Maps an event of the state X to the event of symmetry(X).
Event map_event(const Model& model, const Symmetry& symmetry, const std::uint8_t* from_world, const Event& event);

// Maps a port slot of X to its slot in symmetry(X) (kNoSlot stays).
std::uint32_t map_slot(const Symmetry& symmetry, std::uint32_t slot);

// Returns the identity symmetry of the model.
Symmetry identity_symmetry(const Model& model);

}  // namespace mrdfs::checker
