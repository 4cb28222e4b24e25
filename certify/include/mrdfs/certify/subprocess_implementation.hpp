// An implementation under certification that runs as a subprocess and speaks
// the JSON Lines protocol of docs/certify-protocol.md on its stdin/stdout.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "mrdfs/certify/live.hpp"

namespace mrdfs {

class SubprocessImplementation final : public Implementation {
 public:
  // Starts `/bin/sh -c command` in a process group of its own and exchanges
  // hello messages; throws ImplementationFailure if it does not answer within
  // `timeout_seconds` (a positive number; above 10^9 s, 10^9 s). While it
  // waits for an answer it polls `stop` every 100 ms, and throws
  // CertificationStopped when it says so.
  SubprocessImplementation(std::string command, double timeout_seconds, std::function<bool()> stop_requested = {});
  // Says bye, and kills and reaps whatever of the process group is left.
  ~SubprocessImplementation() override;

  std::string name() const override { return name_; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  Port decide(const Observation& observation) override;
  void crashed(std::uint64_t run, RobotId robot, std::uint32_t time) override;
  void end_run(std::uint64_t run) override;
  void check_unasked(bool wait) override;

 private:
  void send(const std::string& line);
  std::string receive(const std::string& waiting_for);
  // Returns true iff a byte is ready to read within `milliseconds`.
  bool readable(int milliseconds);
  [[noreturn]] void fail(const std::string& what);
  void stop();

  // Says which request was answered twice, if the line read as the answer to
  // the last request, or `extra` (a line after it), shows one; else "".
  std::string answered_twice(const std::string& extra) const;

  std::string command_, name_;
  double timeout_;
  std::function<bool()> stop_;
  pid_t pid_ = -1;  // the shell, leader of the process group pid_
  int to_child_ = -1, from_child_ = -1;
  std::string buffer_;
  std::string last_request_;  // for messages about lines nobody asked for
  // The last two decisions asked in the run (what was asked, the line read),
  // to tell a request answered twice from the next one's answer.
  struct Asked {
    std::string what;
    RobotId robot = 0;
    std::uint32_t time = 0;
    std::uint64_t run = 0;
    std::string line;
  };
  std::vector<Asked> asked_;
};

}  // namespace mrdfs
