// An exact number of executions, of any size.
//
// Synchronous counts fit 128 bits on the instances the suite reaches;
// asynchronous ones do not (interleavings multiply), so a count is a
// Boost.Multiprecision integer once it outgrows 128 bits. A state space with a
// reachable cycle has infinitely many executions, and a reduction that does
// not preserve counts (partial-order reduction) leaves them uncounted: both
// are counts too, so that a report can say so instead of printing a wrong
// number. Sums follow: anything plus "not counted" is "not counted", a finite
// count plus "infinite" is "infinite".
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <string>

#include "mrdfs/model/uint128.hpp"

namespace mrdfs::checker {

class Count {
 public:
  enum class Kind : unsigned char { finite, infinite, uncounted };

  Count() = default;
  Count(Uint128 n) : value_(to_big(n)) {}  // NOLINT: a count is a number
  explicit Count(boost::multiprecision::cpp_int n) : value_(std::move(n)) {}

  // Returns the count of a space with a reachable cycle.
  static Count infinite() { return Count(Kind::infinite); }
  // Returns the count of a search whose reduction does not preserve counts.
  static Count uncounted() { return Count(Kind::uncounted); }

  Kind kind() const { return kind_; }
  bool finite() const { return kind_ == Kind::finite; }
  // Requires finite().
  const boost::multiprecision::cpp_int& value() const { return value_; }

  Count& operator+=(const Count& other);
  friend Count operator+(Count a, const Count& b) { return a += b; }
  friend bool operator==(const Count& a, const Count& b) { return a.kind_ == b.kind_ && a.value_ == b.value_; }

  // Returns the decimal digits, "infinite" or "not counted".
  std::string text() const;
  // Parses what text() writes; throws std::invalid_argument otherwise.
  static Count parse(const std::string& text);

 private:
  explicit Count(Kind kind) : kind_(kind) {}
  static boost::multiprecision::cpp_int to_big(Uint128 n);

  Kind kind_ = Kind::finite;
  boost::multiprecision::cpp_int value_ = 0;
};

inline std::string to_string(const Count& count) { return count.text(); }

}  // namespace mrdfs::checker
