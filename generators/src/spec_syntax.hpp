// The syntax of one instance spec, FAMILY[:ITEM,ITEM,...] with ITEM one of
// NAME=N, NAME=A..B or FLAG (docs/instances.md), and the shape of its error
// messages: "<spec>: <what is wrong> (expected <what>)". Private to the
// generators; the meaning of the items is the family table's business.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrdfs::generators {

// The values first..last, both included.
struct Range {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t size() const { return last - first + 1; }  // 0 for the full 64-bit range
  friend bool operator==(const Range&, const Range&) = default;
};

struct SpecItem {
  std::string key;
  std::optional<std::string> value;  // none for a flag
};

struct SpecSyntax {
  std::string text;    // the whole spec, trimmed
  std::string family;  // before the first ':'
  std::string rest;    // after the first ':' (empty if there is none)
  std::vector<SpecItem> items;  // `rest` split at ',' and '='
};

// Throws the InputError "<spec>: <problem> (expected <expected>)".
[[noreturn]] void spec_error(std::string_view spec, std::string_view problem,
                             std::string_view expected);

// Splits a spec into family and items. Throws InputError for an empty spec or
// an empty item.
SpecSyntax split_spec(std::string_view spec);

// Returns the decimal number in `word`. Throws InputError naming `word`.
std::uint64_t parse_number(std::string_view spec, std::string_view word, std::string_view expected);

// Returns the range N (as N..N) or A..B in `word`. Throws InputError naming
// the part that is wrong.
Range parse_range(std::string_view spec, std::string_view word, std::string_view expected);

}  // namespace mrdfs::generators
