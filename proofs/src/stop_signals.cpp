// Stopping `prove` on SIGINT and SIGTERM (see stop_signals.hpp).
#include "mrdfs/proofs/stop_signals.hpp"

#include <fmt/format.h>
#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <ctime>
#include <iostream>

namespace mrdfs::proofs {

WaitedStopSignals::WaitedStopSignals() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set_, &previous_);
  thread_ = std::thread([this] {
    const timespec tick{0, 100'000'000};
    while (!done_) {
      const int signal = sigtimedwait(&set_, nullptr, &tick);
      if (signal < 0) continue;
      if (raised_) _exit(128 + signal);
      raised_ = true;
      std::cerr << fmt::format("\nmrdfs: {}: stopping after the proof attempt in progress; the partial report "
                               "follows (again to quit at once)\n",
                               signal == SIGINT ? "SIGINT" : "SIGTERM");
    }
  });
}

WaitedStopSignals::~WaitedStopSignals() {
  done_ = true;
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace mrdfs::proofs
