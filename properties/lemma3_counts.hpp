// Shared by the two readings of Lemma 3's decreasing branching property:
// the robot counts of a vertex's outgoing edges on a tree.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tree_usage.hpp"

namespace mrdfs::properties {

// Returns the outgoing edges' robot counts of v, sorted descending.
inline std::vector<std::uint32_t> outgoing_counts(const TreeUsage& usage, Vertex v) {
  std::vector<std::uint32_t> c;
  for (Vertex child : usage.children[v]) c.push_back(usage.robots_at[child]);
  std::sort(c.begin(), c.end(), std::greater<>());
  return c;
}

inline std::string counts_text(const std::vector<std::uint32_t>& c) {
  return fmt::format("{}", fmt::join(c, ","));
}

// The literal statement at one vertex: a violated i, or -1.
inline long statement_violation(std::uint32_t j, const std::vector<std::uint32_t>& c) {
  for (std::uint32_t i = 0; i < j; ++i) {
    std::size_t at_least = static_cast<std::size_t>(std::count_if(c.begin(), c.end(), [&](std::uint32_t x) { return x >= j - i; }));
    if (at_least > i + 1) return i;
  }
  return -1;
}

// The proof's bound at one vertex: a violated a (1-based), or 0.
inline std::size_t proof_violation(std::uint32_t j, const std::vector<std::uint32_t>& c) {
  for (std::size_t a = 1; a <= c.size(); ++a) {
    const std::int64_t bound = std::max<std::int64_t>(static_cast<std::int64_t>(j) - static_cast<std::int64_t>(a) + 1, 1);
    if (c[a - 1] > bound) return a;
  }
  return 0;
}

}  // namespace mrdfs::properties
