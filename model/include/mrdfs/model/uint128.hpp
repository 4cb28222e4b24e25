// A 128-bit unsigned integer (GCC/Clang extension), for exact execution counts
// and exact comparisons of rationals.
#pragma once

#include <string>

namespace mrdfs {

__extension__ typedef unsigned __int128 Uint128;

// Returns the decimal digits of x.
inline std::string to_string(Uint128 x) {
  if (x == 0) return "0";
  std::string s;
  while (x > 0) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(x % 10)));
    x /= 10;
  }
  return s;
}

}  // namespace mrdfs
