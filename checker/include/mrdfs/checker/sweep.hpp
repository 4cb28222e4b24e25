// A sweep: the exhaustive search of many instances, each with several robot
// counts and rule variants, in parallel, streaming.
//
// Instances come from a feed (the CLI wires the generators' InstanceSource to
// it; the checker does not depend on the generators). Worker threads take one
// instance at a time from the feed, search it for every (robots, variant)
// combination and fold the results into rows, one per (family, size, robots,
// variant), and per-claim totals; no instance is held after it is searched.
// The smallest counterexample of each claim is kept: the least (edges,
// vertices, robots, counterexample time, position in the feed).
//
// Each instance's searches make a report of their own, which is merged into
// the sweep's (merge_reports): sums, and the least counterexample by that key,
// so the result depends neither on the order in which instances finish nor on
// where they were searched. The same merge serves resuming from a checkpoint
// (checkpoint.hpp), merging shard reports (`mrdfs merge`) and other processes
// (SweepOptions::coordinate: the MPI layer, distributed.hpp).
#pragma once

#include <atomic>
#include <span>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/graph.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs::checker {

class WorkerPool;
class Exchange;

// The most worker threads a sweep runs (SweepOptions::jobs): the worker pool
// numbers its threads in a byte (pool.hpp).
inline constexpr std::size_t kMaxJobs = 255;

// One instance of the feed.
struct SweepInstance {
  std::string family;  // "trees", "graphs" or a family name
  std::size_t size = 0;
  std::string name;    // a spec naming exactly this instance
  Graph graph = Graph::from_edges(1, {});
  // Generators of the root-fixing automorphism group (vertex maps), for the
  // automorphisms reduction on graphs that are not trees; may be empty.
  std::vector<std::vector<Vertex>> automorphisms;
};

// Stores the next instance and returns true, or returns false at the end.
// Called by one thread at a time.
using InstanceFeed = std::function<bool(SweepInstance&)>;

// A value the exploration time is compared with (a bound, the offline
// optimum): the tightness table keeps, per row, the execution with the
// largest t_c / reference. The checker knows no measure by name.
struct TightnessMeasure {
  std::string name;  // e.g. "opt"
  // Returns the reference value for this instance (> 0), or nullopt where the
  // measure says nothing. Called from worker threads.
  std::function<std::optional<Rational>(const Model&)> reference;
};

// The execution of a row with the largest t_c / reference.
struct TightnessEntry {
  Rational ratio;          // t_c / reference, exact
  std::uint32_t time = 0;  // t_c
  Rational reference;
  std::string instance;    // a spec naming the instance
  std::uint64_t position = 0;  // in the feed (ties: the first)
  std::vector<std::vector<Port>> joint_moves;  // an execution with this t_c
};

struct SweepCheckpoint;
class SweepDispatch;

// What the progress of a sweep reports after each instance.
struct SweepProgress {
  std::uint64_t instances = 0;  // done in all (those of a resumed checkpoint included)
  std::uint64_t states = 0;     // expanded in this run
  // The instance just merged (finished or cut short): its row's family and
  // size, and the states its searches expanded.
  std::string family;
  std::size_t size = 0;
  std::uint64_t instance_states = 0;
};

struct SweepOptions {
  std::vector<std::size_t> robots{1, 2, 3};
  std::vector<Rules> variants{Rules{}};
  Reductions reductions;
  std::uint64_t max_states = 0;  // per search; 0: no limit
  std::uint64_t max_memory = 0;  // the process's resident bytes past which searches stop; 0: no limit
  std::optional<std::chrono::steady_clock::time_point> deadline;  // for the whole sweep
  std::size_t jobs = 1;
  // Robot counts that a reading cannot have (crash:f with f >= k) are skipped
  // for that reading (not applicable), not refused.
  // Only instances whose position p in the feed has p % shard_count == shard_index.
  std::size_t shard_index = 0;
  std::size_t shard_count = 1;
  // Called from a worker (under the sweep's lock) after each instance; may
  // be empty.
  std::function<void(const SweepProgress&)> progress;
  // Measures for the tightness table; empty: no table.
  std::vector<TightnessMeasure> tightness;
  // Stops the sweep once it becomes true (SIGINT, SIGTERM): searches in
  // progress stop, and the report is incomplete ("interrupted"). May be null.
  const std::atomic<bool>* stop = nullptr;
  // Continues a sweep: the instances done there are not searched again, and
  // its totals are the start of this one's. May be null.
  const SweepCheckpoint* resume = nullptr;
  // Called with the finished instances (their totals and shard-local
  // indices) at most every checkpoint_interval, and once at the end; may be
  // empty. An instance stopped by the time limit or a signal is not finished.
  std::function<void(const SweepCheckpoint&)> checkpoint;
  std::chrono::duration<double> checkpoint_interval{30.0};
  // Where the layered searches of an instance cut short keep their window
  // of layers, to continue from it on resume (layer_checkpoint.hpp); may be null.
  const LayerCheckpoints* layer_checkpoints = nullptr;
  // Runs on the calling thread while the local workers search, handing
  // instances to other processes and merging what they send back (the MPI
  // layer); returns when none of its instances is outstanding. May be empty.
  std::function<void(SweepDispatch&)> coordinate;
  std::size_t ranks = 1;  // processes searching, for the report
  // Search every instance together with the other ranks of `exchange`, each
  // layer split between them (SearchOptions::exchange): the instances are
  // searched one after another (the jobs threads all work on the one
  // instance), every rank runs the same sweep, and all stop together. Every
  // rank's report is the single process's. Null: this process alone.
  Exchange* exchange = nullptr;
};

