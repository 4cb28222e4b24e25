// Rooted unlabelled trees by canonical level sequences (Beyer and Hedetniemi,
// SIAM J. Comput. 9(4), 1980, "Constant time generation of rooted trees"),
// and their number by the recurrence of OEIS A000081 (Cayley; Otter 1948).
#include "mrdfs/generators/rooted_trees.hpp"

#include <string>

#include "mrdfs/generators/port_conventions.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

RootedTreeEnumerator::RootedTreeEnumerator(std::size_t edges) : level_(edges + 1) {
  for (std::size_t i = 0; i <= edges; ++i) level_[i] = static_cast<std::uint32_t>(i);
}

bool RootedTreeEnumerator::advance() {
  // Beyer–Hedetniemi successor, with the root at level 0: p is the last vertex
  // not adjacent to the root, q its parent; the subtree pattern of q from p on
  // is copied over the tail. At the star no such p exists.
  const std::size_t n = level_.size();
  std::size_t p = n - 1;
  while (p > 0 && level_[p] <= 1) --p;
  if (p == 0) return false;
  std::size_t q = p - 1;
  while (level_[q] != level_[p] - 1) --q;
  const std::size_t shift = p - q;
  for (std::size_t i = p; i < n; ++i) level_[i] = level_[i - shift];
  return true;
}

Graph RootedTreeEnumerator::tree() const {
  // In preorder the parent of vertex i is the latest earlier vertex one level up.
  std::vector<Vertex> parent(level_.size(), 0);
  std::vector<Vertex> latest_at_level(level_.size(), 0);
  for (std::size_t i = 1; i < level_.size(); ++i) {
    parent[i] = latest_at_level[level_[i] - 1];
    latest_at_level[level_[i]] = static_cast<Vertex>(i);
  }
  return rooted_tree_from_parents(parent, 0, "trees:e=" + std::to_string(edges()));
}

namespace {

__extension__ typedef unsigned __int128 Wide;

// A000081(1..m) for every m whose value fits in 64 bits. With a(n) = 0 for
// n = 0: n·a(n+1) = sum over k = 1..n of (sum over d | k of d·a(d)) · a(n-k+1).
// While a(n) < 2^64 every term is below n·a(n+1) < 2^74, so 128 bits suffice.
std::vector<std::uint64_t> a000081_table() {
  std::vector<std::uint64_t> a{0, 1};
  std::vector<Wide> divisor_sum{0, 1};  // divisor_sum[k] = sum over d | k of d·a(d)
  for (std::size_t n = 1;; ++n) {
    Wide total = 0;
    for (std::size_t k = 1; k <= n; ++k) total += divisor_sum[k] * a[n - k + 1];
    const Wide next = total / n;
    if (next > static_cast<Wide>(UINT64_MAX)) return a;
    a.push_back(static_cast<std::uint64_t>(next));
    Wide sum = 0;
    for (std::size_t d = 1; d <= n + 1; ++d)
      if ((n + 1) % d == 0) sum += static_cast<Wide>(d) * a[d];
    divisor_sum.push_back(sum);
  }
}

}  // namespace

std::optional<std::uint64_t> rooted_tree_count(std::size_t edges) {
  static const std::vector<std::uint64_t> table = a000081_table();
  if (edges + 1 >= table.size()) return std::nullopt;
  return table[edges + 1];
}

}  // namespace mrdfs::generators
