// Certifying or replaying a trace keeps a bounded number of worlds, not one
// per step (issue 14, item 7: a trace of path:n=10000 with k = 3 took 14.8 s
// because every step's world, 100 kB there, was stored and copied). The
// speed itself is a benchmark (bench/certify_bench.cpp, docs/performance.md);
// what is tested here is the memory, which is exact: this binary counts the
// bytes held by operator new, and the peak during certification and replay
// of a long trace must stay within a few worlds.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../model/fixtures.hpp"
#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/trace.hpp"

namespace {

std::atomic<std::size_t> held{0}, peak{0};

void* counted_new(std::size_t size) {
  // The size is kept in front of the block, so that delete knows it.
  void* block = std::malloc(size + 16);
  if (block == nullptr) throw std::bad_alloc();
  *static_cast<std::size_t*>(block) = size;
  std::size_t now = held += size;
  std::size_t before = peak.load();
  while (now > before && !peak.compare_exchange_weak(before, now)) {
  }
  return static_cast<char*>(block) + 16;
}

void counted_delete(void* p) noexcept {
  if (p == nullptr) return;
  void* block = static_cast<char*>(p) - 16;
  held -= *static_cast<std::size_t*>(block);
  std::free(block);
}

}  // namespace

void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
// The nothrow forms too (std::stable_sort's temporary buffer): AddressSanitizer replaces
// them with its own, whose blocks this binary's delete must not be handed.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_delete(p); }

namespace mrdfs {
namespace {

// The first policy's execution of `model` as a trace without choices.
Trace first_policy_trace(const Model& model) {
  Trace trace;
  trace.header = {model.graph(), model.robots(), model.rules(), "first"};
  auto policy = make_policy("first");
  World world;
  run_policy(model, *policy, 1000000, world, [&](const StepRecord& record, const std::uint8_t* w) {
    std::vector<Port> moves(model.robots());
    for (std::size_t i = 0; i < moves.size(); ++i)
      moves[i] = model.layout().status(w, i) == RobotStatus::active ? model.layout().next_port(w, i) : kNoPort;
    trace.steps.push_back({record.time, moves, std::nullopt});
  });
  return trace;
}

TEST(CertifyMemory, ALongTraceIsCertifiedAndReplayedWithinAFewWorlds) {
  // A path of 4,000 edges with k = 3: 8,000 steps, 24 kB per world.
  Model model(test::path(4000), 3);
  Trace trace = first_policy_trace(model);
  ASSERT_GT(trace.steps.size(), 7000u);
  const std::size_t world = model.layout().bytes;
  // Within ten worlds: the current one, the one before, a copy at the end, and scratch.
  const std::size_t allowed = 10 * world + (1u << 16);

  peak = held.load();
  std::size_t base = held.load();
  TraceCertificate c = certify_trace(model, trace);
  ASSERT_TRUE(c.conforms && c.complete);
  EXPECT_LT(peak - base, allowed) << "certification held " << (peak - base) / world << " worlds at once";

  peak = held.load();
  base = held.load();
  Replay replay = replay_trace(model, trace, "path");
  ASSERT_TRUE(replay.complete);
  EXPECT_LT(peak - base, allowed) << "replay held " << (peak - base) / world << " worlds at once";
}

}  // namespace
}  // namespace mrdfs
