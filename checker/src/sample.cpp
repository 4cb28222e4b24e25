// The sampler (see sample.hpp). Workers share one lock, taken to pull the
// next run (and, when an instance's runs are all handed out, the next
// instance from the feed) and to fold a finished run into the report; the
// runs themselves go without it. A run is one unit of work, so a single large
// instance with many runs keeps every worker busy.
#include "mrdfs/checker/sample.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "mrdfs/checker/execution.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/policy.hpp"

namespace mrdfs::checker {

namespace {

// SplitMix64's finaliser: a bijection that scatters nearby inputs.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t run_seed(std::uint64_t seed, std::uint64_t position, std::size_t robots_index,
                       std::size_t variant_index, std::uint64_t run) {
  std::uint64_t s = mix(seed);
  s = mix(s ^ position);
  s = mix(s ^ robots_index);
  s = mix(s ^ variant_index);
  return mix(s ^ run);
}

namespace {

// One (robots, variant) combination of an instance.
struct Combination {
  std::size_t robots_index = 0, variant_index = 0;
  Model model;
  std::uint64_t runs_done = 0;
  std::uint32_t min_time = 0, max_time = 0;
  bool any_complete = false;
  bool folded = false;  // its row has counted the instance
};

// One instance whose runs are being handed out.
struct InstanceWork {
  std::uint64_t position = 0;
  SweepInstance instance;
  std::vector<Combination> combinations;
  std::uint64_t next_unit = 0;  // unit u: combination u / runs, run u % runs
};

// What one run found.
struct RunResult {
  std::uint64_t seed = 0;
  bool complete = false;
  std::uint64_t steps = 0;
  std::uint32_t exploration_time = 0;
  std::vector<std::vector<Port>> joint_moves;
  std::vector<std::uint32_t> times;  // the world's time after each step
  std::vector<ExecutionVerdict> verdicts;
};

// Runs the random policy with `seed` from genesis and evaluates the properties.
RunResult run_once(const Model& model, std::span<const Property* const> properties, std::uint64_t seed,
                   std::uint64_t max_steps) {
  RunResult out;
  out.seed = seed;
  const WorldLayout& L = model.layout();
  const std::size_t k = model.robots();
  std::unique_ptr<Policy> policy = make_policy("random", seed);
  World world = model.genesis(), before;
  ExecutionMonitor monitor(model, properties, world.data());
  StepRecord record;
  std::vector<Port> move(k);
  while (!model.is_final(world.data()) && out.steps < max_steps) {
    const bool observed = monitor.observes_steps();
    if (observed) before = world;
    policy_step(model, world.data(), *policy, record);
    ++out.steps;
    move = joint_move_of(model, record, world.data());
    out.joint_moves.push_back(move);
    out.times.push_back(L.time(world.data()));
    if (observed) monitor.step(before.data(), move, world.data());
  }
  out.complete = model.is_final(world.data());
  if (out.complete) out.exploration_time = model.exploration_time(world.data());
  out.verdicts = monitor.finish(world.data(), out.complete, out.steps);
  return out;
}

class Sampler {
 public:
  Sampler(const InstanceFeed& feed, std::span<const Property* const> properties, const SampleOptions& options)
      : feed_(feed), properties_(properties), options_(options) {
    MRDFS_INVARIANT(options.runs >= 1, "a sample draws at least one run per combination");
    for (const Property* p : properties) {
      ClaimTotals t;
      t.id = std::string(p->id());
      result_.report.claims.push_back(t);
    }
    keys_.resize(properties.size());
    result_.counterexample_seeds.resize(properties.size());
    result_.report.mode = "sampled";
    result_.report.reductions.robot_symmetry = false;
    result_.report.jobs = options.jobs;
    result_.report.robots = options.robots;
    for (const Rules& rules : options.variants) result_.report.variants.push_back(rules.variant_name());
  }

  // Draws the runs on the workers, then counts the instances cut short.
  SampleResult run() {
    const auto start = std::chrono::steady_clock::now();
    run_workers();
    if (error_) std::rethrow_exception(error_);
    fold_cut_short();
    result_.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(result_);
  }

