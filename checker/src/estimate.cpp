// The lower bound on what a sweep has left (see estimate.hpp).
#include "mrdfs/checker/estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mrdfs::checker {

SweepEstimate::SweepEstimate(const std::vector<InstanceClass>& classes) {
  for (const InstanceClass& c : classes) {
    auto same = std::find_if(classes_.begin(), classes_.end(), [&](const Class& k) {
      return k.instances.family == c.family && k.instances.size == c.size;
    });
    if (same != classes_.end())
      same->instances.count += c.count;
    else
      classes_.push_back(Class{c, 0, 0});
  }
}

void SweepEstimate::add(const std::string& family, std::size_t size, std::uint64_t instances, std::uint64_t states) {
  for (Class& c : classes_)
    if (c.instances.family == family && c.instances.size == size) {
      c.done += instances;
      c.states += static_cast<double>(states);
      return;
    }
}

const SweepEstimate::Class* SweepEstimate::basis_of(const Class& c) const {
  if (c.done > 0) return &c;  // (a)
  const Class* best = nullptr;  // (b)
  for (const Class& k : classes_)
    if (k.instances.family == c.instances.family && k.instances.size < c.instances.size && k.done > 0 &&
        (!best || k.instances.size > best->instances.size))
      best = &k;
  return best;
}

SweepEstimate::Left SweepEstimate::left() const {
  Left out;
  for (const Class& c : classes_) {
    if (c.done >= c.instances.count) continue;
    out.anything = true;
    if (const Class* basis = basis_of(c))
      out.states += static_cast<double>(c.instances.count - c.done) * (basis->states / static_cast<double>(basis->done));
    else if (out.unknown.empty())
      out.unknown = fmt::format("{} of size {}: nothing of its family measured yet", c.instances.family,
                                c.instances.size);
  }
  return out;
}

std::string SweepEstimate::eta_text(double states_per_second) const {
  const Left l = left();
  if (!l.anything) return "";
  if (!(states_per_second > 0) || !(l.states > 0))
    return "ETA unknown (" + (l.unknown.empty() ? std::string("nothing measured takes time yet") : l.unknown) + ")";
  const std::string bound = "ETA > " + duration_text(l.states / states_per_second);
  return l.unknown.empty() ? bound : bound + " + unknown (" + l.unknown + ")";
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds >= 1e9) return "a very long time";
  const auto s = static_cast<std::uint64_t>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace mrdfs::checker
