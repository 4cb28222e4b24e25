// The connected graphs on n vertices, one per isomorphism class, read from
// nauty's geng running as a subprocess (`nauty-geng -cq n`, graph6 on its
// standard output), in geng's order.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdio>

#include "mrdfs/generators/graph_io.hpp"

namespace mrdfs::generators {

class ConnectedGraphStream {
 public:
  // Prepares to run geng for `vertices` vertices; geng starts at the first next().
  explicit ConnectedGraphStream(std::size_t vertices) : vertices_(vertices) {}
  ConnectedGraphStream(ConnectedGraphStream&& other) noexcept;
  ConnectedGraphStream& operator=(ConnectedGraphStream&& other) noexcept;
  ConnectedGraphStream(const ConnectedGraphStream&) = delete;
  ConnectedGraphStream& operator=(const ConnectedGraphStream&) = delete;
  // Stops geng if it is still running.
  ~ConnectedGraphStream();

  // Reads the next graph in geng's order into `out`; false at the end. Throws
  // std::runtime_error if geng cannot be started or does not exit cleanly.
  bool next(Graph6& out);

 private:
  void start();
  void finish();
  void stop() noexcept;

  std::size_t vertices_;
  pid_t pid_ = -1;
  std::FILE* output_ = nullptr;
  bool ended_ = false;
  char* line_ = nullptr;
  std::size_t line_capacity_ = 0;
};

}  // namespace mrdfs::generators
