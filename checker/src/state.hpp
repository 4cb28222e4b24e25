// The layout of one search state, shared by the timed and the untimed search.
//
// A state is the world's bytes followed by the monitors that are part of its
// identity (properties in exact mode, or whose monitor cannot be joined):
// their shared parts, then per robot their robot parts. The join monitors
// (docs/checker.md, "Monitors") follow, outside the identity: shared parts,
// then per robot. Only the identity is hashed and compared; the join part of
// merged histories is joined.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "mrdfs/checker/property.hpp"

namespace mrdfs::checker {

struct StateLayout {
  std::size_t world_bytes = 0;
  std::size_t robots = 0;
  std::size_t block_bytes = 0;     // the world's robot block
  std::size_t robots_offset = 0;   // of the world's robot blocks
  // Identity monitors.
  std::size_t id_shared_offset = 0;
  std::size_t id_robot_offset = 0;
  std::size_t id_robot_stride = 0;
  std::size_t identity_bytes = 0;  // world + identity monitors
  // Join monitors.
  std::size_t join_shared_offset = 0;
  std::size_t join_robot_offset = 0;
  std::size_t join_robot_stride = 0;
  std::size_t bytes = 0;           // identity + join monitors
  // Per property: whether it applies, whether its monitor is in the identity,
  // its join, and where its parts are.
  struct Slot {
    bool applies = false;
    bool in_identity = false;
    MonitorJoin join = MonitorJoin::bitwise_or;
    std::size_t shared_at = 0, shared_bytes = 0;  // offset inside its region
    std::size_t robot_at = 0, robot_bytes = 0;    // offset inside its robot stride
  };
  std::vector<Slot> slots;

  // Lays out the states of `model` for `properties`; `exact`: every monitor
  // in the identity, in exact mode.
  StateLayout(const Model& model, std::span<const Property* const> properties, bool exact);
  StateLayout() = default;

  Monitor monitor(std::uint8_t* state, std::size_t p, bool exact) const {
    const Slot& s = slots[p];
    if (s.in_identity)
      return Monitor{state + id_shared_offset + s.shared_at, state + id_robot_offset + s.robot_at, id_robot_stride,
                     exact};
    return Monitor{state + join_shared_offset + s.shared_at, state + join_robot_offset + s.robot_at,
                   join_robot_stride, false};
  }
  ConstMonitor monitor(const std::uint8_t* state, std::size_t p, bool exact) const {
    return monitor(const_cast<std::uint8_t*>(state), p, exact);
  }
  bool has_join() const { return bytes != identity_bytes; }
};

// Joins the join-monitor part of `from` into `into` (both full states).
void join_monitors(const StateLayout& layout, const std::uint8_t* from, std::uint8_t* into);

// Returns true iff joining `from` into `into` would change `into`.
bool join_changes(const StateLayout& layout, const std::uint8_t* from, const std::uint8_t* into);

// Returns a 64-bit hash of `bytes` bytes (multiply-rotate over 8-byte words).
std::uint64_t hash_bytes(const std::uint8_t* p, std::size_t bytes);

// The open-addressing tables of both searches: slots hold state indices
// (kEmptySlot: free), probed linearly from the state's hash. Rebuilds `table`
// with `capacity` slots (a power of two) from the hashes of states 0..size-1.
inline constexpr std::uint32_t kEmptySlot = 0xFFFFFFFFu;
void rebuild_table(std::vector<std::uint32_t>& table, std::size_t& mask, std::size_t capacity,
                   const std::uint64_t* hashes, std::uint32_t size);

}  // namespace mrdfs::checker
