// The findings page's sections on issue 25 (see beyond.hpp): time under
// durations:D and Section V's linear bound.
#include "beyond.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::findings {

namespace {

// Returns the value of a fraction "p/q" or "p" of a linear-bound report.
double fraction_value(const nlohmann::json& j, const std::string& file) {
  const std::string text = j.get<std::string>();
  try {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) return std::stod(text);
    return std::stod(text.substr(0, slash)) / std::stod(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw InputError(fmt::format("{}: expected a fraction, got {}", file, j.dump()));
  }
}

// "2", "4/3": a fraction of the prover ("p/q" or "p"), in lowest terms.
std::string fraction_text(const nlohmann::json& j) {
  const std::string text = j.get<std::string>();
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return text;
  try {
    const long p = std::stol(text.substr(0, slash)), q = std::stol(text.substr(slash + 1));
    const long g = std::gcd(p, q);
    return q / g == 1 ? fmt::format("{}", p / g) : fmt::format("{}/{}", p / g, q / g);
  } catch (const std::exception&) {
    throw InputError(fmt::format("a linear-bound report: expected a fraction, got {}", j.dump()));
  }
}

std::string bound_text(const nlohmann::json& fit) {
  return fmt::format("t_c ≤ ({}) e/k + ({}) r + ({})", fraction_text(fit.at("a")), fraction_text(fit.at("b")),
                     fraction_text(fit.at("c")));
}

}  // namespace

void write_durations(std::ostream& out, const Report& r, const std::string& html) {
  const VariantMatrix matrix = variant_matrix(r);
  std::set<std::size_t> robots;
  for (const nlohmann::json& row : field(r.json, "rows", r.file)) robots.insert(row.at("robots").get<std::size_t>());
  out << "## Time under durations:D\n\n"
      << fmt::format(
             "The sweep {}, k = {}, under {} (SEMANTICS.md, \"durations:D\": the synchronous clock, but every "
             "traversal takes 1 to D time units, chosen per traversal, every choice searched). Each time claim is "
             "read literally (its own id, the paper's bound) and scaled (`-scaled`, the bound times D); per claim, "
             "\"holds\" or the number of searches on which it fails ({}).\n\n| claim |",
             specs_text(r), ranges(robots), fmt::join(matrix.variants, ", "),
             field(r.json, "complete", r.file).get<bool>() ? "complete" : "**incomplete**: a limit was hit");
  for (const std::string& v : matrix.variants) out << " " << v << " |";
  out << " smallest counterexample |\n|---|";
  for (std::size_t i = 0; i < matrix.variants.size(); ++i) out << "---|";
  out << "---|\n";
  for (const nlohmann::json& c : field(r.json, "claims", r.file)) {
    const std::string id = c.at("id").get<std::string>();
    bool decided = false;
    for (const std::string& v : matrix.variants) decided = decided || matrix.cell(id, v).decided > 0;
    if (!decided) continue;
    out << "| `" << id << "` |";
    for (const std::string& v : matrix.variants) {
      const VariantCell cell = matrix.cell(id, v);
      out << " "
          << (cell.decided == 0  ? std::string("n/a")
              : cell.fails == 0 ? std::string("holds")
                                : fmt::format("**fails** ({})", cell.fails))
          << " |";
    }
    const nlohmann::json& cx = c.at("smallest_counterexample");
    out << (cx.is_null() ? std::string(" — |\n")
                         : fmt::format(" `{}`, k = {}, {}, t = {}: {} |\n", cx.at("instance").get<std::string>(),
                                       cx.at("robots").dump(), cx.at("variant").get<std::string>(), cx.at("time").dump(),
                                       cx.at("explanation").get<std::string>()));
  }
  out << "\nClaims decided on no search of this sweep (those about crashes and erasures) are left out.";
  if (!html.empty())
    out << fmt::format(" Every smallest counterexample of this sweep, animated step by step (robots on their way "
                       "included): [{0}]({0}).",
                       html);
  out << "\n\n";
  if (!r.json.contains("tightness")) return;
  const nlohmann::json& t = r.json["tightness"];
  // (family, size, k) -> variant -> the worst t_c / sync.
  std::map<std::tuple<std::string, std::size_t, std::size_t>, std::map<std::string, const nlohmann::json*>> worst;
  for (const nlohmann::json& row : field(t, "rows", r.file)) {
    const nlohmann::json& w = row.at("worst");
    if (!w.contains("sync")) continue;
    worst[{row.at("family").get<std::string>(), row.at("size").get<std::size_t>(), row.at("robots").get<std::size_t>()}]
         [row.at("variant").get<std::string>()] = &w["sync"];
  }
  if (worst.empty()) return;
  out << "Per (family, size, k): the worst ratio of the exploration time under durations:D to the synchronous "
         "exploration time of the same instance (its largest t_c over every execution, unit traversals), over "
         "every execution of every instance, with the instance that attains it (first in the feed) "
         "(`mrdfs verify --tightness`, measure `sync`). A ratio above D would mean asynchrony costs more than the "
         "slowdown.\n\n| family | size | k |";
  for (const std::string& v : matrix.variants) out << " " << v << ": t_c / sync t_c |";
  out << "\n|---|---|---|";
  for (std::size_t i = 0; i < matrix.variants.size(); ++i) out << "---|";
  out << "\n";
  std::map<std::string, std::pair<double, std::string>> overall;
  for (const auto& [key, by] : worst) {
    const auto& [family, size, k] = key;
    out << fmt::format("| {} | {} | {} |", family, size, k);
    for (const std::string& v : matrix.variants) {
      if (!by.count(v)) {
        out << " — |";
        continue;
      }
      const nlohmann::json& w = *by.at(v);
      const double value = w.at("value").get<double>();
      out << fmt::format(" {:.3f} ({} / {}) `{}` |", value, w.at("time").dump(), w.at("reference").get<std::string>(),
                         w.at("instance").get<std::string>());
      auto& [best, where] = overall[v];
      if (value > best) best = value, where = fmt::format("`{}`, k = {}", w.at("instance").get<std::string>(), k);
    }
    out << "\n";
  }
  out << "\n";
  for (const auto& [v, w] : overall) out << fmt::format("- {}: the worst ratio is {:.3f}, on {}.\n", v, w.first, w.second);
  out << "\n";
}

