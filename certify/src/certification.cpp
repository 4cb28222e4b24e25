// The certification that `mrdfs certify` runs (see certification.hpp).
#include "mrdfs/certify/certification.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs {

namespace {

using checker::xml_escape;

// SIGHUP (the terminal went away) stops certification as SIGINT and SIGTERM
// do; the first resets the handler, so a second ends the process at once.
std::atomic<bool> hangup_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_hangup(int) {
  hangup_requested.store(true);
  const char* text = "\nmrdfs: SIGHUP: stopping; the partial certificate follows (again to quit at once)\n";
  [[maybe_unused]] ssize_t written = write(STDERR_FILENO, text, std::strlen(text));
}

nlohmann::json coverage_json(const LiveCertificate& c) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < kCoveredRules; ++i) {
    const auto rule = static_cast<CoveredRule>(i);
    out[std::string(covered_rule_name(rule))] = {{"decisions", c.coverage[rule]},
                                                 {"rule", covered_rule_words(rule, c.rules.algorithm)}};
  }
  return out;
}

// Returns why the header's rules are not the rules asked for, or "".
std::string rules_disagreement(const Trace& trace, const AskedRules& asked) {
  if (!asked.rules || !trace.header.rules_declared) return "";
  const Rules& declared = trace.header.rules;
  std::string why;
  if (asked.variant && declared.variant_name() != asked.rules->variant_name())
    why = fmt::format("the header declares the rules {}, but certification was asked against {} (--variant)",
                      declared.variant_name(), asked.rules->variant_name());
  else if (asked.algorithm && declared.algorithm != asked.rules->algorithm)
    why = fmt::format("the header declares Algorithm {}, but certification was asked against Algorithm {} "
                      "(--algorithm)",
                      static_cast<int>(declared.algorithm), static_cast<int>(asked.rules->algorithm));
  return why;
}

}  // namespace

std::string suite_version() { return std::string("mrdfs-verify ") + MRDFS_VERSION; }

HangupSignal::HangupSignal() {
  hangup_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_hangup;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGHUP, &action, &previous_);
}

HangupSignal::~HangupSignal() { sigaction(SIGHUP, &previous_, nullptr); }

bool HangupSignal::raised() const { return hangup_requested.load(); }

nlohmann::json departure_json(const Departure& d) {
  return {{"time", d.time},       {"robot", d.robot}, {"vertex", d.vertex},  {"device", d.device},
          {"allowed", d.allowed}, {"rule", d.rule},   {"message", d.message}};
}

void print_departure(std::ostream& out, const Departure& d) {
  if (!d.device.empty()) out << "  " << d.device << "\n";
  if (!d.allowed.empty()) out << "  the model allowed: " << d.allowed << "\n";
  out << "  rule: " << d.rule << "\n";
}

