// Checkpoints of one layered search: the window of layers of a search cut
// short in the middle of a large instance, written at a layer boundary, so
// that `mrdfs verify --resume` continues that search from the layer where it
// stopped instead of searching the instance again (issue 21, item 1).
//
// A sweep's checkpoint (checkpoint.hpp) records the finished instances; an
// instance cut short by a signal or the time limit is searched again on
// resume. With layer checkpoints on (SweepOptions::layer_checkpoints), its
// layered search first finishes the layer it is expanding, then writes what
// the rest of the search needs (the layers not yet expanded, with their
// states, exact counts and first reaches; the parent links of every layer
// expanded; what each property has seen; the counters) to a snapshot file of
// its own, and the resumed search reads it back and goes on from there: the
// same states, counts, verdicts and counterexamples as an uninterrupted run.
// A snapshot is also written at a layer boundary every `interval`, so that a
// run killed outright (SIGKILL) leaves one.
//
// Snapshots are zstd streams with zstd's content checksum: a damaged file is
// refused when it is read. Each carries the identity of its search (instance,
// robots, rules, reductions, claims, limits, state layout); a snapshot of
// another search is refused. Both refusals are InputError (exit code 2).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace mrdfs::checker {

// Writes a snapshot: the bytes given, compressed, to a temporary file that
// replaces `path` on commit() (written whole or not at all).
class SnapshotWriter {
 public:
  // Opens the temporary file beside `path`; throws InputError if it cannot.
  explicit SnapshotWriter(std::string path);
  ~SnapshotWriter();  // without commit(): the temporary file is removed
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;
  void put(const void* data, std::size_t bytes);
  // Ends the stream, syncs the file and renames it over `path`.
  void commit();

 private:
  void drain(bool end);
  std::string path_, partial_;
  int fd_ = -1;
  struct Stream;
  std::unique_ptr<Stream> stream_;
};

// Reads a snapshot back; every failure (a missing end, a bad checksum, not a
// zstd stream at all) is an InputError naming the file.
class SnapshotReader {
 public:
  explicit SnapshotReader(std::string path);
  ~SnapshotReader();
  SnapshotReader(const SnapshotReader&) = delete;
  SnapshotReader& operator=(const SnapshotReader&) = delete;
  void get(void* data, std::size_t bytes);
  // Requires the stream to end here, its checksum verified.
  void finish();
  const std::string& path() const { return path_; }

 private:
  bool fill();
  std::string path_;
  int fd_ = -1;
  struct Stream;
  std::unique_ptr<Stream> stream_;
};

// Where the layered searches of a run keep their snapshots: a directory,
// one file per search, named by the instance's position in the feed, the
// robot count and the reading.
class LayerCheckpoints {
 public:
  // Reads snapshots from `read_directory` (a resumed run's; may be empty:
  // none) and writes them to `write_directory` (created on first use);
  // `interval` between the periodic snapshots of a search (inf: only when it
  // is stopped).
  LayerCheckpoints(std::string read_directory, std::string write_directory, std::chrono::duration<double> interval);
  // Returns the file name of a search's snapshot.
  static std::string name(std::uint64_t position, std::size_t robots, const std::string& variant);
  // Returns the path to read the snapshot `name` from, or nullopt if there is none.
  std::optional<std::string> existing(const std::string& name) const;
  // Returns the number of snapshots in the read directory.
  std::size_t readable() const;
  // Returns the path to write the snapshot `name` to (creating the directory).
  std::string target(const std::string& name) const;
  // Removes the snapshot `name` from the write directory (a search that ended).
  void remove(const std::string& name) const;
  // Removes the write directory and every snapshot in it (a run that ended complete).
  void remove_all() const;
  std::chrono::duration<double> interval() const { return interval_; }

 private:
  std::string read_, write_;
  std::chrono::duration<double> interval_;
};

// What a layered search needs to checkpoint itself (SearchOptions::checkpoint).
struct SearchCheckpoint {
  const LayerCheckpoints* store = nullptr;
  std::string name;      // LayerCheckpoints::name(...)
  std::string instance;  // the instance's spec, for messages and the identity
};

}  // namespace mrdfs::checker
