// Splitting instance specs and reading their numbers and ranges (see
// spec_syntax.hpp).
#include "spec_syntax.hpp"

#include <charconv>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

void spec_error(std::string_view spec, std::string_view problem, std::string_view expected) {
  throw InputError(std::string(spec) + ": " + std::string(problem) + " (expected " +
                   std::string(expected) + ")");
}

SpecSyntax split_spec(std::string_view spec) {
  SpecSyntax syntax;
  syntax.text = std::string(trim(spec));
  if (syntax.text.empty())
    spec_error("''", "empty instance spec", "FAMILY[:ITEM,...], e.g. trees:e=1..8");
  const auto colon = syntax.text.find(':');
  syntax.family = std::string(trim(std::string_view(syntax.text).substr(0, colon)));
  if (colon == std::string::npos) return syntax;
  syntax.rest = std::string(trim(std::string_view(syntax.text).substr(colon + 1)));
  if (syntax.rest.empty()) return syntax;
  std::string_view rest = syntax.rest;
  for (;;) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    if (item.empty())
      spec_error(syntax.text, "empty item between commas", "NAME=N, NAME=A..B or FLAG");
    const auto equals = item.find('=');
    SpecItem parsed;
    parsed.key = std::string(trim(item.substr(0, equals)));
    if (parsed.key.empty())
      spec_error(syntax.text, "'" + std::string(item) + "' has no name before '='", "NAME=N");
    if (equals != std::string_view::npos) parsed.value = std::string(trim(item.substr(equals + 1)));
    syntax.items.push_back(std::move(parsed));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return syntax;
}

std::uint64_t parse_number(std::string_view spec, std::string_view word, std::string_view expected) {
  if (word.empty()) spec_error(spec, "a number is missing", expected);
  std::uint64_t value = 0;
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error == std::errc::result_out_of_range)
    spec_error(spec, "'" + std::string(word) + "' is too large a number", expected);
  if (error != std::errc() || stop != end)
    spec_error(spec, "'" + std::string(word) + "' is not a number", expected);
  return value;
}

Range parse_range(std::string_view spec, std::string_view word, std::string_view expected) {
  const auto dots = word.find("..");
  if (dots == std::string_view::npos) {
    const std::uint64_t value = parse_number(spec, word, expected);
    return Range{value, value};
  }
  const Range range{parse_number(spec, word.substr(0, dots), expected),
                    parse_number(spec, word.substr(dots + 2), expected)};
  if (range.first > range.last)
    spec_error(spec, "'" + std::string(word) + "' is an empty range", "A..B with A <= B");
  return range;
}

}  // namespace mrdfs::generators
