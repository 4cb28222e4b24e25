// Stopping `prove` on SIGINT and SIGTERM. Z3 installs a SIGINT handler of its
// own around each check, and the proofs run two checks at once in two
// threads: a SIGINT delivered there would only cancel one query (and can
// reach a handler of a check already over). So the signals are taken by a
// thread of their own while every other thread blocks them.
#pragma once

#include <signal.h>

#include <atomic>
#include <thread>

namespace mrdfs::proofs {

// Blocks SIGINT and SIGTERM while it lives and waits for them on a thread of
// its own: the first sets raised() (the proof attempt in progress ends, the
// partial report follows) and says so on stderr; the second ends the process
// at once (exit status 128 + the signal). Create it on the main thread before
// any other thread starts, so that they inherit the mask.
class WaitedStopSignals {
 public:
  WaitedStopSignals();
  ~WaitedStopSignals();
  WaitedStopSignals(const WaitedStopSignals&) = delete;
  WaitedStopSignals& operator=(const WaitedStopSignals&) = delete;
  bool raised() const { return raised_; }
  // The flag raised() reads, for the calls that take a stop flag.
  const std::atomic<bool>& flag() const { return raised_; }

 private:
  sigset_t set_{}, previous_{};
  std::atomic<bool> done_{false}, raised_{false};
  std::thread thread_;
};

}  // namespace mrdfs::proofs
