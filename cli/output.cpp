// Shared output of the CLI (see output.hpp).
#include "output.hpp"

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
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string_view>

#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::cli {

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

void print_step_table_header(std::ostream& out, const Model& model) {
  out << fmt::format("{:>5}", "t");
  for (std::size_t i = 0; i < model.robots(); ++i) out << fmt::format("  {:<12}", fmt::format("robot {}", i));
  out << "  new finished marks\n";
}

void print_step_table_row(std::ostream& out, const Model& model, const StepRecord& record,
                          const std::uint8_t* w) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  out << fmt::format("{:>5}", record.time);
  for (std::size_t i = 0; i < model.robots(); ++i) {
    Vertex v = L.vertex(w, i);
    std::string cell;
    if (L.status(w, i) == RobotStatus::crashed) {
      cell = fmt::format("{} crashed", v);
    } else if (L.status(w, i) == RobotStatus::terminated) {
      // Without a clock (erase-finished) no finishing time is kept: a robot
      // terminates in the step in which it came back to the root.
      const bool now = model.rules().timed() ? L.finish_time(w, i) == record.time : record.moved[i] != kNoPort;
      cell = now ? fmt::format("{} done", v) : "-";
    } else if (i < record.arrival_port.size() && record.arrival_port[i] == kTravelling) {
      // durations:D: still on its way through its edge.
      cell = fmt::format("{}~{} p{} {}", v, g.target(v, L.next_port(w, i)).neighbour, L.next_port(w, i),
                         L.travelled(w, i));
    } else {
      Port p = L.next_port(w, i);
      char kind = 'e';
      if (record.arrival[i] == Arrival::bounce)
        kind = 'b';
      else if (choice_kind(model, w, static_cast<RobotId>(i), p) == Choice::retreat)
        kind = 'r';
      cell = fmt::format("{}>{} p{} {}", v, g.target(v, p).neighbour, p, kind);
    }
    out << fmt::format("  {:<12}", cell);
  }
  std::string marks;
  for (std::size_t i = 0; i < model.robots(); ++i) {
    if (record.arrival[i] != Arrival::bounce && record.arrival[i] != Arrival::return_) continue;
    Vertex v = L.vertex(w, i);
    std::string mark = fmt::format("{}:{}-{}", v, v, g.target(v, record.arrival_port[i]).neighbour);
    if (marks.find(mark) == std::string::npos) marks += (marks.empty() ? "" : " ") + mark;
  }
  out << "  " << marks << '\n';
}

void print_event_table_header(std::ostream& out) {
  out << fmt::format("{:>6}  {:>5}  {:<6}  {}\n", "event", "robot", "kind", "what");
}

void print_event_table_row(std::ostream& out, const Model& model, std::uint64_t n, const Event& e,
                           const std::uint8_t* before, const std::uint8_t* after) {
  const WorldLayout& L = model.layout();
  std::string what;
  switch (e.kind) {
    case EventKind::choose:
      what = e.port == kNoPort ? fmt::format("terminates at {}", L.vertex(before, e.robot))
                               : fmt::format("at {} takes port {} (to {})", L.vertex(before, e.robot), e.port,
                                             model.graph().target(L.vertex(before, e.robot), e.port).neighbour);
      break;
    case EventKind::arrive:
      what = fmt::format("{} > {}{}", L.vertex(before, e.robot), L.vertex(after, e.robot),
                         L.status(after, e.robot) == RobotStatus::active ? " (bounces back)" : "");
      break;
    case EventKind::crash: what = fmt::format("crashes at {}", L.vertex(before, e.robot)); break;
    case EventKind::erase: what = fmt::format("finished mark of port {} at {} erased", e.port, e.vertex); break;
  }
  out << fmt::format("{:>6}  {:>5}  {:<6}  {}\n", n, e.kind == EventKind::erase ? std::string("-") : std::to_string(e.robot),
                     event_kind_name(e.kind), what);
}

void print_fault_row(std::ostream& out, std::uint32_t t, const Event& e) {
  if (e.kind == EventKind::crash)
    out << fmt::format("  (before t = {}: robot {} crashes)\n", t, e.robot);
  else
    out << fmt::format("  (before t = {}: the finished mark of port {} at {} is erased)\n", t, e.port, e.vertex);
}

namespace {

std::string rational_text(const Rational& r) {
  if (r.p % r.q == 0) return std::to_string(r.p / r.q);
  return fmt::format("{}/{} ({:.2f})", r.p, r.q, r.value());
}

}  // namespace

void print_summary(std::ostream& out, const Model& model, const RunSummary& s) {
  const Graph& g = model.graph();
  const std::size_t e = g.edge_count(), r = g.radius(), k = model.robots();
  out << fmt::format("instance: {} vertices, e = {} edges, radius r = {}, {}; k = {} robots; rules: "
                     "Algorithm {}, {}\n",
                     g.vertex_count(), e, r, g.is_tree() ? "a tree" : "not a tree", k,
                     static_cast<int>(model.rules().algorithm), model.rules().variant_name());
  if (!s.complete) {
    out << fmt::format("incomplete: stopped after {} steps with robots still active\n", s.steps);
    return;
  }
  out << fmt::format("exploration time t_c = {}\n", s.exploration_time);
  out << "finishing times:";
  for (std::size_t i = 0; i < k; ++i) out << fmt::format(" r{}={}", i, s.finish_times[i]);
  out << "\nmultiplicity (distinct robots per edge):";
  for (EdgeId id = 0; id < e; ++id)
    out << fmt::format(" {}-{}:{}", g.edge(id).u, g.edge(id).v, s.multiplicity[id]);
  out << '\n';
  Rational lower = lower_bound(e, r, k, g.is_tree());
  out << fmt::format("lower bound max({}e/k, 2r) = {}\n", g.is_tree() ? "2" : "", rational_text(lower));
  out << fmt::format("single-robot DFS 2e = {}\n", 2 * e);
  if (g.is_tree()) {
    if (auto t2 = theorem2_bound(e, r, k))
      out << fmt::format("Theorem 2 min(2e, 2e/k + (2/k)C(k+r,k-1)) = {}\n", rational_text(*t2));
    if (k == 2) out << fmt::format("Theorem 3 e + r = {}\n", theorem3_bound(e, r));
  }
}

std::string summary_json(const Model& model, const RunSummary& s, const std::string& policy) {
  const Graph& g = model.graph();
  const std::size_t e = g.edge_count(), r = g.radius(), k = model.robots();
  nlohmann::json bounds;
  Rational lower = lower_bound(e, r, k, g.is_tree());
  bounds["lower"] = lower.value();
  bounds["single_robot_dfs"] = 2 * e;
  if (g.is_tree()) {
    if (auto t2 = theorem2_bound(e, r, k)) bounds["theorem2"] = t2->value();
    if (k == 2) bounds["theorem3"] = theorem3_bound(e, r);
  }
  nlohmann::json j = {
      {"complete", s.complete},
      {"vertices", g.vertex_count()},
      {"edges", e},
      {"radius", r},
      {"tree", g.is_tree()},
      {"robots", k},
      {"algorithm", static_cast<int>(model.rules().algorithm)},
      {"variant", model.rules().variant_name()},
      {"policy", policy},
      {"exploration_time", s.complete ? nlohmann::json(s.exploration_time) : nlohmann::json(nullptr)},
      {"finish_times", s.finish_times},
      {"multiplicity", s.multiplicity},
      {"moves", s.moves},
      {"steps", s.steps},
      {"bounds", bounds},
  };
  return j.dump(2);
}

}  // namespace mrdfs::cli
