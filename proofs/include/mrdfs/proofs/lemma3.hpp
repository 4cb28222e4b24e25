// Lemma 3 (decreasing branching) at one vertex, as a Z3 satisfiability problem.
//
// Paper, Section IV-C: "If a vertex is visited by j robots, then among the
// outgoing edges there is at most one edge that is taken by all j robots, and
// at most i+1 edges that are taken by at least j-i robots, for i = 0,...,j-1."
// Its proof concludes: sorted descending, the d outgoing edges are used by at
// most j, j-1, ..., j-d+1 robots if j >= d, and j, j-1, ..., 1, 1, ..., 1 if j < d.
//
// The encodings (src/lemma3_decreasing_branching.cpp: ranked, and the
// portfolio; src/lemma3_sequence_encoding.cpp: sequence) abstract everything
// below and above the vertex v and keep v's rules exact; docs/proofs.md says
// why they include every behaviour of every tree. The replay (src/lemma3_replay.cpp)
// turns a schedule into a spider and runs it through the model.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

// Which choice rule the robots at v follow (SEMANTICS.md step 3; rules.hpp).
enum class ChoiceRule { least_used, no_preference };

// What is assumed of an excursion into a child subtree.
enum class Abstraction {
  // Each excursion lasts any even number >= 2 of steps, independently of all others.
  free_durations,
  // As free_durations, and every robot that entered the same child edge returns
  // through it at the same step (true on every tree: docs/proofs.md, "Synchronised returns").
  synchronised_returns,
};

// Which bound is negated.
enum class Lemma3Reading {
  statement,  // at most i+1 edges taken by >= j-i robots, for one given i
  proof,      // sorted counts <= max(j-a+1, 1), a = 1..d
  // The proof's worst case is not attained: sorted counts != (max(j-a+1, 1))_a.
  // Negated: the counts are exactly the proof's list (e.g. 4,3,2,1 for d = j = 4).
  worst_case,
};

// Two encodings of the same abstraction (cross-checked in the tests), and
// both at once on two threads, the first definite answer winning.
enum class Lemma3Encoding { portfolio, sequence, ranked };

// Lets one thread interrupt the Z3 contexts of another (thread-safe).
class Lemma3Interrupter {
 public:
  void attach(z3::context* context);
  void detach(z3::context* context);
  // Interrupts every attached context, and every one attached later.
  void interrupt_all();

 private:
  std::mutex mutex_;
  std::vector<z3::context*> contexts_;
  bool interrupted_ = false;
};

struct Lemma3Query {
  unsigned robots = 1;  // j
  unsigned edges = 1;   // d, the outgoing edges of v
  Lemma3Reading reading = Lemma3Reading::proof;
  unsigned statement_i = 0;  // the i of the statement reading, 0..j-1
  ChoiceRule rule = ChoiceRule::least_used;
  Abstraction abstraction = Abstraction::free_durations;
  // All j robots reach v at the same step (e.g. v is the root), so a schedule replays on a spider.
  bool arrivals_together = false;
  unsigned timeout_ms = 0;  // 0 = no timeout
  Lemma3Encoding encoding = Lemma3Encoding::portfolio;
  Lemma3Interrupter* interrupter = nullptr;  // set by the portfolio
};

// One announcement at v. Times are in units of two steps: every robot is at v
// only at steps of one parity (a tree is bipartite), so step = 2 * time + offset.
struct Lemma3Announcement {
  unsigned robot = 0;
  unsigned time = 0;
  unsigned order = 0;        // rank among all announcements (same time: announcement order)
  unsigned edge = 0;         // 1..d an outgoing edge; 0: no edge eligible, the robot leaves v upwards
  unsigned return_time = 0;  // when the robot is back at v through `edge` (edge >= 1)
};

// A schedule found by Z3: all announcements at v, in announcement order.
struct Lemma3Schedule {
  unsigned robots = 0;
  unsigned edges = 0;
  std::vector<unsigned> arrival;                 // per robot
  std::vector<Lemma3Announcement> announcements;  // sorted by order
  std::vector<unsigned> counts;                  // per edge 1..d (index edge-1): robots that took it

  // Returns a readable timeline, one announcement per line, and the counts.
  std::string text() const;
};

struct Lemma3Outcome {
  ProofResult result;
  std::optional<Lemma3Schedule> schedule;  // present iff the verdict is counterexample
};

// Asserts the rules at v and the negation of the chosen bound; unsat = the
// bound holds at every vertex with j robots and d outgoing edges of every tree
// (under the query's abstraction and rule). Requires robots, edges >= 1.
// Dispatches on query.encoding; the portfolio runs both encodings on two threads.
Lemma3Outcome check_lemma3(const Lemma3Query& query);

// Attaches a Z3 context to a query's interrupter (if any) while it lives.
class Lemma3ContextGuard {
 public:
  Lemma3ContextGuard(const Lemma3Query& query, z3::context& context);
  ~Lemma3ContextGuard();
  Lemma3ContextGuard(const Lemma3ContextGuard&) = delete;
  Lemma3ContextGuard& operator=(const Lemma3ContextGuard&) = delete;

 private:
  Lemma3Interrupter* interrupter_;
  z3::context* context_;
};

// The two encodings behind check_lemma3: ranked (every pair of announcements
// compared by a rank) and sequence (one slot per announcement, prefix sums).
Lemma3Outcome check_lemma3_ranked(const Lemma3Query& query);
Lemma3Outcome check_lemma3_sequence(const Lemma3Query& query);

// The outcome of running a schedule through the model.
struct Lemma3Replay {
  bool realised = false;        // the model reproduced every announcement and count
  std::vector<unsigned> legs;   // the spider's leg lengths, one per outgoing edge of the root
  std::vector<unsigned> counts; // departures through each root port in the model's final world
  std::string message;          // what matched, or the first step that did not
};

// Builds the spider whose leg c has length (first return through c) - (first
// entry into c), puts the j robots at its root, and drives the model's
// successor enumerator so that at every step the robots at the root take the
// schedule's edges. Requires all arrivals equal. Realised iff every step
// matched and the model's departure counts equal the schedule's counts.
Lemma3Replay replay_on_spider(const Lemma3Schedule& schedule, ChoiceRule rule);

}  // namespace mrdfs::proofs
