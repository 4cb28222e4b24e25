// Snapshot files of the layered search (layer_checkpoint.hpp): zstd streams
// written to a temporary file beside their name, synced and renamed over it,
// so that a run killed while writing leaves the previous snapshot whole.
// checker/ includes no report/ (docs/design.md): this small writer is its own.
#include "mrdfs/checker/layer_checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

namespace {

constexpr std::size_t kBuffer = std::size_t{1} << 20;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(fmt::format("layer checkpoint {}: {}", path, what));
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

struct SnapshotWriter::Stream {
  ZSTD_CCtx* context = nullptr;
  std::vector<char> in, out;
  ~Stream() { ZSTD_freeCCtx(context); }
};

SnapshotWriter::SnapshotWriter(std::string path) : path_(std::move(path)), stream_(std::make_unique<Stream>()) {
  partial_ = fmt::format("{}.partial.{}", path_, getpid());
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(partial_, "cannot write: " + errno_text());
  stream_->context = ZSTD_createCCtx();
  // Level 1: a snapshot of gigabytes is written in seconds; the checksum
  // makes a damaged file an error when it is read.
  ZSTD_CCtx_setParameter(stream_->context, ZSTD_c_compressionLevel, 1);
  ZSTD_CCtx_setParameter(stream_->context, ZSTD_c_checksumFlag, 1);
  stream_->in.reserve(kBuffer);
  stream_->out.resize(ZSTD_CStreamOutSize());
}

SnapshotWriter::~SnapshotWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(partial_.c_str());
  }
}

void SnapshotWriter::put(const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const std::size_t n = std::min(bytes, kBuffer - stream_->in.size());
    stream_->in.insert(stream_->in.end(), p, p + n);
    p += n;
    bytes -= n;
    if (stream_->in.size() == kBuffer) drain(false);
  }
}

void SnapshotWriter::drain(bool end) {
  ZSTD_inBuffer input{stream_->in.data(), stream_->in.size(), 0};
  for (;;) {
    ZSTD_outBuffer output{stream_->out.data(), stream_->out.size(), 0};
    const std::size_t left = ZSTD_compressStream2(stream_->context, &output, &input, end ? ZSTD_e_end : ZSTD_e_continue);
    if (ZSTD_isError(left)) fail(partial_, std::string("zstd: ") + ZSTD_getErrorName(left));
    for (std::size_t done = 0; done < output.pos;) {
      const ssize_t w = ::write(fd_, stream_->out.data() + done, output.pos - done);
      if (w < 0 && errno == EINTR) continue;
      if (w < 0) fail(partial_, "cannot write: " + errno_text());
      done += static_cast<std::size_t>(w);
    }
    if (end ? left == 0 : input.pos == input.size) break;
  }
  stream_->in.clear();
}

void SnapshotWriter::commit() {
  drain(true);
  if (::fsync(fd_) != 0) fail(partial_, "cannot sync: " + errno_text());
  ::close(fd_);
  fd_ = -1;
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(partial_.c_str());
    fail(path_, "cannot replace: " + why);
  }
}

struct SnapshotReader::Stream {
  ZSTD_DCtx* context = nullptr;
  std::vector<char> in, out;
  std::size_t in_pos = 0, out_pos = 0;
  std::size_t last = 1;  // ZSTD_decompressStream's last answer: 0 at the end of a frame
  bool pending = false;  // the last call filled the output buffer
  ~Stream() { ZSTD_freeDCtx(context); }
};

SnapshotReader::SnapshotReader(std::string path) : path_(std::move(path)), stream_(std::make_unique<Stream>()) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) fail(path_, "cannot read: " + errno_text());
  stream_->context = ZSTD_createDCtx();
  stream_->in.reserve(ZSTD_DStreamInSize());
  stream_->out.reserve(ZSTD_DStreamOutSize());
  // A first pass checks the whole stream (zstd's checksum is at its end), so
  // that nothing read from a damaged file is believed, not even a length.
  while (fill()) {
  }
  if (stream_->last != 0) fail(path_, "cut short (the compressed stream does not end)");
  if (::lseek(fd_, 0, SEEK_SET) != 0) fail(path_, "cannot read: " + errno_text());
  ZSTD_DCtx_reset(stream_->context, ZSTD_reset_session_only);
  stream_->in.clear();
  stream_->out.clear();
  stream_->in_pos = stream_->out_pos = 0;
  stream_->pending = false;
  stream_->last = 1;
}

