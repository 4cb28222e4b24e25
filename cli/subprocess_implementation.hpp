// An implementation under certification that runs as a subprocess and speaks
// the JSON Lines protocol of docs/certify-protocol.md on its stdin/stdout.
#pragma once

#include <sys/types.h>

#include <string>

#include "mrdfs/checker/live.hpp"

namespace mrdfs::cli {

class SubprocessImplementation final : public Implementation {
 public:
  // Starts `/bin/sh -c command` and exchanges hello messages; throws
  // ImplementationFailure if it does not answer within `timeout_seconds`.
  SubprocessImplementation(std::string command, double timeout_seconds);
  ~SubprocessImplementation() override;

  std::string name() const override { return name_; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  Port decide(const Observation& observation) override;
  void end_run(std::uint64_t run) override;

 private:
  void send(const std::string& line);
  std::string receive(const std::string& waiting_for);
  [[noreturn]] void fail(const std::string& what);
  void stop();

  std::string command_, name_;
  double timeout_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::string buffer_;
};

}  // namespace mrdfs::cli
