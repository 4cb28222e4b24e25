// Rooted unlabelled trees by canonical level sequences (Beyer and Hedetniemi,
// SIAM J. Comput. 9(4), 1980, "Constant time generation of rooted trees"),
// and their number by the recurrence of OEIS A000081 (Cayley; Otter 1948).
#include "mrdfs/generators/rooted_trees.hpp"

#include <limits>
#include <mutex>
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

std::optional<std::uint64_t> rooted_tree_count(std::size_t edges) {
  const boost::multiprecision::cpp_int count = exact_rooted_tree_count(edges);
  if (count > std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return static_cast<std::uint64_t>(count);
}

boost::multiprecision::cpp_int exact_rooted_tree_count(std::size_t edges) {
  using Big = boost::multiprecision::cpp_int;
  // A000081(1..m), extended as asked and kept. With a(n) = 0 for n = 0:
  // n·a(n+1) = sum over k = 1..n of (sum over d | k of d·a(d)) · a(n-k+1).
  static std::mutex mutex;
  static std::vector<Big> a{0, 1};
  static std::vector<Big> divisor_sum{0, 1};  // divisor_sum[k] = sum over d | k of d·a(d)
  std::lock_guard<std::mutex> lock(mutex);
  while (a.size() <= edges + 1) {
    const std::size_t n = a.size() - 1;
    Big total = 0;
    for (std::size_t k = 1; k <= n; ++k) total += divisor_sum[k] * a[n - k + 1];
    a.push_back(total / n);
    Big sum = 0;
    for (std::size_t d = 1; d <= n + 1; ++d)
      if ((n + 1) % d == 0) sum += d * a[d];
    divisor_sum.push_back(std::move(sum));
  }
  return a[edges + 1];
}

}  // namespace mrdfs::generators
