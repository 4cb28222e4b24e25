// The parallel sweep over instances (see sweep.hpp). Workers share one lock,
// taken to pull an instance from the feed and to merge a finished instance's
// report into the sweep's; the searches themselves run without it. A
// checkpoint is copied under the lock and written outside it, by one thread
// at a time, so that a slow disk does not stall the workers.
#include "mrdfs/checker/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "mrdfs/checker/checkpoint.hpp"
#include "mrdfs/checker/exchange.hpp"
#include "mrdfs/checker/pool.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

Verdict ClaimTotals::verdict() const {
  if (quantifier == Quantifier::existential) {
    if (holds > 0) return Verdict::holds;
    if (unknown > 0) return Verdict::unknown;
    if (fails > 0) return Verdict::fails;
    return Verdict::not_applicable;
  }
  if (fails > 0) return Verdict::fails;
  if (unknown > 0) return Verdict::unknown;
  if (holds > 0) return Verdict::holds;
  return Verdict::not_applicable;
}

Verdict claim_verdict(const SweepReport& report, const ClaimTotals& totals) {
  const Verdict searched = totals.verdict();
  if (report.all_instances_reached) return searched;
  // What an instance not reached could change: a claim that holds
  // (universal) or has no witness yet (existential), or one that applied to
  // no instance reached.
  const bool overturnable = searched == Verdict::not_applicable ||
                            (totals.quantifier == Quantifier::universal ? searched == Verdict::holds
                                                                        : searched == Verdict::fails);
  return overturnable ? Verdict::unknown : searched;
}

bool any_claim_fails(const SweepReport& report) {
  return std::any_of(report.claims.begin(), report.claims.end(),
                     [&](const ClaimTotals& t) { return claim_verdict(report, t) == Verdict::fails; });
}

std::string reached_verdict_text(const SweepReport& report, const ClaimTotals& totals) {
  const Verdict searched = totals.verdict();
  const std::string found = searched == Verdict::holds             ? "holds on"
                            : searched == Verdict::not_applicable ? "not applicable to"
                            : searched == Verdict::fails          ? "no witness in"
                                                                  : "unknown on";
  if (report.sweep_instances)
    return fmt::format("{} {} of {} instances", found, report.instances, *report.sweep_instances);
  return fmt::format("{} the {} instances reached", found, report.instances);
}

std::string claim_verdict_text(const SweepReport& report, const ClaimTotals& totals) {
  const Verdict verdict = claim_verdict(report, totals);
  if (verdict == totals.verdict()) return std::string(verdict_name(verdict));
  return "unknown (" + reached_verdict_text(report, totals) + ")";
}

namespace {

// Returns the reasons of a comma-separated stopped_by, sorted.
std::set<std::string> reasons_of(std::string_view text) {
  std::set<std::string> out;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    if (comma != 0) out.emplace(text.substr(0, comma));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return out;
}

}  // namespace

std::string limit_name(std::string_view stopped_by) { return std::string(stopped_by.substr(0, stopped_by.find(':'))); }

void mark_incomplete(SweepReport& report, const std::string& why) {
  report.complete = false;
  std::set<std::string> reasons = reasons_of(report.stopped_by);
  reasons.merge(reasons_of(why));
  report.stopped_by.clear();
  for (const std::string& r : reasons) report.stopped_by += (report.stopped_by.empty() ? "" : ",") + r;
}

bool repeatable(const SweepReport& report) {
  const std::set<std::string> reasons = reasons_of(report.stopped_by);
  return !reasons.contains("time-limit") && !reasons.contains("interrupted");
}

bool count_verdict(ClaimTotals& totals, Row& row, Verdict verdict, const Count& executions) {
  if (verdict == Verdict::not_applicable) return false;
  ++totals.instances;
  totals.executions += executions;
  if (verdict != Verdict::unknown) ++row.decided[totals.id];
  if (verdict == Verdict::unknown) ++row.undecided[totals.id];
  if (verdict == Verdict::holds) ++totals.holds;
  if (verdict == Verdict::unknown) ++totals.unknown;
  if (verdict != Verdict::fails) return false;
  ++totals.fails;
  ++row.violations[totals.id];
  return true;
}

