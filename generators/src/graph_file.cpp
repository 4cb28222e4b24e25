// Opening a graph file and choosing its reader by the file name's ending;
// reading a whole file with a bound on its size.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <string>

#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

std::string read_text_file(const std::string& path, std::size_t limit, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(what + ": cannot read the file (" + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(what + ": is a directory, not a file");
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) return text;
    if (n < 0) {
      if (errno == EINTR) throw InputError(what + ": reading stopped by a signal");
      throw InputError(what + ": cannot read the file (" + std::strerror(errno) + ")");
    }
    if (text.size() + static_cast<std::size_t>(n) > limit)
      throw InputError(what + ": more than " +
                       (limit % (1 << 20) == 0 ? std::to_string(limit >> 20) + " MiB" : std::to_string(limit) + " bytes") +
                       " (is it the file meant?)");
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

Graph read_graph_file(const std::string& path) {
  std::istringstream in(read_text_file(path, kMaxGraphFileBytes, path));
  if (path.ends_with(".dot") || path.ends_with(".gv")) return read_dot(in, path);
  if (path.ends_with(".g6")) return read_graph6(in, path);
  return read_edge_list(in, path);
}

}  // namespace mrdfs::generators
