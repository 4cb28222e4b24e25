// Files written whole or not at all (see atomic_file.hpp).
#include "mrdfs/report/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <ostream>
#include <string_view>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

namespace {

// The most symbolic links followed from an output path (Linux's own limit).
constexpr int kMaxLinks = 40;

// What an output path names, once its symbolic links are followed.
struct Target {
  enum class Kind { replace, through, descriptor } kind = Kind::replace;
  std::string path;     // the file replaced or made, or the device or FIFO written
  int descriptor = -1;  // Kind::descriptor: this process's descriptor
  bool exists = false;  // Kind::replace: a regular file is there
  mode_t mode = 0;      // its permission bits
};

// Returns N for a path that names descriptor N of this process (/dev/stdout,
// /dev/stderr, /dev/stdin, /dev/fd/N, /proc/self/fd/N, /proc/PID/fd/N).
std::optional<int> descriptor_of(std::string_view path) {
  if (path == "/dev/stdin") return 0;
  if (path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  const std::string own = fmt::format("/proc/{}/fd/", ::getpid());
  for (std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/"),
                                  std::string_view("/proc/thread-self/fd/"), std::string_view(own)}) {
    if (!path.starts_with(prefix)) continue;
    const std::string_view digits = path.substr(prefix.size());
    int fd = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), fd);
    if (error == std::errc() && end == digits.data() + digits.size() && !digits.empty()) return fd;
  }
  return std::nullopt;
}

std::string parent_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string error_text(int error) { return std::strerror(error); }

// Resolves an output path (AtomicFile); throws InputError naming `path`.
Target resolve(const std::string& path) {
  if (path.empty()) throw InputError("an empty path (expected a file to write)");
  std::string current = path;
  for (int links = 0;;) {
    Target t;
    t.path = current;
    if (const std::optional<int> fd = descriptor_of(current)) {
      t.kind = Target::Kind::descriptor;
      t.descriptor = *fd;
      return t;
    }
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0) {
      if (errno == ENOENT) return t;  // made by the write; its directory is checked then
      throw InputError(fmt::format("{}: cannot write here ({})", path, error_text(errno)));
    }
    if (S_ISLNK(st.st_mode)) {
      // Another process's descriptors (/proc/PID/fd/N) name no path to follow.
      if (current.starts_with("/proc/")) {
        t.kind = Target::Kind::through;
        return t;
      }
      if (++links > kMaxLinks) throw InputError(path + ": too many levels of symbolic links");
      std::error_code error;
      const std::string link = std::filesystem::read_symlink(current, error).string();
      if (error) throw InputError(fmt::format("{}: cannot follow the symbolic link {} ({})", path, current, error.message()));
      current = !link.empty() && link.front() == '/' ? link : parent_of(current) + "/" + link;
      continue;
    }
    if (S_ISREG(st.st_mode)) {
      t.exists = true;
      t.mode = st.st_mode & 07777;
      return t;
    }
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      t.kind = Target::Kind::through;
      return t;
    }
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory (expected a file to write)");
    throw InputError(path + ": not a regular file, a character device or a FIFO (nothing can be written there)");
  }
}

// Returns true iff this process's descriptor fd is open for writing.
bool writable_descriptor(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  return flags >= 0 && ((flags & O_ACCMODE) == O_WRONLY || (flags & O_ACCMODE) == O_RDWR);
}

// A stream buffer that writes to a descriptor it does not own. Nothing is
// written on destruction: what was not flushed is dropped.
class DescriptorBuffer final : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }

 protected:
  int overflow(int c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return true;
  }

  int fd_;
  char buffer_[1 << 16];
};

