// Signals and progress for long runs (see long_run.hpp).
#include "mrdfs/checker/long_run.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>

namespace mrdfs {
namespace {

// Set by the handler; an atomic that is always lock-free is safe to store
// from a signal handler.
std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

struct sigaction previous_int, previous_term;

extern "C" void on_stop_signal(int signal) {
  stop_requested.store(true);
  // write(2) is async-signal-safe; fmt and iostreams are not.
  // No promise of a report: under mpirun a rank killed is followed by
  // SIGTERM, then SIGKILL before rank 0 may have written one.
  const char* text = signal == SIGINT ? "\nmrdfs: SIGINT: stopping the searches (again to quit at once)\n"
                                      : "\nmrdfs: SIGTERM: stopping the searches (again to quit at once)\n";
  [[maybe_unused]] ssize_t written = write(STDERR_FILENO, text, std::strlen(text));
}

}  // namespace

StopSignals::StopSignals() {
  stop_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

const std::atomic<bool>& StopSignals::flag() const { return stop_requested; }

namespace {

// Returns 1234567 as "1.23 M", 950 as "950".
std::string amount(double x) {
  if (x >= 1e9) return fmt::format("{:.2f} G", x / 1e9);
  if (x >= 1e6) return fmt::format("{:.2f} M", x / 1e6);
  if (x >= 1e4) return fmt::format("{:.1f} k", x / 1e3);
  return fmt::format("{:.0f}", x);
}

std::string bytes(std::uint64_t b) {
  const double x = static_cast<double>(b);
  if (x >= 1024.0 * 1024 * 1024) return fmt::format("{:.2f} GiB", x / (1024.0 * 1024 * 1024));
  return fmt::format("{:.0f} MiB", x / (1024.0 * 1024));
}

}  // namespace

std::string ProgressLine::format(const std::string& command, const std::string& items_name,
                                 const std::string& work_name, std::uint64_t items, std::optional<std::uint64_t> total,
                                 double work_per_second, std::uint64_t memory, double elapsed, const std::string& eta) {
  std::string line = fmt::format("{}: {} ", command, checker::duration_text(elapsed));
  if (total && *total > 0)
    line += fmt::format("{}/{} {} ({:.1f}%)", items, *total, items_name,
                        100.0 * static_cast<double>(items) / static_cast<double>(*total));
  else
    line += fmt::format("{} {}", items, items_name);
  line += fmt::format(", {} {}/s, RSS {}", amount(work_per_second), work_name, bytes(memory));
  if (!eta.empty()) line += ", " + eta;
  return line;
}

std::string ProgressLine::eta_by_items(std::uint64_t items, std::optional<std::uint64_t> total,
                                       double items_per_second) {
  if (!total || items >= *total) return "";
  if (!(items_per_second > 0)) return "ETA ?";
  return "ETA " + checker::duration_text(static_cast<double>(*total - items) / items_per_second);
}

ProgressLine::ProgressLine(std::string command, std::string items, std::string work,
                           std::optional<std::uint64_t> total, std::uint64_t initial_items, bool terminal,
                           std::chrono::duration<double> plain_interval)
    : command_(std::move(command)),
      items_name_(std::move(items)),
      work_name_(std::move(work)),
      total_(total),
      initial_items_(initial_items),
      terminal_(terminal),
      plain_interval_(plain_interval),
      start_(std::chrono::steady_clock::now()),
      items_(initial_items) {
  thread_ = std::thread([this] { run(); });
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(std::uint64_t items, std::uint64_t work) {
  items_ = items;
  work_ = work;
}

void ProgressLine::set_estimate(checker::SweepEstimate estimate) {
  std::lock_guard<std::mutex> lock(estimate_mutex_);
  estimate_ = std::move(estimate);
}

void ProgressLine::finished(const std::string& family, std::size_t size, std::uint64_t states) {
  std::lock_guard<std::mutex> lock(estimate_mutex_);
  if (estimate_) estimate_->add(family, size, 1, states);
}

void ProgressLine::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (terminal_)
    std::cerr << "\r\033[K" << std::flush;
  else
    print();
}

void ProgressLine::print() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::uint64_t items = items_;
  const double rate = elapsed > 0 ? static_cast<double>(items - initial_items_) / elapsed : 0;
  const double work_rate = elapsed > 0 ? static_cast<double>(work_.load()) / elapsed : 0;
  std::string eta;
  {
    std::lock_guard<std::mutex> lock(estimate_mutex_);
    eta = estimate_ ? estimate_->eta_text(work_rate) : eta_by_items(items, total_, rate);
  }
  const std::string line = format(command_, items_name_, work_name_, items, total_, work_rate,
                                  resident_memory() + other_memory_.load(), elapsed, eta);
  if (terminal_)
    std::cerr << "\r" << line << "\033[K" << std::flush;
  else
    std::cerr << line << '\n' << std::flush;
}

void ProgressLine::run() {
  const auto interval = terminal_ ? std::chrono::duration<double>(0.5) : plain_interval_;
  if (terminal_) print();  // at once: the terminal shows the run has started
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, interval, [this] { return done_; })) {
    lock.unlock();
    print();
    lock.lock();
  }
}

}  // namespace mrdfs