nlohmann::json live_certificate_json(const LiveRequest& request, const LiveCertificate& c) {
  nlohmann::json claims = nlohmann::json::object();
  for (const LiveCertificate::Claim& claim : c.claims) {
    nlohmann::json j = {{"runs", claim.runs}, {"fails", claim.fails}};
    j["verdict"] = claim.runs == 0 ? "not applicable" : claim.fails ? "fails" : "holds";
    if (claim.fails) j["first_failure"] = claim.first_failure;
    claims[claim.id] = j;
  }
  const LiveVerdict verdict = c.verdict();
  const bool reduced = c.rules.async && c.options.orders == OrderSearch::all;
  nlohmann::json j = {{"format", "mrdfs-certificate"},
                      {"version", 2},
                      {"suite", suite_version()},
                      {"implementation", request.implementation},
                      {"mode", "live"},
                      {"command", request.command},
                      {"instances", request.instances},
                      {"robots", request.robots},
                      {"variant", c.rules.variant_name()},
                      {"algorithm", static_cast<int>(c.rules.algorithm)},
                      {"orders", orders_name(c.options.orders, c.options.pct_depth)},
                      {"reduction", reduced ? "optimal DPOR (source sets and wakeup trees)" : "none"},
                      {"seed", c.options.seed},
                      {"max_runs", c.options.max_runs},
                      {"instance_count", c.instances},
                      {"instances_dropped", {{"count", c.dropped}, {"first", c.first_dropped},
                                             {"reason", "not trees: Algorithm 2 is for trees only"}}},
                      {"robots_skipped", c.skipped_robots},
                      {"checks", c.checks},
                      {"checks_exhaustive", c.exhaustive_checks},
                      {"checks_conforming", c.conforming_checks},
                      {"checks_capped", c.capped_checks},
                      {"runs", c.runs},
                      {"blocked_runs", c.blocked_runs},
                      {"steps_checked", c.steps},
                      {"events_checked", c.events},
                      {"decisions_checked", c.decisions},
                      {"crashes", c.crashes},
                      {"checked", c.checked()},
                      {"exhaustive", c.exhaustive()},
                      {"all_announcement_orders", c.exhaustive() && !c.bad},
                      {"interrupted", c.interrupted},
                      {"coverage", coverage_json(c)},
                      {"never_reached", c.never_reached()},
                      {"claims", claims},
                      {"verdict", verdict_word(verdict)},
                      {"summary", request.started ? c.summary("--max-runs") : "FAILS before the first run"}};
  if (c.bad) {
    if (c.bad->departure) {
      nlohmann::json d = departure_json(*c.bad->departure);
      d["instance"] = c.bad->instance;
      d["robots"] = c.bad->robots;
      d["run"] = c.bad->run;
      j["departure"] = d;
    } else {
      j["failure"] = c.bad->failure;
    }
    if (const std::optional<Nondeterminism>& n = c.bad->nondeterminism)
      j["nondeterminism"] = {{"robot", n->robot},           {"vertex", n->vertex},
                             {"first_run", n->first_run},   {"first_time", n->first_time},
                             {"first_answer", port_words(n->first_answer)},
                             {"second_run", n->second_run}, {"second_time", n->second_time},
                             {"second_answer", port_words(n->second_answer)}};
  }
  return j;
}

