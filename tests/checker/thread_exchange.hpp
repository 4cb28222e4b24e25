// An Exchange between threads of one process: each thread plays one rank of
// a distributed search (exchange.hpp), so that the tests check the
// distribution of a layer without MPI.
#pragma once

#include <barrier>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

#include "mrdfs/checker/exchange.hpp"

namespace mrdfs::test {

class ThreadRanks {
 public:
  explicit ThreadRanks(std::size_t ranks) : ranks_(ranks), barrier_(static_cast<std::ptrdiff_t>(ranks)),
                                            boxes_(ranks * ranks), gathered_(ranks) {
    for (std::size_t r = 0; r < ranks; ++r) members_.emplace_back(*this, r);
  }

  // Runs body(exchange of rank r) on one thread per rank and waits for all.
  void run(const std::function<void(checker::Exchange&)>& body) {
    std::vector<std::thread> threads;
    for (Member& m : members_) threads.emplace_back([&body, &m] { body(m); });
    for (std::thread& t : threads) t.join();
  }

 private:
  class Member final : public checker::Exchange {
   public:
    Member(ThreadRanks& all, std::size_t rank) : all_(all), rank_(rank) {}
    std::size_t rank() const override { return rank_; }
    std::size_t ranks() const override { return all_.ranks_; }
    std::vector<checker::Bytes> all_to_all(std::vector<checker::Bytes> outgoing) override {
      for (std::size_t r = 0; r < all_.ranks_; ++r) all_.boxes_[rank_ * all_.ranks_ + r] = std::move(outgoing[r]);
      all_.barrier_.arrive_and_wait();
      std::vector<checker::Bytes> in(all_.ranks_);
      for (std::size_t r = 0; r < all_.ranks_; ++r) in[r] = std::move(all_.boxes_[r * all_.ranks_ + rank_]);
      all_.barrier_.arrive_and_wait();
      return in;
    }
    std::vector<checker::Bytes> all_gather(std::span<const std::uint8_t> mine) override {
      all_.gathered_[rank_].assign(mine.begin(), mine.end());
      all_.barrier_.arrive_and_wait();
      std::vector<checker::Bytes> all = all_.gathered_;
      all_.barrier_.arrive_and_wait();
      return all;
    }

   private:
    ThreadRanks& all_;
    std::size_t rank_;
  };

  std::size_t ranks_;
  std::barrier<> barrier_;
  std::vector<checker::Bytes> boxes_;     // [from * ranks + to]
  std::vector<checker::Bytes> gathered_;  // by rank
  std::vector<Member> members_;
};

}  // namespace mrdfs::test
