// The HTML report: one self-contained page (no network; its script, style
// sheet and drawings inline) from the JSON report of a sweep. First every
// refuted claim's smallest counterexample (and every confirmed prediction's
// smallest witness) animated (frames.hpp): the instance drawn (layout.hpp),
// the robots moving step by step or event by event, play (at a chosen
// speed), pause, step (buttons or arrow keys) and a slider, the device of a
// vertex on hover or click, the frame where the claim breaks or the loop of a
// lasso marked, the current frame exported as SVG, and the replay command;
// then the claims table, the variant x claim matrix and the tightness table.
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
  // A counterexample that cannot be animated (it does not replay, Graphviz
  // fails) is named on the page with the reason instead of failing it
  // (`mrdfs verify --html`: the run's report must not be lost). Otherwise
  // it is an InputError (`mrdfs report`: bad input writes nothing).
  bool keep_going = false;
};

// Animations holding more values than this (robots and device entries over
// all frames) are left out of the page, with the replay command in their place.
inline constexpr std::size_t kMaxAnimationValues = 400'000;

// Returns the page. Throws InputError naming the report and the field if the
// report lacks one, or (unless keep_going) if a counterexample does not replay.
std::string report_page(const PageInput& input);

}  // namespace mrdfs::html
