// The claims table and the JSON report of a sweep (see report.hpp).
#include "mrdfs/report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <ostream>
#include <utility>

namespace mrdfs::checker {

std::string counterexample_summary(const FoundCounterexample& found) {
  const Counterexample& cx = found.counterexample;
  // Under async a counterexample is counted in events, not steps; a lasso
  // says where its loop starts.
  std::string length = found.rules.async ? fmt::format("events={}", cx.events.size()) : fmt::format("t={}", cx.time);
  if (cx.loop_start) length += fmt::format(", loop from {}", *cx.loop_start);
  return fmt::format("{}, k={}, {}, {}", found.instance, found.robots, found.rules.variant_name(), length);
}

namespace {

// Prints rows of cells as an aligned table with a rule under the header;
// columns in `numbers` are right-aligned.
void print_cells(std::ostream& out, const std::vector<std::vector<std::string>>& cells,
                 const std::vector<std::size_t>& numbers) {
  std::vector<std::size_t> width(cells[0].size(), 0);
  for (const auto& row : cells)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  for (std::size_t r = 0; r < cells.size(); ++r) {
    std::string line;
    for (std::size_t i = 0; i < cells[r].size(); ++i) {
      const bool last = i + 1 == cells[r].size();
      const bool number = std::find(numbers.begin(), numbers.end(), i) != numbers.end();
      const std::string& cell = cells[r][i];
      std::string padding(width[i] - cell.size(), ' ');
      line += (number && r > 0 ? padding + cell : cell + (last ? "" : padding));
      if (!last) line += " | ";
    }
    out << line << '\n';
    if (r == 0) {
      std::string rule;
      for (std::size_t i = 0; i < width.size(); ++i) rule += std::string(width[i], '-') + (i + 1 < width.size() ? "-+-" : "");
      out << rule << '\n';
    }
  }
}

}  // namespace

std::string rational_text(Rational x) {
  std::uint64_t a = x.p, b = x.q;
  while (b != 0) a = std::exchange(b, a % b);
  if (a == 0) return "0";
  return x.q / a == 1 ? std::to_string(x.p / a) : fmt::format("{}/{}", x.p / a, x.q / a);
}

void print_claims_table(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels) {
  std::vector<std::vector<std::string>> cells;
  cells.push_back({"claim", "scope", "instances", "executions", "verdict", "smallest counterexample"});
  for (std::size_t c = 0; c < report.claims.size(); ++c) {
    const ClaimTotals& t = report.claims[c];
    cells.push_back({t.id, std::string(labels.at(c).scope), std::to_string(t.instances), to_string(t.executions),
                     claim_verdict_text(report, t),
                     t.smallest ? counterexample_summary(*t.smallest) : std::string("-")});
  }
  print_cells(out, cells, {2, 3});
  out << fmt::format("{} instances, {} searches, {} executions, {} states, {:.2f} s, reductions: {}, jobs: {}{}{}\n",
                     report.instances, report.searches, to_string(report.executions), report.states, report.seconds,
                     report.reductions.names(), report.jobs,
                     report.ranks > 1 ? fmt::format(", ranks: {}", report.ranks) : std::string(),
                     report.complete ? "" : ", INCOMPLETE (stopped by " + report.stopped_by + ")");
  for (const ClaimTotals& t : report.claims)
    if (t.smallest)
      out << fmt::format("{} {} {}: {}\n", t.id,
                         t.quantifier == Quantifier::existential ? "is confirmed by a run of" : "fails on",
                         counterexample_summary(*t.smallest), t.smallest->counterexample.explanation);
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// Returns why a claim's verdict is unknown, for JUnit's skipped message.
std::string unknown_reason(const SweepReport& report, const ClaimTotals& t) {
  const std::string stopped = report.stopped_by.empty() ? std::string() : " (stopped by " + report.stopped_by + ")";
  if (t.verdict() != Verdict::unknown)
    return fmt::format("incomplete{}: {}, the rest not searched", stopped, reached_verdict_text(report, t));
  return fmt::format("incomplete{}: undecided on {} of {} searches", stopped, t.unknown, t.instances);
}

}  // namespace

void write_junit(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels) {
  std::size_t failures = 0, skipped = 0;
  for (const ClaimTotals& t : report.claims) {
    const Verdict verdict = claim_verdict(report, t);
    if (verdict == Verdict::fails) ++failures;
    if (verdict == Verdict::not_applicable || verdict == Verdict::unknown) ++skipped;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << fmt::format("<testsuites><testsuite name=\"mrdfs verify\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" "
                     "time=\"{:.3f}\">\n",
                     report.claims.size(), failures, skipped, report.seconds);
  for (std::size_t c = 0; c < report.claims.size(); ++c) {
    const ClaimTotals& t = report.claims[c];
    out << fmt::format("  <testcase classname=\"claims.{}\" name=\"{}\">", xml_escape(labels.at(c).scope),
                       xml_escape(t.id));
    switch (claim_verdict(report, t)) {
      case Verdict::fails:
        // An existential claim fails with no witness, and so no counterexample.
        if (t.smallest)
          out << fmt::format("<failure message=\"{}\">{}</failure>", xml_escape(counterexample_summary(*t.smallest)),
                             xml_escape(t.smallest->counterexample.explanation));
        else
          out << "<failure message=\"no run confirms the claim\"/>";
        break;
      case Verdict::not_applicable: out << "<skipped message=\"not applicable to any instance\"/>"; break;
      case Verdict::unknown:
        out << fmt::format("<skipped message=\"{}\"/>", xml_escape(unknown_reason(report, t)));
        break;
      case Verdict::holds: break;
    }
    out << "</testcase>\n";
  }
  out << "</testsuite></testsuites>\n";
}

void print_remark3_summary(std::ostream& out, const SweepReport& report) {
  std::map<std::size_t, TightnessEntry> worst;  // k -> worst t_c/OPT
  for (const auto& [key, row] : report.rows)
    if (!row.tightness.empty() && row.tightness[0]) {
      auto it = worst.find(key.robots);
      if (it == worst.end() || it->second.ratio < row.tightness[0]->ratio) worst[key.robots] = *row.tightness[0];
    }
  for (const auto& [k, e] : worst)
    out << fmt::format("remark3: k = {}: worst t_c/OPT_k = {} = {:.3f} on {} (2 - 1/k = {:.3f})\n", k,
                       rational_text(e.ratio), e.ratio.value(), e.instance, 2.0 - 1.0 / static_cast<double>(k));
}

void print_tightness_table(std::ostream& out, const SweepReport& report) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header{"family", "size", "k", "variant"};
  for (const std::string& m : report.tightness_measures) header.push_back("t_c/" + m);
  cells.push_back(header);
  for (const auto& [key, row] : report.rows) {
    bool any = false;
    for (const auto& entry : row.tightness) any |= entry.has_value();
    if (!any) continue;
    std::vector<std::string> line{key.family, std::to_string(key.size), std::to_string(key.robots), key.variant};
    for (std::size_t m = 0; m < report.tightness_measures.size(); ++m) {
      const bool has = m < row.tightness.size() && row.tightness[m];
      line.push_back(has ? fmt::format("{:.3f} ({} / {}) {}", row.tightness[m]->ratio.value(), row.tightness[m]->time,
                                       rational_text(row.tightness[m]->reference), row.tightness[m]->instance)
                         : "-");
    }
    cells.push_back(line);
  }
  out << "Tightness: per row, the largest t_c / reference over every execution of every instance "
         "(ratio (t_c / reference) instance)\n";
  print_cells(out, cells, {1, 2});
}

namespace {

// Returns a row's key as the JSON object {family, size, robots, variant}.
nlohmann::json row_key_json(const RowKey& key) {
  return {{"family", key.family}, {"size", key.size}, {"robots", key.robots}, {"variant", key.variant}};
}

// Returns a row of the report: its key and its totals.
nlohmann::json row_json(const RowKey& key, const Row& row) {
  nlohmann::json r = row_key_json(key);
  r["instances"] = row.instances;
  r["incomplete"] = row.incomplete;
  r["executions"] = to_string(row.executions);
  r["states"] = row.states;
  r["sum_min_time"] = row.sum_min_time;
  r["sum_max_time"] = row.sum_max_time;
  nlohmann::json violations = nlohmann::json::object();
  for (const auto& [claim, count] : row.violations) violations[claim] = count;
  r["violations"] = violations;
  nlohmann::json decided = nlohmann::json::object();
  for (const auto& [claim, count] : row.decided) decided[claim] = count;
  r["decided"] = decided;
  // Only where a limit left some claim undecided (reports of complete sweeps are unchanged).
  if (!row.undecided.empty()) {
    nlohmann::json undecided = nlohmann::json::object();
    for (const auto& [claim, count] : row.undecided) undecided[claim] = count;
    r["undecided"] = undecided;
  }
  return r;
}

}  // namespace

nlohmann::json checkpoint_json(const SweepCheckpoint& checkpoint, const std::vector<ClaimLabel>& labels,
                               const std::vector<std::string>& specs) {
  nlohmann::json j = report_json(checkpoint.finished, labels, specs);
  nlohmann::json done = nlohmann::json::array();
  for (const auto& [begin, end] : checkpoint.done.ranges()) done.push_back({begin, end});
  j["checkpoint"] = {{"done", done}};
  return j;
}

nlohmann::json graph_json(const Graph& graph) {
  nlohmann::json edges = nlohmann::json::array();
  for (const Edge& e : graph.edges()) edges.push_back({e.u, e.v});
  return {{"vertices", graph.vertex_count()}, {"edges", edges}, {"root", graph.root()}};
}

std::vector<std::string> compare_rows(const std::map<RowKey, Row>& baseline, const std::map<RowKey, Row>& current) {
  auto name = [](const RowKey& key) {
    return fmt::format("{} size {} k={} {}", key.family, key.size, key.robots, key.variant);
  };
  std::vector<std::string> out;
  for (const auto& [key, row] : baseline)
    if (!current.contains(key)) out.push_back(name(key) + ": in the baseline only");
  for (const auto& [key, row] : current) {
    auto it = baseline.find(key);
    if (it == baseline.end()) {
      out.push_back(name(key) + ": not in the baseline");
      continue;
    }
    const nlohmann::json before = row_json(key, it->second), after = row_json(key, row);
    for (const char* field : {"instances", "executions", "sum_min_time", "sum_max_time", "violations"})
      if (after.at(field) != before.at(field))
        out.push_back(fmt::format("{}: {} {} -> {}", name(key), field, before.at(field).dump(), after.at(field).dump()));
  }
  return out;
}

nlohmann::json tightness_json(const SweepReport& report) {
  nlohmann::json t;
  t["measures"] = report.tightness_measures;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [key, row] : report.rows) {
    nlohmann::json r = row_key_json(key);
    nlohmann::json worst = nlohmann::json::object();
    bool any = false;
    for (std::size_t m = 0; m < report.tightness_measures.size(); ++m) {
      if (m >= row.tightness.size() || !row.tightness[m]) continue;
      const TightnessEntry& e = *row.tightness[m];
      any = true;
      worst[report.tightness_measures[m]] = {{"ratio", rational_text(e.ratio)},
                                             {"value", e.ratio.value()},
                                             {"time", e.time},
                                             {"reference", rational_text(e.reference)},
                                             {"instance", e.instance},
                                             {"position", e.position},
                                             {"joint_moves", joint_moves_json(e.joint_moves)}};
    }
    if (!any) continue;
    r["worst"] = worst;
    rows.push_back(r);
  }
  t["rows"] = rows;
  return t;
}