bool smaller(const FoundCounterexample& a, const FoundCounterexample& b) {
  auto key = [](const FoundCounterexample& c) {
    return std::make_tuple(c.graph.edge_count(), c.graph.vertex_count(), c.robots, c.counterexample.time, c.position);
  };
  return key(a) < key(b);
}

namespace {

// Returns true iff entry a is worse (a larger t_c / reference) than b; ties go
// to the earlier instance in the feed.
bool worse(const TightnessEntry& a, const TightnessEntry& b) {
  return b.ratio < a.ratio || (!(a.ratio < b.ratio) && a.position < b.position);
}

}  // namespace

SweepReport empty_report(std::span<const Property* const> properties, const SweepOptions& options) {
  SweepReport report;
  for (const Property* p : properties) {
    ClaimTotals t;
    t.id = std::string(p->id());
    t.quantifier = p->quantifier();
    report.claims.push_back(t);
  }
  report.reductions = options.reductions;
  report.jobs = options.jobs;
  report.ranks = options.ranks;
  for (const TightnessMeasure& m : options.tightness) report.tightness_measures.push_back(m.name);
  report.robots = options.robots;
  for (const Rules& rules : options.variants) report.variants.push_back(rules.variant_name());
  report.max_states = options.max_states;
  report.shard_index = options.shard_index;
  report.shard_count = options.shard_count;
  return report;
}

namespace {

// Folds one search of the instance into its report.
void fold_search(SweepReport& report, const SweepInstance& instance, std::uint64_t position, std::size_t k,
                 const Rules& rules, const Model& model, const SearchResult& r, const SweepOptions& options) {
  Row& row = report.rows[RowKey{instance.family, instance.size, k, rules.variant_name()}];
  ++row.instances;
  ++report.searches;
  if (!r.complete) {
    ++row.incomplete;
    mark_incomplete(report, limit_name(r.stopped_by));
  }
  row.executions += r.summary.executions;
  row.states += r.summary.states;
  row.sum_min_time += r.summary.min_exploration_time;
  row.sum_max_time += r.summary.max_exploration_time;
  report.executions += r.summary.executions;
  report.states += r.summary.states;
  // The tightness entries of this search: its largest execution against each
  // measure's reference.
  if (r.complete && !r.largest_execution.empty()) {
    row.tightness.resize(options.tightness.size());
    for (std::size_t m = 0; m < options.tightness.size(); ++m) {
      const std::optional<Rational> ref = options.tightness[m].reference(model);
      if (!ref || ref->p == 0) continue;
      const std::uint32_t t = r.summary.max_exploration_time;
      TightnessEntry entry{Rational{t * ref->q, ref->p}, t, *ref, instance.name, position, r.largest_execution};
      std::optional<TightnessEntry>& worst = row.tightness[m];
      if (!worst || worse(entry, *worst)) worst = std::move(entry);
    }
  }
  for (std::size_t p = 0; p < r.properties.size(); ++p) {
    const PropertyResult& pr = r.properties[p];
    ClaimTotals& totals = report.claims[p];
    if (pr.verdict == Verdict::not_applicable && totals.not_applicable_reason.empty())
      totals.not_applicable_reason = pr.not_applicable_reason;
    const bool failed = count_verdict(totals, row, pr.verdict, r.summary.executions);
    // The smallest counterexample (universal) or witness (existential).
    const bool keep = totals.quantifier == Quantifier::universal ? failed : pr.verdict == Verdict::holds;
    if (!keep || !pr.counterexample) continue;
    FoundCounterexample found{instance.name, instance.family, instance.size, instance.graph, k, rules,
                              *pr.counterexample, position};
    if (!totals.smallest || smaller(found, *totals.smallest)) totals.smallest = std::move(found);
  }
}

}  // namespace