TraceVerdict certify_trace_file(const std::string& path, std::span<const checker::Property* const> claims,
                                const AskedRules& asked, std::ostream& out, std::ostream& err) {
  TraceVerdict v;
  try {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
      throw InputError(path + ": is a directory, not a trace file");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot read this file");
    Trace trace = read_trace(in, path, asked.rules ? *asked.rules : Rules{});
    if (const std::string why = rules_disagreement(trace, asked); !why.empty()) {
      // The rules asked for are the rules checked: a trace of other rules does not certify.
      const std::string rule = "a trace is certified against the rules asked for (docs/certify.md, \"The rules "
                               "checked\")";
      out << fmt::format("{}:1: DEPARTS from the rules asked for: {}\n  rule: {}\n", path, why, rule);
      v.verdict = "departs";
      v.failure = why;
      v.json = {{"trace", path},
                {"variant", trace.header.rules.variant_name()},
                {"algorithm", static_cast<int>(trace.header.rules.algorithm)},
                {"verdict", v.verdict},
                {"departure", {{"line", 1}, {"rule", rule}, {"message", why}}}};
      return v;
    }
    Model model(std::move(trace.header.graph), trace.header.robots, trace.header.rules);  // the trace keeps its steps
    TraceCertificate c = certify_trace(model, trace, claims);
    v.steps = c.steps_checked + c.events_checked;
    // A lasso whose loop closes is a whole (infinite) run: it conforms.
    v.verdict = !c.conforms ? "departs" : c.complete || c.lasso ? "conforms" : "incomplete";
    v.json = {{"trace", path},
              {"robots", model.robots()},
              {"edges", model.graph().edge_count()},
              {"variant", model.rules().variant_name()},
              {"algorithm", static_cast<int>(model.rules().algorithm)},
              {"trace_version", trace.version},
              {"steps_checked", c.steps_checked},
              {"events_checked", c.events_checked},
              {"lasso", c.lasso},
              {"verdict", v.verdict}};
    if (c.departure) {
      const Departure& d = *c.departure;
      v.json["departure"] = departure_json(d);
      v.json["departure"]["line"] = c.departure_line;
      out << fmt::format("{}:{}: DEPARTS from the model at {} {}: {}\n", path, c.departure_line,
                               model.rules().async ? "event" : "t =", d.time, d.message);
      print_departure(out, d);
      v.failure = d.message;
      return v;
    }
    if (!c.complete && !c.lasso) {
      out << fmt::format("{}: incomplete: {} conform, but the trace ends before every robot has "
                               "terminated\n",
                               path, counted(c.steps_checked + c.events_checked, "line"));
      v.failure = "incomplete trace";
    } else {
      out << fmt::format("{}: conforms ({}{}, k = {}, {}){}\n", path,
                               model.rules().async ? counted(c.events_checked, "event") : counted(c.steps_checked, "step"),
                               !model.rules().async && c.events_checked ? ", " + counted(c.events_checked, "fault") : "",
                               model.robots(), model.rules().variant_name(),
                               c.lasso ? fmt::format("; a lasso: the loop from line {} returns to where it began, so the "
                                                     "run never terminates", trace.loop->line)
                                       : "");
    }
    // The paper's claims on this execution: findings about the paper, not
    // about the implementation, so they do not change the verdict.
    nlohmann::json results = nlohmann::json::object();
    for (const checker::ExecutionVerdict& r : c.claims) {
      results[r.id] = std::string(checker::verdict_name(r.verdict));
      if (r.verdict == checker::Verdict::fails)
        out << fmt::format("  claim {} fails on this execution: {}\n", r.id, r.explanation);
    }
    v.json["claims"] = results;
  } catch (const InputError& e) {
    // Bad input in one file: that file gets its verdict, the others theirs.
    err << "mrdfs: error: " << e.what() << "\n";
    out << fmt::format("{}: unreadable: {}\n", path, e.what());
    v.verdict = "unreadable";
    v.failure = e.what();
    v.json = {{"trace", path}, {"verdict", v.verdict}, {"error", e.what()}};
  }
  return v;
}

std::size_t TraceBatch::traces_with(const std::string& verdict) const {
  const auto at = count.find(verdict);
  return at == count.end() ? 0 : at->second;
}

std::string TraceBatch::verdict() const {
  // No trace is no check: never "conforms" for an empty batch.
  if (paths.empty()) return "nothing checked";
  return traces_with("departs")      ? "departs"
         : traces_with("unreadable") ? "unreadable"
         : traces_with("incomplete") ? "incomplete"
                                     : "conforms";
}

int TraceBatch::exit_code() const {
  return traces_with("departs") ? 1 : traces_with("unreadable") ? 2 : traces_with("incomplete") || paths.empty() ? 3 : 0;
}

std::string TraceBatch::summary() const {
  const std::size_t conforms = traces_with("conforms"), departs = traces_with("departs");
  return fmt::format("{}: {} conform{}, {} depart{}, {} incomplete, {} unreadable; {} checked",
                     counted(paths.size(), "trace"), conforms, conforms == 1 ? "s" : "", departs,
                     departs == 1 ? "s" : "", traces_with("incomplete"), traces_with("unreadable"),
                     counted(steps, "step"));
}

std::string TraceBatch::junit_xml(const std::string& suite) const {
  return junit_suite(suite, paths.size(), paths.size() - traces_with("conforms"), 0, junit_cases);
}

TraceBatch certify_trace_files(const std::vector<std::string>& paths,
                               std::span<const checker::Property* const> claims, const AskedRules& asked,
                               std::ostream& out, std::ostream& err) {
  TraceBatch batch;
  batch.paths = paths;
  for (const std::string& path : paths) {
    TraceVerdict v = certify_trace_file(path, claims, asked, out, err);
    ++batch.count[v.verdict];
    batch.steps += v.steps;
    batch.junit_cases += junit_case(path, v.failure);
    batch.traces.push_back(std::move(v.json));
  }
  return batch;
}