nlohmann::json joint_moves_json(const Counterexample& counterexample) { return joint_moves_json(counterexample.joint_moves); }

nlohmann::json joint_moves_json(const std::vector<std::vector<Port>>& joint_moves) {
  nlohmann::json moves = nlohmann::json::array();
  for (const std::vector<Port>& move : joint_moves) {
    nlohmann::json m = nlohmann::json::array();
    for (Port p : move) {
      if (p == kNoPort)
        m.push_back(nullptr);
      else if (p == kCrashed)
        m.push_back("crash");
      else if (p == kTravelling)
        m.push_back("travel");
      else
        m.push_back(static_cast<int>(p));
    }
    moves.push_back(m);
  }
  return moves;
}

nlohmann::json report_json(const SweepReport& report, const std::vector<ClaimLabel>& labels,
                           const std::vector<std::string>& specs) {
  nlohmann::json j;
  j["version"] = kReportVersion;
  j["mode"] = report.mode;
  j["specs"] = specs;
  j["reductions"] = report.reductions.names();
  j["jobs"] = report.jobs;
  j["ranks"] = report.ranks;
  j["robots"] = report.robots;
  j["variants"] = report.variants;
  j["max_states"] = report.max_states;
  j["shard"] = fmt::format("{}/{}", report.shard_index, report.shard_count);
  j["complete"] = report.complete;
  if (!report.complete) j["stopped_by"] = report.stopped_by;
  // Written only for a sweep cut short, so that complete reports keep their bytes.
  if (!report.all_instances_reached) {
    j["all_instances_reached"] = false;
    if (report.sweep_instances) j["sweep_instances"] = *report.sweep_instances;
  }
  j["instances"] = report.instances;
  j["searches"] = report.searches;
  j["executions"] = to_string(report.executions);
  j["states"] = report.states;
  j["seconds"] = report.seconds;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [key, row] : report.rows) rows.push_back(row_json(key, row));
  j["rows"] = rows;
  nlohmann::json claims = nlohmann::json::array();
  for (std::size_t c = 0; c < report.claims.size(); ++c) {
    const ClaimTotals& t = report.claims[c];
    nlohmann::json cj;
    cj["id"] = t.id;
    cj["scope"] = std::string(labels.at(c).scope);
    cj["statement"] = std::string(labels.at(c).statement);
    cj["verdict"] = std::string(verdict_name(claim_verdict(report, t)));
    // What the searches made found, where the instances not reached leave
    // the claim unknown.
    if (claim_verdict(report, t) != t.verdict()) cj["verdict_on_reached"] = std::string(verdict_name(t.verdict()));
    // An existential claim (some run ...) holds where a witness was found;
    // its smallest counterexample is then the smallest witness.
    if (t.quantifier == Quantifier::existential) cj["quantifier"] = "existential";
    if (!t.not_applicable_reason.empty()) cj["not_applicable_reason"] = t.not_applicable_reason;
    cj["instances"] = t.instances;
    cj["holds"] = t.holds;
    cj["fails"] = t.fails;
    cj["unknown"] = t.unknown;
    cj["executions"] = to_string(t.executions);
    if (t.smallest) {
      const FoundCounterexample& f = *t.smallest;
      nlohmann::json cx;
      cx["instance"] = f.instance;
      cx["family"] = f.family;
      cx["size"] = f.size;
      cx["robots"] = f.robots;
      cx["variant"] = f.rules.variant_name();
      cx["time"] = f.counterexample.time;
      cx["explanation"] = f.counterexample.explanation;
      cx["joint_moves"] = joint_moves_json(f.counterexample);
      // The faults and events of the readings beyond the synchronous model,
      // only where they occur (docs/report-format.md).
      if (!f.counterexample.erasures.empty()) {
        nlohmann::json erasures = nlohmann::json::array();
        for (std::uint32_t slot : f.counterexample.erasures)
          erasures.push_back(slot == kNoSlot ? nlohmann::json(nullptr) : nlohmann::json(slot));
        cx["erasures"] = erasures;
      }
      if (!f.counterexample.events.empty()) {
        nlohmann::json events = nlohmann::json::array();
        for (const Event& e : f.counterexample.events) {
          nlohmann::json ej{{"kind", event_kind_name(e.kind)}, {"robot", static_cast<int>(e.robot)}};
          if (e.kind == EventKind::choose || e.kind == EventKind::erase)
            ej["port"] = e.port == kNoPort ? nlohmann::json(nullptr) : nlohmann::json(static_cast<int>(e.port));
          if (e.kind == EventKind::erase) ej["vertex"] = e.vertex;
          events.push_back(ej);
        }
        cx["events"] = events;
      }
      if (f.counterexample.loop_start) cx["loop_start"] = *f.counterexample.loop_start;
      cx["position"] = f.position;
      cx["graph"] = graph_json(f.graph);
      cj["smallest_counterexample"] = cx;
    } else {
      cj["smallest_counterexample"] = nullptr;
    }
    claims.push_back(cj);
  }
  j["claims"] = claims;
  if (!report.tightness_measures.empty()) j["tightness"] = tightness_json(report);
  return j;
}

}  // namespace mrdfs::checker
