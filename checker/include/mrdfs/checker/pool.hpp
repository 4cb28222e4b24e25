// A pool of worker threads that share parallel loops.
//
// A sweep runs one search per worker; a search with a large layer posts a
// parallel loop over its chunks, works on it itself, and every worker that
// is idle (the sweep's feed is empty, or it waits for its own loop to finish)
// takes chunks of any posted loop. So a single large instance uses every core
// while the many small instances of a sweep each use one.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace mrdfs::checker {

class WorkerPool {
 public:
  // Starts `helpers` helper threads (workers 1..helpers; worker 0 is the
  // caller of run()). Requires helpers < 255.
  explicit WorkerPool(std::size_t helpers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // The number of workers, the callers' included.
  std::size_t workers() const { return helpers_.size() + 1; }

  // Calls body(chunk, worker) for every chunk in [0, chunks), on the calling
  // thread (as worker `self`) and on every idle worker, and returns when all
  // chunks are done. Safe to call from several workers at once. If a body
  // throws (std::bad_alloc), the chunks not yet begun are skipped, the call
  // waits for those begun on other workers, and rethrows the first exception
  // on the calling thread: nothing the loop touches is freed while a helper
  // still works on it.
  void parallel_for(std::size_t chunks, std::size_t self,
                    const std::function<void(std::size_t chunk, std::size_t worker)>& body);

  // Runs body(worker) on every worker, the caller as worker 0, and returns
  // when all have returned; while one waits for the others it helps with
  // their parallel loops. The first exception a body throws is rethrown once
  // all have returned.
  void run_on_all(const std::function<void(std::size_t worker)>& body);

  // Called by a worker that has nothing of its own to do: helps with posted
  // loops until `done()` returns true.
  void help_until(std::size_t self, const std::function<bool()>& done);

 private:
  struct Loop {
    std::function<void(std::size_t, std::size_t)> body;
    std::size_t chunks = 0;
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> failed{false};
    std::mutex error_lock;
    std::exception_ptr error;  // the first exception of a body
  };
  // Runs chunk `chunk` of `loop` as `self` (skipped once the loop failed),
  // keeping its exception, and counts it finished.
  void run_chunk(Loop& loop, std::size_t chunk, std::size_t self);
  // Runs one chunk of some posted loop as `self`; false if there was none.
  bool help_once(std::size_t self);
  void helper_main(std::size_t self);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Loop>> loops_;
  std::function<void(std::size_t)> all_body_;
  std::size_t all_generation_ = 0, all_running_ = 0;
  std::exception_ptr all_error_;
  bool stopping_ = false;
  std::vector<std::thread> helpers_;
};

}  // namespace mrdfs::checker
