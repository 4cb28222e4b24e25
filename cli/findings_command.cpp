// `mrdfs findings`: docs/findings.md, generated from JSON reports.
//
// Reads the report of a canonical `mrdfs verify --tightness --json` run, and
// optionally a report of the same sweep under every rule variant (for the
// variants table) and a `mrdfs prove --json` report, and writes one Markdown
// page: claim by claim what the suite established (holds on which sizes and
// k, refuted by which minimal instance, with its execution, a replay command
// and a drawing), the tightness table, and the proofs. Nothing in the page is
// typed by hand; scripts/findings regenerates it and the reports.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"
#include "options.hpp"
#include "output.hpp"

namespace mrdfs::cli {
namespace {

struct FindingsOptions {
  std::string report;
  std::string variants_report;
  std::string proofs_report;
  std::string out;
  std::string figures;
};

// Returns the value of `key` in `j`, or throws InputError naming the file.
const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) throw InputError(fmt::format("{}: missing \"{}\"", file, key));
  return j.at(key);
}

// Returns "1..8" or "2, 4" for a set of sizes or robot counts.
std::string ranges(const std::set<std::size_t>& values) {
  std::string out;
  for (auto it = values.begin(); it != values.end();) {
    std::size_t first = *it, last = *it;
    for (++it; it != values.end() && *it == last + 1; ++it) last = *it;
    out += (out.empty() ? "" : ", ") + (first == last ? std::to_string(first) : fmt::format("{}..{}", first, last));
  }
  return out;
}

// Returns, per family, where a claim was decided under `variant`:
// "trees e = 1..8, k = 1..3; graphs n = 2..5, k = 1..3".
std::string checked_on(const nlohmann::json& rows, const std::string& claim, const std::string& variant) {
  std::map<std::string, std::pair<std::set<std::size_t>, std::set<std::size_t>>> where;  // family -> sizes, k
  for (const nlohmann::json& row : rows) {
    if (row.at("variant") != variant || !row.contains("decided") || !row["decided"].contains(claim)) continue;
    auto& [sizes, robots] = where[row.at("family").get<std::string>()];
    sizes.insert(row.at("size").get<std::size_t>());
    robots.insert(row.at("robots").get<std::size_t>());
  }
  std::string out;
  for (const auto& [family, sets] : where) {
    const bool vertices = family == "graphs";
    out += fmt::format("{}{} {} = {}, k = {}", out.empty() ? "" : "; ", family, vertices ? "n" : "e",
                       ranges(sets.first), ranges(sets.second));
  }
  return out.empty() ? "nowhere" : out;
}

// Returns the joint moves as "t=0 (0,1) · t=1 (0,-) ...".
std::string moves_text(const nlohmann::json& moves) {
  std::string out;
  for (std::size_t t = 0; t < moves.size(); ++t) {
    std::string m;
    for (const nlohmann::json& p : moves[t]) m += (m.empty() ? "" : ",") + (p.is_null() ? "-" : p.dump());
    out += fmt::format("{}{}:({})", t == 0 ? "" : " ", t, m);
  }
  return out;
}

// Replays a counterexample on its instance and draws the last world as DOT.
void draw_counterexample(const std::string& path, const nlohmann::json& cx, const std::string& claim) {
  Graph graph = generators::single_instance(cx.at("instance").get<std::string>());
  std::optional<Rules> rules = parse_variant(cx.at("variant").get<std::string>());
  if (!rules) throw InputError("counterexample of " + claim + ": unknown variant " + cx.at("variant").dump());
  Model model(graph, cx.at("robots").get<std::size_t>(), *rules);
  SuccessorEnumerator enumerator(model);
  World world = model.genesis(), next(model.layout().bytes);
  for (const nlohmann::json& m : cx.at("joint_moves")) {
    std::vector<Port> move;
    for (const nlohmann::json& p : m) move.push_back(p.is_null() ? kNoPort : p.get<Port>());
    if (!enumerator.find(world.data(), move, next.data()))
      throw InputError(fmt::format("counterexample of {}: its joint moves do not replay on {}", claim,
                                   cx.at("instance").get<std::string>()));
    world.swap(next);
  }
  write_file_atomically(path, [&](std::ostream& out) {
    write_world_dot(out, model, world.data(),
                    fmt::format("{} fails on {}, k = {}, {}, t = {}", claim, cx.at("instance").get<std::string>(),
                                cx.at("robots").get<std::size_t>(), cx.at("variant").get<std::string>(),
                                cx.at("time").get<std::uint32_t>()));
  });
}

