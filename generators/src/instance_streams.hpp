// The stream of one spec: the interface InstanceSource consumes, and the
// streams of each kind of family. Private to the generators.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "family_table.hpp"
#include "mrdfs/generators/instances.hpp"

namespace mrdfs::generators {

class SpecStream {
 public:
  virtual ~SpecStream() = default;
  // Stores the next instance in `out`; false at the end.
  virtual bool next(Instance& out) = 0;
  // Passes over the next instance without building its graph; false at the end.
  virtual bool skip() = 0;
  // Returns the instances a fresh stream delivers, by family and size, in
  // the order they come, with their exact numbers.
  virtual std::vector<InstanceClassCount> classes() const = 0;
  // Returns the number of instances a fresh stream delivers, exactly.
  boost::multiprecision::cpp_int count() const;
};

// Every rooted tree with e edges for each e of the spec (rooted_trees.hpp).
std::unique_ptr<SpecStream> open_trees(const ParsedSpec& spec);
// Every rooted connected graph on n vertices for each n, filtered (rooted_graphs.hpp).
std::unique_ptr<SpecStream> open_graphs(const ParsedSpec& spec);
// One instance per parameter tuple and seed, smallest first (families.hpp).
std::unique_ptr<SpecStream> open_family(const ParsedSpec& spec);
// The one graph of a file, read now (graph_io.hpp).
std::unique_ptr<SpecStream> open_file(const ParsedSpec& spec);

// Returns the stream of only the instance at position `index` (from 0) of `all`.
// Throws InputError naming `spec` if there is no such position.
std::unique_ptr<SpecStream> select_index(std::unique_ptr<SpecStream> all, std::uint64_t index,
                                         const std::string& spec);

}  // namespace mrdfs::generators
