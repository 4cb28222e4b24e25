// The parallel sweep over instances (see sweep.hpp). Workers share one lock,
// taken to pull an instance from the feed and to fold a finished instance
// into the report; the searches themselves run without it.
#include "mrdfs/checker/sweep.hpp"

#include <exception>
#include <mutex>
#include <thread>

#include "mrdfs/checker/pool.hpp"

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

void mark_incomplete(SweepReport& report, const std::string& why) {
  report.complete = false;
  if (report.stopped_by.find(why) == std::string::npos)
    report.stopped_by += (report.stopped_by.empty() ? "" : ",") + why;
}

bool count_verdict(ClaimTotals& totals, Row& row, Verdict verdict, const Count& executions) {
  if (verdict == Verdict::not_applicable) return false;
  ++totals.instances;
  totals.executions += executions;
  if (verdict != Verdict::unknown) ++row.decided[totals.id];
  if (verdict == Verdict::holds) ++totals.holds;
  if (verdict == Verdict::unknown) ++totals.unknown;
  if (verdict != Verdict::fails) return false;
  ++totals.fails;
  ++row.violations[totals.id];
  return true;
}

namespace {

// Returns true iff a is a smaller counterexample than b.
bool smaller(const FoundCounterexample& a, const FoundCounterexample& b) {
  auto key = [](const FoundCounterexample& c) {
    return std::make_tuple(c.graph.edge_count(), c.graph.vertex_count(), c.robots, c.counterexample.time, c.position);
  };
  return key(a) < key(b);
}

// The results of one instance, folded into the report at once.
struct InstanceResults {
  std::uint64_t position = 0;
  SweepInstance instance;
  std::vector<std::pair<std::size_t, Rules>> combinations;
  std::vector<SearchResult> results;
  // Per combination, per tightness measure: the reference value.
  std::vector<std::vector<std::optional<Rational>>> references;
};

class Sweep {
 public:
  Sweep(const InstanceFeed& feed, std::span<const Property* const> properties, const SweepOptions& options)
      : feed_(feed), properties_(properties), options_(options) {
    for (const Property* p : properties) {
      ClaimTotals t;
      t.id = std::string(p->id());
      t.quantifier = p->quantifier();
      report_.claims.push_back(t);
    }
    report_.reductions = options.reductions;
    report_.jobs = options.jobs;
    for (const TightnessMeasure& m : options.tightness) report_.tightness_measures.push_back(m.name);
  }

  SweepReport run() {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t jobs = std::max<std::size_t>(1, options_.jobs);
    // One search per worker; a worker whose feed is empty helps the others'
    // large layers (pool.hpp).
    WorkerPool pool(jobs - 1);
    pool_ = &pool;
    pool.run_on_all([this](std::size_t worker) { work(worker); });
    if (error_) std::rethrow_exception(error_);
    report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(report_);
  }

 private:
  // Takes the next instance of this shard; false at the end or past the deadline.
  bool take(InstanceResults& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (true) {
      if (stop_ || error_) return false;
      if (options_.deadline && std::chrono::steady_clock::now() > *options_.deadline) {
        mark_incomplete(report_, "time-limit");
        stop_ = true;
        return false;
      }
      if (!feed_(out.instance)) return false;
      const std::uint64_t position = next_position_++;
      if (position % options_.shard_count != options_.shard_index) continue;
      out.position = position;
      ++report_.instances;
      return true;
    }
  }