std::string edges_text(const std::string& instance) {
  Graph g = generators::single_instance(instance);
  std::string out;
  for (const Edge& e : g.edges()) out += fmt::format("{}{}-{}", out.empty() ? "" : ", ", e.u, e.v);
  return fmt::format("{} vertices, root {}, edges {}", g.vertex_count(), g.root(), out);
}

void write_settings(std::ostream& out, const nlohmann::json& report, const std::string& file) {
  std::set<std::size_t> robots;
  std::set<std::string> variants;
  for (const nlohmann::json& row : field(report, "rows", file)) {
    robots.insert(row.at("robots").get<std::size_t>());
    variants.insert(row.at("variant").get<std::string>());
  }
  std::string specs;
  for (const nlohmann::json& s : field(report, "specs", file)) specs += (specs.empty() ? "`" : " `") + s.get<std::string>() + "`";
  out << fmt::format(
      "The sweep ({}): {}, k = {}, rules {}: {} instances, {} searches, {} executions (distinct joint-move "
      "sequences; every announcement order and every least-used tie), {} states, reductions: {}. {}\n\n",
      field(report, "mode", file).get<std::string>(), specs, ranges(robots),
      fmt::format("{}", fmt::join(variants, ", ")), field(report, "instances", file).dump(),
      field(report, "searches", file).dump(), field(report, "executions", file).get<std::string>(),
      field(report, "states", file).dump(), field(report, "reductions", file).get<std::string>(),
      field(report, "complete", file).get<bool>() ? "The sweep is complete."
                                                  : "**The sweep is incomplete** (a limit was hit): verdicts cover "
                                                    "only what was searched.");
}

void write_verdicts(std::ostream& out, const nlohmann::json& report, const std::string& file,
                    const std::string& figures, const std::string& figures_link) {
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
    std::string shown = verdict == "holds" ? "holds up to the sizes checked" : verdict == "fails" ? "**refuted**" : verdict;
    out << fmt::format("| `{}` | {} | {} | {} | {} |\n", id, shown, c.at("instances").dump(), checked_on(rows, id, variant),
                       cx.is_null() ? "—"
                                    : fmt::format("`{}`, k = {}, t = {}", cx.at("instance").get<std::string>(),
                                                  cx.at("robots").dump(), cx.at("time").dump()));
  }
  out << "\n## Refuted claims\n\n";
  bool any = false;
  for (const nlohmann::json& c : field(report, "claims", file)) {
    const nlohmann::json& cx = c.at("smallest_counterexample");
    if (cx.is_null()) continue;
    any = true;
    const std::string id = c.at("id").get<std::string>();
    const std::string instance = cx.at("instance").get<std::string>();
    std::size_t failing = 0;
    for (const nlohmann::json& row : rows)
      if (row.contains("violations") && row["violations"].contains(id)) failing += row["violations"][id].get<std::size_t>();
    out << fmt::format("### `{}`\n\n> {}\n\n", id, c.at("statement").get<std::string>());
    out << fmt::format(
        "Fails on {} of the {} searches where it applies. Smallest counterexample (fewest edges, then vertices, "
        "robots, time): `{}` ({}), k = {}, {} rules, at t = {}: {}.\n\n",
        failing, c.at("instances").dump(), instance, edges_text(instance), cx.at("robots").dump(),
        cx.at("variant").get<std::string>(), cx.at("time").dump(), cx.at("explanation").get<std::string>());
    out << fmt::format("The execution (per time t, the port each robot announced; `-`: none): `{}`\n\n",
                       moves_text(cx.at("joint_moves")));
    out << fmt::format(
        "Replay it: `mrdfs verify {} --robots {} --variant {} --claims {} --counterexamples DIR` writes "
        "`DIR/{}.trace.jsonl` for `mrdfs replay`.",
        instance, cx.at("robots").dump(), cx.at("variant").get<std::string>(), id, id);
    if (!figures.empty()) {
      draw_counterexample(figures + "/" + id + ".dot", cx, id);
      out << fmt::format(" Drawn (the violating world): [`{0}/{1}.dot`]({0}/{1}.dot), [svg]({0}/{1}.svg).",
                         figures_link, id);
    }
    out << "\n\n";
  }
  if (!any) out << "None: every claim holds on every execution checked.\n\n";
}

