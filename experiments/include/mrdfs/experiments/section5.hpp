// The experiments of the paper's Section V ("Simulation results", Figs. 6-10),
// as tables of points: which trees, which numbers of robots, and per point the
// mean exploration time next to the paper's bounds; each figure written as CSV
// and as a gnuplot script (gnuplot.hpp draws it). `mrdfs reproduce`
// (cli/reproduce_command.cpp) parses its options and calls these and
// reproduce.hpp (the progress, the files, the bound check); docs/reproduction.md compares the result with the paper.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mrdfs::experiments {

// The kinds of tree Section V simulates on (docs/generators.md, "Families").
enum class TreeKind { long_tree, wide_tree, nary };

// What a reproduction is run with; every field has the default of the command.
struct Settings {
  std::uint64_t seed = 1;           // the base seed every instance and run seed derives from
  std::size_t trees = 100;          // random trees per point of Figs. 6, 7 and 10 (the paper: 100)
  std::size_t nary_runs = 10;       // seeded tie-break runs per point of Figs. 8 and 9 (the paper: 1)
  std::size_t max_edges = 2000;     // the largest e of Figs. 6, 7 and 10
  std::size_t points = 20;          // e = max_edges * j / points, j = 1..points
  std::size_t long_branches = 3;    // long:e=E,branches=B
  std::size_t wide_radius = 3;      // wide:e=E,radius=R
  std::string policy = "random";    // the tie-break policy (model/policy.hpp)
  std::size_t jobs = 1;             // worker threads
};

// One point of a figure: one kind and size of tree, one number of robots,
// `runs` runs (random trees, or tie-break seeds on the one N-ary tree).
struct Point {
  std::string panel;                // the sub-figure, e.g. "k=2", "N=3", "long"
  TreeKind kind = TreeKind::long_tree;
  std::size_t children = 0;         // N of an N-ary tree, else 0
  std::size_t radius_parameter = 0; // r of an N-ary tree, R of a wide tree, B of a long tree
  std::size_t edges = 0;            // e
  std::size_t robots = 0;           // k
  std::size_t runs = 0;
  // Results, filled by run_figure().
  double radius_mean = 0;
  double exploration_time_mean = 0;
  std::uint32_t exploration_time_min = 0, exploration_time_max = 0;
  double lower_bound_mean = 0;      // max(2e/k, 2r)
  double theorem2_mean = 0;         // min(2e, 2e/k + (2/k) C(k+r, k-1))
  double theorem3_mean = 0;         // e + r, k = 2 only
  double reduction_mean = 0;        // 1 - t_c / 2e: the saving against single-robot DFS
  std::size_t below_lower_bound = 0, above_theorem2 = 0, above_theorem3 = 0, incomplete = 0;
};

// One run, for --runs: enough to repeat it with `mrdfs simulate`.
struct Run {
  std::size_t point = 0;            // index into Figure::points
  std::size_t index = 0;            // tree or tie-break run number, 0-based
  std::string instance;             // the instance language spec of the tree
  std::uint64_t policy_seed = 0;
  std::size_t radius = 0;
  std::uint32_t exploration_time = 0;
};

struct Figure {
  int number = 0;                   // 6..10: the paper's figure number
  std::string name;                 // "fig6"
  std::string caption;              // the paper's caption
  std::vector<Point> points;        // grouped by panel, then by the x value
  std::vector<Run> runs;
};

// The figure numbers, in order.
std::span<const int> figure_numbers();

// Returns the figure numbers that `name` asks for: fig6..fig10 one, all
// every one in order. Throws InputError naming `name` otherwise.
std::vector<int> figures_named(const std::string& name);

// Returns figure `number` (6..10) with its points laid out but not yet run.
// Throws InputError if the settings give an instance out of a family's range
// or name an unknown policy.
Figure plan_figure(int number, const Settings& settings);

// Returns the number of runs the figure's points take in all.
std::size_t run_count(const Figure& figure);

// Runs every point of `figure` with `settings.jobs` threads and fills in the
// results (and figure.runs if `keep_runs`). `done` counts finished runs, for
// progress reports. Deterministic: the same settings give the same numbers.
void run_figure(Figure& figure, const Settings& settings, bool keep_runs, std::atomic<std::size_t>& done);

// Writes the figure's points as CSV (a header line, then one line per point).
void write_csv(std::ostream& out, const Figure& figure);
// Writes the figure's runs as CSV.
void write_runs_csv(std::ostream& out, const Figure& figure);
// Writes the gnuplot script of the figure: it reads figN.csv (or the gnuplot
// variable `data`) and draws figN.png and figN.svg (or `out`.png and `out`.svg).
void write_gnuplot_script(std::ostream& out, const Figure& figure, const Settings& settings);

// A point some of whose runs break one of the paper's bounds.
struct BoundViolation {
  std::size_t point = 0;            // index into Figure::points
  std::size_t runs = 0;             // how many of the point's runs break it
  std::string_view bound;           // "below the lower bound max(2e/k, 2r)", ...
};

// Returns, point by point, every bound that some run of a run figure breaks
// (lower bound, Theorem 2, Theorem 3, the step limit); empty if none.
std::vector<BoundViolation> bound_violations(const Figure& figure);

// The two-robot saving against single-robot DFS (1 - t_c / 2e), averaged over
// every run of the points of `kind` with k = 2.
double two_robot_reduction(const Figure& figure, TreeKind kind);

// The column names of the CSV, for tests and docs.
std::span<const std::string_view> csv_columns();

}  // namespace mrdfs::experiments
