// The subprocess side of live certification (see subprocess_implementation.hpp
// and docs/certify-protocol.md). Every read waits at most the time-out; a
// child that exits, closes its output, or answers something malformed is
// reported, never waited for forever.
#include "subprocess_implementation.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace mrdfs::cli {

using nlohmann::json;

SubprocessImplementation::SubprocessImplementation(std::string command, double timeout_seconds)
    : command_(std::move(command)), name_(command_), timeout_(timeout_seconds) {
  ::signal(SIGPIPE, SIG_IGN);  // a child that died makes write() fail with EPIPE instead
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw ImplementationFailure("cannot create pipes");
  pid_ = ::fork();
  if (pid_ < 0) throw ImplementationFailure("cannot start a process");
  if (pid_ == 0) {
    ::dup2(in[0], 0);
    ::dup2(out[1], 1);
    ::close(in[0]);
    ::close(in[1]);
    ::close(out[0]);
    ::close(out[1]);
    ::execl("/bin/sh", "sh", "-c", command_.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  send(json{{"type", "hello"}, {"protocol", 1}}.dump());
  json hello;
  try {
    hello = json::parse(receive("its hello"));
  } catch (const json::parse_error&) {
    fail("its hello is not valid JSON");
  }
  if (!hello.is_object() || hello.value("type", "") != "hello") fail("the first answer must be {\"type\": \"hello\", ...}");
  name_ = hello.value("name", command_);
}

SubprocessImplementation::~SubprocessImplementation() {
  if (pid_ > 0) {
    try {
      send(json{{"type", "bye"}}.dump());
    } catch (...) {
    }
    stop();
  }
}

void SubprocessImplementation::stop() {
  if (to_child_ >= 0) ::close(to_child_);
  if (from_child_ >= 0) ::close(from_child_);
  to_child_ = from_child_ = -1;
  if (pid_ <= 0) return;
  // Give it a moment to exit after "bye" or EOF, then kill it.
  for (int i = 0; i < 50; ++i) {
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    ::usleep(10000);
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

void SubprocessImplementation::fail(const std::string& what) {
  std::string status;
  if (pid_ > 0) {
    int code = 0;
    if (::waitpid(pid_, &code, WNOHANG) == pid_) {
      status = WIFEXITED(code) ? fmt::format(" (it exited with status {})", WEXITSTATUS(code))
                               : fmt::format(" (it was killed by signal {})", WTERMSIG(code));
      pid_ = -1;
    }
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
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("it stopped reading its input");
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

std::string SubprocessImplementation::receive(const std::string& waiting_for) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::duration<double>(timeout_);
  while (true) {
    std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) fail(fmt::format("no answer within {} s while waiting for {}", timeout_, waiting_for));
    pollfd fd{from_child_, POLLIN, 0};
    int ready = ::poll(&fd, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    char chunk[4096];
    ssize_t n = ::read(from_child_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(fmt::format("it closed its output (crashed?) while we waited for {}", waiting_for));
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

void SubprocessImplementation::start_run(std::uint64_t run, std::size_t robots, const std::string& instance) {
  send(json{{"type", "run"}, {"run", run}, {"robots", robots}, {"instance", instance}}.dump());
  std::string line = receive(fmt::format("its answer to run {}", run));
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error&) {
    fail(fmt::format("its answer to run {} is not valid JSON: {}", run, line));
  }
  if (!j.is_object() || j.value("type", "") != "ready") fail(fmt::format("it must answer run {} with {{\"type\": \"ready\"}}", run));
}

Port SubprocessImplementation::decide(const Observation& o) {
  json ports = json::array();
  for (const auto& p : o.ports) ports.push_back({{"finished", p.finished}, {"departures", p.departures}});
  json visitors = json::array();
  for (const auto& v : o.visitors)
    visitors.push_back({{"robot", v.robot},
                        {"entrance", v.entrance == kNoEntrance ? json(nullptr) : json(v.entrance)},
                        {"last_left", v.last_left == kNoPort ? json(nullptr) : json(v.last_left)}});
  json announced = json::array();
  for (const auto& [r, p] : o.announced)
    announced.push_back({{"robot", r}, {"port", p == kNoPort ? json(nullptr) : json(p)}});
  json request = {{"type", "decide"},
                  {"run", o.run},
                  {"t", o.time},
                  {"robot", o.robot},
                  {"vertex", o.vertex},
                  {"root", o.root},
                  {"degree", o.ports.size()},
                  {"arrival_port", o.arrival_port == kNoPort ? json(nullptr) : json(o.arrival_port)},
                  {"ports", ports},
                  {"visitors", visitors},
                  {"here", o.here},
                  {"announced", announced}};
  send(request.dump());
  const std::string waiting = fmt::format("robot {}'s decision at t = {} in run {}", o.robot, o.time, o.run);
  std::string line = receive(waiting);
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error&) {
    fail(fmt::format("{}: the answer is not valid JSON: {}", waiting, line));
  }
  if (!j.is_object() || !j.contains("port"))
    fail(fmt::format("{}: expected {{\"port\": P}} or {{\"port\": null}}, got {}", waiting, line));
  const json& p = j["port"];
  if (p.is_null()) return kNoPort;
  if (!p.is_number_integer() || p.get<std::int64_t>() < 0 || p.get<std::int64_t>() >= 254)
    fail(fmt::format("{}: \"port\" must be a port number or null, got {}", waiting, p.dump()));
  return static_cast<Port>(p.get<std::int64_t>());
}

void SubprocessImplementation::end_run(std::uint64_t run) { send(json{{"type", "end"}, {"run", run}}.dump()); }

}  // namespace mrdfs::cli
