// Fuzzes the instance language (generators/src/spec_syntax.cpp,
// family_table.cpp, instance_streams.cpp): one spec per line of the input is
// parsed, and, if every number in it is at most 6, up to three instances are
// drawn (the language allows instances of up to 10^6 vertices, which take
// seconds to build under the sanitizers: `nary:N=88,r=3` is 689,306 vertices,
// built in 1.1 s by the release build, and nary:N=8,r=6 (299,593 vertices)
// took the fuzz build more than 10 s: the first two runs called them time-outs).
// Specs that name files or nauty's graphs are left out: `file:` reads the disk
// and `graphs` runs geng as a subprocess, neither of which a fuzzer should do a
// million times; their syntax is the same split_spec and parse_range as every
// other family's.
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  const std::string text = fuzz::text(data, size);
  if (text.find("file") != std::string::npos || text.find("graphs") != std::string::npos) return 0;
  std::vector<std::string> specs;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) specs.push_back(line);
  if (specs.empty() || specs.size() > 8) return 0;
  bool small = true;
  for (std::size_t i = 0; i < text.size();) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    small = small && (end - i > 2 ? false : std::stoul(text.substr(i, end - i)) <= 6);
    i = end;
  }
  try {
    generators::InstanceSource source = generators::InstanceSource::parse(specs);
    generators::Instance instance;
    for (int drawn = 0; small && drawn < 3 && source.next(instance); ++drawn)
      fuzz::require(instance.graph.vertex_count() >= 1, "an instance without vertices");
  } catch (const InputError&) {
  }
  return 0;
}
