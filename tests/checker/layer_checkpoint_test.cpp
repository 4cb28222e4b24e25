// Checkpoints of one layered search (issue 21, item 1): a search stopped
// after layer L by a signal (the stop flag, set by the test after L layers)
// or by the time limit writes its window of layers at that boundary; the
// search resumed from the snapshot reports exactly what an uninterrupted
// search does (describe.hpp: states, counts, times, verdicts, counterexamples
// move for move, the largest execution, the peak). A damaged snapshot, or one
// of another search, is refused with a message naming it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "describe.hpp"
#include "mrdfs/checker/layer_checkpoint.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/generators/automorphisms.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {
namespace {

using test::AllClaims;
using test::describe;

// A directory of its own, removed at the end.
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& name)
      : dir(std::filesystem::temp_directory_path() / fmt::format("mrdfs-layers-{}-{}", name, ::getpid())) {
    std::filesystem::remove_all(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
};

std::uint32_t layers_of(const Model& model, const AllClaims& s, SearchOptions o) {
  std::uint32_t layers = 0;
  o.on_layer = [&](const LayerProgress&) { ++layers; };
  search(model, s.props, o);
  return layers;
}

// Stops the search after `after` layers, then resumes it from its snapshot
// (with `resume_threads` threads) and returns what the resumed search reports.
std::string stop_and_resume(const Model& model, const AllClaims& s, const SearchOptions& o, std::uint32_t after,
                            std::size_t resume_threads, const std::string& what) {
  Scratch scratch("stop");
  const LayerCheckpoints store(scratch.dir.string(), scratch.dir.string(), std::chrono::duration<double>::max());
  std::atomic<bool> stop{false};
  SearchOptions first = o;
  first.limits.stop = &stop;
  first.checkpoint = SearchCheckpoint{&store, "search.zst", "test instance"};
  std::uint32_t layers = 0;
  first.on_layer = [&](const LayerProgress&) {
    if (++layers == after) stop = true;
  };
  const SearchResult cut = search(model, s.props, first);
  EXPECT_FALSE(cut.complete) << what;
  EXPECT_EQ(cut.stopped_by, "interrupted") << what;
  EXPECT_EQ(layers, after) << what << ": the layer being expanded is finished, and no other begun";
  EXPECT_TRUE(std::filesystem::exists(scratch.dir / "search.zst")) << what;
  stop = false;
  SearchOptions second = first;
  second.on_layer = nullptr;
  second.threads = resume_threads;
  const SearchResult resumed = search(model, s.props, second);
  EXPECT_FALSE(std::filesystem::exists(scratch.dir / "search.zst")) << what << ": the snapshot of a search that ended";
  return describe(resumed, s);
}

TEST(LayerCheckpoint, AResumedSearchReportsWhatAnUninterruptedOneDoes) {
  AllClaims s;
  // Lemma 2's smallest counterexample (a violation read back across the
  // resume), a star with large async layers, and crash faults, timed and not.
  const Graph k4_pendant = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}});
  std::vector<Edge> five;
  for (Vertex v = 1; v <= 5; ++v) five.push_back({0, v});
  const Graph star = Graph::from_edges(6, five);
  const Graph spider = Graph::from_edges(7, {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}});
  struct Case {
    Graph graph;
    std::size_t robots;
    const char* reading;
  };
  std::size_t failures = 0;
  for (const auto& [g, k, reading] : {Case{k4_pendant, 2, "canonical"}, Case{spider, 3, "canonical"},
                                      Case{star, 3, "async"}, Case{spider, 2, "crash:1"},
                                      Case{k4_pendant, 2, "async+crash:1"}}) {
    Model model(g, k, *parse_variant(reading));
    SearchOptions o;
    o.automorphism_generators = generators::root_fixing_automorphisms(g);
    o.record_largest = true;
    if (model.rules().async) o.reductions = Reductions{true, false, false};  // larger layers, exact counts
    const SearchResult whole = search(model, s.props, o);
    ASSERT_TRUE(whole.complete) << reading;
    for (const PropertyResult& p : whole.properties) failures += p.verdict == Verdict::fails;
    const std::string reference = describe(whole, s);
    const std::uint32_t layers = layers_of(model, s, o);
    ASSERT_GE(layers, 4u) << reading;
    for (std::uint32_t after : {1u, layers / 2, layers - 1}) {
      const std::string what = fmt::format("{} k={} e={}, stopped after layer {} of {}", reading, k, g.edge_count(),
                                           after, layers);
      EXPECT_EQ(stop_and_resume(model, s, o, after, 1, what), reference) << what;
    }
    EXPECT_EQ(stop_and_resume(model, s, o, layers / 3, 2, "two threads"), reference) << reading << ", two threads";
  }
  EXPECT_GE(failures, 2u);  // counterexamples were read back through resumed searches
}