// The totals of one row: (family, size, robots, variant).
struct RowKey {
  std::string family;
  std::size_t size = 0;
  std::size_t robots = 0;
  std::string variant;
  friend auto operator<=>(const RowKey&, const RowKey&) = default;
};

struct Row {
  std::uint64_t instances = 0;
  std::uint64_t incomplete = 0;  // searches stopped by a limit
  Count executions = 0;
  std::uint64_t states = 0;
  std::uint64_t sum_min_time = 0;
  std::uint64_t sum_max_time = 0;
  std::map<std::string, std::uint64_t> violations;  // claim id -> instances where it fails
  std::map<std::string, std::uint64_t> decided;     // claim id -> searches where it applied and was decided
  std::map<std::string, std::uint64_t> undecided;   // claim id -> searches where it applied and a limit left it unknown
  // Per measure of SweepOptions::tightness (same order): the worst execution,
  // or nullopt where the measure never applied.
  std::vector<std::optional<TightnessEntry>> tightness;
};

// Where a claim failed first (smallest).
struct FoundCounterexample {
  std::string instance;  // the instance's name (a spec)
  std::string family;
  std::size_t size = 0;
  Graph graph = Graph::from_edges(1, {});
  std::size_t robots = 0;
  Rules rules;
  Counterexample counterexample;
  std::uint64_t position = 0;  // in the feed
};

// Returns true iff a is a smaller counterexample than b: by (edges, vertices,
// robots, counterexample time, position in the feed).
bool smaller(const FoundCounterexample& a, const FoundCounterexample& b);

struct ClaimTotals {
  std::string id;
  Quantifier quantifier = Quantifier::universal;
  // For an existential claim, `smallest` is the smallest witness, and the
  // claim is confirmed (verdict holds) where any search holds.
  std::string not_applicable_reason;  // the reason the first search it did not apply to gave
  std::uint64_t instances = 0;       // searches where the claim applies
  std::uint64_t holds = 0, fails = 0, unknown = 0;
  Count executions = 0;            // over the searches where it applies
  std::optional<FoundCounterexample> smallest;

  // The verdict over the searches counted here, and only those.
  // Universal: returns fails if any search failed, else unknown if any was
  // undecided, else holds if it applied anywhere, else not_applicable.
  // Existential: holds if any search found a witness, else unknown if any
  // was undecided, else fails if it applied anywhere, else not_applicable.
  // The sweep's verdict, which also counts the instances it never reached,
  // is claim_verdict(report, totals).
  Verdict verdict() const;
};

struct SweepReport {
  std::vector<ClaimTotals> claims;  // in the order of the properties given
  std::map<RowKey, Row> rows;
  std::uint64_t instances = 0;      // instances taken from the feed (this shard)
  std::uint64_t searches = 0;       // (instance, robots, variant) searches
  Count executions = 0;
  std::uint64_t states = 0;
  bool complete = true;             // no limit was hit
  std::string stopped_by;           // "interrupted", "max-states", "time-limit", sorted, comma-separated
  // False iff some instance of the sweep (this shard) was not searched at all:
  // the sweep stopped (time limit, signal, ...) before the feed ended, or an
  // instance handed out never came back. The instances of the feed it holds
  // are then a part of the sweep, and a claim that held on every one of them
  // is not known to hold (claim_verdict).
  bool all_instances_reached = true;
  // The instances of the whole sweep (this shard), where the generators can
  // count them; set by the caller, for the report of a sweep cut short.
  std::optional<std::uint64_t> sweep_instances;
  double seconds = 0;
  // "exhaustive" (every execution of every instance, `mrdfs verify`) or
  // "sampled" (random executions, `mrdfs sample`: a claim that holds there
  // holds on the runs drawn, not on every execution).
  std::string mode = "exhaustive";
  std::vector<std::string> tightness_measures;  // the names, in order; empty: no table
  Reductions reductions;
  std::size_t jobs = 1;
  std::size_t ranks = 1;
  // The settings the rows depend on, so that reports can be merged and a
  // checkpoint resumed only with the sweep it belongs to.
  std::vector<std::size_t> robots;
  std::vector<std::string> variants;  // variant names
  std::uint64_t max_states = 0;
  std::size_t shard_index = 0, shard_count = 1;
};

