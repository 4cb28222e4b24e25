// `mrdfs reproduce`: the paper's Section V experiments (Figs. 6-10), written
// as CSV, gnuplot scripts and PNG/SVG plots. The experiments and the gnuplot
// run are the library experiments/ (mrdfs/experiments/section5.hpp,
// gnuplot.hpp, reproduce.hpp: the progress, the files, the bound check);
// this file holds the options and the order in which they are called.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "mrdfs/experiments/gnuplot.hpp"
#include "mrdfs/experiments/reproduce.hpp"
#include "mrdfs/experiments/section5.hpp"
#include "mrdfs/model/errors.hpp"
#include "output.hpp"

namespace mrdfs::cli {

namespace {

using experiments::Figure;
using experiments::PlotResult;
using experiments::Settings;

struct ReproduceOptions {
  std::string figure;
  std::string out = "mrdfs-figures";
  Settings settings;
  std::size_t jobs = 0;
  std::string gnuplot = "gnuplot";
  bool no_plots = false, runs = false, quiet = false;
};

int run_reproduce(const ReproduceOptions& o) {
  const std::vector<int> numbers = experiments::figures_named(o.figure);
  Settings settings = o.settings;
  settings.jobs = o.jobs != 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  // Every figure is planned (and its settings checked) before anything runs.
  std::vector<Figure> figures;
  for (int number : numbers) figures.push_back(experiments::plan_figure(number, settings));
  make_directory(o.out);
  { AtomicFile probe(o.out + "/.mrdfs-reproduce-probe"); }  // throws InputError if the directory is not writable

  std::cout << experiments::settings_line(o.figure, settings);
  bool counterexample = false, plots_skipped = false;
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  for (Figure& figure : figures) {
    const double seconds =
        experiments::run_figure_with_progress(figure, settings, o.runs, o.quiet ? nullptr : &std::cerr, terminal);
    std::vector<std::string> written = experiments::write_figure_files(o.out, figure, settings, o.runs);
    std::cout << fmt::format("{}: {} points, {} runs, {:.1f} s; ", figure.name, figure.points.size(),
                             experiments::run_count(figure), seconds);
    counterexample = experiments::print_bound_check(std::cout, figure) != 0 || counterexample;
    if (!o.no_plots && !plots_skipped) {
      const std::string stem = o.out + "/" + figure.name;
      const PlotResult result = experiments::plot(o.gnuplot, o.out, figure.name);
      if (result == PlotResult::drawn) {
        written.push_back(stem + ".png");
        written.push_back(stem + ".svg");
      } else {
        std::cerr << experiments::plot_skipped_message(result, o.gnuplot, stem);
        plots_skipped = true;
      }
    }
    std::cout << "  wrote";
    for (const std::string& path : written) std::cout << ' ' << path;
    std::cout << '\n' << experiments::two_robot_savings(figure, settings) << std::flush;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("done in {:.1f} s{}\n", seconds, plots_skipped ? " (plots skipped)" : "");
  if (counterexample) return 1;
  return plots_skipped ? 3 : 0;
}

constexpr const char* kDescription =
    "Reproduce the simulations of the paper's Section V (Figs. 6 to 10): run MR-DFS (the\n"
    "reference model, canonical rules, a seeded tie-break policy) on the paper's tree families\n"
    "and write, per figure, a CSV table, a gnuplot script and the plot as PNG and SVG. Each\n"
    "run is checked against the paper's bounds; the command says where one fails.";

constexpr const char* kFooter =
    "FIGURES (the paper's captions; sizes and shape parameters are ours, the paper gives none)\n"
    "  fig6   long trees (long:e=E,branches=B) of growing e, panels a-d for k = 2, 3, 5, 20:\n"
    "         mean t_c over --trees random trees per e, the lower bound max(2e/k, 2r), Theorem 2's\n"
    "         bound min(2e, 2e/k + (2/k) C(k+r, k-1)) and single-robot DFS 2e (all means over trees).\n"
    "  fig7   the same on wide trees (wide:e=E,radius=R).\n"
    "  fig8   full N-ary trees, N = 2, 3, 5 (top to bottom), radius r = 1..12, 1..8, 1..6,\n"
    "         k = 2..6: Theorem 2's bound (solid) and t_c (dashed), log scale.\n"
    "  fig9   the full 7-ary tree of radius 5 (19607 edges), k = 1..15: t_c (mean, min to max over\n"
    "         --nary-runs tie-break seeds), the lower bound, Theorem 2 and 2e.\n"
    "  fig10  k = 2 on long (left) and wide (right) trees of growing e: t_c, Theorem 3's e + r, 2e\n"
    "         and the lower bound (bottom row: t_c's distance to e + r and to the lower bound);\n"
    "         prints the two-robot saving against single-robot DFS\n"
    "         (mean of 1 - t_c/2e), which the paper gives as about 50% (wide) and 30% (long).\n"
    "  all    every figure, in order. With the defaults: 21450 runs, under a minute on 2 cores.\n"
    "  Figs. 6, 7 and 10 use e = E*j/P for j = 1..P (E = --max-edges, P = --points).\n"
    "\n"
    "OUTPUT (in --out DIR, each file written whole or not at all)\n"
    "  figN.csv       one line per point: figure, panel, family, N, radius_parameter (r of an N-ary\n"
    "                 tree, R of a wide tree, B of a long tree), k, edges, runs, radius_mean, t_c_mean,\n"
    "                 t_c_min, t_c_max, lower_bound_mean, theorem2_mean, theorem3_mean (k = 2 only),\n"
    "                 single_robot_dfs (2e), reduction_mean (1 - t_c/2e), and per bound the number of\n"
    "                 runs that break it: below_lower_bound, above_theorem2, above_theorem3,\n"
    "                 incomplete.\n"
    "  figN.gp        the gnuplot script; `cd DIR && gnuplot figN.gp` redraws figN.png and figN.svg.\n"
    "  figN.png/.svg  the plot (skipped with --no-plots, or if gnuplot cannot be run).\n"
    "  figN-runs.csv  with --runs: every run's instance spec and policy seed, its radius and t_c;\n"
    "                 `mrdfs simulate --family SPEC --robots K --policy P --seed SEED` repeats it.\n"
    "  Standard output: the settings, per figure the runs, the time taken, the bound check and the\n"
    "  files written, and for fig10 the two-robot savings. Progress goes to standard error.\n"
    "\n"
    "SEEDS\n"
    "  Tree j of size e (and its tie-break run) has the seed splitmix64 mixed from --seed, the\n"
    "  family, e and j; an N-ary point's run j likewise. The same options give the same files,\n"
    "  whatever --jobs is.\n"
    "\n"
    "EXIT STATUS\n"
    "  0  every figure written (CSV, script, plots) and every run within its bounds\n"
    "  1  some run breaks a bound (the points are printed; all files are still written)\n"
    "  2  bad usage or input: an unknown figure, a bad option value, an --out that cannot be\n"
    "     created or written (nothing is written)\n"
    "  3  plots skipped: gnuplot could not be run or failed; the CSV files and scripts are\n"
    "     written (use --no-plots to skip plotting on purpose, with status 0)\n";

}  // namespace

void register_reproduce(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", kDescription);
  cmd->footer(kFooter);
  cmd->add_option("figure", o->figure, "fig6 | fig7 | fig8 | fig9 | fig10 | all")->required()->type_name("FIGURE");
  cmd->add_option("--out", o->out, "Directory for the CSV, scripts and plots (created if missing)")
      ->capture_default_str()
      ->type_name("DIR");
  cmd->add_option("--seed", o->settings.seed, "Base seed of every tree and run")->capture_default_str();
  cmd->add_option("--trees", o->settings.trees, "Random trees per point of Figs. 6, 7, 10 (the paper: 100)")
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--nary-runs", o->settings.nary_runs,
                  "Tie-break seeds per point of Figs. 8, 9 (the paper ran 1: it expected no variation)")
      ->capture_default_str()
      ->type_name("N");
  cmd->add_option("--max-edges", o->settings.max_edges, "The largest e of Figs. 6, 7, 10")
      ->capture_default_str()
      ->type_name("E");
  cmd->add_option("--points", o->settings.points, "Values of e per curve of Figs. 6, 7, 10")
      ->capture_default_str()
      ->type_name("P");
  cmd->add_option("--long-branches", o->settings.long_branches, "Branches at the root of a long tree")
      ->capture_default_str()
      ->type_name("B");
  cmd->add_option("--wide-radius", o->settings.wide_radius, "Radius of a wide tree")
      ->capture_default_str()
      ->type_name("R");
  cmd->add_option("--policy", o->settings.policy,
                  "Tie-break policy: random (seeded), first, homogeneous (mrdfs simulate --help)")
      ->capture_default_str()
      ->type_name("NAME");
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores)")->type_name("N");
  cmd->add_flag("--runs", o->runs, "Also write figN-runs.csv: every run, repeatable with mrdfs simulate");
  cmd->add_flag("--no-plots", o->no_plots, "Write the CSV and scripts only; do not run gnuplot");
  cmd->add_option("--gnuplot", o->gnuplot, "The gnuplot program")->capture_default_str()->type_name("PROG");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress on standard error");
  cmd->callback([o] { throw CommandResult{run_reproduce(*o)}; });
}

}  // namespace mrdfs::cli
