// Reading the reports of verify and prove (see reports.hpp).
#include "mrdfs/findings/reports.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "mrdfs/report/report.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/rules.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::findings {

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) throw InputError(fmt::format("{}: missing \"{}\"", file, key));
  return j.at(key);
}

void check_verify_report(const Report& report) {
  if (field(report.json, "version", report.file) != checker::kReportVersion)
    throw InputError(fmt::format("{}: expected a report of mrdfs verify --json (version {})", report.file,
                                 checker::kReportVersion));
}

std::string ranges(const std::set<std::size_t>& values) {
  std::string out;
  for (auto it = values.begin(); it != values.end();) {
    std::size_t first = *it, last = *it;
    for (++it; it != values.end() && *it == last + 1; ++it) last = *it;
    out += (out.empty() ? "" : ", ") + (first == last ? std::to_string(first) : fmt::format("{}..{}", first, last));
  }
  return out;
}

std::string specs_text(const Report& report) {
  std::string specs;
  for (const nlohmann::json& s : field(report.json, "specs", report.file))
    specs += (specs.empty() ? "`" : " `") + s.get<std::string>() + "`";
  return specs;
}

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

std::string moves_text(const nlohmann::json& moves) {
  std::string out;
  for (std::size_t t = 0; t < moves.size(); ++t) {
    std::string m;
    for (const nlohmann::json& p : moves[t]) m += (m.empty() ? "" : ",") + (p.is_null() ? "-" : p.dump());
    out += fmt::format("{}{}:({})", t == 0 ? "" : " ", t, m);
  }
  return out;
}

std::string breaks_at(const nlohmann::json& cx) {
  const std::optional<Rules> rules = parse_variant(cx.at("variant").get<std::string>());
  const bool async = rules && rules->async;
  if (cx.contains("loop_start"))
    return fmt::format("a lasso looping from {} {}", async ? "event" : "step", cx["loop_start"].dump());
  if (async && cx.contains("events")) return fmt::format("{} events", cx["events"].size());
  if (rules && !rules->timed()) return fmt::format("{} steps", cx.at("joint_moves").size());
  return fmt::format("t = {}", cx.at("time").dump());
}

bool existential(const nlohmann::json& claim) { return claim.value("quantifier", "universal") == "existential"; }

std::string replay_command(const nlohmann::json& cx, const std::string& claim) {
  return fmt::format("mrdfs verify {} --robots {} --variant {} --claims {} --counterexamples DIR",
                     cx.at("instance").get<std::string>(), cx.at("robots").dump(), cx.at("variant").get<std::string>(),
                     claim);
}

VariantCell VariantMatrix::cell(const std::string& claim, const std::string& variant) const {
  auto by_claim = cells.find(claim);
  if (by_claim == cells.end()) return {};
  auto it = by_claim->second.find(variant);
  return it == by_claim->second.end() ? VariantCell{} : it->second;
}

std::string cell_text(const VariantCell& cell, std::string_view fails) {
  if (cell.fails > 0) return fmt::format(fmt::runtime(fails), cell.fails);
  if (cell.undecided > 0)
    return fmt::format("undecided ({} search{} cut short)", cell.undecided, cell.undecided == 1 ? "" : "es");
  return "holds";
}

VariantMatrix variant_matrix(const Report& report) {
  VariantMatrix m;
  // The order of --variant where the report lists it (rows come in the order the jobs finished them).
  if (report.json.contains("variants") && report.json["variants"].is_array())
    for (const nlohmann::json& v : report.json["variants"]) m.variants.push_back(v.get<std::string>());
  for (const nlohmann::json& row : field(report.json, "rows", report.file)) {
    const std::string v = row.at("variant").get<std::string>();
    if (std::find(m.variants.begin(), m.variants.end(), v) == m.variants.end()) m.variants.push_back(v);
    if (row.contains("incomplete")) m.incomplete[v] += row["incomplete"].get<std::size_t>();
    if (row.contains("decided"))
      for (const auto& [claim, n] : row["decided"].items()) m.cells[claim][v].decided += n.get<std::size_t>();
    for (const auto& [claim, n] : row.at("violations").items()) m.cells[claim][v].fails += n.get<std::size_t>();
    if (row.contains("undecided"))
      for (const auto& [claim, n] : row["undecided"].items()) m.cells[claim][v].undecided += n.get<std::size_t>();
  }
  for (const nlohmann::json& c : field(report.json, "claims", report.file)) m.claims.push_back(c.at("id").get<std::string>());
  for (const std::string& claim : m.claims)
    for (const std::string& v : m.variants)
      if (m.cells[claim][v].decided == 0 && m.cells[claim][v].undecided == 0) m.cells[claim][v].not_applicable = not_applicable_reason(claim, v);
  return m;
}

std::string not_applicable_reason(const std::string& claim, const std::string& variant) {
  const std::string nowhere = "no instance of the sweep is in the claim's scope";
  const properties::Claim* c = properties::find_claim(claim);
  const std::optional<Rules> rules = parse_variant(variant);
  if (c == nullptr || !rules) return nowhere;
  const Model probe(Graph::from_edges(2, {{0, 1}}), std::max<std::size_t>(2, rules->crash + 1), *rules);
  const checker::Property& property = c->property();
  return property.applies(probe) ? nowhere : property.not_applicable_reason(probe);
}

bool shown_tightness_row(const nlohmann::json& row) {
  return row.at("variant") == "canonical" && row.at("family") != "graphs";
}

std::map<std::size_t, Remark3Worst> remark3_worst(const Report& report) {
  std::map<std::size_t, Remark3Worst> worst;
  if (!report.json.contains("tightness")) return worst;
  for (const nlohmann::json& row : field(report.json["tightness"], "rows", report.file)) {
    if (!shown_tightness_row(row) || !row.at("worst").contains("opt")) continue;
    const nlohmann::json& w = row.at("worst").at("opt");
    const std::size_t k = row.at("robots").get<std::size_t>();
    const double v = w.at("value").get<double>();
    if (!worst.count(k) || worst[k].value < v)
      worst[k] = {v, w.at("ratio").get<std::string>(), w.at("instance").get<std::string>()};
  }
  return worst;
}

}  // namespace mrdfs::findings