void write_linear_bounds(std::ostream& out, const std::vector<Report>& reports) {
  if (reports.empty()) return;
  out << "## Section V's linear bound\n\n"
         "Section V suggests \"a linear function of k, r and e that actually defines the exploration time or that at "
         "least upperbounds it more tightly\". Per k, `mrdfs prove linear-bound` fits t_c ≤ a e/k + b r + c with "
         "Z3's optimizer (νZ, linear real arithmetic) to the worst t_c (every execution, every tie-break) of every "
         "rooted tree up to N edges, two ways: the least total slack over those trees, and the lexicographically "
         "least (a, then b, then c). \"Optimal\" is Z3's `unsat` of \"a better bound exists\" on those trees; the "
         "bound itself is not proved for all trees: it holds up to the sizes checked, and the check on N + 1 and "
         "more edges is exhaustive there only.\n\n"
         "| k | fitted on | fit | bound | total slack | Z3 | tight on (the first that are not paths) | every tree of N + 1.. edges |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const Report& r : reports) {
    const std::string k = field(r.json, "robots", r.file).dump();
    const std::size_t max_edges = field(r.json, "max_edges", r.file).get<std::size_t>();
    const std::string trees = field(r.json, "trees", r.file).dump();
    for (const char* key : {"least_slack", "lexicographic"}) {
      const nlohmann::json& fit = field(r.json, key, r.file);
      const std::string objective = fit.at("objective").get<std::string>();
      if (!fit.contains("a")) {
        out << fmt::format("| {} | {} trees, 1..{} edges | {} | none: {} | — | {} | — | — |\n", k, trees, max_edges,
                           objective, fit.at("certificate").get<std::string>(), fit.at("result").get<std::string>());
        continue;
      }
      const nlohmann::json& tight = fit.at("tight");
      // The first tight trees that are not paths (on a path, e = r, every bound of the form is tight).
      std::vector<std::string> shown;
      for (std::size_t i = 0; i < tight.size() && shown.size() < 3; ++i)
        if (tight[i].at("radius") != tight[i].at("edges"))
          shown.push_back(fmt::format("`{}` (e = {}, r = {}, t_c = {})", tight[i].at("instance").get<std::string>(),
                                    tight[i].at("edges").dump(), tight[i].at("radius").dump(), tight[i].at("time").dump()));
      std::string checked = "not checked";
      for (const nlohmann::json& c : field(r.json, "checks", r.file)) {
        if (c.at("objective") != fit.at("objective")) continue;
        const nlohmann::json& edges = c.at("edges");
        checked = c.at("holds").get<bool>()
                      ? fmt::format("holds on all {} trees of {}..{} edges", c.at("trees").dump(), edges[0].dump(),
                                    edges[1].dump())
                      : fmt::format("**fails** on `{}` (e = {}, r = {}): t_c = {} > {} ({}..{} edges checked)",
                                    c.at("counterexample").at("instance").get<std::string>(),
                                    c.at("counterexample").at("edges").dump(), c.at("counterexample").at("radius").dump(),
                                    c.at("counterexample").at("time").dump(),
                                    c.at("counterexample").at("bound").get<std::string>(), edges[0].dump(), edges[1].dump());
      }
      out << fmt::format("| {} | {} trees, 1..{} edges | {} | {} | {} | {} | {} trees: {}{} | {} |\n", k, trees,
                         max_edges, objective, bound_text(fit), fit.at("total_slack").get<std::string>(),
                         fit.at("result").get<std::string>() == "proved" ? "optimal" : fit.at("result").get<std::string>(),
                         fit.value("tight_count", tight.size()), fmt::join(shown, ", "),
                         fit.value("tight_count", tight.size()) > shown.size() ? ", ..." : "", checked);
    }
  }
  out << "\nAgainst the paper: per k, over every (e, r) of the fitted trees, how far Theorem 2's bound "
         "min(2e, 2e/k + (2/k) C(k+r, k−1)) is above the worst t_c, and how far the worst t_c is above the lower "
         "bound max(2e/k, 2r).\n\n"
         "| k | Theorem 2 / worst t_c, at most | Theorem 2 − worst t_c, at most | worst t_c / lower bound, at most | "
         "least-slack bound − worst t_c, at most |\n|---|---|---|---|---|\n";
  for (const Report& r : reports) {
    double ratio = 0, gap = 0, above = 0, slack = 0;
    std::string ratio_at, gap_at, above_at, slack_at;
    for (const nlohmann::json& c : field(r.json, "comparison", r.file)) {
      const double worst = c.at("worst").get<double>();
      const std::string at = fmt::format("e = {}, r = {}", c.at("edges").dump(), c.at("radius").dump());
      if (!c.at("theorem2").get<std::string>().empty()) {
        const double t2 = fraction_value(c.at("theorem2"), r.file);
        if (t2 / worst > ratio) ratio = t2 / worst, ratio_at = at;
        if (t2 - worst > gap) gap = t2 - worst, gap_at = at;
      }
      const double lower = fraction_value(c.at("lower_bound"), r.file);
      if (worst / lower > above) above = worst / lower, above_at = at;
      if (c.at("least_slack").get<std::string>() != "-") {
        const double s = fraction_value(c.at("least_slack"), r.file) - worst;
        if (s > slack) slack = s, slack_at = at;
      }
    }
    out << fmt::format("| {} | {:.3f} ({}) | {:.3f} ({}) | {:.3f} ({}) | {:.3f} ({}) |\n",
                       field(r.json, "robots", r.file).dump(), ratio, ratio_at, gap, gap_at, above, above_at, slack,
                       slack_at);
  }
  out << "\n";
  for (const Report& r : reports) {
    out << fmt::format("<details><summary>k = {}: per (e, r), the worst t_c against the bounds</summary>\n\n"
                       "| e | r | trees | worst t_c | max(2e/k, 2r) | Theorem 2 | least-slack fit | lexicographic fit |\n"
                       "|---|---|---|---|---|---|---|---|\n",
                       field(r.json, "robots", r.file).dump());
    for (const nlohmann::json& c : field(r.json, "comparison", r.file))
      out << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", c.at("edges").dump(), c.at("radius").dump(),
                         c.at("trees").dump(), c.at("worst").dump(), fraction_text(c.at("lower_bound")),
                         c.at("theorem2").get<std::string>().empty() ? std::string("—") : fraction_text(c.at("theorem2")),
                         fraction_text(c.at("least_slack")), fraction_text(c.at("lexicographic")));
    out << "\n</details>\n\n";
  }
}

}  // namespace mrdfs::findings
