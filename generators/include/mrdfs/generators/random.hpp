// Portable random sampling for the seeded families.
//
// Every random family draws from std::mt19937_64, whose output sequence the C++
// standard fixes for a given seed. The standard's distributions
// (std::uniform_int_distribution and friends) are not fixed: libstdc++, libc++
// and MSVC turn the same engine output into different numbers. So the families
// never use them; they sample only through the functions below, which are
// defined here bit for bit, and the same seed gives the same instance on every
// platform.
#pragma once

#include <cstdint>
#include <random>

namespace mrdfs::generators {

using RandomEngine = std::mt19937_64;

// Returns an integer drawn uniformly from 0..bound-1 (bound >= 1), by rejecting
// the engine outputs below 2^64 mod bound and reducing the rest modulo bound.
std::uint64_t uniform_below(RandomEngine& engine, std::uint64_t bound);

// Returns true with probability numerator/denominator (0 < denominator).
bool bernoulli(RandomEngine& engine, std::uint64_t numerator, std::uint64_t denominator);

}  // namespace mrdfs::generators
