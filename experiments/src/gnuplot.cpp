// gnuplot as a subprocess (see gnuplot.hpp): posix_spawnp, so that a missing
// program is told apart from a failing one without a shell in between.
#include "mrdfs/experiments/gnuplot.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <vector>

extern char** environ;

namespace mrdfs::experiments {

std::string gnuplot_string(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

PlotResult plot(const std::string& program, const std::string& directory, const std::string& name) {
  const std::string stem = directory + "/" + name;
  const std::string temporary = fmt::format("{}.partial.{}", stem, ::getpid());
  const std::string assignments =
      fmt::format("data = {}; out = {}", gnuplot_string(stem + ".csv"), gnuplot_string(temporary));
  const std::string script = stem + ".gp";
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>("-e"),
                             const_cast<char*>(assignments.c_str()), const_cast<char*>(script.c_str()), nullptr};
  pid_t pid = 0;
  int spawned = ::posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  auto remove_partials = [&] {
    std::remove((temporary + ".png").c_str());
    std::remove((temporary + ".svg").c_str());
  };
  if (spawned != 0) return spawned == ENOENT ? PlotResult::missing : PlotResult::failed;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    remove_partials();
    return WIFEXITED(status) && WEXITSTATUS(status) == 127 ? PlotResult::missing : PlotResult::failed;
  }
  for (const char* format : {".png", ".svg"}) {
    if (std::rename((temporary + format).c_str(), (stem + format).c_str()) != 0) {
      remove_partials();
      return PlotResult::failed;
    }
  }
  return PlotResult::drawn;
}

}  // namespace mrdfs::experiments
