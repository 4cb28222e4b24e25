// Checkpoints of a sweep: what a long run has finished, written as it goes
// so that a killed run can be continued (`mrdfs verify --checkpoint FILE`,
// `--resume FILE`).
//
// A checkpoint is a report (docs/report-format.md) of the finished instances
// only, with one more key, "checkpoint", listing which instances of the feed
// they are. An instance is finished when all its searches ended on their own
// or at the state limit; one stopped by the time limit or a signal is left
// out and searched again on resume (its layered search continuing from the
// window of layers it wrote, layer_checkpoint.hpp). Since a sweep's report is the merge of
// its instances' reports (sweep.hpp), a resumed run's final report is the one
// an uninterrupted run writes. Writing a checkpoint as JSON and reading it
// back are the report's (report/: checkpoint_json in report.hpp,
// read_checkpoint in report_reader.hpp).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::checker {

// A set of instance indices, kept as disjoint half-open ranges, since a
// sweep finishes its instances nearly in order.
class PositionSet {
 public:
  // Adds p; does nothing if it is already there.
  void insert(std::uint64_t p);
  // Adds [begin, end); returns false (and adds nothing) if it overlaps the set.
  bool insert_range(std::uint64_t begin, std::uint64_t end);
  bool contains(std::uint64_t p) const;
  // Returns the number of indices in the set.
  std::uint64_t size() const { return size_; }
  // The ranges, begin -> end, disjoint and not touching, in order.
  const std::map<std::uint64_t, std::uint64_t>& ranges() const { return ranges_; }

 private:
  std::map<std::uint64_t, std::uint64_t> ranges_;
  std::uint64_t size_ = 0;
};

// The finished part of a sweep.
struct SweepCheckpoint {
  SweepReport finished;  // the merge of the finished instances' reports
  // Their indices within the shard: position / shard_count (positions of the
  // shard are shard_index + i * shard_count).
  PositionSet done;
};

// Returns the differences between the settings of two reports (a checkpoint
// and the run that wants to continue it, or two shards): one line per setting
// ("--robots: 1,2,3 in the checkpoint, 1,2 in this run", with the names
// given), empty if they agree.
std::vector<std::string> settings_differences(const SweepReport& a, const SweepReport& b,
                                              const std::vector<std::string>& specs_a,
                                              const std::vector<std::string>& specs_b, std::string_view name_a,
                                              std::string_view name_b);

}  // namespace mrdfs::checker
