// The collective operations that one search distributed over several
// processes needs (issue 13, item 4: one large instance over MPI ranks).
//
// The timed search (search.hpp) can split each time layer between ranks: a
// state belongs to the rank that owns its hash partition, each rank expands
// the states it owns, and the successors that belong to other ranks are sent
// to them once per layer (all_to_all). The small things every rank must agree
// on (layer sizes, the first violation, whether to stop) are gathered from
// all (all_gather). Every rank makes the same calls in the same order; a
// rank's search then returns the same result as the single process's.
//
// The checker knows no transport: the MPI implementation is in
// mrdfs::checker_mpi (distributed.hpp), and the tests use one of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mrdfs::checker {

using Bytes = std::vector<std::uint8_t>;

class Exchange {
 public:
  virtual ~Exchange() = default;
  // This process's rank, in [0, ranks()).
  virtual std::size_t rank() const = 0;
  virtual std::size_t ranks() const = 0;
  // Sends outgoing[r] to rank r, for every r (outgoing.size() == ranks();
  // outgoing[rank()] comes back as is), and returns what each rank sent to
  // this one, by rank. Collective: every rank calls it.
  virtual std::vector<Bytes> all_to_all(std::vector<Bytes> outgoing) = 0;
  // Returns every rank's `mine`, by rank. Collective.
  virtual std::vector<Bytes> all_gather(std::span<const std::uint8_t> mine) = 0;

  // Returns true iff `mine` is true on some rank. Collective.
  bool any(bool mine);
};

}  // namespace mrdfs::checker
