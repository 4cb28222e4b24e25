// A run of Section V's figures as `mrdfs reproduce` makes it (see reproduce.hpp).
#include "mrdfs/experiments/reproduce.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <ostream>

#include "mrdfs/report/atomic_file.hpp"

namespace mrdfs::experiments {

std::string settings_line(const std::string& figures, const Settings& settings) {
  return fmt::format(
      "mrdfs reproduce {}: --seed {} --trees {} --nary-runs {} --max-edges {} --points {} --long-branches {} "
      "--wide-radius {} --policy {} (jobs: {})\n",
      figures, settings.seed, settings.trees, settings.nary_runs, settings.max_edges, settings.points,
      settings.long_branches, settings.wide_radius, settings.policy, settings.jobs);
}

double run_figure_with_progress(Figure& figure, const Settings& settings, bool keep_runs, std::ostream* progress,
                                bool terminal) {
  std::atomic<std::size_t> done{0};
  const std::size_t total = run_count(figure);
  const auto start = std::chrono::steady_clock::now();
  auto job = std::async(std::launch::async, [&] { run_figure(figure, settings, keep_runs, done); });
  auto last_line = start;
  while (job.wait_for(std::chrono::milliseconds(250)) != std::future_status::ready) {
    if (progress == nullptr) continue;
    const auto now = std::chrono::steady_clock::now();
    if (terminal) {
      *progress << fmt::format("\r{:<50}", fmt::format("{}: {}/{} runs ({}%)", figure.name, done.load(), total,
                                                        100 * done.load() / std::max<std::size_t>(total, 1)))
                << std::flush;
    } else if (now - last_line >= std::chrono::seconds(10)) {
      *progress << fmt::format("{}: {}/{} runs\n", figure.name, done.load(), total);
      last_line = now;
    }
  }
  job.get();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress != nullptr)
    *progress << fmt::format("{}{:<50}\n", terminal ? "\r" : "",
                             fmt::format("{}: {} runs in {:.1f} s", figure.name, total, seconds));
  return seconds;
}

std::vector<std::string> write_figure_files(const std::string& dir, const Figure& figure, const Settings& settings,
                                            bool keep_runs) {
  const std::string stem = dir + "/" + figure.name;
  write_file_atomically(stem + ".csv", [&](std::ostream& out) { write_csv(out, figure); });
  write_file_atomically(stem + ".gp", [&](std::ostream& out) { write_gnuplot_script(out, figure, settings); });
  std::vector<std::string> written = {stem + ".csv", stem + ".gp"};
  if (keep_runs) {
    write_file_atomically(stem + "-runs.csv", [&](std::ostream& out) { write_runs_csv(out, figure); });
    written.push_back(stem + "-runs.csv");
  }
  return written;
}

std::size_t print_bound_check(std::ostream& out, const Figure& figure) {
  const std::vector<BoundViolation> violations = bound_violations(figure);
  for (const BoundViolation& v : violations) {
    const Point& p = figure.points[v.point];
    out << fmt::format("  COUNTEREXAMPLE {} {} k={} e={}: {} of {} runs {}\n", figure.name, p.panel, p.robots,
                       p.edges, v.runs, p.runs, v.bound);
  }
  if (violations.empty())
    out << "every run within its bounds (lower bound <= t_c <= Theorem 2" << (figure.number == 10 ? ", Theorem 3" : "")
        << ")\n";
  return violations.size();
}

std::string two_robot_savings(const Figure& figure, const Settings& settings) {
  if (figure.number != 10) return "";
  return fmt::format(
      "two robots against single-robot DFS (mean of 1 - t_c / 2e over the {} trees of Fig. 10 per kind):\n"
      "  wide trees: t_c {:.1f}% below 2e (the paper: about 50%)\n"
      "  long trees: t_c {:.1f}% below 2e (the paper: about 30%)\n",
      settings.trees * settings.points, 100 * two_robot_reduction(figure, TreeKind::wide_tree),
      100 * two_robot_reduction(figure, TreeKind::long_tree));
}

std::string plot_skipped_message(PlotResult result, const std::string& program, const std::string& stem) {
  switch (result) {
    case PlotResult::drawn:
      return "";
    case PlotResult::missing:
      return fmt::format("mrdfs: plots skipped: cannot run '{}' (install gnuplot, or pass --gnuplot PROG "
                         "or --no-plots); the CSV files and gnuplot scripts are written\n",
                         program);
    case PlotResult::failed:
      return fmt::format("mrdfs: plots skipped: '{}' failed on {}.gp (its message is above); the CSV "
                         "files and gnuplot scripts are written\n",
                         program, stem);
  }
  return "";
}

}  // namespace mrdfs::experiments