  void work(std::size_t worker) {
    try {
      InstanceResults item;
      while (take(item)) {
        item.combinations.clear();
        item.results.clear();
        item.references.clear();
        for (const Rules& rules : options_.variants)
          for (std::size_t k : options_.robots) {
            if (rules.crash >= k) continue;  // crash:f needs f + 1 robots
            Model model(item.instance.graph, k, rules);
            SearchOptions search_options;
            search_options.reductions = options_.reductions;
            search_options.limits.max_states = options_.max_states;
            search_options.limits.deadline = options_.deadline;
            search_options.limits.stop = options_.stop;
            search_options.record_largest = !options_.tightness.empty();
            search_options.automorphism_generators = item.instance.automorphisms;
            search_options.pool = pool_;
            search_options.worker = worker;
            item.combinations.emplace_back(k, rules);
            item.results.push_back(search(model, properties_, search_options));
            std::vector<std::optional<Rational>>& refs = item.references.emplace_back();
            for (const TightnessMeasure& m : options_.tightness) refs.push_back(m.reference(model));
          }
        fold(item);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }

  void fold(InstanceResults& item) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t c = 0; c < item.results.size(); ++c) {
      const SearchResult& r = item.results[c];
      const auto& [k, rules] = item.combinations[c];
      Row& row = report_.rows[RowKey{item.instance.family, item.instance.size, k, rules.variant_name()}];
      ++row.instances;
      ++report_.searches;
      if (!r.complete) {
        ++row.incomplete;
        mark_incomplete(report_, r.stopped_by);
      }
      row.executions += r.summary.executions;
      row.states += r.summary.states;
      row.sum_min_time += r.summary.min_exploration_time;
      row.sum_max_time += r.summary.max_exploration_time;
      report_.executions += r.summary.executions;
      report_.states += r.summary.states;
      if (r.complete && !r.largest_execution.empty()) fold_tightness(item, c, row);
      for (std::size_t p = 0; p < r.properties.size(); ++p) {
        const PropertyResult& pr = r.properties[p];
        ClaimTotals& totals = report_.claims[p];
        if (pr.verdict == Verdict::not_applicable && totals.not_applicable_reason.empty())
          totals.not_applicable_reason = pr.not_applicable_reason;
        const bool failed = count_verdict(totals, row, pr.verdict, r.summary.executions);
        // The smallest counterexample (universal) or witness (existential).
        const bool keep = totals.quantifier == Quantifier::universal ? failed
                                                                     : pr.verdict == Verdict::holds && pr.counterexample;
        if (!keep || !pr.counterexample) continue;
        FoundCounterexample found{item.instance.name, item.instance.family, item.instance.size,
                                  item.instance.graph, k, rules, *pr.counterexample, item.position};
        if (!totals.smallest || smaller(found, *totals.smallest)) totals.smallest = std::move(found);
      }
    }
    if (options_.progress) options_.progress(report_.instances, report_.states);
  }

  // Keeps the combination's largest execution where it beats the row's worst
  // ratio of a measure (ties: the first in the feed).
  void fold_tightness(const InstanceResults& item, std::size_t c, Row& row) {
    const SearchResult& r = item.results[c];
    row.tightness.resize(options_.tightness.size());
    for (std::size_t m = 0; m < options_.tightness.size(); ++m) {
      const std::optional<Rational>& ref = item.references[c][m];
      if (!ref || ref->p == 0) continue;
      const std::uint32_t t = r.summary.max_exploration_time;
      const Rational ratio{t * ref->q, ref->p};
      std::optional<TightnessEntry>& worst = row.tightness[m];
      const bool better = !worst || worst->ratio < ratio || (!(ratio < worst->ratio) && item.position < worst->position);
      if (!better) continue;
      worst = TightnessEntry{ratio, t, *ref, item.instance.name, item.position, r.largest_execution};
    }
  }

  const InstanceFeed& feed_;
  std::span<const Property* const> properties_;
  const SweepOptions& options_;
  WorkerPool* pool_ = nullptr;
  std::mutex mutex_;
  SweepReport report_;
  std::uint64_t next_position_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace

SweepReport sweep(const InstanceFeed& feed, std::span<const Property* const> properties,
                  const SweepOptions& options) {
  Sweep s(feed, properties, options);
  return s.run();
}

}  // namespace mrdfs::checker
