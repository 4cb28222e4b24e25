// The subprocess side of live certification (see subprocess_implementation.hpp
// and docs/certify-protocol.md). Every read waits at most the time-out; a
// child that exits, closes its output, or answers something malformed is
// reported, never waited for forever. The messages themselves are built and
// parsed in certify/src/protocol.cpp; this file only moves lines.
//
// The command runs under /bin/sh in a process group of its own, and this
// process is a child subreaper (Linux), so that whatever the implementation
// starts can be killed with the group and reaped here: an implementation that
// ignores "bye" or hangs leaves no process behind.
#include "mrdfs/certify/subprocess_implementation.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <fmt/format.h>

#include "mrdfs/certify/protocol.hpp"

namespace mrdfs {

namespace {

// The longest wait the clock arithmetic is asked for (about 31 years).
constexpr double kLongestWait = 1e9;

// How a child ended, from waitid's report.
std::string exit_status(const siginfo_t& info) {
  return info.si_code == CLD_EXITED ? fmt::format(" (it exited with status {})", info.si_status)
                                    : fmt::format(" (it was killed by signal {})", info.si_status);
}

}  // namespace

SubprocessImplementation::SubprocessImplementation(std::string command, double timeout_seconds,
                                                   std::function<bool()> stop_requested)
    : command_(std::move(command)), name_(command_), timeout_(std::min(timeout_seconds, kLongestWait)),
      stop_(std::move(stop_requested)) {
  ::signal(SIGPIPE, SIG_IGN);  // a child that died makes write() fail with EPIPE instead
#ifdef __linux__
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);  // orphans of the implementation become ours to reap
#endif
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw ImplementationFailure("cannot create pipes");
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw ImplementationFailure("cannot create pipes");
  }
  pid_ = ::fork();
  if (pid_ < 0) {
    for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
    throw ImplementationFailure("cannot start a process");
  }
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::dup2(in[0], 0);  // dup2 clears close-on-exec on 0 and 1
    ::dup2(out[1], 1);
    ::execl("/bin/sh", "sh", "-c", command_.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also here, so that no kill can come before the child's own setpgid
  ::close(in[0]);
  ::close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  last_request_ = "hello";
  send(protocol::hello_request());
  std::string line;
  try {
    line = receive("its hello");
  } catch (const CertificationStopped&) {
    stop();
    throw;
  }
  try {
    std::string name = protocol::parse_hello(line);
    if (!name.empty()) name_ = std::move(name);
  } catch (const ImplementationFailure& e) {
    fail(e.what());
  }
}

SubprocessImplementation::~SubprocessImplementation() {
  if (pid_ > 0) {
    try {
      send(protocol::bye_request());
    } catch (...) {
    }
    stop();
  }
}

void SubprocessImplementation::stop() {
  if (to_child_ >= 0) ::close(to_child_);
  if (from_child_ >= 0) ::close(from_child_);
  to_child_ = from_child_ = -1;
  if (pid_ <= 1) return;
  // Give the shell a moment to exit after "bye" or EOF. It is not reaped yet,
  // so its pid still names the process group.
  for (int i = 0; i < 50; ++i) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_)
      break;
    ::usleep(10000);
  }
  // Whatever is left of the group (an implementation that ignored "bye", or
  // what it started) is killed, then everything of it that is ours is reaped.
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
  }
  while (::waitpid(-pid_, nullptr, 0) > 0 || errno == EINTR) {
  }
  pid_ = -1;
}

void SubprocessImplementation::fail(const std::string& what) {
  std::string status;
  // A child that closed its output is usually exiting: a moment for its status.
  for (int i = 0; pid_ > 1 && i < 10 && status.empty(); ++i) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_)
      status = exit_status(info);
    else
      ::usleep(10000);
  }
  stop();
  throw ImplementationFailure(fmt::format("implementation \"{}\": {}{}", command_, what, status));
}