nlohmann::json trace_certificate_json(const TraceBatch& batch, const std::string& implementation,
                                      const AskedRules& asked) {
  return {{"format", "mrdfs-certificate"},
          {"version", 2},
          {"suite", suite_version()},
          {"implementation", implementation},
          {"mode", "trace"},
          {"rules_asked", asked.rules ? nlohmann::json(asked.rules->variant_name()) : nlohmann::json()},
          {"runs", batch.paths.size()},
          {"steps_checked", batch.steps},
          {"verdict", batch.verdict()},
          {"traces", batch.traces}};
}

void print_live_findings(std::ostream& out, const LiveCertificate& certificate) {
  if (certificate.bad) {
    const LiveResult& bad = *certificate.bad;
    if (bad.departure) {
      out << fmt::format("DEPARTS from the model: run {} on {} (k = {}): {}\n", bad.run, bad.instance, bad.robots,
                         bad.departure->message);
      print_departure(out, *bad.departure);
    } else {
      out << "FAILED: " << bad.failure << "\n";
    }
  }
  for (const LiveCertificate::Claim& claim : certificate.claims)
    if (claim.fails)
      out << fmt::format("  claim {} fails on {} of {} conforming runs (a finding about the paper, not a "
                         "departure); first on {}\n",
                         claim.id, claim.fails, claim.runs, claim.first_failure);
}

void LiveJUnit::add(const LiveResult& r, std::uint64_t max_runs) {
  const std::string failure =
      r.departure ? fmt::format("run {} on {} (k = {}): {}", r.run, r.instance, r.robots, r.departure->message)
                  : r.failure;
  const std::string skip = r.capped        ? fmt::format("stopped at --max-runs {} with orders left", max_runs)
                           : r.interrupted ? "interrupted"
                                           : "";
  failed += failure.empty() ? 0 : 1;
  skipped += failure.empty() && !skip.empty() ? 1 : 0;
  cases += junit_case(fmt::format("{} k={}", r.instance, r.robots), failure, skip);
}

std::string LiveJUnit::xml(const std::string& suite, const LiveCertificate& certificate) const {
  const LiveVerdict verdict = certificate.verdict();
  std::string all = cases;
  // A certification with no check still has one case: what it did not do.
  if (certificate.checks == 0 && all.empty())
    all = junit_case("certify", "",
                     verdict == LiveVerdict::nothing_checked ? "nothing checked: no instance x k check in scope" : "");
  const std::size_t tests = std::max<std::size_t>(certificate.checks, all.empty() ? 0 : 1);
  return junit_suite(suite, tests, failed + (certificate.bad && failed == 0 ? 1 : 0),
                     skipped + (verdict == LiveVerdict::nothing_checked ? 1 : 0), all);
}

std::string junit_case(const std::string& name, const std::string& failure, const std::string& skipped) {
  std::string body = !failure.empty()   ? fmt::format("<failure message=\"{}\"/>", xml_escape(failure))
                     : !skipped.empty() ? fmt::format("<skipped message=\"{}\"/>", xml_escape(skipped))
                                        : "";
  return fmt::format("    <testcase classname=\"mrdfs.certify\" name=\"{}\">{}</testcase>\n", xml_escape(name), body);
}

std::string junit_suite(const std::string& suite, std::size_t tests, std::size_t failures, std::size_t skipped,
                        const std::string& cases) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" +
         fmt::format("<testsuites><testsuite name=\"mrdfs certify: {}\" tests=\"{}\" failures=\"{}\" "
                     "skipped=\"{}\">\n",
                     xml_escape(suite), tests, failures, skipped) +
         cases + "</testsuite></testsuites>\n";
}

}  // namespace mrdfs
