// Instances for every command, named in one instance language
// (docs/instances.md): `trees:e=1..8`, `graphs:n=2..6,nonbipartite`,
// `nary:N=2,r=3`, `wide:e=40,seed=1..100`, `file:path.dot`, ...
//
// An InstanceSource streams the instances of several specs, spec after spec in
// the order given, smallest first within a spec, never holding more than the
// current instance. Every instance carries a name: a spec that names exactly
// it, so a counterexample found on it can be replayed with single_instance.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

struct Instance {
  std::string family;  // "trees", "graphs", or the family name ("nary", "wide", "file", ...)
  std::size_t size;    // edges for trees and tree families; vertices for graphs and graph families
  std::string name;    // a spec naming exactly this instance, accepted by single_instance()
  Graph graph;
};

class SpecStream;

// The instances of one family and size that specs name (InstanceSource::classes).
struct InstanceClassCount {
  std::string family;  // as Instance::family
  std::size_t size = 0;
  boost::multiprecision::cpp_int count;
};

// Streams the instances of several specs. Movable, not copyable; use it from
// one thread at a time.
class InstanceSource {
 public:
  // Parses and checks every spec (reading `file:` graphs and checking every
  // `index=`). Throws InputError naming the spec, the token and what was expected.
  static InstanceSource parse(const std::vector<std::string>& specs);

  InstanceSource(InstanceSource&&) noexcept;
  InstanceSource& operator=(InstanceSource&&) noexcept;
  ~InstanceSource();

  // Stores the next instance in `out`; returns false at the end. Throws
  // std::runtime_error only if nauty's geng cannot run.
  bool next(Instance& out);
  // Returns how many instances the specs describe in all, exactly, however
  // many next() has delivered (graphs are counted by enumerating them; trees
  // by OEIS A000081's recurrence, beyond 2^64 from 47 edges).
  boost::multiprecision::cpp_int exact_count() const;
  // Returns the same, or nullopt if the number exceeds 2^64-1.
  std::optional<std::uint64_t> count() const;
  // Returns the instances by family and size, in the order they come (the
  // same family and size may come more than once, from several specs), with
  // their exact numbers; they add up to exact_count().
  std::vector<InstanceClassCount> classes() const;

 private:
  InstanceSource();
  std::vector<std::unique_ptr<SpecStream>> streams_;
  std::size_t current_ = 0;
};

// Returns the one graph the spec names. Throws InputError if it is not a valid
// spec or names no instance or more than one.
Graph single_instance(const std::string& spec);

// Returns the help text of the instance language (`mrdfs help instances`).
std::string_view instance_language_help();

}  // namespace mrdfs::generators