SnapshotReader::~SnapshotReader() {
  if (fd_ >= 0) ::close(fd_);
}

// Decompresses more into out; false at the end of the file.
bool SnapshotReader::fill() {
  Stream& s = *stream_;
  s.out.resize(ZSTD_DStreamOutSize());
  s.out_pos = 0;
  for (;;) {
    // More input only once zstd has flushed what it holds (an output buffer
    // filled to the end may leave some).
    if (s.in_pos == s.in.size() && !s.pending) {
      s.in.resize(ZSTD_DStreamInSize());
      ssize_t r;
      do r = ::read(fd_, s.in.data(), s.in.size());
      while (r < 0 && errno == EINTR);
      if (r < 0) fail(path_, "cannot read: " + errno_text());
      s.in.resize(static_cast<std::size_t>(r));
      s.in_pos = 0;
      if (r == 0) {
        s.out.clear();
        return false;
      }
    }
    ZSTD_inBuffer input{s.in.data(), s.in.size(), s.in_pos};
    ZSTD_outBuffer output{s.out.data(), s.out.size(), 0};
    s.last = ZSTD_decompressStream(s.context, &output, &input);
    if (ZSTD_isError(s.last))
      fail(path_, std::string("not a snapshot of a layered search, or damaged (zstd: ") + ZSTD_getErrorName(s.last) + ")");
    s.in_pos = input.pos;
    s.pending = output.pos == output.size;
    if (output.pos > 0) {
      s.out.resize(output.pos);
      return true;
    }
  }
}

void SnapshotReader::get(void* data, std::size_t bytes) {
  char* p = static_cast<char*>(data);
  Stream& s = *stream_;
  while (bytes > 0) {
    if (s.out_pos == s.out.size() && !fill()) fail(path_, "cut short (the file ends inside the snapshot)");
    const std::size_t n = std::min(bytes, s.out.size() - s.out_pos);
    std::memcpy(p, s.out.data() + s.out_pos, n);
    s.out_pos += n;
    p += n;
    bytes -= n;
  }
}

void SnapshotReader::finish() {
  Stream& s = *stream_;
  if (s.out_pos != s.out.size() || fill()) fail(path_, "data after the end of the snapshot");
  // The frame's end, where zstd checks the content checksum, must have been read.
  if (s.last != 0) fail(path_, "cut short (the compressed stream does not end)");
}

LayerCheckpoints::LayerCheckpoints(std::string read_directory, std::string write_directory,
                                   std::chrono::duration<double> interval)
    : read_(std::move(read_directory)), write_(std::move(write_directory)), interval_(interval) {}

std::string LayerCheckpoints::name(std::uint64_t position, std::size_t robots, const std::string& variant) {
  std::string v;
  for (char ch : variant) v += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  return fmt::format("instance-{}-k{}-{}.zst", position, robots, v);
}

std::optional<std::string> LayerCheckpoints::existing(const std::string& name) const {
  if (read_.empty()) return std::nullopt;
  const std::string path = read_ + "/" + name;
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  return path;
}

std::size_t LayerCheckpoints::readable() const {
  std::size_t n = 0;
  std::error_code error;
  if (read_.empty() || !std::filesystem::is_directory(read_, error)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(read_, error))
    n += entry.path().extension() == ".zst";
  return n;
}

std::string LayerCheckpoints::target(const std::string& name) const {
  std::error_code error;
  std::filesystem::create_directories(write_, error);
  if (error) fail(write_, "cannot create the directory: " + error.message());
  return write_ + "/" + name;
}

void LayerCheckpoints::remove(const std::string& name) const {
  std::error_code error;
  std::filesystem::remove(write_ + "/" + name, error);
}

void LayerCheckpoints::remove_all() const {
  std::error_code error;
  std::filesystem::remove_all(write_, error);
}

}  // namespace mrdfs::checker
