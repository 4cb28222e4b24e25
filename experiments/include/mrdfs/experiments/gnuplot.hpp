// Drawing a figure with gnuplot, run as a subprocess on the script and CSV
// that section5.hpp writes. The images are written under temporary names and
// renamed into place only when gnuplot succeeds, so no half-drawn image is
// ever left behind.
#pragma once

#include <string>

namespace mrdfs::experiments {

enum class PlotResult {
  drawn,    // <stem>.png and <stem>.svg are in place
  missing,  // the program could not be run (not installed)
  failed,   // it ran and failed (its message went to standard error)
};

// Runs `program -e "data = '<dir>/<name>.csv'; out = ..." <dir>/<name>.gp`,
// which draws <dir>/<name>.png and <dir>/<name>.svg. Requires the CSV and the
// script to be written already.
PlotResult plot(const std::string& program, const std::string& directory, const std::string& name);

// Returns `text` as a single-quoted gnuplot string ('it''s').
std::string gnuplot_string(const std::string& text);

}  // namespace mrdfs::experiments