void write_variants(std::ostream& out, const nlohmann::json& report, const std::string& file) {
  std::vector<std::string> variants;
  std::map<std::string, std::map<std::string, std::pair<std::size_t, std::size_t>>> cell;  // claim, variant -> decided, fails
  for (const nlohmann::json& row : field(report, "rows", file)) {
    const std::string v = row.at("variant").get<std::string>();
    if (std::find(variants.begin(), variants.end(), v) == variants.end()) variants.push_back(v);
    if (row.contains("decided"))
      for (const auto& [claim, n] : row["decided"].items()) cell[claim][v].first += n.get<std::size_t>();
    for (const auto& [claim, n] : row.at("violations").items()) cell[claim][v].second += n.get<std::size_t>();
  }
  std::string specs;
  for (const nlohmann::json& spec : field(report, "specs", file)) specs += (specs.empty() ? "`" : " `") + spec.get<std::string>() + "`";
  std::set<std::size_t> robots;
  for (const nlohmann::json& row : field(report, "rows", file)) robots.insert(row.at("robots").get<std::size_t>());
  out << "## Under the rule variants\n\n"
      << fmt::format("The sweep {}, k = {}, under each named variant of SEMANTICS.md (`mrdfs help variants`): per "
                     "claim, \"holds\" or the number of searches on which it fails ({}).\n\n| claim |",
                     specs, ranges(robots),
                     field(report, "complete", file).get<bool>() ? "complete" : "**incomplete**: a limit was hit");
  for (const std::string& v : variants) out << " " << v << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) out << "---|";
  out << "\n";
  for (const nlohmann::json& c : field(report, "claims", file)) {
    const std::string id = c.at("id").get<std::string>();
    out << "| `" << id << "` |";
    for (const std::string& v : variants) {
      auto [decided, fails] = cell[id][v];
      out << " " << (decided == 0 ? std::string("—") : fails == 0 ? std::string("holds") : fmt::format("**fails** ({})", fails))
          << " |";
    }
    out << "\n";
  }
  out << "\n";
}

void write_tightness(std::ostream& out, const nlohmann::json& report, const std::string& file) {
  if (!report.contains("tightness")) return;
  const nlohmann::json& t = report["tightness"];
  const nlohmann::json& measures = field(t, "measures", file);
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
  std::map<std::size_t, std::pair<double, std::string>> remark3;  // k -> worst t_c/OPT, where
  for (const nlohmann::json& row : field(t, "rows", file)) {
    // Rooted graphs that happen to be trees are left out: their rows are by vertices.
    if (row.at("variant") != "canonical" || row.at("family") == "graphs") continue;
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
      if (m == "opt") {
        const std::size_t k = row.at("robots").get<std::size_t>();
        const double v = w.at("value").get<double>();
        if (!remark3.count(k) || remark3[k].first < v)
          remark3[k] = {v, fmt::format("{} (`{}`)", w.at("ratio").get<std::string>(), w.at("instance").get<std::string>())};
      }
    }
    out << "\n";
  }
  if (!remark3.empty()) {
    out << "\nRemark 3 (no strategy guarantees better than 2 − 1/k against the offline optimum): the worst "
           "t_c / OPT_k that MR-DFS reaches on the trees checked, per k.\n\n"
           "| k | worst t_c / OPT_k | 2 − 1/k |\n|---|---|---|\n";
    for (const auto& [k, worst] : remark3)
      out << fmt::format("| {} | {:.3f} = {} | {:.3f} |\n", k, worst.first, worst.second,
                         2.0 - 1.0 / static_cast<double>(k));
  }
  out << "\n";
}

