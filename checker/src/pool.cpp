// The worker pool (see pool.hpp). Loops are taken chunk by chunk through an
// atomic counter; the mutex guards only the list of posted loops and the
// run_on_all hand-over. A chunk's exception is kept in its loop, never let
// out of a helper thread (which would call std::terminate).
#include "mrdfs/checker/pool.hpp"

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

WorkerPool::WorkerPool(std::size_t helpers) {
  MRDFS_INVARIANT(helpers < 255, "too many worker threads");
  for (std::size_t i = 0; i < helpers; ++i) helpers_.emplace_back([this, i] { helper_main(i + 1); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

bool WorkerPool::help_once(std::size_t self) {
  std::shared_ptr<Loop> loop;
  std::size_t chunk = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    while (!loops_.empty()) {
      std::shared_ptr<Loop>& front = loops_.front();
      chunk = front->next.fetch_add(1);
      if (chunk < front->chunks) {
        loop = front;
        break;
      }
      loops_.pop_front();  // every chunk is taken; the poster waits for the last ones
    }
  }
  if (!loop) return false;
  run_chunk(*loop, chunk, self);
  return true;
}

void WorkerPool::run_chunk(Loop& loop, std::size_t chunk, std::size_t self) {
  if (!loop.failed.load()) {
    try {
      loop.body(chunk, self);
    } catch (...) {
      std::lock_guard<std::mutex> lock(loop.error_lock);
      if (!loop.error) loop.error = std::current_exception();
      loop.failed.store(true);
    }
  }
  // The poster may free what the loop touches once the last chunk counts.
  if (loop.finished.fetch_add(1) + 1 == loop.chunks) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
}

void WorkerPool::parallel_for(std::size_t chunks, std::size_t self,
                              const std::function<void(std::size_t, std::size_t)>& body) {
  if (chunks == 0) return;
  if (chunks == 1 || helpers_.empty()) {
    for (std::size_t c = 0; c < chunks; ++c) body(c, self);
    return;
  }
  auto loop = std::make_shared<Loop>();
  loop->body = body;
  loop->chunks = chunks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    loops_.push_back(loop);
  }
  wake_.notify_all();
  while (true) {
    std::size_t chunk = loop->next.fetch_add(1);
    if (chunk >= chunks) break;
    run_chunk(*loop, chunk, self);
  }
  // Wait for chunks taken by others, helping with other loops meanwhile.
  while (loop->finished.load() < chunks) {
    if (help_once(self)) continue;
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::microseconds(200),
                   [&] { return loop->finished.load() >= chunks || !loops_.empty(); });
  }
  if (loop->error) std::rethrow_exception(loop->error);
}

void WorkerPool::help_until(std::size_t self, const std::function<bool()>& done) {
  while (!done()) {
    if (help_once(self)) continue;
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::milliseconds(1), [&] { return !loops_.empty(); });
  }
}

void WorkerPool::run_on_all(const std::function<void(std::size_t)>& body) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    all_body_ = body;
    all_running_ = helpers_.size() + 1;
    ++all_generation_;
  }
  wake_.notify_all();
  std::exception_ptr mine;
  try {
    body(0);
  } catch (...) {
    mine = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    --all_running_;
  }
  wake_.notify_all();
  help_until(0, [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    return all_running_ == 0;
  });
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    all_body_ = nullptr;
    error = mine ? mine : all_error_;
    all_error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void WorkerPool::helper_main(std::size_t self) {
  std::size_t seen = 0;
  while (true) {
    std::function<void(std::size_t)> body;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || all_generation_ != seen || !loops_.empty(); });
      if (stopping_) return;
      if (all_generation_ != seen) {
        seen = all_generation_;
        body = all_body_;
      }
    }
    if (body) {
      std::exception_ptr error;
      try {
        body(self);
      } catch (...) {
        error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (error && !all_error_) all_error_ = error;
        --all_running_;
      }
      wake_.notify_all();
      continue;
    }
    help_once(self);
  }
}

}  // namespace mrdfs::checker
