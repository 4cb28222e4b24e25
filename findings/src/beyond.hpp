// The findings page's sections beyond the paper's analysis (issue 25), used by
// page.cpp: time under durations:D (the time claims read literally and
// scaled, and per (e, k) the worst ratio of durations:D time to synchronous
// time), and Section V's linear bound (the fits of `mrdfs prove linear-bound`,
// their checks further out, and the comparison with Theorem 2 and the lower
// bound). Throw InputError naming the report and the field if one is missing.
#pragma once

#include <ostream>
#include <vector>

#include "mrdfs/findings/reports.hpp"

namespace mrdfs::findings {

// A verify --tightness report under durations:D variants; `html`, if not
// empty, is its HTML report (linked).
void write_durations(std::ostream& out, const Report& durations, const std::string& html);

// Reports of mrdfs prove linear-bound --json, one per k; nothing if empty.
void write_linear_bounds(std::ostream& out, const std::vector<Report>& reports);

}  // namespace mrdfs::findings