// Returns the verdict of the sweep on a claim of the report: totals.verdict(),
// except that a verdict the unsearched instances could overturn is unknown
// when the sweep did not reach every instance (a universal claim that holds
// on every search made, an existential one with no witness yet, a claim
// that applied to no instance reached). A counterexample (universal) or a
// witness (existential) stands however the sweep ended.
Verdict claim_verdict(const SweepReport& report, const ClaimTotals& totals);

// Returns true iff the sweep's verdict on some claim is `fails` (exit code 1):
// a counterexample to a universal claim, or no witness of an existential
// one; a witness found (an existential claim that holds) is not.
bool any_claim_fails(const SweepReport& report);

// Returns the text of the claims table's verdict column: the verdict's name,
// and for a verdict made unknown by instances never reached, what was found
// on those reached, e.g. "unknown (holds on 878 of 7812 instances)".
std::string claim_verdict_text(const SweepReport& report, const ClaimTotals& totals);

// Returns what the searches made say of the claim, over the instances
// reached: "holds on 878 of 7812 instances" (or "... the 878 instances
// reached" where the sweep's size is not known).
std::string reached_verdict_text(const SweepReport& report, const ClaimTotals& totals);

// Returns the name of the limit that stopped a search, as a report records
// it: "model-limit: departure counter of port 2 at vertex 0 would exceed
// 255" is "model-limit" (a report's stop reasons are names of letters and
// '-', so that it can be read back, merged and resumed).
std::string limit_name(std::string_view stopped_by);

// Marks the report incomplete, adding `why` ("max-states", "time-limit", ...)
// to stopped_by once (the reasons kept sorted, so that the text does not
// depend on which thread hit which limit first).
void mark_incomplete(SweepReport& report, const std::string& why);

// Returns true iff the report's searches would give the same results again:
// none was stopped by the time limit or a signal (a state limit is part of
// the settings). Resuming redoes the instances of reports that are not.
bool repeatable(const SweepReport& report);

// Merges `part` into `total`: rows, claim totals and counts summed, the
// smaller counterexample and the worse tightness entry kept, stopped_by
// joined, seconds added, all_instances_reached only if both reached theirs
// (sweep_instances is left to the caller). Requires both to check the same
// claims in the same order with the same tightness measures.
void merge_reports(SweepReport& total, const SweepReport& part);

// Returns a report of no instance with the claims and settings of the
// options (what a checkpoint must share with the run that resumes it).
SweepReport empty_report(std::span<const Property* const> properties, const SweepOptions& options);

// Returns the report of one instance: every robot count and variant of the
// options searched and folded, as a sweep folds it (instances = 1). Used by
// sweep() and by processes searching for another's sweep. With a pool, the
// searches' layers are expanded by the pool's idle workers too (`worker` is
// the caller's index in it).
SweepReport search_instance(const SweepInstance& instance, std::uint64_t position,
                            std::span<const Property* const> properties, const SweepOptions& options,
                            WorkerPool* pool = nullptr, std::size_t worker = 0);

// What a coordinator of other processes sees of a running sweep
// (SweepOptions::coordinate). Thread-safe.
class SweepDispatch {
 public:
  virtual ~SweepDispatch() = default;
  // Takes the next instance of the shard that is not yet done; false at the
  // end of the feed or once the sweep stops.
  virtual bool take(SweepInstance& instance, std::uint64_t& position) = 0;
  // Merges the report of the instance taken at `position`.
  virtual void finish(std::uint64_t position, SweepReport part) = 0;
  // Returns true once the sweep is stopping (a signal, the deadline, an error):
  // searches elsewhere should stop too.
  virtual bool stopping() const = 0;
  // Stops the sweep for `why` (e.g. "rank-lost"), marking it incomplete; the
  // instances taken whose reports never come back are not reached.
  virtual void abandon(const std::string& why) = 0;
};

// Counts a claim's verdict on one search (or one sampled run) covering
// `executions` executions into the claim's totals and its row. Returns true
// iff the verdict is `fails`; the caller then keeps the counterexample if it is
// the smallest.
bool count_verdict(ClaimTotals& totals, Row& row, Verdict verdict, const Count& executions);

// Searches every instance of the feed with every robot count and variant and
// evaluates every property, on options.jobs threads (and wherever
// options.coordinate sends instances). Requires properties to be thread-safe
// (they are stateless). Rethrows the first exception a worker hit (e.g.
// ModelLimit).
SweepReport sweep(const InstanceFeed& feed, std::span<const Property* const> properties,
                  const SweepOptions& options);

}  // namespace mrdfs::checker