 private:
  using Key = std::tuple<std::size_t, std::size_t, std::size_t, std::uint32_t, std::uint64_t, std::uint64_t>;

  // Runs work() on `jobs` threads, each drawing runs until none is left.
  void run_workers() {
    std::vector<std::thread> workers;
    for (std::size_t j = 0; j < std::max<std::size_t>(1, options_.jobs); ++j) workers.emplace_back([this] { work(); });
    for (std::thread& w : workers) w.join();
  }

  // Counts the instances cut short by a stop with the runs they had.
  void fold_cut_short() {
    for (const std::shared_ptr<InstanceWork>& item : open_)
      for (Combination& c : item->combinations)
        if (c.runs_done > 0) fold_instance(*item, c);
  }

  // Hands out the next run; false at the end or past the deadline.
  bool take(std::shared_ptr<InstanceWork>& item, std::uint64_t& unit) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_ || error_ || stopped_early()) return false;
    if (!current_ || current_->next_unit == current_->combinations.size() * options_.runs) {
      if (!open_next_instance()) return false;
      if (current_->combinations.empty()) return false;
    }
    item = current_;
    unit = current_->next_unit++;
    return true;
  }

  // Returns true, and marks the report incomplete, if a signal or the
  // deadline stops the sample before the end: runs not drawn
  // (SweepReport::all_instances_reached; under the lock).
  bool stopped_early() {
    std::string why;
    if (options_.stop && options_.stop->load())
      why = "interrupted";
    else if (options_.deadline && std::chrono::steady_clock::now() > *options_.deadline)
      why = "time-limit";
    if (why.empty()) return false;
    mark_incomplete(result_.report, why);
    result_.report.all_instances_reached = false;
    stop_ = true;
    return true;
  }

  // Takes the next instance of the feed with a model per (robots, variant);
  // false, and stop_, at the end of the feed (under the lock).
  bool open_next_instance() {
    auto next = std::make_shared<InstanceWork>();
    if (!feed_(next->instance)) {
      stop_ = true;
      return false;
    }
    next->position = next_position_++;
    for (std::size_t v = 0; v < options_.variants.size(); ++v)
      for (std::size_t r = 0; r < options_.robots.size(); ++r)
        next->combinations.push_back(
            Combination{r, v, Model(next->instance.graph, options_.robots[r], options_.variants[v]), 0, 0, 0, false,
                        false});
    ++result_.report.instances;
    current_ = next;
    open_.push_back(next);
    return true;
  }

