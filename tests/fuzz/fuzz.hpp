// What every fuzz target shares: the input as text, and the one rule of
// this suite's readers under fuzzing: a reader returns, or throws InputError
// (bad input, exit 2); anything else (another exception, a crash, a
// sanitizer report, a hang, a broken round trip) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Aborts (a finding) with `what` if `holds` is false.
inline void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

// Returns true iff a and b are the same rooted graph with the same ports.
inline bool same_graph(const Graph& a, const Graph& b) { return a == b; }

}  // namespace mrdfs::fuzz
