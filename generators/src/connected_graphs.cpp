// Running nauty's geng (Brendan McKay, "nauty and Traces User's Guide", section
// "geng") and reading its graph6 output line by line, so that the graphs are
// streamed and never all held in memory.
//
// The program is `nauty-geng` (Debian's name) unless the environment variable
// MRDFS_GENG names another. `-c` keeps the connected graphs, `-q` silences the
// summary on standard error. geng's output order is its own (canonical
// augmentation); it is fixed for a given nauty version.
#include "mrdfs/generators/connected_graphs.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace mrdfs::generators {

namespace {

std::string geng_program() {
  const char* program = std::getenv("MRDFS_GENG");
  return program != nullptr && *program != '\0' ? program : "nauty-geng";
}

}  // namespace

ConnectedGraphStream::ConnectedGraphStream(ConnectedGraphStream&& other) noexcept
    : vertices_(other.vertices_),
      pid_(std::exchange(other.pid_, -1)),
      output_(std::exchange(other.output_, nullptr)),
      ended_(other.ended_),
      line_(std::exchange(other.line_, nullptr)),
      line_capacity_(std::exchange(other.line_capacity_, 0)) {}

ConnectedGraphStream& ConnectedGraphStream::operator=(ConnectedGraphStream&& other) noexcept {
  if (this != &other) {
    stop();
    std::free(line_);
    vertices_ = other.vertices_;
    pid_ = std::exchange(other.pid_, -1);
    output_ = std::exchange(other.output_, nullptr);
    ended_ = other.ended_;
    line_ = std::exchange(other.line_, nullptr);
    line_capacity_ = std::exchange(other.line_capacity_, 0);
  }
  return *this;
}

ConnectedGraphStream::~ConnectedGraphStream() {
  stop();
  std::free(line_);
}

void ConnectedGraphStream::start() {
  const std::string program = geng_program();
  const std::string count = std::to_string(vertices_);
  int pipe_ends[2];
  if (pipe2(pipe_ends, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot create a pipe for " + program + ": " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], STDOUT_FILENO);
  std::string arg0 = program, arg1 = "-cq", arg2 = count;
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), nullptr};
  const int error = posix_spawnp(&pid_, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_ends[1]);
  if (error != 0) {
    close(pipe_ends[0]);
    pid_ = -1;
    throw std::runtime_error("cannot run " + program + " -cq " + count + ": " + std::strerror(error) +
                             " (install Debian's package nauty, or set MRDFS_GENG to geng's path)");
  }
  output_ = fdopen(pipe_ends[0], "r");
  if (output_ == nullptr) {
    close(pipe_ends[0]);
    stop();
    throw std::runtime_error("cannot read the output of " + program);
  }
}

void ConnectedGraphStream::finish() {
  std::fclose(output_);
  output_ = nullptr;
  int status = 0;
  const pid_t pid = std::exchange(pid_, -1);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ended_ = true;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(geng_program() + " -cq " + std::to_string(vertices_) +
                             " did not finish cleanly (status " + std::to_string(status) + ")");
}

void ConnectedGraphStream::stop() noexcept {
  if (output_ != nullptr) std::fclose(output_);
  output_ = nullptr;
  if (pid_ > 0) {
    // The child has not been waited for, so pid_ still names it (perhaps a zombie).
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
}

bool ConnectedGraphStream::next(Graph6& out) {
  if (ended_) return false;
  if (output_ == nullptr) start();
  const ssize_t length = getline(&line_, &line_capacity_, output_);
  if (length < 0) {
    finish();
    return false;
  }
  out = decode_graph6(std::string_view(line_, static_cast<std::size_t>(length)),
                      geng_program() + " output");
  return true;
}

}  // namespace mrdfs::generators