void SubprocessImplementation::send(const std::string& line) {
  std::string text = line + "\n";
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(to_child_, p, left);
    if (n < 0 && errno == EINTR) {
      if (stop_ && stop_()) throw CertificationStopped("stopped while writing to the implementation");
      continue;
    }
    if (n <= 0) fail("it stopped reading its input");
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

bool SubprocessImplementation::readable(int milliseconds) {
  if (!buffer_.empty()) return true;
  pollfd fd{from_child_, POLLIN, 0};
  int ready;
  do ready = ::poll(&fd, 1, milliseconds);
  while (ready < 0 && errno == EINTR);
  return ready > 0;
}

std::string SubprocessImplementation::receive(const std::string& waiting_for) {
  using clock = std::chrono::steady_clock;
  const auto deadline =
      clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(timeout_));
  while (true) {
    std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    if (stop_ && stop_()) throw CertificationStopped("stopped while waiting for " + waiting_for);
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) fail(fmt::format("no answer within {} s while waiting for {}", timeout_, waiting_for));
    // In slices of 100 ms, so that a request to stop is seen within one.
    pollfd fd{from_child_, POLLIN, 0};
    int ready = ::poll(&fd, 1, static_cast<int>(std::min<decltype(left)>(left, 100)));
    if (ready <= 0) continue;  // a slice passed, or a signal came (EINTR)
    char chunk[4096];
    ssize_t n = ::read(from_child_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(fmt::format("it closed its output (crashed?) while we waited for {}", waiting_for));
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

void SubprocessImplementation::check_unasked(bool wait) {
  if (from_child_ < 0) return;
  const int grace = wait ? static_cast<int>(std::min(timeout_, 0.25) * 1000) : 0;
  if (!readable(grace)) return;
  // Something is there: read it (a moment more for the rest of its line) to quote it.
  for (int i = 0; i < 10 && buffer_.find('\n') == std::string::npos; ++i) {
    pollfd fd{from_child_, POLLIN, 0};
    if (::poll(&fd, 1, 10) <= 0) continue;
    char chunk[4096];
    ssize_t n = ::read(from_child_, chunk, sizeof chunk);
    if (n <= 0) break;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
  if (buffer_.empty()) return;  // the output was closed: the next request reports it
  std::string line = buffer_.substr(0, buffer_.find('\n'));
  if (std::string twice = answered_twice(line); !twice.empty()) fail(twice);
  // Without echoed fields which request was answered twice cannot be known;
  // when the last two answers read are the same line, the earlier one may be.
  std::string perhaps;
  if (asked_.size() >= 2 && asked_.back().line == asked_[asked_.size() - 2].line)
    perhaps = fmt::format("; a request was answered twice, perhaps {} (its answer {} came again and was read as "
                          "the answer to {}): repeat the request's \"robot\", \"t\" and \"run\" in each answer "
                          "to have it named",
                          asked_[asked_.size() - 2].what, protocol::quoted(asked_[asked_.size() - 2].line),
                          asked_.back().what);
  fail(fmt::format("protocol error: it wrote a line nobody asked for (after {}): {}{}", last_request_,
                   protocol::quoted(line), perhaps));
}

std::string SubprocessImplementation::answered_twice(const std::string& extra) const {
  // The line read as the answer to the last request belongs to the one
  // before it if it repeats that one's "robot", "t" and "run": then that one
  // was answered twice, and the line after it is the last one's answer.
  if (asked_.size() < 2) return "";
  const Asked& before = asked_[asked_.size() - 2];
  const Asked& last = asked_.back();
  if (protocol::echoes(last.line, last.robot, last.time, last.run)) return "";
  if (!protocol::echoes(last.line, before.robot, before.time, before.run)) return "";
  const std::string rest =
      extra.empty() ? std::string() : fmt::format("; its answer to that is the next line, {}", protocol::quoted(extra));
  return fmt::format("protocol error: it answered {} twice ({} came on two lines), and the second line was read "
                     "as the answer to {}{}",
                     before.what, protocol::quoted(before.line), last.what, rest);
}

void SubprocessImplementation::crashed(std::uint64_t run, RobotId robot, std::uint32_t time) {
  check_unasked(false);
  last_request_ = fmt::format("the crash of robot {} in run {}", robot, run);
  send(protocol::crash_request(run, robot, time));
}

void SubprocessImplementation::start_run(std::uint64_t run, std::size_t robots, const std::string& instance) {
  check_unasked(false);
  asked_.clear();
  last_request_ = fmt::format("its answer to run {}", run);
  send(protocol::run_request(run, robots, instance));
  std::string line = receive(last_request_);
  try {
    protocol::parse_ready(line, run);
  } catch (const ImplementationFailure& e) {
    fail(e.what());
  }
}

Port SubprocessImplementation::decide(const Observation& o) {
  check_unasked(false);
  const std::string waiting = fmt::format("robot {}'s decision at t = {} in run {}", o.robot, o.time, o.run);
  last_request_ = "its answer to " + waiting;
  send(protocol::decide_request(o));
  std::string line = receive(waiting);
  if (asked_.size() == 2) asked_.erase(asked_.begin());
  asked_.push_back(Asked{waiting, o.robot, o.time, o.run, line});
  try {
    return protocol::parse_decision(line, o);
  } catch (const ImplementationFailure& e) {
    // An answer to the request before (its echoes say so) is that one answered twice.
    if (std::string twice = answered_twice(""); !twice.empty() && !protocol::echoes(line, o.robot, o.time, o.run))
      fail(twice);
    fail(e.what());
  }
}

void SubprocessImplementation::end_run(std::uint64_t run) {
  check_unasked(false);
  last_request_ = fmt::format("the end of run {}", run);
  send(protocol::end_request(run));
}

}  // namespace mrdfs
