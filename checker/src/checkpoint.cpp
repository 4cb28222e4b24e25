// Checkpoints of a sweep (see checkpoint.hpp): the set of finished
// instances and the settings a resumed run must share
// with the run it continues.
#include "mrdfs/checker/checkpoint.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>

namespace mrdfs::checker {

void PositionSet::insert(std::uint64_t p) {
  if (contains(p)) return;
  insert_range(p, p + 1);
}

bool PositionSet::insert_range(std::uint64_t begin, std::uint64_t end) {
  if (begin >= end) return true;
  // The first range that ends at or after begin: it and the ones after it
  // either overlap [begin, end), touch it, or lie beyond.
  auto it = ranges_.upper_bound(begin);
  if (it != ranges_.begin() && std::prev(it)->second > begin) return false;
  if (it != ranges_.end() && it->first < end) return false;
  size_ += end - begin;
  if (it != ranges_.begin() && std::prev(it)->second == begin) {
    begin = std::prev(it)->first;
    ranges_.erase(std::prev(it));
  }
  if (it != ranges_.end() && it->first == end) {
    end = it->second;
    ranges_.erase(it);
  }
  ranges_[begin] = end;
  return true;
}

bool PositionSet::contains(std::uint64_t p) const {
  auto it = ranges_.upper_bound(p);
  return it != ranges_.begin() && std::prev(it)->second > p;
}

std::vector<std::string> settings_differences(const SweepReport& a, const SweepReport& b,
                                              const std::vector<std::string>& specs_a,
                                              const std::vector<std::string>& specs_b, std::string_view name_a,
                                              std::string_view name_b) {
  std::vector<std::string> out;
  auto differ = [&](std::string_view setting, const std::string& x, const std::string& y) {
    if (x != y) out.push_back(fmt::format("{}: {} in {}, {} in {}", setting, x, name_a, y, name_b));
  };
  auto claims = [](const SweepReport& r) {
    std::vector<std::string> ids;
    for (const ClaimTotals& t : r.claims) ids.push_back(t.id);
    return fmt::format("{}", fmt::join(ids, ","));
  };
  auto list = [](const auto& items, std::string_view separator) {
    return fmt::format("{}", fmt::join(items, separator));
  };
  differ("mode", a.mode, b.mode);
  differ("specs", list(specs_a, " "), list(specs_b, " "));
  differ("--robots", list(a.robots, ","), list(b.robots, ","));
  differ("--variant", list(a.variants, ","), list(b.variants, ","));
  differ("--claims", claims(a), claims(b));
  differ("--reductions", a.reductions.names(), b.reductions.names());
  differ("--max-states", std::to_string(a.max_states), std::to_string(b.max_states));
  differ("--shard", fmt::format("{}/{}", a.shard_index, a.shard_count), fmt::format("{}/{}", b.shard_index, b.shard_count));
  differ("--tightness", list(a.tightness_measures, ","), list(b.tightness_measures, ","));
  return out;
}

}  // namespace mrdfs::checker
