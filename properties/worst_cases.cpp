// The worst case of each instance (see worst_cases.hpp): one search per
// instance, instances taken from the feed by the workers of one pool, each
// search's large layers shared with the idle workers.
#include "mrdfs/properties/worst_cases.hpp"

#include <mutex>

#include "mrdfs/checker/pool.hpp"

namespace mrdfs::properties {

std::vector<InstanceWorstCase> worst_cases(const checker::InstanceFeed& feed, std::size_t robots, const Rules& rules,
                                           std::size_t jobs, const checker::SearchLimits& limits) {
  std::vector<InstanceWorstCase> out;
  std::mutex lock;
  checker::WorkerPool pool(jobs > 1 ? jobs - 1 : 0);
  pool.run_on_all([&](std::size_t worker) {
    while (true) {
      checker::SweepInstance instance;
      std::size_t at = 0;
      {
        std::lock_guard<std::mutex> guard(lock);
        if (!feed(instance)) return;
        at = out.size();
        out.emplace_back();
      }
      checker::SearchOptions options;
      options.limits = limits;
      options.record_largest = true;
      options.automorphism_generators = instance.automorphisms;
      options.pool = &pool;
      options.worker = worker;
      const Model model(instance.graph, robots, rules);
      checker::SearchResult r = checker::search(model, {}, options);
      InstanceWorstCase w;
      w.instance = instance.name;
      w.edges = instance.graph.edge_count();
      w.radius = instance.graph.radius();
      w.complete = r.complete;
      w.stopped_by = r.stopped_by;
      w.time = r.summary.max_exploration_time;
      w.execution = std::move(r.largest_execution);
      std::lock_guard<std::mutex> guard(lock);
      out[at] = std::move(w);
    }
  });
  return out;
}

}  // namespace mrdfs::properties
