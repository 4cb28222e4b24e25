// A run of Section V's figures as `mrdfs reproduce` makes it (section5.hpp
// plans and runs them, gnuplot.hpp draws them): the settings line, a figure
// run with its progress, its files, its bound check, Fig. 10's two-robot
// savings and the message when plots are skipped.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "mrdfs/experiments/gnuplot.hpp"
#include "mrdfs/experiments/section5.hpp"

namespace mrdfs::experiments {

// Returns the line printed first: the figures asked for and every setting
// that fixes the files (so that the same line gives the same files), with its newline.
std::string settings_line(const std::string& figures, const Settings& settings);

// Runs the figure (run_figure) and reports its progress on `progress` every
// 250 ms, rewritten in place if `terminal`, else a line every 10 s, then the
// runs and seconds taken; `progress` null: quiet. Returns the seconds taken.
double run_figure_with_progress(Figure& figure, const Settings& settings, bool keep_runs, std::ostream* progress,
                                bool terminal);

// Writes DIR/figN.csv, DIR/figN.gp and, if `keep_runs`, DIR/figN-runs.csv,
// each atomically; returns their paths in that order.
std::vector<std::string> write_figure_files(const std::string& dir, const Figure& figure, const Settings& settings,
                                            bool keep_runs);

// Prints a figure's bound check: a COUNTEREXAMPLE line per point whose runs
// break a bound, or else the line that every run is within its bounds.
// Returns the number of such points.
std::size_t print_bound_check(std::ostream& out, const Figure& figure);

// Returns Fig. 10's two-robot savings against single-robot DFS on wide and
// long trees, next to the paper's, as three lines; "" for another figure.
std::string two_robot_savings(const Figure& figure, const Settings& settings);

// Returns the message for plots skipped because `program` is missing or
// failed on <stem>.gp; "" for PlotResult::drawn.
std::string plot_skipped_message(PlotResult result, const std::string& program, const std::string& stem);

}  // namespace mrdfs::experiments