void merge_reports(SweepReport& total, const SweepReport& part) {
  MRDFS_INVARIANT(total.claims.size() == part.claims.size(), "merged reports check different claims");
  MRDFS_INVARIANT(total.tightness_measures == part.tightness_measures, "merged reports use different measures");
  for (std::size_t c = 0; c < total.claims.size(); ++c) {
    ClaimTotals& t = total.claims[c];
    const ClaimTotals& p = part.claims[c];
    MRDFS_INVARIANT(t.id == p.id, "merged reports list their claims in different orders");
    t.instances += p.instances;
    t.holds += p.holds;
    t.fails += p.fails;
    t.unknown += p.unknown;
    t.executions += p.executions;
    if (t.not_applicable_reason.empty()) t.not_applicable_reason = p.not_applicable_reason;
    if (p.smallest && (!t.smallest || smaller(*p.smallest, *t.smallest))) t.smallest = p.smallest;
  }
  for (const auto& [key, p] : part.rows) {
    Row& r = total.rows[key];
    r.instances += p.instances;
    r.incomplete += p.incomplete;
    r.executions += p.executions;
    r.states += p.states;
    r.sum_min_time += p.sum_min_time;
    r.sum_max_time += p.sum_max_time;
    for (const auto& [claim, count] : p.violations) r.violations[claim] += count;
    for (const auto& [claim, count] : p.decided) r.decided[claim] += count;
    for (const auto& [claim, count] : p.undecided) r.undecided[claim] += count;
    if (p.tightness.empty()) continue;
    r.tightness.resize(total.tightness_measures.size());
    for (std::size_t m = 0; m < p.tightness.size(); ++m)
      if (p.tightness[m] && (!r.tightness[m] || worse(*p.tightness[m], *r.tightness[m])))
        r.tightness[m] = p.tightness[m];
  }
  total.instances += part.instances;
  total.searches += part.searches;
  total.executions += part.executions;
  total.states += part.states;
  total.seconds += part.seconds;
  total.all_instances_reached = total.all_instances_reached && part.all_instances_reached;
  if (!part.complete) mark_incomplete(total, part.stopped_by);
}

SweepReport search_instance(const SweepInstance& instance, std::uint64_t position,
                            std::span<const Property* const> properties, const SweepOptions& options,
                            WorkerPool* pool, std::size_t worker) {
  SweepReport report = empty_report(properties, options);
  report.instances = 1;
  for (const Rules& rules : options.variants)
    for (std::size_t k : options.robots) {
      if (rules.crash >= k) continue;  // crash:f needs f + 1 robots
      Model model(instance.graph, k, rules);
      SearchOptions search_options;
      search_options.reductions = options.reductions;
      search_options.limits.max_states = options.max_states;
      search_options.limits.max_memory = options.max_memory;
      search_options.limits.deadline = options.deadline;
      search_options.limits.stop = options.stop;
      search_options.record_largest = !options.tightness.empty();
      search_options.automorphism_generators = instance.automorphisms;
      search_options.pool = pool;
      search_options.worker = worker;
      search_options.exchange = options.exchange;
      if (options.layer_checkpoints)
        search_options.checkpoint = SearchCheckpoint{
            options.layer_checkpoints, LayerCheckpoints::name(position, k, rules.variant_name()), instance.name};
      fold_search(report, instance, position, k, rules, model, search(model, properties, search_options), options);
    }
  return report;
}

namespace {

class Sweep final : public SweepDispatch {
 public:
  Sweep(const InstanceFeed& feed, std::span<const Property* const> properties, const SweepOptions& options)
      : feed_(feed), properties_(properties), options_(options), finished_(empty_report(properties, options)) {
    MRDFS_INVARIANT(options.shard_count >= 1 && options.shard_index < options.shard_count, "a bad shard");
    if (options.resume) {
      merge_reports(finished_, options.resume->finished);
      done_ = options.resume->done;
      restored_ = finished_.instances;
    }
    earlier_ = finished_.seconds;
    start_ = last_checkpoint_ = std::chrono::steady_clock::now();
  }

  // Searches the feed on the workers (beside a coordinator of other
  // processes, if any), then makes the sweep's report.
  SweepReport run() {
    run_workers();
    if (error_) std::rethrow_exception(error_);
    if (options_.checkpoint) write_checkpoint(true);
    return final_report();
  }