void write_proofs(std::ostream& out, const nlohmann::json& report, const std::string& file) {
  struct Tally {
    std::size_t proved = 0, counterexample = 0, other = 0;
    std::vector<std::string> refuted, open;
  };
  std::vector<std::string> order;
  std::map<std::string, Tally> tally;
  for (const nlohmann::json& r : field(report, "results", file)) {
    const std::string claim = r.at("claim").get<std::string>();
    const std::string result = r.at("result").get<std::string>();
    if (!tally.count(claim)) order.push_back(claim);
    Tally& t = tally[claim];
    const std::string parameters = r.at("parameters").get<std::string>();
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
                     field(report, "timeout_seconds", file).dump());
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

void run_findings(const FindingsOptions& o) {
  const nlohmann::json report = read_json_file("REPORT", o.report);
  if (field(report, "version", o.report) != 1)
    throw InputError(o.report + ": expected a report of mrdfs verify --json (version 1)");
  std::optional<nlohmann::json> variants, proofs;
  if (!o.variants_report.empty()) variants = read_json_file("--variants", o.variants_report);
  if (!o.proofs_report.empty()) proofs = read_json_file("--proofs", o.proofs_report);
  if (!o.figures.empty()) make_directory(o.figures);
  // Links from the page to the figures are relative to the page's directory.
  std::string figures_link = o.figures;
  if (!o.out.empty()) {
    const std::size_t slash = o.out.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : o.out.substr(0, slash + 1);
    if (!dir.empty() && figures_link.rfind(dir, 0) == 0) figures_link = figures_link.substr(dir.size());
  }

  std::ostringstream page;
  page << "# Findings\n\n"
          "<!-- Generated by `mrdfs findings` from the reports in docs/findings/ (scripts/findings runs the "
          "sweeps and regenerates this page). Do not edit by hand: tests/cli checks that this page is what the "
          "reports give. -->\n\n"
          "What the suite established about the claims of Brass, Cabrera-Mora, Gasparri, Xiao, \"Multi-Robot Tree "
          "and Graph Exploration\", generated from the reports of `mrdfs verify` and `mrdfs prove`. The claims and "
          "their readings are in [claims.md](claims.md), which also explains the mechanism behind each "
          "refutation; the encodings of the proofs in [proofs.md](proofs.md).\n\n";
  write_settings(page, report, o.report);
  write_verdicts(page, report, o.report, o.figures, figures_link);
  if (variants) write_variants(page, *variants, o.variants_report);
  write_tightness(page, report, o.report);
  if (proofs) write_proofs(page, *proofs, o.proofs_report);

  if (o.out.empty())
    std::cout << page.str();
  else
    write_file_atomically(o.out, [&](std::ostream& out) { out << page.str(); });
  throw CommandResult{0};
}

}  // namespace

void register_findings(CLI::App& app) {
  auto o = std::make_shared<FindingsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "findings", "Write the findings page (docs/findings.md) from the JSON reports of verify and prove");
  const std::string what =
      "The page says, claim by claim: where each claim holds (the sizes and k checked), which\n"
      "refuted claim fails on which smallest instance (its execution, a replay command, a\n"
      "drawing), the claims under every rule variant (--variants), the tightness table with\n"
      "Remark 3's comparison, and the Z3 proofs (--proofs). REPORT is the JSON of\n"
      "`mrdfs verify --tightness --json` under the canonical rules. Nothing on the page is typed\n"
      "by hand: scripts/findings runs the sweeps and this command.\n\n";
  cmd->add_option("report", o->report, "The canonical verify report (mrdfs verify --tightness --json)")->required();
  cmd->add_option("--variants", o->variants_report,
                  "A verify report of the same sweep under several --variant values: the variants table");
  cmd->add_option("--proofs", o->proofs_report, "A report of mrdfs prove --json: the proofs table");
  cmd->add_option("--figures", o->figures,
                  "Draw each refuted claim's counterexample (its last world) as DIR/CLAIM.dot here");
  cmd->add_option("--out", o->out, "Write the page to this file (atomically) instead of stdout");
  cmd->footer(what +
      "Exit status: 0 the page was written; 2 a report is unreadable, not JSON, lacks a field\n"
      "(the message names the file and the field), or a counterexample does not replay.\n\n"
      "Example:\n"
      "  mrdfs verify --tightness --json verify.json\n"
      "  mrdfs findings verify.json --figures docs/findings --out docs/findings.md");
  cmd->callback([o] { run_findings(*o); });
}

}  // namespace mrdfs::cli
