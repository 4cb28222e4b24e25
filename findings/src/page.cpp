// The findings page (see page.hpp), section by section: the sweep, the
// verdicts claim by claim, the refuted claims, the rule variants, the
// tightness table, the Z3 proofs.
#include "mrdfs/findings/page.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "beyond.hpp"
#include "mrdfs/findings/counterexample.hpp"

namespace mrdfs::findings {

namespace {

void write_settings(std::ostream& out, const Report& r) {
  const nlohmann::json& report = r.json;
  const std::string& file = r.file;
  std::set<std::size_t> robots;
  std::set<std::string> variants;
  for (const nlohmann::json& row : field(report, "rows", file)) {
    robots.insert(row.at("robots").get<std::size_t>());
    variants.insert(row.at("variant").get<std::string>());
  }
  out << fmt::format(
      "The sweep ({}): {}, k = {}, rules {}: {} instances, {} searches, {} executions (distinct joint-move "
      "sequences; every announcement order and every least-used tie), {} states, reductions: {}. {}\n\n",
      field(report, "mode", file).get<std::string>(), specs_text(r), ranges(robots),
      fmt::format("{}", fmt::join(variants, ", ")), field(report, "instances", file).dump(),
      field(report, "searches", file).dump(), field(report, "executions", file).get<std::string>(),
      field(report, "states", file).dump(), field(report, "reductions", file).get<std::string>(),
      field(report, "complete", file).get<bool>() ? "The sweep is complete."
                                                  : "**The sweep is incomplete** (a limit was hit): verdicts cover "
                                                    "only what was searched.");
}

void write_counterexamples(std::ostream& out, const Report& r, const PageLinks& links, bool witnesses);

void write_verdicts(std::ostream& out, const Report& r, const PageLinks& links) {
  const nlohmann::json& report = r.json;
  const std::string& file = r.file;
  const nlohmann::json& rows = field(report, "rows", file);
  out << "## Verdicts, claim by claim\n\n"
         "\"Holds up to\" means: true in every execution of every instance listed, and nothing more; "
         "only the Z3 proofs below prove anything for all sizes.\n\n"
         "| claim | verdict | searches | checked on (where it applies) | smallest counterexample |\n"
         "|---|---|---|---|---|\n";
  for (const nlohmann::json& c : field(report, "claims", file)) {
    const std::string id = c.at("id").get<std::string>();
    const std::string verdict = c.at("verdict").get<std::string>();
    const nlohmann::json& cx = c.at("smallest_counterexample");
    std::string variant = cx.is_null() ? "canonical" : cx.at("variant").get<std::string>();
    // An existential claim (a prediction) that holds has a witness: it is confirmed.
    std::string shown = verdict == "holds" ? (existential(c) ? "**confirmed**" : "holds up to the sizes checked")
                        : verdict == "fails" ? "**refuted**"
                                             : verdict;
    out << fmt::format("| `{}` | {} | {} | {} | {} |\n", id, shown, c.at("instances").dump(), checked_on(rows, id, variant),
                       cx.is_null() ? "—"
                                    : fmt::format("{}`{}`, k = {}, {}", existential(c) ? "witness: " : "",
                                                  cx.at("instance").get<std::string>(), cx.at("robots").dump(),
                                                  breaks_at(cx)));
  }
  write_counterexamples(out, r, links, false);
  write_counterexamples(out, r, links, true);
}

void write_counterexamples(std::ostream& out, const Report& r, const PageLinks& links, bool witnesses) {
  const nlohmann::json& report = r.json;
  const std::string& file = r.file;
  const nlohmann::json& rows = field(report, "rows", file);
  bool any = false;
  for (const nlohmann::json& c : field(report, "claims", file)) {
    const nlohmann::json& cx = c.at("smallest_counterexample");
    if (cx.is_null() || existential(c) != witnesses) continue;
    if (!any) out << (witnesses ? "## Confirmed predictions\n\n" : "\n## Refuted claims\n\n");
    any = true;
    const std::string id = c.at("id").get<std::string>();
    const std::string instance = cx.at("instance").get<std::string>();
    std::size_t failing = 0;
    for (const nlohmann::json& row : rows)
      if (row.contains("violations") && row["violations"].contains(id)) failing += row["violations"][id].get<std::size_t>();
    out << fmt::format("### `{}`\n\n> {}\n\n", id, c.at("statement").get<std::string>());
    const std::string variant = cx.at("variant").get<std::string>();
    const std::string where = breaks_at(cx);
    if (witnesses)
      out << fmt::format("Confirmed on {} of the {} searches where it applies. Smallest witness (fewest edges, then "
                         "vertices, robots, length): `{}` ({}), k = {}, {} rules, {}: {}.\n\n",
                         field(c, "holds", file).dump(), c.at("instances").dump(), instance,
                         edges_text(counterexample_graph(cx, file)), cx.at("robots").dump(), variant, where,
                         cx.at("explanation").get<std::string>());
    else
      out << fmt::format("Fails on {} of the {} searches where it applies. Smallest counterexample (fewest edges, then "
                         "vertices, robots, time): `{}` ({}), k = {}, {} rules, {}{}: {}.\n\n",
                         failing, c.at("instances").dump(), instance, edges_text(counterexample_graph(cx, file)),
                         cx.at("robots").dump(), variant, where.rfind("t = ", 0) == 0 ? "at " : "", where,
                         cx.at("explanation").get<std::string>());
    const std::optional<Rules> rules = parse_variant(variant);
    if (rules && trace_version_for(*rules) == 1)
      out << fmt::format("The execution (per time t, the port each robot announced; `-`: none): `{}`\n\n",
                         moves_text(cx.at("joint_moves")));
    else
      out << fmt::format("The execution, line by line as its trace has it (t:(ports) per step; faults and events in "
                         "words; after `loop:` the lines repeat for ever): `{}`\n\n",
                         execution_text(counterexample_trace(cx, id).trace));
    out << fmt::format("Replay it: `{}` writes `DIR/{}.trace.jsonl` for `mrdfs replay`.", replay_command(cx, id), id);
    if (links.drawings)
      out << fmt::format(" Drawn (the violating world): [`{0}/{1}.dot`]({0}/{1}.dot), [svg]({0}/{1}.svg).",
                         links.figures, id);
    out << "\n\n";
  }
  if (!any && !witnesses) out << "\n## Refuted claims\n\nNone: every claim holds on every execution checked.\n\n";
}

void write_variants(std::ostream& out, const Report& r) {
  const VariantMatrix matrix = variant_matrix(r);
  std::set<std::size_t> robots;
  for (const nlohmann::json& row : field(r.json, "rows", r.file)) robots.insert(row.at("robots").get<std::size_t>());
  out << "## Under the rule variants\n\n"
      << fmt::format("The sweep {}, k = {}, under each named variant of SEMANTICS.md and each reading beyond the "
                     "synchronous model (`mrdfs help variants`): per claim, \"holds\" or the number of searches on "
                     "which it fails, \"undecided (N searches cut short)\" where it fails nowhere but a limit "
                     "stopped N of its searches before they decided it, \"n/a\" where it does not apply (the "
                     "reason in the notes below) ({}).\n\n"
                     "| claim |",
                     specs_text(r), ranges(robots),
                     field(r.json, "complete", r.file).get<bool>()
                         ? std::string("complete")
                         : fmt::format("**incomplete**: {}",
                                       r.json.value("max_states", std::uint64_t{0}) != 0
                                           ? fmt::format("each search stops after {} states, and the last row counts "
                                                         "the searches stopped there",
                                                         r.json["max_states"].get<std::uint64_t>())
                                           : std::string("a limit was hit")));
  for (const std::string& v : matrix.variants) out << " " << v << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < matrix.variants.size(); ++i) out << "---|";
  out << "\n";
  std::vector<std::string> reasons;  // the notes, numbered in order of first use
  for (const std::string& id : matrix.claims) {
    out << "| `" << id << "` |";
    for (const std::string& v : matrix.variants) {
      const VariantCell cell = matrix.cell(id, v);
      if (cell.decided == 0 && cell.undecided == 0) {
        auto it = std::find(reasons.begin(), reasons.end(), cell.not_applicable);
        if (it == reasons.end()) it = reasons.insert(reasons.end(), cell.not_applicable);
        out << fmt::format(" n/a [{}] |", it - reasons.begin() + 1);
        continue;
      }
      out << " " << cell_text(cell, "**fails** ({})") << " |";
    }
    out << "\n";
  }
  std::size_t stopped = 0;
  for (const auto& [v, n] : matrix.incomplete) stopped += n;
  if (stopped > 0) {
    out << "| searches stopped by the state limit (claims undecided there) |";
    for (const std::string& v : matrix.variants)
      out << " " << (matrix.incomplete.count(v) ? matrix.incomplete.at(v) : 0) << " |";
    out << "\n";
  }
  out << "\n";
  if (reasons.empty()) return;
  out << "Not applicable:\n\n";
  for (std::size_t i = 0; i < reasons.size(); ++i) out << fmt::format("- [{}] {}\n", i + 1, reasons[i]);
  out << "\n";
}

void write_tightness(std::ostream& out, const Report& r) {
  if (!r.json.contains("tightness")) return;
  const nlohmann::json& t = r.json["tightness"];
  const nlohmann::json& measures = field(t, "measures", r.file);
  out << "## Tightness\n\n"
         "Per (e, k), over every execution of every tree with e edges: the largest ratio of t_c to the exact "
         "offline optimum OPT_k (`opt`), to the lower bound max(2e/k, 2r), to Theorem 2's bound, and (k = 2) to "
         "Theorem 3's e + r, each with the first instance that reaches it (`mrdfs verify --tightness`; "
         "the rooted graphs of the sweep that are trees are in the report, not here).\n\n"
         "| family | e | k |";
  for (const nlohmann::json& m : measures) out << " t_c / " << m.get<std::string>() << " |";
  out << "\n|---|---|---|";
  for (std::size_t i = 0; i < measures.size(); ++i) out << "---|";
  out << "\n";
  for (const nlohmann::json& row : field(t, "rows", r.file)) {
    if (!shown_tightness_row(row)) continue;
    out << fmt::format("| {} | {} | {} |", row.at("family").get<std::string>(), row.at("size").dump(),
                       row.at("robots").dump());
    for (const nlohmann::json& m : measures) {
      const nlohmann::json& worst = row.at("worst");
      if (!worst.contains(m.get<std::string>())) {
        out << " — |";
        continue;
      }
      const nlohmann::json& w = worst[m.get<std::string>()];
      out << fmt::format(" {:.3f} (t_c {} / {}) `{}` |", w.at("value").get<double>(), w.at("time").dump(),
                         w.at("reference").get<std::string>(), w.at("instance").get<std::string>());
    }
    out << "\n";
  }
  const std::map<std::size_t, Remark3Worst> remark3 = remark3_worst(r);
  if (!remark3.empty()) {
    out << "\nRemark 3 (no strategy guarantees better than 2 − 1/k against the offline optimum): the worst "
           "t_c / OPT_k that MR-DFS reaches on the trees checked, per k.\n\n"
           "| k | worst t_c / OPT_k | 2 − 1/k |\n|---|---|---|\n";
    for (const auto& [k, worst] : remark3)
      out << fmt::format("| {} | {:.3f} = {} (`{}`) | {:.3f} |\n", k, worst.value, worst.ratio, worst.instance,
                         2.0 - 1.0 / static_cast<double>(k));
  }
  out << "\n";
}

void write_proofs(std::ostream& out, const Report& r) {
  struct Tally {
    std::size_t proved = 0, counterexample = 0, other = 0;
    std::vector<std::string> refuted, open;
  };
  std::vector<std::string> order;
  std::map<std::string, Tally> tally;
  for (const nlohmann::json& result_json : field(r.json, "results", r.file)) {
    const std::string claim = result_json.at("claim").get<std::string>();
    const std::string result = result_json.at("result").get<std::string>();
    if (!tally.count(claim)) order.push_back(claim);
    Tally& t = tally[claim];
    const std::string parameters = result_json.at("parameters").get<std::string>();
    if (result == "proved") {
      ++t.proved;
    } else if (result == "counterexample") {
      ++t.counterexample;
      t.refuted.push_back(parameters);
    } else {
      ++t.other;
      t.open.push_back(parameters + " " + result);
    }
  }
  out << fmt::format("## Z3 proofs\n\n`mrdfs prove` (timeout {} s per query; docs/proofs.md for the encodings): "
                     "`unsat` of the negation is \"proved\" for every instance the parameters describe.\n\n"
                     "| claim | proved | counterexample | unknown or timeout |\n|---|---|---|---|\n",
                     field(r.json, "timeout_seconds", r.file).dump());
  for (const std::string& claim : order) {
    const Tally& t = tally[claim];
    auto list = [](std::size_t n, const std::vector<std::string>& what) {
      return n == 0 ? std::string("0") : fmt::format("{}: {}", n, fmt::join(what, "; "));
    };
    out << fmt::format("| `{}` | {} | {} | {} |\n", claim, t.proved, list(t.counterexample, t.refuted),
                       list(t.other, t.open));
  }
  out << "\n";
}

}  // namespace

