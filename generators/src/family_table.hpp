// The one table of the instance language: every family, its parameters and
// flags, their ranges and meanings, how it is streamed. The parser, the help
// text (instance_language_help) and the docs' list all come from it.
// Private to the generators.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/model/graph.hpp"
#include "spec_syntax.hpp"

namespace mrdfs::generators {

class SpecStream;
struct FamilyInfo;

struct ParameterInfo {
  std::string_view name;
  std::string_view meaning;
  std::uint64_t min;
  std::uint64_t max;
  // The range taken when the parameter is not given; none if it is required.
  std::optional<Range> default_range;
  // A seed varies the instance but not its size: seeds are the innermost loop.
  bool is_seed = false;
};

struct FlagInfo {
  std::string_view name;
  std::string_view meaning;
};

// A spec whose items have been checked against its family's row.
struct ParsedSpec {
  std::string text;
  const FamilyInfo* family = nullptr;
  std::vector<Range> values;    // one per parameter of the family, defaults filled in
  std::vector<bool> flags;      // one per flag of the family
  std::optional<std::uint64_t> index;
  std::string path;             // the file, for `file:`
};

// One parameter tuple of a family: a value per parameter, in table order.
using Values = std::span<const std::uint64_t>;

struct FamilyInfo {
  std::string_view name;
  std::string_view summary;
  // What Instance::size counts: "edges" or "vertices".
  std::string_view size_measure;
  std::vector<ParameterInfo> parameters;
  std::vector<FlagInfo> flags;
  std::vector<std::string_view> examples;
  // Opens the stream of a parsed spec of this family. Throws InputError.
  std::unique_ptr<SpecStream> (*open)(const ParsedSpec&);
  // For the families of one instance per tuple (null for trees, graphs, file):
  // what is wrong with a tuple beyond its parameters' ranges, or "" if it is
  // fine (null: nothing can be); its size; its graph.
  std::string (*check)(Values) = nullptr;
  std::uint64_t (*size)(Values) = nullptr;
  Graph (*build)(Values) = nullptr;
};

// Returns every family, in the order the help lists them.
const std::vector<FamilyInfo>& family_table();

// Parses and checks one spec against the table. Throws InputError.
ParsedSpec parse_spec(std::string_view spec);

}  // namespace mrdfs::generators
