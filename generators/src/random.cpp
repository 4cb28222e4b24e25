// Portable sampling from std::mt19937_64 (see random.hpp for why the standard
// distributions are not used).
#include "mrdfs/generators/random.hpp"

#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

std::uint64_t uniform_below(RandomEngine& engine, std::uint64_t bound) {
  MRDFS_INVARIANT(bound >= 1, "uniform_below needs a positive bound");
  // 2^64 mod bound, computed in 64-bit arithmetic: the outputs below it are the
  // incomplete last block of residues and would bias the result.
  const std::uint64_t threshold = (0 - bound) % bound;
  for (;;) {
    const std::uint64_t x = engine();
    if (x >= threshold) return x % bound;
  }
}

bool bernoulli(RandomEngine& engine, std::uint64_t numerator, std::uint64_t denominator) {
  return uniform_below(engine, denominator) < numerator;
}

}  // namespace mrdfs::generators