  void work() {
    try {
      std::shared_ptr<InstanceWork> item;
      std::uint64_t unit = 0;
      while (take(item, unit)) {
        const Combination& c = item->combinations[unit / options_.runs];
        const std::uint64_t run = unit % options_.runs;
        const std::uint64_t max_steps =
            options_.max_steps != 0 ? options_.max_steps : 8 * std::uint64_t{c.model.graph().edge_count()} + 64;
        RunResult r = run_once(c.model, properties_,
                               run_seed(options_.seed, item->position, c.robots_index, c.variant_index, run),
                               max_steps);
        fold(*item, unit, r);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }

  Row& row_of(const InstanceWork& item, const Combination& c) {
    return result_.report.rows[RowKey{item.instance.family, item.instance.size, c.model.robots(),
                                      c.model.rules().variant_name()}];
  }

  // Counts the instance in its row with the least and largest t_c of its runs.
  void fold_instance(const InstanceWork& item, Combination& c) {
    if (c.folded) return;
    c.folded = true;
    Row& row = row_of(item, c);
    ++row.instances;
    row.sum_min_time += c.min_time;
    row.sum_max_time += c.max_time;
  }

  // Folds one run into the report: its counts, its claims' verdicts with the
  // smallest counterexample of each, and its instance once all its runs are in.
  void fold(InstanceWork& item, std::uint64_t unit, const RunResult& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    Combination& c = item.combinations[unit / options_.runs];
    Row& row = row_of(item, c);
    count_run(c, row, r);
    for (std::size_t p = 0; p < r.verdicts.size(); ++p)
      if (count_verdict(result_.report.claims[p], row, r.verdicts[p].verdict, 1))
        keep_smallest_counterexample(item, c, unit, r, p);
    if (++c.runs_done == options_.runs) close_combination(item, c);
    ++runs_done_;
    if (options_.progress) options_.progress(runs_done_, result_.report.states);
  }

  // Counts one run's execution and steps, and its t_c among the least and
  // largest of its combination (a run cut at max_steps makes it incomplete).
  void count_run(Combination& c, Row& row, const RunResult& r) {
    SweepReport& report = result_.report;
    ++report.searches;
    report.executions += 1;
    report.states += r.steps;
    row.executions += 1;
    row.states += r.steps;
    if (!r.complete) {
      ++row.incomplete;
      mark_incomplete(result_.report, "max-steps");
    } else {
      c.min_time = c.any_complete ? std::min(c.min_time, r.exploration_time) : r.exploration_time;
      c.max_time = c.any_complete ? std::max(c.max_time, r.exploration_time) : r.exploration_time;
      c.any_complete = true;
    }
  }

  // Keeps the run's counterexample to claim p if it is the smallest so far:
  // the least (edges, vertices, robots, time, position, run), so that the
  // result depends on no thread's timing.
  void keep_smallest_counterexample(const InstanceWork& item, const Combination& c, std::uint64_t unit,
                                    const RunResult& r, std::size_t p) {
    const ExecutionVerdict& v = r.verdicts[p];
    ClaimTotals& totals = result_.report.claims[p];
    const Graph& g = item.instance.graph;
    const Key key{g.edge_count(), g.vertex_count(), c.model.robots(), v.time, item.position, unit};
    if (totals.smallest && !(key < keys_[p])) return;
    // The joint moves up to the violating world.
    std::size_t length = 0;
    while (length < r.times.size() && r.times[length] <= v.time) ++length;
    Counterexample counterexample;
    counterexample.joint_moves.assign(r.joint_moves.begin(),
                                      r.joint_moves.begin() + static_cast<std::ptrdiff_t>(length));
    counterexample.time = v.time;
    counterexample.explanation =
        fmt::format("{} (sampled run {} of {}, policy random with seed {})", v.explanation, unit % options_.runs,
                    options_.runs, r.seed);
    totals.smallest = FoundCounterexample{item.instance.name,       item.instance.family, item.instance.size, g,
                                          c.model.robots(),         c.model.rules(),      std::move(counterexample),
                                          item.position};
    keys_[p] = key;
    result_.counterexample_seeds[p] = r.seed;
  }

  // Counts a combination whose runs are all in; an instance whose
  // combinations are all counted is no longer open.
  void close_combination(InstanceWork& item, Combination& c) {
    fold_instance(item, c);
    bool all_folded = true;
    for (const Combination& other : item.combinations) all_folded &= other.folded;
    if (all_folded)
      std::erase_if(open_, [&item](const std::shared_ptr<InstanceWork>& open) { return open.get() == &item; });
  }

  const InstanceFeed& feed_;
  std::span<const Property* const> properties_;
  const SampleOptions& options_;
  std::mutex mutex_;
  SampleResult result_;
  std::vector<Key> keys_;  // parallel to the claims: the key of the smallest counterexample
  std::shared_ptr<InstanceWork> current_;
  std::vector<std::shared_ptr<InstanceWork>> open_;
  std::uint64_t next_position_ = 0;
  std::uint64_t runs_done_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace

std::optional<std::uint64_t> sample_run_total(std::optional<std::uint64_t> instances, const SampleOptions& options) {
  const std::uint64_t per_instance = options.runs * options.robots.size() * options.variants.size();
  if (!instances || (per_instance != 0 && *instances > UINT64_MAX / per_instance)) return std::nullopt;
  return *instances * per_instance;
}

SampleResult sample(const InstanceFeed& feed, std::span<const Property* const> properties,
                    const SampleOptions& options) {
  Sampler s(feed, properties, options);
  return s.run();
}

}  // namespace mrdfs::checker
