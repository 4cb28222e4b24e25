// Guards against a known miscompilation: g++ 12.2's SLP vectorizer at -O2/-O3
// turns (d[0]==255)+(d[1]==255)+(d[2]==255)+(d[3]==255) into 252 instead of 4.
// The model counts marks the same way (e.g. finished exits of a device), so a
// release build that gets this wrong must not pass its tests. The values come
// through a volatile so that the compiler cannot fold the sum away.
#include <gtest/gtest.h>

#include <cstdint>

namespace {

// Seen here (g++ 12.2.0-14+deb12u1, -O2 and -O3): 252 without
// -fno-tree-slp-vectorize, 4 with it. The sum is narrowed to uint8_t.
__attribute__((noinline)) std::uint8_t count_full(const std::uint8_t* d) {
  return static_cast<std::uint8_t>((d[0] == 255) + (d[1] == 255) + (d[2] == 255) + (d[3] == 255));
}

__attribute__((noinline)) std::uint8_t count_full8(const std::uint8_t* d) {
  return static_cast<std::uint8_t>(
      (d[0] == 255) + (d[1] == 255) + (d[2] == 255) + (d[3] == 255) + (d[4] == 255) +
      (d[5] == 255) + (d[6] == 255) + (d[7] == 255));
}

TEST(CompilerGuard, SumOfUint8ComparisonsIsNotMiscompiled) {
  volatile std::uint8_t source[8] = {255, 255, 255, 255, 255, 0, 255, 7};
  std::uint8_t d[8];
  for (int i = 0; i < 8; ++i) d[i] = source[i];
  EXPECT_EQ(count_full(d), 4u);
  EXPECT_EQ(count_full8(d), 6u);
  d[2] = 0;
  EXPECT_EQ(count_full(d), 3u);
}

#if !defined(__OPTIMIZE__)
#error "the compiler guard must be built with optimization, as the release build is"
#endif

}  // namespace
