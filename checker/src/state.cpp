// Search states: layout and join (see state.hpp).
#include "state.hpp"

#include <algorithm>

namespace mrdfs::checker {

StateLayout::StateLayout(const Model& model, std::span<const Property* const> properties, bool exact) {
  const WorldLayout& L = model.layout();
  world_bytes = L.bytes;
  robots = L.robots;
  block_bytes = L.block_bytes;
  robots_offset = L.robots_offset;
  std::size_t id_shared = 0, id_stride = 0, join_shared = 0, join_stride = 0;
  for (const Property* p : properties) {
    Slot s;
    s.applies = p->applies(model);
    if (s.applies) {
      s.in_identity = exact || p->exact_monitor();
      s.join = p->join();
      s.shared_bytes = exact ? p->exact_shared_monitor_bytes(model) : p->shared_monitor_bytes(model);
      s.robot_bytes = exact ? p->exact_robot_monitor_bytes(model) : p->robot_monitor_bytes(model);
      std::size_t& shared = s.in_identity ? id_shared : join_shared;
      std::size_t& stride = s.in_identity ? id_stride : join_stride;
      s.shared_at = shared;
      s.robot_at = stride;
      shared += s.shared_bytes;
      stride += s.robot_bytes;
    }
    slots.push_back(s);
  }
  id_shared_offset = world_bytes;
  id_robot_offset = id_shared_offset + id_shared;
  id_robot_stride = id_stride;
  identity_bytes = id_robot_offset + id_stride * robots;
  join_shared_offset = identity_bytes;
  join_robot_offset = join_shared_offset + join_shared;
  join_robot_stride = join_stride;
  bytes = join_robot_offset + join_stride * robots;
}

namespace {

// Calls f(offset, length, join) for every join-monitor region of a state.
template <class F>
void for_each_join_region(const StateLayout& layout, F&& f) {
  for (const StateLayout::Slot& s : layout.slots) {
    if (!s.applies || s.in_identity) continue;
    if (s.shared_bytes) f(layout.join_shared_offset + s.shared_at, s.shared_bytes, s.join);
    if (s.robot_bytes)
      for (std::size_t i = 0; i < layout.robots; ++i)
        f(layout.join_robot_offset + i * layout.join_robot_stride + s.robot_at, s.robot_bytes, s.join);
  }
}

}  // namespace

void join_monitors(const StateLayout& layout, const std::uint8_t* from, std::uint8_t* into) {
  for_each_join_region(layout, [&](std::size_t at, std::size_t n, MonitorJoin join) {
    if (join == MonitorJoin::bitwise_or)
      for (std::size_t b = 0; b < n; ++b) into[at + b] = static_cast<std::uint8_t>(into[at + b] | from[at + b]);
    else
      for (std::size_t b = 0; b < n; ++b) into[at + b] = std::max(into[at + b], from[at + b]);
  });
}

bool join_changes(const StateLayout& layout, const std::uint8_t* from, const std::uint8_t* into) {
  bool changes = false;
  for_each_join_region(layout, [&](std::size_t at, std::size_t n, MonitorJoin join) {
    for (std::size_t b = 0; b < n && !changes; ++b)
      changes = join == MonitorJoin::bitwise_or ? (from[at + b] & ~into[at + b]) != 0 : from[at + b] > into[at + b];
  });
  return changes;
}

std::uint64_t hash_bytes(const std::uint8_t* p, std::size_t bytes) {
  std::uint64_t h = 0x243F6A8885A308D3ull ^ bytes;
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
  }
  if (i < bytes) {
    std::uint64_t w = 0;
    std::memcpy(&w, p + i, bytes - i);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
  }
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return h;
}

void rebuild_table(std::vector<std::uint32_t>& table, std::size_t& mask, std::size_t capacity,
                   const std::uint64_t* hashes, std::uint32_t size) {
  table.assign(capacity, kEmptySlot);
  mask = capacity - 1;
  for (std::uint32_t i = 0; i < size; ++i) {
    std::size_t slot = hashes[i] & mask;
    while (table[slot] != kEmptySlot) slot = (slot + 1) & mask;
    table[slot] = i;
  }
}

}  // namespace mrdfs::checker