// Removes the temporary files TARGET.partial.PID of processes that no
// longer run: what a process killed while writing TARGET left behind.
void remove_stale_temporaries(const std::string& target) {
  const std::string directory = parent_of(target);
  const std::string prefix = target.substr(target.rfind('/') + 1) + ".partial.";
  std::error_code error;
  for (std::filesystem::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string_view digits = std::string_view(name).substr(prefix.size());
    pid_t pid = 0;
    auto [last, bad] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (bad != std::errc() || last != digits.data() + digits.size() || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // running, or not ours to judge
    std::filesystem::remove(it->path(), error);
    error.clear();
  }
}

std::string temporary_name(const std::string& target) { return target + ".partial." + std::to_string(::getpid()); }

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const Target target = resolve(path_);
  target_ = target.path;
  switch (target.kind) {
    case Target::Kind::descriptor: {
      if (!writable_descriptor(target.descriptor))
        throw InputError(fmt::format("{}: descriptor {} is not open for writing", path_, target.descriptor));
      std::streambuf* buffer = target.descriptor == 1   ? std::cout.rdbuf()
                               : target.descriptor == 2 ? std::cerr.rdbuf()
                                                        : nullptr;
      if (buffer == nullptr) {
        through_buffer_ = std::make_unique<DescriptorBuffer>(target.descriptor);
        buffer = through_buffer_.get();
      }
      through_ = std::make_unique<std::ostream>(buffer);
      stream_ = through_.get();
      return;
    }
    case Target::Kind::through:
      descriptor_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (descriptor_ < 0) throw InputError(fmt::format("{}: cannot write this file ({})", path_, error_text(errno)));
      through_buffer_ = std::make_unique<DescriptorBuffer>(descriptor_);
      through_ = std::make_unique<std::ostream>(through_buffer_.get());
      stream_ = through_.get();
      return;
    case Target::Kind::replace:
      remove_stale_temporaries(target_);
      temporary_ = temporary_name(target_);
      errno = 0;
      out_.open(temporary_, std::ios::binary | std::ios::trunc);
      if (!out_)
        throw InputError(fmt::format("{}: cannot write this file ({})", path_,
                                     errno != 0 ? error_text(errno) : std::string("cannot create ") + temporary_));
      if (target.exists) ::chmod(temporary_.c_str(), target.mode);
      stream_ = &out_;
      return;
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temporary_.empty()) {
    out_.close();
    std::remove(temporary_.c_str());
  }
  if (descriptor_ >= 0) ::close(descriptor_);
}

void AtomicFile::commit() {
  stream_->flush();
  if (!*stream_) throw InputError(path_ + ": writing failed");
  if (!temporary_.empty()) {
    out_.close();
    if (!out_) throw InputError(path_ + ": writing failed");
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
      throw InputError(fmt::format("{}: cannot move the finished file into place ({})", path_, error_text(errno)));
  } else if (descriptor_ >= 0) {
    const int closed = ::close(std::exchange(descriptor_, -1));
    if (closed != 0 && errno != EINTR) throw InputError(fmt::format("{}: writing failed ({})", path_, error_text(errno)));
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path == "-") {  // --json -: to stdout
    write(std::cout);
    std::cout.flush();
    return;
  }
  AtomicFile file(path);
  write(file.stream());
  file.commit();
}

void check_output(const std::string& option, const std::string& path) {
  if (path == "-") return;  // stdout, written as write_file_atomically does
  try {
    const Target target = resolve(path);
    switch (target.kind) {
      case Target::Kind::descriptor:
        if (!writable_descriptor(target.descriptor))
          throw InputError(fmt::format("{}: descriptor {} is not open for writing", path, target.descriptor));
        break;
      case Target::Kind::through:
        if (::access(target.path.c_str(), W_OK) != 0)
          throw InputError(fmt::format("{}: cannot write this file ({})", path, error_text(errno)));
        break;
      case Target::Kind::replace: {
        // The file is made under this name and renamed, so the directory must take one.
        const std::string probe = temporary_name(target.path);
        const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (fd < 0) throw InputError(fmt::format("{}: cannot write here ({})", path, error_text(errno)));
        ::close(fd);
        ::unlink(probe.c_str());
        break;
      }
    }
  } catch (const InputError& e) {
    throw InputError(option + " " + e.what());
  }
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, std::size_t>> seen;  // the file's identity, the output naming it
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option, path] = outputs[i];
    if (path.empty() || path == "-") continue;
    Target target;
    try {
      target = resolve(path);
    } catch (const InputError& e) {
      throw InputError(option + " " + e.what());
    }
    if (target.kind != Target::Kind::replace) continue;  // devices and FIFOs take several writes
    std::string identity;
    struct stat st {};
    if (::stat(target.path.c_str(), &st) == 0) {
      identity = fmt::format("inode {}:{}", st.st_dev, st.st_ino);
    } else {
      std::error_code error;
      identity = std::filesystem::weakly_canonical(std::filesystem::absolute(target.path, error), error).string();
    }
    for (const auto& [other, j] : seen)
      if (other == identity)
        throw InputError(fmt::format("{} {} and {} {} name the same file (each output needs a file of its own)",
                                     outputs[j].first, outputs[j].second, option, path));
    seen.emplace_back(identity, i);
  }
}

void make_directory(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error || !std::filesystem::is_directory(path))
    throw InputError(path + ": cannot create this directory (" + error.message() + ")");
}

}  // namespace mrdfs