  bool take(SweepInstance& instance, std::uint64_t& position) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_ || error_ || exhausted_) return false;
    if (stopped_everywhere(stop_reason_here())) return false;
    if (!next_to_search(instance, position)) return false;
    ++taken_;
    return true;
  }

  void finish(std::uint64_t position, SweepReport part) override {
    bool due = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const SweepProgress progress = progress_after(part);
      fold_finished(position, std::move(part));
      if (options_.progress) options_.progress(progress);
      due = checkpoint_due();
    }
    if (due) write_checkpoint(false);
  }

  void abandon(const std::string& why) override {
    std::lock_guard<std::mutex> lock(mutex_);
    stop(why);
  }

  bool stopping() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return stop_ || error_ || (options_.stop && options_.stop->load());
  }

 private:
  // Runs work() on every worker; one search per worker, and a worker whose
  // feed is empty helps the others' large layers (pool.hpp). A coordinator
  // of other processes runs on this thread beside them.
  void run_workers() {
    WorkerPool pool(std::max<std::size_t>(1, options_.jobs) - 1);
    pool_ = &pool;
    if (!options_.coordinate) {
      pool.run_on_all([this](std::size_t worker) { work(worker); });
    } else {
      std::thread workers([&] { pool.run_on_all([this](std::size_t worker) { work(worker); }); });
      try {
        options_.coordinate(*this);
      } catch (...) {
        fail(std::current_exception());
      }
      workers.join();
    }
    pool_ = nullptr;  // the pool ends here
  }

  // Returns the report of the finished instances with those cut short, marked
  // incomplete for every reason the sweep stopped (a verdict never claims
  // more than was searched).
  SweepReport final_report() {
    SweepReport report = std::move(finished_);
    for (const SweepReport& part : unfinished_) merge_reports(report, part);
    for (const std::string& why : stop_reasons_) mark_incomplete(report, why);
    report.all_instances_reached = reached_all();
    report.seconds = seconds();
    return report;
  }

  // Returns why this process should stop handing out instances ("" if it
  // should not): a signal, or the deadline passed (under the lock).
  std::string stop_reason_here() const {
    if (options_.stop && options_.stop->load()) return "interrupted";
    if (options_.deadline && std::chrono::steady_clock::now() > *options_.deadline) return "time-limit";
    return "";
  }

  // Returns true, having stopped, if the sweep stops for `why` or, when
  // ranks search together, for the reasons any of them has: they stop
  // together (under the lock).
  bool stopped_everywhere(const std::string& why) {
    if (!options_.exchange) return !why.empty() && !stop(why);
    bool any = false;
    for (const Bytes& b :
         options_.exchange->all_gather(std::span(reinterpret_cast<const std::uint8_t*>(why.data()), why.size())))
      if (!b.empty()) any = true, stop(std::string(b.begin(), b.end()));
    return any;
  }

  // Counts one finished instance and returns the progress after it (every
  // row of one instance has its family and size; under the lock).
  SweepProgress progress_after(const SweepReport& part) {
    states_ += part.states;
    ++instances_;
    SweepProgress progress;
    progress.instance_states = part.states;
    if (!part.rows.empty()) {
      progress.family = part.rows.begin()->first.family;
      progress.size = part.rows.begin()->first.size;
    }
    progress.instances = restored_ + instances_;
    progress.states = states_;
    return progress;
  }

  // Merges a finished instance into the report, or, if a deadline or a
  // signal (here or in another process) cut it short, stops the whole sweep
  // and keeps it apart: it is searched again on resume (under the lock).
  void fold_finished(std::uint64_t position, SweepReport part) {
    if (repeatable(part)) {
      merge_reports(finished_, part);
      done_.insert(position / options_.shard_count);
    } else {
      stop_ = true;
      unfinished_.push_back(std::move(part));
    }
  }

  // Returns true if a periodic checkpoint is due, and starts its interval
  // again (under the lock).
  bool checkpoint_due() {
    const auto now = std::chrono::steady_clock::now();
    if (!options_.checkpoint || now - last_checkpoint_ < options_.checkpoint_interval) return false;
    last_checkpoint_ = now;
    return true;
  }

  // Stops handing out instances because of `why`; returns false for take().
  // Looks ahead in the feed once, under the lock, so that a sweep stopped
  // after its last instance still knows it reached them all.
  bool stop(const std::string& why) {
    stop_reasons_.insert(why);
    if (!stop_) {
      SweepInstance next;
      std::uint64_t position = 0;
      next_to_search(next, position);
    }
    stop_ = true;
    return false;
  }

  // Takes the next instance of the feed that is in the shard and not done
  // (under the lock); false, and exhausted_, at the end of the feed.
  bool next_to_search(SweepInstance& instance, std::uint64_t& position) {
    while (!exhausted_) {
      if (!feed_(instance)) {
        exhausted_ = true;
        break;
      }
      const std::uint64_t p = next_position_++;
      if (p % options_.shard_count != options_.shard_index) continue;
      if (done_.contains(p / options_.shard_count)) continue;
      position = p;
      return true;
    }
    return false;
  }

  // Returns true iff every instance of the shard was taken and came back
  // (SweepReport::all_instances_reached).
  bool reached_all() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return exhausted_ && taken_ == instances_;
  }

  void fail(std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = error;
  }

  void work(std::size_t worker) {
    // Searching with other ranks, one instance at a time: the other workers
    // help with its layers.
    if (options_.exchange && worker != 0) return;
    try {
      SweepInstance instance;
      std::uint64_t position = 0;
      while (take(instance, position))
        finish(position, search_instance(instance, position, properties_, options_, pool_, worker));
    } catch (const std::bad_alloc&) {
      // Out of memory outside a search (which stops by itself, "memory"):
      // the sweep stops as at a limit, and its partial report is kept.
      std::lock_guard<std::mutex> lock(mutex_);
      stop("memory");
    } catch (...) {
      fail(std::current_exception());
    }
  }

  // Hands a copy of the finished part to options.checkpoint. A periodic
  // checkpoint is skipped while another is being written (the next one
  // covers it); the final one waits.
  void write_checkpoint(bool final) {
    std::unique_lock<std::mutex> writing(checkpoint_mutex_, std::defer_lock);
    if (final)
      writing.lock();
    else if (!writing.try_lock())
      return;
    SweepCheckpoint copy;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      copy.finished = finished_;
      copy.done = done_;
      // The finished instances are the whole sweep only at its end, when
      // none was cut short.
      copy.finished.all_instances_reached = final && exhausted_ && taken_ == instances_ && unfinished_.empty();
    }
    copy.finished.seconds = seconds();
    options_.checkpoint(copy);
  }

  // Returns the wall-clock time of this run and of the runs it resumes.
  double seconds() const {
    return earlier_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  const InstanceFeed& feed_;
  std::span<const Property* const> properties_;
  const SweepOptions& options_;
  WorkerPool* pool_ = nullptr;
  mutable std::mutex mutex_;
  std::mutex checkpoint_mutex_;
  SweepReport finished_;                  // the merge of the finished instances
  PositionSet done_;                      // their shard-local indices
  std::vector<SweepReport> unfinished_;   // instances cut short by the deadline or a signal
  std::set<std::string> stop_reasons_;
  std::uint64_t next_position_ = 0;
  std::uint64_t restored_ = 0;                // instances done by the runs resumed
  std::uint64_t instances_ = 0, states_ = 0;  // merged in this run, finished or not
  std::uint64_t taken_ = 0;                   // handed out in this run
  std::chrono::steady_clock::time_point start_, last_checkpoint_;
  double earlier_ = 0;  // seconds of the runs resumed
  bool stop_ = false, exhausted_ = false;
  std::exception_ptr error_;
};

}  // namespace

SweepReport sweep(const InstanceFeed& feed, std::span<const Property* const> properties,
                  const SweepOptions& options) {
  Sweep s(feed, properties, options);
  return s.run();
}

}  // namespace mrdfs::checker
