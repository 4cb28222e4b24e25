// Exact execution counts (see count.hpp).
#include "mrdfs/checker/count.hpp"

#include <stdexcept>

namespace mrdfs::checker {

boost::multiprecision::cpp_int Count::to_big(Uint128 n) {
  boost::multiprecision::cpp_int high = static_cast<std::uint64_t>(n >> 64);
  return (high << 64) + static_cast<std::uint64_t>(n);
}

Count& Count::operator+=(const Count& other) {
  if (kind_ == Kind::uncounted || other.kind_ == Kind::uncounted) {
    *this = uncounted();
  } else if (kind_ == Kind::infinite || other.kind_ == Kind::infinite) {
    *this = infinite();
  } else {
    value_ += other.value_;
  }
  return *this;
}

std::string Count::text() const {
  switch (kind_) {
    case Kind::finite: return value_.str();
    case Kind::infinite: return "infinite";
    case Kind::uncounted: return "not counted";
  }
  return "";
}

Count Count::parse(const std::string& text) {
  if (text == "infinite") return infinite();
  if (text == "not counted") return uncounted();
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("not an execution count: \"" + text + "\"");
  return Count(boost::multiprecision::cpp_int(text));
}

}  // namespace mrdfs::checker