std::string findings_page(const Reports& reports, const PageLinks& links) {
  check_verify_report(reports.verify);
  std::ostringstream page;
  page << "# Findings\n\n"
          "<!-- Generated by `mrdfs findings` from the reports in docs/findings/ (scripts/findings runs the "
          "sweeps and regenerates this page). Do not edit by hand: tests/cli checks that this page is what the "
          "reports give. -->\n\n"
          "What the suite established about the claims of Brass, Cabrera-Mora, Gasparri, Xiao, \"Multi-Robot Tree "
          "and Graph Exploration\", generated from the reports of `mrdfs verify` and `mrdfs prove`. The claims and "
          "their readings are in [claims.md](claims.md), which also explains the mechanism behind each "
          "refutation; the encodings of the proofs in [proofs.md](proofs.md).\n\n";
  if (!links.html.empty())
    page << fmt::format("The same findings as one HTML page, with each refuted claim's smallest counterexample "
                        "animated step by step: [{0}]({0}) (open it in a browser; it needs no network).\n\n",
                        links.html);
  write_settings(page, reports.verify);
  write_verdicts(page, reports.verify, links);
  if (reports.variants) write_variants(page, *reports.variants);
  write_tightness(page, reports.verify);
  if (reports.durations) write_durations(page, *reports.durations, links.durations_html);
  write_linear_bounds(page, reports.linear_bounds);
  if (reports.proofs) write_proofs(page, *reports.proofs);
  return page.str();
}

std::vector<Drawing> counterexample_drawings(const Report& verify) {
  std::vector<Drawing> out;
  for (const nlohmann::json& c : field(verify.json, "claims", verify.file)) {
    const nlohmann::json& cx = c.at("smallest_counterexample");
    if (cx.is_null()) continue;
    const std::string id = c.at("id").get<std::string>();
    out.push_back(Drawing{id, counterexample_dot(cx, id)});
  }
  return out;
}

}  // namespace mrdfs::findings
