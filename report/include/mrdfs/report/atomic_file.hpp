// Files written whole or not at all (`--json`, `--checkpoint`, certificates,
// pages): a run that is interrupted, or fails while writing, leaves the file
// it replaces as it was and no half-written one.
#pragma once

#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

namespace mrdfs {

// Writes a file atomically (AtomicFile): `write` fills it, and it is in
// place only if `write` returns normally; `path` "-" writes to stdout
// (--json -). Throws InputError if the file cannot be written.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// An output file, written whole or not at all where the file system allows.
// The path is resolved first: symbolic links are followed (the target gets
// the new content, the link stays), then
// - a regular file, or a path that does not exist yet, is written under a
//   temporary name next to it (TARGET.partial.PID) and renamed into place by
//   commit(); removed if never committed, so an interrupted run leaves nothing
//   half-written. The file replaced keeps its permission bits. Temporary files
//   of processes that no longer run (killed by SIGKILL while writing) are
//   removed when the next one is made for the same target;
// - a character device (/dev/null, a terminal) or a FIFO is written through,
//   without renaming, as is a descriptor of this process (/dev/stdout,
//   /dev/stderr, /dev/fd/N, /proc/self/fd/N: written to the descriptor
//   itself, in order with what the program prints there);
// - anything else (a directory, a socket, a block device) is refused.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return *stream_; }
  void commit();

 private:
  std::string path_, target_, temporary_;
  std::ofstream out_;                     // the temporary file
  std::unique_ptr<std::streambuf> through_buffer_;
  std::unique_ptr<std::ostream> through_;  // a device, a FIFO or a descriptor
  std::ostream* stream_ = nullptr;
  int descriptor_ = -1;  // opened here, for a device or a FIFO
  bool committed_ = false;
};

// Checks, before any work, that `path` can be written as an AtomicFile:
// resolved as above, its directory writable (a temporary file is made and
// removed there), or the device, FIFO or descriptor open for writing. Throws
// InputError naming the option and the path.
void check_output(const std::string& option, const std::string& path);

// Throws InputError if two of the outputs (option, path) name the same file
// (after symbolic links; devices, FIFOs and descriptors may be shared), e.g.
// --json F --checkpoint F. Empty paths are left out.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Creates the directory (and parents) or throws InputError.
void make_directory(const std::string& path);

}  // namespace mrdfs
