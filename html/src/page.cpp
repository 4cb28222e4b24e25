// The HTML report page (see page.hpp): the tables written as HTML, one
// player per refuted claim, the animations' frames embedded as JSON, and the
// script and style sheet of html/assets/ inlined (assets.hpp is generated
// from them at build time).
#include "mrdfs/html/page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>

#include "mrdfs/report/report.hpp"
#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/html/assets.hpp"
#include "mrdfs/html/frames.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::html {

namespace {

using findings::field;

// Returns the name a report is shown by: its file's name without the
// directory, so that a page does not depend on where it was written from.
std::string shown_name(const std::string& file) {
  const std::size_t slash = file.rfind('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

// Returns text with the HTML special characters escaped.
std::string escape(std::string_view text) { return checker::xml_escape(text); }

// Returns JSON that can stand inside a <script> element: '<' is written as
// \u003c, so that no "</script>" or "<!--" can end or open anything.
std::string script_json(const nlohmann::json& j) {
  std::string text = j.dump();
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// A confirmed existential claim (a witness found) holds in the report's
// terms; the page says "confirmed".
std::string verdict_cell(const std::string& verdict, bool existential) {
  const std::string css = verdict == "fails" ? "fails" : verdict == "holds" ? "holds" : "other";
  const std::string shown = verdict == "fails" ? "refuted" : existential && verdict == "holds" ? "confirmed" : verdict;
  return fmt::format("<td class=\"verdict {}\">{}</td>", css, escape(shown));
}


void write_summary(std::ostream& out, const findings::Report& r) {
  const nlohmann::json& j = r.json;
  std::set<std::size_t> robots;
  std::set<std::string> variants;
  for (const nlohmann::json& row : field(j, "rows", r.file)) {
    robots.insert(row.at("robots").get<std::size_t>());
    variants.insert(row.at("variant").get<std::string>());
  }
  std::string specs;
  for (const nlohmann::json& s : field(j, "specs", r.file))
    specs += (specs.empty() ? "" : " ") + fmt::format("<code>{}</code>", escape(s.get<std::string>()));
  std::string variant_list;
  for (const std::string& v : variants) variant_list += (variant_list.empty() ? "" : ", ") + escape(v);
  out << fmt::format(
      "<p class=\"summary\">The sweep ({}): {}, k = {}, rules {}: {} instances, {} searches, {} executions "
      "(every announcement order and every least-used tie), {} states, reductions: {}. {}</p>\n",
      escape(field(j, "mode", r.file).get<std::string>()), specs, findings::ranges(robots), variant_list,
      field(j, "instances", r.file).dump(), field(j, "searches", r.file).dump(),
      escape(field(j, "executions", r.file).get<std::string>()), field(j, "states", r.file).dump(),
      escape(field(j, "reductions", r.file).get<std::string>()),
      field(j, "complete", r.file).get<bool>()
          ? "The sweep is complete."
          : "<strong>The sweep is incomplete</strong> (a limit was hit): verdicts cover only what was searched.");
}

void write_claims(std::ostream& out, const findings::Report& r, const std::set<std::string>& animated) {
  const nlohmann::json& rows = field(r.json, "rows", r.file);
  out << "<section id=\"claims\">\n<h2>Claims</h2>\n"
         "<p>\u201cHolds\u201d means: holds up to the sizes checked, true in every execution of every instance "
         "listed, and nothing more.</p>\n"
         "<table class=\"claims\">\n<thead><tr><th>claim</th><th>scope</th><th>verdict</th><th>searches</th>"
         "<th>executions</th><th>checked on (where it applies)</th><th>smallest counterexample or witness</th></tr>"
         "</thead>\n"
         "<tbody>\n";
  for (const nlohmann::json& c : field(r.json, "claims", r.file)) {
    const std::string id = c.at("id").get<std::string>();
    const nlohmann::json& cx = c.at("smallest_counterexample");
    const std::string variant = cx.is_null() ? "canonical" : cx.at("variant").get<std::string>();
    std::string smallest = "\u2014";
    if (!cx.is_null()) {
      smallest = fmt::format("{}<code>{}</code>, k = {}, {}", findings::existential(c) ? "witness: " : "",
                             escape(cx.at("instance").get<std::string>()), cx.at("robots").dump(),
                             escape(findings::breaks_at(cx)));
      if (animated.count(id)) smallest += fmt::format(" <a href=\"#cx-{}\">animated</a>", escape(id));
    }
    out << fmt::format("<tr data-claim=\"{0}\"><td title=\"{1}\"><code>{0}</code></td><td>{2}</td>{3}<td class=\"number\">{4}"
                       "</td><td class=\"number\">{5}</td><td>{6}</td><td>{7}</td></tr>\n",
                       escape(id), escape(c.at("statement").get<std::string>()), escape(c.at("scope").get<std::string>()),
                       verdict_cell(c.at("verdict").get<std::string>(), findings::existential(c)), c.at("instances").dump(),
                       escape(c.at("executions").get<std::string>()), escape(findings::checked_on(rows, id, variant)),
                       smallest);
  }
  out << "</tbody>\n</table>\n</section>\n";
}

void write_matrix(std::ostream& out, const findings::Report& r) {
  const findings::VariantMatrix m = findings::variant_matrix(r);
  out << "<section id=\"variants\">\n<h2>Claims under the rule variants</h2>\n"
      << fmt::format("<p>From <code>{}</code>: per claim and rule variant (<code>mrdfs help variants</code>), "
                     "\u201cholds\u201d or the number of searches on which it fails; n/a where the claim does not "
                     "apply (the reason as the cell\u2019s tooltip).</p>\n",
                     escape(shown_name(r.file)))
      << "<table class=\"matrix\">\n<thead><tr><th>claim</th>";
  for (const std::string& v : m.variants) out << "<th>" << escape(v) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const std::string& id : m.claims) {
    out << "<tr><td><code>" << escape(id) << "</code></td>";
    for (const std::string& v : m.variants) {
      const findings::VariantCell cell = m.cell(id, v);
      if (cell.decided == 0 && cell.undecided == 0)
        out << fmt::format("<td class=\"other\" title=\"{}\">n/a</td>", escape(cell.not_applicable));
      else
        out << fmt::format("<td class=\"{}\">{}</td>",
                           cell.fails ? "fails" : cell.undecided ? "other" : "holds",
                           escape(findings::cell_text(cell, "fails ({})")));
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n</section>\n";
}

void write_tightness(std::ostream& out, const findings::Report& r) {
  if (!r.json.contains("tightness")) return;
  const nlohmann::json& t = r.json["tightness"];
  const nlohmann::json& measures = field(t, "measures", r.file);
  out << "<section id=\"tightness\">\n<h2>Tightness</h2>\n"
         "<p>Per (e, k), over every execution of every tree with e edges: the largest ratio of t_c to the exact "
         "offline optimum OPT_k (<code>opt</code>), to the lower bound max(2e/k, 2r), to Theorem 2\u2019s bound and "
         "(k = 2) to Theorem 3\u2019s e + r, with the first instance reaching it.</p>\n"
         "<table class=\"tightness\">\n<thead><tr><th>family</th><th>e</th><th>k</th>";
  for (const nlohmann::json& m : measures) out << "<th>t_c / " << escape(m.get<std::string>()) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const nlohmann::json& row : field(t, "rows", r.file)) {
    if (!findings::shown_tightness_row(row)) continue;
    out << fmt::format("<tr><td>{}</td><td class=\"number\">{}</td><td class=\"number\">{}</td>",
                       escape(row.at("family").get<std::string>()), row.at("size").dump(), row.at("robots").dump());
    for (const nlohmann::json& m : measures) {
      const nlohmann::json& worst = row.at("worst");
      if (!worst.contains(m.get<std::string>())) {
        out << "<td class=\"other\">\u2014</td>";
        continue;
      }
      const nlohmann::json& w = worst[m.get<std::string>()];
      out << fmt::format("<td title=\"{}\">{:.3f} <small>({} / {})</small></td>", escape(w.at("instance").get<std::string>()),
                         w.at("value").get<double>(), w.at("time").dump(), escape(w.at("reference").get<std::string>()));
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n";
  const auto remark3 = findings::remark3_worst(r);
  if (!remark3.empty()) {
    out << "<p>Remark 3 (no strategy guarantees better than 2 \u2212 1/k against the offline optimum): the worst "
           "t_c / OPT_k that MR-DFS reaches on the trees checked.</p>\n"
           "<table class=\"remark3\">\n<thead><tr><th>k</th><th>worst t_c / OPT_k</th><th>2 \u2212 1/k</th></tr>"
           "</thead>\n<tbody>\n";
    for (const auto& [k, worst] : remark3)
      out << fmt::format("<tr><td class=\"number\">{}</td><td>{:.3f} = {} (<code>{}</code>)</td><td>{:.3f}</td></tr>\n",
                         k, worst.value, escape(worst.ratio), escape(worst.instance), 2.0 - 1.0 / static_cast<double>(k));
    out << "</tbody>\n</table>\n";
  }
  out << "</section>\n";
}

// Writes one drawing of the instance: the edges and vertices; the script adds
// the port labels and the robots. The view box scales with the page.
void write_drawing(std::ostream& out, const Animation& a, const Graph& graph, const std::string& caption,
                   std::size_t stage) {
  out << fmt::format("<figure class=\"drawing\" data-stage=\"{}\">", stage);
  if (a.compare) out << fmt::format("<figcaption>{}</figcaption>", escape(caption));
  // It fills its column, but a small instance at most twice as large as its layout's points.
  out << fmt::format("<svg class=\"instance\" viewBox=\"0 0 {0:.0f} {1:.0f}\" preserveAspectRatio=\"xMidYMid meet\" "
                     "style=\"max-width: {2:.0f}px\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" "
                     "aria-label=\"the instance {3}\">\n",
                     a.layout.width, a.layout.height, 2 * a.layout.width, escape(a.instance));
  out << "<g class=\"edges\">";
  for (std::size_t e = 0; e < a.layout.edges.size(); ++e)
    out << fmt::format("<path class=\"edge\" data-edge=\"{}\" d=\"{}\"/>", e, a.layout.edges[e].path);
  out << "</g>\n<g class=\"ports\"></g>\n<g class=\"vertices\">";
  for (std::size_t v = 0; v < a.layout.vertices.size(); ++v) {
    const Point& p = a.layout.vertices[v];
    const bool root = v == graph.root();
    out << fmt::format("<g class=\"vertex{}\" data-vertex=\"{}\" tabindex=\"-1\">", root ? " root" : "", v);
    if (root)
      out << fmt::format("<circle class=\"ring\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>", p.x, p.y,
                         a.layout.vertex_radius + 3);
    out << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/><text x=\"{:.1f}\" y=\"{:.1f}\">{}</text></g>",
                       p.x, p.y, a.layout.vertex_radius, p.x, p.y, v);
  }
  out << "</g>\n<g class=\"robots\"></g>\n</svg></figure>\n";
}

// Writes the legend of the drawings, with one swatch per robot.
void write_legend(std::ostream& out, const Animation& a) {
  out << "<ul class=\"legend\">";
  out << "<li><span class=\"swatch robots\">";
  for (std::size_t i = 0; i < a.robots && i < 10; ++i) out << fmt::format("<i data-robot=\"{}\"></i>", i);
  out << "</span>robots r0, r1, \u2026 beside the vertex they stand at, on the middle of an edge while "
         "travelling; faded: terminated; grey: crashed</li>"
         "<li><span class=\"swatch root\"></span>the root</li>"
         "<li><span class=\"swatch port\">0</span>port number at each edge end; <span class=\"finished\">red"
         "</span>: the edge is finished at that vertex</li>"
         "<li><span class=\"swatch moved\"></span>the edges traversed into this frame</li>"
         "<li>keys: \u2190 \u2192 step, Home / End first / last, space play / pause</li></ul>\n";
}

// Writes the static part of a player: the description, the controls and the
// drawings of the instance; the script adds the robots and runs it.
void write_player(std::ostream& out, const Animation& a, const nlohmann::json& cx, const std::string& file) {
  const std::string id = escape(a.claim);
  const Graph graph = findings::counterexample_graph(cx, file);
  const ExecutionFrames& run = a.execution;
  out << fmt::format("<article class=\"counterexample{}\" id=\"cx-{}\" data-claim=\"{}\">\n<h3><code>{}</code> "
                     "<span class=\"badge\">{}</span></h3>\n<blockquote>{}</blockquote>\n",
                     a.witness ? " witness" : "", id, id, id, a.witness ? "confirmed prediction" : "refuted",
                     escape(a.statement));
  out << fmt::format("<p>{}: <code>{}</code> ({}), k = {}, {} rules, {}: {}.</p>\n",
                     a.witness ? "Smallest witness" : "Smallest counterexample", escape(a.instance),
                     escape(findings::edges_text(graph)), a.robots, escape(a.variant), escape(findings::breaks_at(cx)),
                     escape(a.explanation));
  const std::size_t frames = std::max(run.frames.size(), a.compare ? a.compare->frames.size() : 0);
  out << "<div class=\"player\" tabindex=\"0\">\n<div class=\"controls\">"
         "<button type=\"button\" data-action=\"first\" title=\"first frame (Home)\">\u00ab first</button>"
         "<button type=\"button\" data-action=\"back\" title=\"one frame back (\u2190)\">\u25c0 step</button>"
         "<button type=\"button\" data-action=\"play\" title=\"play / pause (space)\">\u25b6 play</button>"
         "<button type=\"button\" data-action=\"step\" title=\"one frame on (\u2192)\">step \u25b6</button>"
         "<button type=\"button\" data-action=\"last\" title=\"last frame (End)\">last \u00bb</button>"
      << fmt::format("<input type=\"range\" class=\"slider\" min=\"0\" max=\"{}\" value=\"0\" step=\"1\" "
                     "aria-label=\"frame\">",
                     frames - 1)
      << "<label class=\"speed\">speed <select aria-label=\"speed\"><option value=\"0.25\">\u00bc\u00d7</option>"
         "<option value=\"0.5\">\u00bd\u00d7</option><option value=\"1\" selected>1\u00d7</option>"
         "<option value=\"2\">2\u00d7</option><option value=\"4\">4\u00d7</option></select></label>"
         "<button type=\"button\" data-action=\"export\" title=\"save the current frame as an SVG file\">"
         "export SVG</button>"
         "<span class=\"frame-label\"></span></div>\n<div class=\"timeline\"></div>\n";
  out << fmt::format("<div class=\"break-banner\" hidden><strong><code>{}</code> {} here</strong>: {}</div>\n", id,
                     a.witness ? "is confirmed" : "breaks", escape(a.explanation));
  if (run.loop_from)
    out << fmt::format("<div class=\"loop-banner\" hidden><strong>\u21bb repeats for ever from here</strong>: after "
                       "its last frame the run goes on with frame {} again, its world being that of frame {}. "
                       "{}{}.</div>\n",
                       *run.loop_from, *run.loop_from - 1,
                       a.witness ? "This lasso confirms the prediction: " : "This lasso refutes the claim: ",
                       escape(a.explanation));
  out << fmt::format("<p class=\"event\"></p>\n<div class=\"stage{}\">\n<div class=\"drawings\">\n",
                     a.compare ? " compare" : "");
  write_drawing(out, a, graph, run.caption, 0);
  if (a.compare) write_drawing(out, a, graph, a.compare->caption, 1);
  out << "</div>\n<aside class=\"device\"><p class=\"hint\">Hover over or click a vertex to see its device.</p>"
         "</aside>\n</div>\n";
  write_legend(out, a);
  out << "</div>\n";
  out << fmt::format("<p class=\"replay\">Replay it: <code>{}</code> writes <code>DIR/{}.trace.jsonl</code> for "
                     "<code>mrdfs replay</code>; the frames above are that trace as <code>mrdfs replay</code> "
                     "replays it.</p>\n</article>\n",
                     escape(a.replay_command), id);
}

}  // namespace

std::string report_page(const PageInput& input) {
  findings::check_verify_report(input.report);
  const findings::Report& r = input.report;
  // Every animation is computed (and every counterexample replayed) first.
  std::vector<std::pair<Animation, const nlohmann::json*>> animations;
  std::vector<std::string> not_animated;
  std::set<std::string> animated;
  for (const nlohmann::json& c : field(r.json, "claims", r.file)) {
    if (c.at("smallest_counterexample").is_null()) continue;
    const nlohmann::json& cx = c.at("smallest_counterexample");
    std::optional<Animation> a;
    try {
      a = animate_counterexample(c);
    } catch (const InputError& e) {
      if (!input.keep_going) throw;
      not_animated.push_back(fmt::format("<li><code>{}</code>: it could not be animated ({}); replay its trace with "
                                         "<code>{}</code></li>",
                                         escape(c.at("id").get<std::string>()), escape(e.what()),
                                         escape(findings::replay_command(cx, c.at("id").get<std::string>()))));
      continue;
    }
    if (animation_size(*a) > kMaxAnimationValues) {
      not_animated.push_back(fmt::format("<li><code>{}</code>: too large to animate here ({} frames on <code>{}</code>); "
                                         "replay it with <code>{}</code></li>",
                                         escape(a->claim), a->execution.frames.size(), escape(a->instance),
                                         escape(a->replay_command)));
      continue;
    }
    animated.insert(a->claim);
    animations.emplace_back(std::move(*a), &cx);
  }

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << fmt::format("<title>mrdfs report: {}</title>\n", escape(shown_name(r.file))) << "<style>\n"
      << kReportCss << "</style>\n</head>\n<body>\n<header>\n<h1>mrdfs-verify report</h1>\n";
  write_summary(out, r);
  out << "<nav><a href=\"#counterexamples\">counterexamples</a>";
  for (const auto& [a, cx] : animations) out << fmt::format(" (<a href=\"#cx-{0}\">{0}</a>)", escape(a.claim));
  out << " \u00b7 <a href=\"#claims\">claims</a> \u00b7 <a href=\"#variants\">rule variants</a>";
  if (r.json.contains("tightness")) out << " \u00b7 <a href=\"#tightness\">tightness</a>";
  out << "</nav>\n</header>\n<main>\n";
  // The counterexamples first: they are what a reader comes for; the tables after.
  out << "<section id=\"counterexamples\">\n<h2>Counterexamples and witnesses, animated</h2>\n";
  if (animations.empty() && not_animated.empty())
    out << "<p>None: every claim holds on every execution checked, and no prediction has a witness.</p>\n";
  else
    out << "<p>Each refuted claim\u2019s smallest counterexample, and each confirmed prediction\u2019s smallest "
           "witness, replayed through the reference model from the trace <code>--counterexamples</code> writes. "
           "One frame per step of time (synchronous readings, with one more for each crash or erasure between two "
           "steps) or per event (<code>async</code>); a lasso repeats its loop for ever.</p>\n";
  for (const auto& [a, cx] : animations) write_player(out, a, *cx, r.file);
  if (!not_animated.empty()) {
    out << "<p>Not animated here:</p>\n<ul class=\"not-animated\">\n";
    for (const std::string& line : not_animated) out << line << "\n";
    out << "</ul>\n";
  }
  out << "</section>\n";
  write_claims(out, r, animated);
  write_matrix(out, input.variants ? *input.variants : r);
  write_tightness(out, r);
  out << "</main>\n"
      << fmt::format("<footer>Written by <code>{}</code> from <code>{}</code> (mrdfs-verify; docs/html-report.md)."
                     "</footer>\n",
                     escape(input.generator), escape(shown_name(r.file)));
  nlohmann::json data = {{"report", shown_name(r.file)}, {"animations", nlohmann::json::array()}};
  for (const auto& [a, cx] : animations) data["animations"].push_back(animation_json(a));
  out << "<script type=\"application/json\" id=\"mrdfs-data\">" << script_json(data) << "</script>\n"
      << "<script>\n" << kReportJs << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace mrdfs::html
