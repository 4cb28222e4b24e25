// How much of a sweep is left, for the progress line of long runs
// (`mrdfs verify --progress`; docs/checker.md, "Long runs").
//
// Instances are far from alike. Within a spec the feed goes from small to
// large, and within one size from the path to the star (trees) or from sparse
// to dense (nauty's geng): the later instances take orders of magnitude more
// states than the earlier ones. A time left computed from the instances done
// per second is therefore wrong by as much (it said "under a minute" for 30
// minutes on graphs:n=7), and so is any average over the instances done.
//
// The estimate here is a lower bound on the states left, from what the run
// has measured and two assumptions that the feed's order makes hold on the
// exhaustive families (not a theorem: a family whose instances get cheaper
// along the feed would break them):
//   (a) an instance not yet searched of a size already begun takes at least
//       the mean states of that size's instances searched so far;
//   (b) an instance of a size not yet begun takes at least the mean of the
//       largest smaller size of its family begun so far.
// A size with no smaller size of its family measured has no bound: the
// estimate is then unknown, and says which. The time left is the bound
// divided by the states searched per second so far: a lower bound too, shown
// as "ETA > 1:23", never as a point estimate. The states of the search in
// progress are not seen until it ends (the engine reports a search when it
// is done), so neither are its layers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mrdfs::checker {

// Instances of one family and size (SweepReport's rows, without robots and
// variant), as many as the sweep (its shard) has.
struct InstanceClass {
  std::string family;
  std::size_t size = 0;
  std::uint64_t count = 0;
};

class SweepEstimate {
 public:
  // The sweep's instances by class (several of one family and size are
  // counted together).
  explicit SweepEstimate(const std::vector<InstanceClass>& classes);

  // Counts `instances` instances of (family, size) as done, with `states`
  // states searched in all: one that finished, or those of a resumed
  // checkpoint. A class not listed is ignored.
  void add(const std::string& family, std::size_t size, std::uint64_t instances, std::uint64_t states);

  // What is left: at least `states` states in the classes (a) or (b) bound;
  // `unknown` names the first class neither bounds ("graphs of size 5:
  // nothing of its family measured yet"), empty if there is none.
  struct Left {
    bool anything = false;  // some instance is left
    double states = 0;
    std::string unknown;
  };
  Left left() const;

  // Returns "ETA > 1:23" (the lower bound at `states_per_second`), with
  // " + unknown (WHY)" for the classes it cannot bound; "ETA unknown (WHY)"
  // when it bounds nothing above zero; "" when nothing is left.
  std::string eta_text(double states_per_second) const;

 private:
  struct Class {
    InstanceClass instances;
    std::uint64_t done = 0;
    double states = 0;  // of the instances done
  };
  // Returns the class whose mean states bound those of an instance of c from
  // below: c itself if begun (a), else the largest smaller size of its
  // family begun (b); null if there is none.
  const Class* basis_of(const Class& c) const;

  std::vector<Class> classes_;
};

// Returns seconds as "1:02:03" or "2:03".
std::string duration_text(double seconds);

}  // namespace mrdfs::checker