// The time limit stops a checkpointed search at the next layer boundary too,
// and a snapshot written at every boundary (interval 0) replaces the last.
TEST(LayerCheckpoint, TheTimeLimitAndPeriodicSnapshots) {
  AllClaims s;
  std::vector<Edge> five;
  for (Vertex v = 1; v <= 5; ++v) five.push_back({0, v});
  Model model(Graph::from_edges(6, five), 3, *parse_variant("async"));
  SearchOptions o;
  o.reductions = Reductions{true, false, false};
  const std::string reference = describe(search(model, s.props, o), s);
  Scratch scratch("time");
  const LayerCheckpoints store(scratch.dir.string(), scratch.dir.string(), std::chrono::duration<double>(0));
  SearchOptions first = o;
  first.checkpoint = SearchCheckpoint{&store, "search.zst", "test instance"};
  first.limits.deadline = std::chrono::steady_clock::now();
  const SearchResult cut = search(model, s.props, first);
  EXPECT_FALSE(cut.complete);
  EXPECT_EQ(cut.stopped_by, "time-limit");
  ASSERT_TRUE(std::filesystem::exists(scratch.dir / "search.zst"));
  // Resumed and stopped again a few layers later, then to the end.
  std::uint32_t layers = 0;
  SearchOptions again = first;
  again.limits.deadline.reset();
  std::atomic<bool> stop{false};
  again.limits.stop = &stop;
  again.on_layer = [&](const LayerProgress&) {
    if (++layers == 5) stop = true;
  };
  EXPECT_FALSE(search(model, s.props, again).complete);
  stop = false;
  again.on_layer = nullptr;
  EXPECT_EQ(describe(search(model, s.props, again), s), reference);
}

TEST(LayerCheckpoint, ADamagedSnapshotOrOneOfAnotherSearchIsRefused) {
  AllClaims s;
  const Graph spider = Graph::from_edges(7, {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}});
  Model model(spider, 2);
  Scratch scratch("refused");
  const LayerCheckpoints store(scratch.dir.string(), scratch.dir.string(), std::chrono::duration<double>::max());
  std::atomic<bool> stop{false};
  SearchOptions o;
  o.limits.stop = &stop;
  o.checkpoint = SearchCheckpoint{&store, "search.zst", "spider"};
  o.on_layer = [&](const LayerProgress& p) {
    if (p.layer == 4) stop = true;
  };
  ASSERT_FALSE(search(model, s.props, o).complete);
  const std::filesystem::path file = scratch.dir / "search.zst";
  ASSERT_TRUE(std::filesystem::exists(file));
  stop = false;
  o.on_layer = nullptr;
  auto refusal = [&](const Model& m, const SearchOptions& options) -> std::string {
    try {
      search(m, s.props, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  // Another robot count, another reading, other reductions, another instance.
  EXPECT_THAT(refusal(Model(spider, 3), o), testing::HasSubstr("the snapshot is of another search ('robots 2' in the "
                                                               "snapshot, 'robots 3' in this run"));
  EXPECT_THAT(refusal(Model(spider, 2, *parse_variant("crash:1")), o), testing::HasSubstr("'variant canonical' in the snapshot"));
  SearchOptions other = o;
  other.reductions = Reductions{false, false, false};
  EXPECT_THAT(refusal(model, other), testing::HasSubstr("'reductions none' in this run"));
  other = o;
  other.checkpoint->instance = "path";
  EXPECT_THAT(refusal(model, other), testing::HasSubstr("'instance spider' in the snapshot, 'instance path' in this run"));
  const std::string path = file.string();
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& content) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << content;
  };
  write(bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(refusal(model, o), testing::HasSubstr("layer checkpoint " + path + ": cut short"));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5A;
  write(flipped);
  EXPECT_THAT(refusal(model, o), testing::HasSubstr("layer checkpoint " + path + ": not a snapshot of a layered search, or damaged"));
  write("{\"not\": \"a snapshot\"}\n");
  EXPECT_THAT(refusal(model, o), testing::HasSubstr("not a snapshot of a layered search, or damaged (zstd: Unknown frame descriptor)"));
  // The intact snapshot still resumes.
  write(bytes);
  SearchOptions plain;
  EXPECT_EQ(describe(search(model, s.props, o), s), describe(search(model, s.props, plain), s));
}

}  // namespace
}  // namespace mrdfs::checker
