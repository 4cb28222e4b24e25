// The collective operations of a distributed search (see exchange.hpp).
#include "mrdfs/checker/exchange.hpp"

#include <algorithm>

namespace mrdfs::checker {

bool Exchange::any(bool mine) {
  const std::uint8_t byte = mine ? 1 : 0;
  const std::vector<Bytes> all = all_gather(std::span<const std::uint8_t>(&byte, 1));
  return std::any_of(all.begin(), all.end(), [](const Bytes& b) { return !b.empty() && b[0] != 0; });
}

}  // namespace mrdfs::checker
