// The findings page (docs/findings.md): what the suite established about the
// paper's claims, written as Markdown from the JSON reports of a canonical
// `mrdfs verify --tightness` sweep, optionally the same sweep under every
// rule variant and a `mrdfs prove` run. Claim by claim: where it holds (the
// sizes and k checked), which refuted claim fails on which smallest instance
// (its execution, a replay command, a drawing), the variants table, the
// tightness table with Remark 3's comparison, and the proofs. Nothing on the
// page is typed by hand: scripts/findings runs the sweeps and `mrdfs findings`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mrdfs/findings/reports.hpp"

namespace mrdfs::findings {

// The reports a findings page is written from.
struct Reports {
  Report verify;                    // canonical, with --tightness
  std::optional<Report> variants;   // the same sweep under several --variant values
  std::optional<Report> proofs;     // mrdfs prove --json
  // The same kind of sweep under durations:D (--variant durations:2,durations:3
  // --tightness): the time claims read literally and scaled, and per (e, k) the
  // worst ratio of durations:D time to synchronous time (the "sync" measure).
  std::optional<Report> durations;
  std::vector<Report> linear_bounds;  // mrdfs prove linear-bound --json, one per k
};

// Where the page links to, relative to the page's directory.
struct PageLinks {
  bool drawings = false;  // link each refuted claim's drawing, <figures>/<claim>.dot and .svg
  std::string figures;    // the directory of the drawings
  std::string html;       // the HTML version of the page; empty: none
  // The HTML report of the durations:D sweep (its counterexamples animated); empty: none.
  std::string durations_html = {};
};

// Returns the page. Throws InputError naming the report and the field if a
// report lacks one.
std::string findings_page(const Reports& reports, const PageLinks& links);

// The violating world of a refuted claim's smallest counterexample, as DOT.
struct Drawing {
  std::string claim;
  std::string dot;
};

// Returns the drawing of every refuted claim of a verify report, in the order
// of its claims. Throws InputError if a counterexample does not replay.
std::vector<Drawing> counterexample_drawings(const Report& verify);

}  // namespace mrdfs::findings
