// The HTML report: one self-contained page (no network; its script, style
// sheet and drawings inline) from the JSON report of a sweep. It holds the
// claims table, the variant x claim matrix, the tightness table, and for
// every refuted claim its smallest counterexample animated (frames.hpp): the
// instance drawn by Graphviz, the robots moving step by step, play, pause,
// step and a slider, the device of a vertex on hover or click, the frame where
// the claim breaks highlighted with its explanation, and the replay command.
// `mrdfs verify --html`, `mrdfs report --html` and `mrdfs findings --html`
// write it; docs/html-report.md describes it.
#pragma once

#include <optional>
#include <string>

#include "mrdfs/findings/reports.hpp"

namespace mrdfs::html {

struct PageInput {
  findings::Report report;                   // a report of mrdfs verify (or sample) --json
  std::optional<findings::Report> variants;  // the same sweep under several variants (the matrix)
  std::string generator;                     // the command that wrote the page, for its footer
};

// Animations holding more values than this (robots and device entries over
// all frames) are left out of the page, with the replay command in their place.
inline constexpr std::size_t kMaxAnimationValues = 400'000;

// Returns the page. Throws InputError naming the report and the field if the
// report lacks one, or if a counterexample does not replay.
std::string report_page(const PageInput& input);

}  // namespace mrdfs::html
