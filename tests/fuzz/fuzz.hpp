// What every fuzz target shares: the input as text, and the one rule of
// this suite's readers under fuzzing: a reader returns, or throws InputError
// (bad input, exit 2); anything else (another exception, a crash, a
// sanitizer report, a hang, a broken round trip) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "mrdfs/model/errors.hpp"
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

// The graph readers' rule: read(text) returns a graph or throws InputError,
// and a graph it returns reads back `same` after write.
template <class Read, class Write, class Same>
int round_trip(const std::string& text, Read read, Write write, Same same) {
  std::optional<Graph> g;
  try {
    std::istringstream in(text);
    g = read(in, "fuzz");
  } catch (const InputError&) {
    return 0;
  }
  std::ostringstream out;
  write(out, *g);
  std::istringstream again(out.str());
  require(same(read(again, "written"), *g), "a graph written does not read back the same");
  return 0;
}

}  // namespace mrdfs::fuzz
