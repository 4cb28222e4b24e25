// The report reader (see report_reader.hpp). One Reader walks the JSON with
// the path of the value in hand, so every message can say where it is; the
// checks follow docs/report-format.md key by key, then the sums that tie the
// claims, the rows and the top level together.
#include "mrdfs/report/report_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs::checker {

using nlohmann::json;

std::vector<ClaimLabel> ReadReport::labels() const {
  std::vector<ClaimLabel> out;
  for (std::size_t c = 0; c < report.claims.size(); ++c) out.push_back({report.claims[c].id, scopes[c], statements[c]});
  return out;
}

namespace {

// Returns the JSON pointer of key `key` under `path` (RFC 6901: '~' and '/'
// escaped).
std::string child(const std::string& path, std::string_view key) {
  std::string out = path + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

// Appends j as compact JSON to `out` until `out` holds `limit` characters;
// the depth it goes to is bounded by `limit` too (each level adds one).
void preview(const json& j, std::string& out, std::size_t limit) {
  if (out.size() >= limit) return;
  if (!j.is_structured()) {
    out += j.dump(-1, ' ', true, json::error_handler_t::replace);
    return;
  }
  const bool object = j.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = j.begin(); it != j.end() && out.size() < limit; ++it) {
    if (!first) out += ',';
    first = false;
    if (object) out += json(it.key()).dump(-1, ' ', true, json::error_handler_t::replace) + ":";
    preview(*it, out, limit);
  }
  out += object ? '}' : ']';
}

// Reading with messages that name the file and the JSON path.
class Reader {
 public:
  explicit Reader(std::string_view file) : file_(file) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("{}: at {}: {}", file_, path.empty() ? "/" : path, what));
  }

  const json& object(const json& j, const std::string& path, const char* expected) const {
    if (!j.is_object()) fail(path, fmt::format("expected {} (a JSON object), got {}", expected, kind(j)));
    return j;
  }
  const json& array(const json& j, const std::string& path, const char* expected) const {
    if (!j.is_array()) fail(path, fmt::format("expected {} (a JSON array), got {}", expected, kind(j)));
    return j;
  }
  // Returns the value at object[key], which must exist.
  const json& field(const json& object, const std::string& path, const char* key, const char* expected) const {
    auto it = object.find(key);
    if (it == object.end()) fail(child(path, key), fmt::format("missing (expected {})", expected));
    return *it;
  }
  std::uint64_t natural(const json& j, const std::string& path,
                        std::uint64_t largest = std::numeric_limits<std::uint64_t>::max()) const {
    std::uint64_t value = 0;
    if (j.is_number_unsigned())
      value = j.get<std::uint64_t>();
    else if (j.is_number_integer() && j.get<std::int64_t>() >= 0)
      value = static_cast<std::uint64_t>(j.get<std::int64_t>());
    else
      fail(path, fmt::format("expected a non-negative integer, got {}", kind(j)));
    if (value > largest) fail(path, fmt::format("expected at most {}, got {}", largest, value));
    return value;
  }
  std::uint64_t natural_field(const json& object, const std::string& path, const char* key,
                              std::uint64_t largest = std::numeric_limits<std::uint64_t>::max()) const {
    return natural(field(object, path, key, "a non-negative integer"), child(path, key), largest);
  }
  std::string string(const json& j, const std::string& path, const char* expected) const {
    if (!j.is_string()) fail(path, fmt::format("expected {} (a string), got {}", expected, kind(j)));
    return j.get<std::string>();
  }
  std::string string_field(const json& object, const std::string& path, const char* key, const char* expected) const {
    return string(field(object, path, key, expected), child(path, key), expected);
  }
  bool boolean_field(const json& object, const std::string& path, const char* key) const {
    const json& j = field(object, path, key, "true or false");
    if (!j.is_boolean()) fail(child(path, key), fmt::format("expected true or false, got {}", kind(j)));
    return j.get<bool>();
  }
  // A number of executions, of any size, written as a decimal string, or
  // "infinite" or "not counted" (count.hpp).
  Count count_field(const json& object, const std::string& path, const char* key) const {
    const std::string where = child(path, key);
    const std::string text = string(field(object, path, key, "a decimal string"), where, "a decimal string");
    if (text == "infinite") return Count::infinite();
    if (text == "not counted") return Count::uncounted();
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || (text.size() > 1 && text[0] == '0'))
      fail(where, fmt::format("expected a decimal number as a string without leading zeros, e.g. \"42\", or "
                              "\"infinite\" or \"not counted\", got \"{}\"",
                              text));
    if (text.size() > 4096) fail(where, fmt::format("a number of {} digits is past any count", text.size()));
    return Count::parse(text);
  }
  // A fraction in lowest terms, "p/q" with q > 1, or an integer "p".
  Rational rational_field(const json& object, const std::string& path, const char* key) const {
    const std::string where = child(path, key);
    const std::string text = string(field(object, path, key, "a fraction"), where, "a fraction like \"5/3\"");
    const std::size_t slash = text.find('/');
    auto number = [&](std::string_view part) {
      if (part.empty() || part.size() > 19 || part.find_first_not_of("0123456789") != std::string_view::npos ||
          (part.size() > 1 && part[0] == '0'))
        fail(where, fmt::format("expected a fraction in lowest terms like \"5/3\" or an integer, got \"{}\"", text));
      return std::stoull(std::string(part));
    };
    Rational r{number(std::string_view(text).substr(0, slash)), 1};
    if (slash != std::string::npos) r.q = number(std::string_view(text).substr(slash + 1));
    if (r.q == 0 || rational_text(r) != text)
      fail(where, fmt::format("expected a fraction in lowest terms like \"5/3\" or an integer, got \"{}\"", text));
    return r;
  }
  Rules variant(const json& object, const std::string& path) const {
    const std::string name = string_field(object, path, "variant", "a rule variant");
    std::optional<Rules> rules = parse_variant(name);
    if (!rules || rules->variant_name() != name)
      fail(child(path, "variant"), fmt::format("\"{}\" is not a rule variant (mrdfs help variants)", name));
    return *rules;
  }
  std::vector<std::vector<Port>> joint_moves(const json& j, const std::string& path, std::size_t robots) const {
    std::vector<std::vector<Port>> out;
    array(j, path, "a list of joint moves, one per time");
    for (std::size_t t = 0; t < j.size(); ++t) {
      const std::string at = child(path, t);
      const json& move = array(j[t], at, "a joint move: one port or null per robot");
      if (move.size() != robots)
        fail(at, fmt::format("expected one port or null per robot ({}), got {} entries", robots, move.size()));
      std::vector<Port>& ports = out.emplace_back();
      for (std::size_t i = 0; i < robots; ++i) {
        if (move[i].is_null())
          ports.push_back(kNoPort);
        else if (move[i].is_string() && move[i].get<std::string>() == "crash")
          ports.push_back(kCrashed);
        else if (move[i].is_string() && move[i].get<std::string>() == "travel")
          ports.push_back(kTravelling);
        else
          ports.push_back(static_cast<Port>(natural(move[i], child(at, i), kMaxDegree - 1)));
      }
    }
    return out;
  }
  Graph graph(const json& j, const std::string& path) const {
    object(j, path, "a graph {\"vertices\": n, \"edges\": [[u, v], ...], \"root\": r}");
    const json& list = array(field(j, path, "edges", "a list of [u, v] pairs"), child(path, "edges"),
                             "a list of [u, v] pairs");
    // A connected graph has at most edges + 1 vertices; checked before the
    // graph is built, so that no count in the file makes us allocate.
    const std::uint64_t n = natural_field(j, path, "vertices", list.size() + 1);
    std::vector<Edge> edges;
    for (std::size_t e = 0; e < list.size(); ++e) {
      const std::string at = child(child(path, "edges"), e);
      const json& pair = array(list[e], at, "an edge [u, v]");
      if (pair.size() != 2) fail(at, fmt::format("expected an edge [u, v], got {} entries", pair.size()));
      edges.push_back({static_cast<Vertex>(natural(pair[0], child(at, 0), n == 0 ? 0 : n - 1)),
                       static_cast<Vertex>(natural(pair[1], child(at, 1), n == 0 ? 0 : n - 1))});
    }
    const std::uint64_t root = natural_field(j, path, "root", n == 0 ? 0 : n - 1);
    return Graph::from_edges(n, std::move(edges), static_cast<Vertex>(root), fmt::format("{}: at {}", file_, path));
  }

  // Returns a description of what j is, for messages: its type and its
  // first 40 characters, never more (a value nested 10^5 deep is not
  // written out to be cut: dump() recurses as deep as the value goes).
  static std::string kind(const json& j) {
    std::string text;
    preview(j, text, 41);
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(j.type_name()) + " " + text;
  }

 private:
  std::string_view file_;
};

// Returns a + b, or fails at `path` if the sum overflows.
template <typename T>
T add(const Reader& r, T a, T b, const std::string& path) {
  if (a > std::numeric_limits<T>::max() - b) r.fail(path, "the totals overflow");
  return a + b;
}
Count add(const Reader&, Count a, const Count& b, const std::string&) { return a += b; }

// The stop reasons as mark_incomplete writes them: sorted, distinct, each
// made of lowercase letters and '-'.
void check_stopped_by(const Reader& r, const std::string& text, const std::string& path) {
  std::string previous;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string reason = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (reason.empty() || reason.find_first_not_of("abcdefghijklmnopqrstuvwxyz-") != std::string::npos ||
        (!previous.empty() && reason <= previous))
      r.fail(path, fmt::format("expected limit names (e.g. \"max-states,time-limit\"), sorted and comma-separated, "
                               "got \"{}\"",
                               text));
    previous = reason;
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
}

// Returns true iff replaying `steps` joint moves on the model surely costs at
// most about 2^24 successors: each step lists at most (largest degree)^k. A
// report of an exhaustive search stays far below (the search listed every
// successor of every state); a file made up to be slow does not.
bool cheap_to_replay(const Model& model, std::size_t steps) {
  std::size_t degree = 1;
  for (Vertex v = 0; v < model.graph().vertex_count(); ++v) degree = std::max(degree, model.graph().degree(v));
  double work = static_cast<double>(steps);
  for (std::size_t i = 0; i < model.robots() && work <= 0x1p24; ++i) work *= static_cast<double>(degree);
  return work <= 0x1p24;
}

// Checks that the joint moves replay from genesis on the model, and returns
// the time of the world they reach.
std::uint32_t replay(const Reader& r, const Model& model, const std::vector<std::vector<Port>>& moves,
                     const std::string& path) {
  SuccessorEnumerator enumerator(model);
  World world = model.genesis(), next = world;
  for (std::size_t t = 0; t < moves.size(); ++t) {
    if (model.is_final(world.data()))
      r.fail(child(path, t), "every robot has terminated before this joint move");
    if (!enumerator.find(world.data(), moves[t], next.data()))
      r.fail(child(path, t), "not a joint move the model allows at this point of the execution");
    world.swap(next);
  }
  return model.layout().time(world.data());
}

class ReportReader {
 public:
  ReportReader(const json& j, std::string_view file, ReportParts parts) : j_(j), r_(file), parts_(parts) {}

  ReadReport read() {
    r_.object(j_, "", "a report of mrdfs verify --json");
    const std::uint64_t version = r_.natural_field(j_, "", "version");
    if (version != static_cast<std::uint64_t>(kReportVersion))
      r_.fail("/version", fmt::format("report version {} is not supported (this mrdfs reads version {})", version,
                                      kReportVersion));
    if (parts_ == ReportParts::all) {
      header();
      claims();
    } else if (j_.contains("mode")) {
      // A baseline written before reports named their mode is exhaustive.
      out_.report.mode = r_.string_field(j_, "", "mode", "\"exhaustive\" or \"sampled\"");
    }
    rows();
    if (parts_ == ReportParts::all) {
      tightness();
      totals();
      checkpoint();
    }
    return std::move(out_);
  }

 private:
  // Reads the report's settings and totals, one part of the header at a time.
  void header() {
    mode_and_specs();
    reductions_and_parallelism();
    robot_counts();
    rule_variants();
    limits_and_shard();
    completion();
    run_totals();
  }

  // Reads the sweep's mode and instance specs: what was swept.
  void mode_and_specs() {
    SweepReport& report = out_.report;
    report.mode = r_.string_field(j_, "", "mode", "\"exhaustive\" or \"sampled\"");
    if (report.mode != "exhaustive" && report.mode != "sampled")
      r_.fail("/mode", fmt::format("expected \"exhaustive\" or \"sampled\", got \"{}\"", report.mode));
    const json& specs = r_.array(r_.field(j_, "", "specs", "the instance specs"), "/specs", "the instance specs");
    for (std::size_t i = 0; i < specs.size(); ++i)
      out_.specs.push_back(r_.string(specs[i], child("/specs", i), "an instance spec"));
  }

  // Reads the reductions, threads and processes: how it was searched (refused if a reduction is unknown or a count is 0).
  void reductions_and_parallelism() {
    SweepReport& report = out_.report;
    const std::string reductions = r_.string_field(j_, "", "reductions", "the reductions");
    std::optional<Reductions> parsed = parse_reductions(reductions);
    if (!parsed || parsed->names() != reductions)
      r_.fail("/reductions", fmt::format("\"{}\" is not a list of reductions", reductions));
    report.reductions = *parsed;
    report.jobs = r_.natural_field(j_, "", "jobs", 1u << 20);
    report.ranks = r_.natural_field(j_, "", "ranks", 1u << 24);
    if (report.jobs == 0) r_.fail("/jobs", "expected at least 1 thread");
    if (report.ranks == 0) r_.fail("/ranks", "expected at least 1 process");
  }

  // Reads the robot counts, each at least 1 and listed once, as a sweep takes them.
  void robot_counts() {
    SweepReport& report = out_.report;
    const json& robots = r_.array(r_.field(j_, "", "robots", "the robot counts"), "/robots", "the robot counts");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::size_t k = r_.natural(robots[i], child("/robots", i), kMaxRobots);
      if (k == 0) r_.fail(child("/robots", i), "expected a robot count of at least 1");
      if (std::find(report.robots.begin(), report.robots.end(), k) != report.robots.end())
        r_.fail(child("/robots", i), fmt::format("robot count {} is listed twice", k));
      report.robots.push_back(k);
    }
  }

  // Reads the rule variants, each spelt as variant_name() spells it, so that rows match by name.
  void rule_variants() {
    SweepReport& report = out_.report;
    const json& variants = r_.array(r_.field(j_, "", "variants", "the rule variants"), "/variants", "the rule variants");
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const std::string at = child("/variants", i);
      const std::string name = r_.string(variants[i], at, "a rule variant");
      std::optional<Rules> rules = parse_variant(name);
      if (!rules || rules->variant_name() != name)
        r_.fail(at, fmt::format("\"{}\" is not a rule variant (mrdfs help variants)", name));
      report.variants.push_back(name);
    }
  }

  // Reads the state limit and the shard "i/N" (0 <= i < N, written as i/N writes it).
  void limits_and_shard() {
    SweepReport& report = out_.report;
    report.max_states = r_.natural_field(j_, "", "max_states");
    const std::string shard = r_.string_field(j_, "", "shard", "the shard \"i/N\"");
    const std::size_t slash = shard.find('/');
    auto part = [&](std::string_view text) {
      if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string_view::npos)
        r_.fail("/shard", fmt::format("expected \"i/N\" with 0 <= i < N, got \"{}\"", shard));
      return static_cast<std::size_t>(std::stoul(std::string(text)));
    };
    if (slash == std::string::npos) r_.fail("/shard", fmt::format("expected \"i/N\" with 0 <= i < N, got \"{}\"", shard));
    report.shard_index = part(std::string_view(shard).substr(0, slash));
    report.shard_count = part(std::string_view(shard).substr(slash + 1));
    if (report.shard_index >= report.shard_count || fmt::format("{}/{}", report.shard_index, report.shard_count) != shard)
      r_.fail("/shard", fmt::format("expected \"i/N\" with 0 <= i < N, got \"{}\"", shard));
  }

  // Reads whether the run finished, and if not what stopped it and how much it reached: a report never claims more than its run checked.
  void completion() {
    SweepReport& report = out_.report;
    report.complete = r_.boolean_field(j_, "", "complete");
    if (!report.complete) {
      report.stopped_by = r_.string_field(j_, "", "stopped_by", "the limits that stopped the run");
      check_stopped_by(r_, report.stopped_by, "/stopped_by");
    } else if (j_.contains("stopped_by")) {
      r_.fail("/stopped_by", "a complete report names no limit");
    }
    if (j_.contains("all_instances_reached")) {
      if (r_.boolean_field(j_, "", "all_instances_reached"))
        r_.fail("/all_instances_reached", "expected false (the key is left out when every instance was reached)");
      if (report.complete && !j_.contains("checkpoint"))
        r_.fail("/all_instances_reached", "a complete report reached every instance");
      report.all_instances_reached = false;
      if (j_.contains("sweep_instances")) report.sweep_instances = r_.natural_field(j_, "", "sweep_instances");
    } else if (j_.contains("sweep_instances")) {
      r_.fail("/sweep_instances", "only a report with \"all_instances_reached\": false counts the sweep's instances");
    }
  }

  // Reads the totals (instances, searches, executions, states, seconds), the instances no more than the sweep's.
  void run_totals() {
    SweepReport& report = out_.report;
    report.instances = r_.natural_field(j_, "", "instances");
    if (report.sweep_instances && *report.sweep_instances < report.instances)
      r_.fail("/sweep_instances", fmt::format("{} is fewer than the {} instances taken", *report.sweep_instances,
                                              report.instances));
    report.searches = r_.natural_field(j_, "", "searches");
    report.executions = r_.count_field(j_, "", "executions");
    report.states = r_.natural_field(j_, "", "states");
    const json& seconds = r_.field(j_, "", "seconds", "the wall-clock time");
    if (!seconds.is_number() || !std::isfinite(seconds.get<double>()) || seconds.get<double>() < 0)
      r_.fail("/seconds", fmt::format("expected a number of seconds >= 0, got {}", Reader::kind(seconds)));
    report.seconds = seconds.get<double>();
  }

  void claims() {
    const json& claims = r_.array(r_.field(j_, "", "claims", "the claims checked"), "/claims", "the claims checked");
    std::set<std::string> ids;
    for (std::size_t c = 0; c < claims.size(); ++c) {
      const std::string path = child("/claims", c);
      const json& cj = r_.object(claims[c], path, "a claim");
      ClaimTotals t;
      t.id = r_.string_field(cj, path, "id", "a claim id");
      if (t.id.empty()) r_.fail(child(path, "id"), "expected a claim id, got \"\"");
      if (!ids.insert(t.id).second) r_.fail(child(path, "id"), fmt::format("claim \"{}\" is listed twice", t.id));
      const std::string scope = r_.string_field(cj, path, "scope", "\"trees\" or \"graphs\"");
      if (scope != "trees" && scope != "graphs")
        r_.fail(child(path, "scope"), fmt::format("expected \"trees\" or \"graphs\", got \"{}\"", scope));
      out_.scopes.push_back(scope);
      out_.statements.push_back(r_.string_field(cj, path, "statement", "the claim's statement"));
      t.instances = r_.natural_field(cj, path, "instances");
      t.holds = r_.natural_field(cj, path, "holds");
      t.fails = r_.natural_field(cj, path, "fails");
      t.unknown = r_.natural_field(cj, path, "unknown");
      t.executions = r_.count_field(cj, path, "executions");
      if (cj.contains("quantifier")) {
        const std::string q = r_.string_field(cj, path, "quantifier", "\"existential\"");
        if (q != "existential") r_.fail(child(path, "quantifier"), fmt::format("expected \"existential\", got \"{}\"", q));
        t.quantifier = Quantifier::existential;
      }
      if (cj.contains("not_applicable_reason"))
        t.not_applicable_reason = r_.string_field(cj, path, "not_applicable_reason", "a reason");
      if (add(r_, add(r_, t.holds, t.fails, path), t.unknown, path) != t.instances)
        r_.fail(path, fmt::format("holds + fails + unknown = {} + {} + {}, but instances = {}", t.holds, t.fails,
                                  t.unknown, t.instances));
      const std::string verdict = r_.string_field(cj, path, "verdict", "a verdict");
      const Verdict expected = claim_verdict(out_.report, t);
      if (verdict != verdict_name(expected))
        r_.fail(child(path, "verdict"),
                fmt::format("\"{}\" does not follow from holds {}, fails {}, unknown {}{} (expected \"{}\")", verdict,
                            t.holds, t.fails, t.unknown,
                            out_.report.all_instances_reached ? "" : " on a sweep that did not reach every instance",
                            verdict_name(expected)));
      if (expected != t.verdict()) {
        const std::string on_reached = r_.string_field(cj, path, "verdict_on_reached", "the verdict on the instances reached");
        if (on_reached != verdict_name(t.verdict()))
          r_.fail(child(path, "verdict_on_reached"),
                  fmt::format("\"{}\" does not follow from holds {}, fails {}, unknown {} (expected \"{}\")",
                              on_reached, t.holds, t.fails, t.unknown, verdict_name(t.verdict())));
      } else if (cj.contains("verdict_on_reached")) {
        r_.fail(child(path, "verdict_on_reached"), "expected only where it differs from \"verdict\"");
      }
      const json& found = r_.field(cj, path, "smallest_counterexample", "a counterexample or null");
      const std::string at = child(path, "smallest_counterexample");
      if (t.quantifier == Quantifier::universal && found.is_null() != (t.fails == 0))
        r_.fail(at, t.fails == 0 ? "a claim that never fails has no counterexample (expected null)"
                                 : "a claim that fails needs its smallest counterexample");
      if (!found.is_null()) t.smallest = counterexample(found, at);
      out_.report.claims.push_back(std::move(t));
    }
  }

  FoundCounterexample counterexample(const json& j, const std::string& path) {
    r_.object(j, path, "a counterexample");
    FoundCounterexample f;
    f.instance = r_.string_field(j, path, "instance", "the instance's spec");
    f.family = r_.string_field(j, path, "family", "the instance's family");
    f.size = r_.natural_field(j, path, "size");
    f.robots = r_.natural_field(j, path, "robots", kMaxRobots);
    if (f.robots == 0) r_.fail(child(path, "robots"), "expected at least 1 robot");
    const std::vector<std::size_t>& robots = out_.report.robots;
    if (std::find(robots.begin(), robots.end(), f.robots) == robots.end())
      r_.fail(child(path, "robots"), fmt::format("k = {} is not one of the report's robot counts", f.robots));
    f.rules = r_.variant(j, path);
    const std::vector<std::string>& variants = out_.report.variants;
    if (std::find(variants.begin(), variants.end(), f.rules.variant_name()) == variants.end())
      r_.fail(child(path, "variant"), fmt::format("\"{}\" is not one of the report's variants", f.rules.variant_name()));
    f.counterexample.time = static_cast<std::uint32_t>(r_.natural_field(j, path, "time", UINT32_MAX));
    f.counterexample.explanation = r_.string_field(j, path, "explanation", "the property's explanation");
    f.position = r_.natural_field(j, path, "position");
    f.graph = r_.graph(r_.field(j, path, "graph", "the instance's graph"), child(path, "graph"));
    const std::string moves_path = child(path, "joint_moves");
    f.counterexample.joint_moves =
        r_.joint_moves(r_.field(j, path, "joint_moves", "the joint moves"), moves_path, f.robots);
    if (j.contains("erasures")) {
      const std::string at = child(path, "erasures");
      const json& list = r_.array(j["erasures"], at, "a list of erased slots (or null), one per joint move");
      for (std::size_t t = 0; t < list.size(); ++t)
        f.counterexample.erasures.push_back(
            list[t].is_null() ? kNoSlot : static_cast<std::uint32_t>(r_.natural(list[t], child(at, t), 2 * f.graph.edge_count() - 1)));
    }
    if (j.contains("events")) {
      const std::string at = child(path, "events");
      const json& list = r_.array(j["events"], at, "a list of events");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string e_at = child(at, i);
        r_.object(list[i], e_at, "an event {\"kind\", \"robot\", ...}");
        Event e;
        const std::string kind = r_.string_field(list[i], e_at, "kind", "choose, arrive, crash or erase");
        if (kind == "choose") e.kind = EventKind::choose;
        else if (kind == "arrive") e.kind = EventKind::arrive;
        else if (kind == "crash") e.kind = EventKind::crash;
        else if (kind == "erase") e.kind = EventKind::erase;
        else r_.fail(child(e_at, "kind"), fmt::format("expected choose, arrive, crash or erase, got \"{}\"", kind));
        e.robot = static_cast<RobotId>(r_.natural_field(list[i], e_at, "robot", f.robots - 1));
        if (list[i].contains("port") && !list[i]["port"].is_null())
          e.port = static_cast<Port>(r_.natural(list[i]["port"], child(e_at, "port"), kMaxDegree - 1));
        if (list[i].contains("vertex"))
          e.vertex = static_cast<Vertex>(r_.natural_field(list[i], e_at, "vertex", f.graph.vertex_count() - 1));
        f.counterexample.events.push_back(e);
      }
    }
    if (j.contains("loop_start")) f.counterexample.loop_start = r_.natural_field(j, path, "loop_start");
    const Model model(f.graph, f.robots, f.rules);
    // Joint moves replay with the fault-free step enumerator; faults and
    // events are read, not replayed.
    const bool plain = f.rules.timed() && f.rules.crash == 0 && f.rules.erase_finished == 0;
    if (plain && cheap_to_replay(model, f.counterexample.joint_moves.size())) {
      const std::uint32_t reached = replay(r_, model, f.counterexample.joint_moves, moves_path);
      if (reached != f.counterexample.time)
        r_.fail(child(path, "time"),
                fmt::format("the joint moves reach time {}, not {}", reached, f.counterexample.time));
    }
    return f;
  }

  RowKey key(const json& j, const std::string& path) const {
    RowKey k;
    k.family = r_.string_field(j, path, "family", "the instances' family");
    if (k.family.empty()) r_.fail(child(path, "family"), "expected a family name, got \"\"");
    k.size = r_.natural_field(j, path, "size");
    k.robots = r_.natural_field(j, path, "robots", kMaxRobots);
    if (k.robots == 0) r_.fail(child(path, "robots"), "expected at least 1 robot");
    k.variant = r_.variant(j, path).variant_name();
    return k;
  }

  // Reads {claim id: count} with every count at most `largest`.
  std::map<std::string, std::uint64_t> counts(const json& j, const std::string& path, std::uint64_t largest) const {
    r_.object(j, path, "claim ids with counts");
    std::map<std::string, std::uint64_t> out;
    for (const auto& [claim, count] : j.items()) {
      const std::string at = child(path, claim);
      if (parts_ == ReportParts::all && !has_claim(claim))
        r_.fail(at, fmt::format("\"{}\" is not one of the report's claims", claim));
      out[claim] = r_.natural(count, at, largest);
      if (out[claim] == 0) r_.fail(at, "expected a count of at least 1 (claims with none are left out)");
    }
    return out;
  }

  bool has_claim(const std::string& id) const {
    for (const ClaimTotals& t : out_.report.claims)
      if (t.id == id) return true;
    return false;
  }

  void rows() {
    const json& rows = r_.array(r_.field(j_, "", "rows", "the rows"), "/rows", "the rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string path = child("/rows", i);
      const json& rj = r_.object(rows[i], path, "a row");
      RowKey k = key(rj, path);
      if (!out_.report.rows.empty() && !(out_.report.rows.rbegin()->first < k))
        r_.fail(path, "rows must be sorted by family, size, robots and variant, each once");
      if (parts_ == ReportParts::all) {
        const std::vector<std::size_t>& robots = out_.report.robots;
        if (std::find(robots.begin(), robots.end(), k.robots) == robots.end())
          r_.fail(child(path, "robots"), fmt::format("k = {} is not one of the report's robot counts", k.robots));
        const std::vector<std::string>& variants = out_.report.variants;
        if (std::find(variants.begin(), variants.end(), k.variant) == variants.end())
          r_.fail(child(path, "variant"), fmt::format("\"{}\" is not one of the report's variants", k.variant));
      }
      Row row;
      row.instances = r_.natural_field(rj, path, "instances");
      // In a sampled report a row counts instances, but its incomplete runs,
      // violations and decided claims count runs (docs/sampling.md).
      const bool exhaustive = out_.report.mode == "exhaustive";
      const std::uint64_t per_search = exhaustive ? row.instances : std::numeric_limits<std::uint64_t>::max();
      row.incomplete = r_.natural_field(rj, path, "incomplete", per_search);
      row.executions = r_.count_field(rj, path, "executions");
      row.states = r_.natural_field(rj, path, "states");
      row.sum_min_time = r_.natural_field(rj, path, "sum_min_time");
      row.sum_max_time = r_.natural_field(rj, path, "sum_max_time");
      if (row.sum_min_time > row.sum_max_time)
        r_.fail(child(path, "sum_min_time"), fmt::format("the sum of least times {} exceeds the sum of largest "
                                                         "times {}",
                                                         row.sum_min_time, row.sum_max_time));
      row.violations = counts(r_.field(rj, path, "violations", "claim ids with counts"), child(path, "violations"),
                              per_search);
      // Reports of earlier versions have no "decided"; a baseline needs none.
      if (parts_ == ReportParts::all || rj.contains("decided"))
        row.decided =
            counts(r_.field(rj, path, "decided", "claim ids with counts"), child(path, "decided"), per_search);
      if (rj.contains("undecided"))
        row.undecided = counts(r_.field(rj, path, "undecided", "claim ids with counts"), child(path, "undecided"),
                               exhaustive ? row.incomplete : per_search);
      if (parts_ == ReportParts::all)
        for (const auto& [claim, count] : row.violations)
          if (count > (row.decided.contains(claim) ? row.decided.at(claim) : 0))
            r_.fail(child(child(path, "violations"), claim),
                    fmt::format("{} violations, but the claim was decided on fewer searches", count));
      out_.report.rows.emplace_hint(out_.report.rows.end(), std::move(k), std::move(row));
    }
  }

  void tightness() {
    SweepReport& report = out_.report;
    if (!j_.contains("tightness")) return;
    const json& tj = r_.object(j_["tightness"], "/tightness", "the tightness table");
    const json& measures =
        r_.array(r_.field(tj, "/tightness", "measures", "the measures' names"), "/tightness/measures", "names");
    for (std::size_t m = 0; m < measures.size(); ++m) {
      const std::string at = child("/tightness/measures", m);
      const std::string name = r_.string(measures[m], at, "a measure's name");
      if (name.empty() || std::find(report.tightness_measures.begin(), report.tightness_measures.end(), name) !=
                              report.tightness_measures.end())
        r_.fail(at, fmt::format("expected a new measure name, got \"{}\"", name));
      report.tightness_measures.push_back(name);
    }
    if (report.tightness_measures.empty()) r_.fail("/tightness/measures", "expected at least one measure");
    const json& rows = r_.array(r_.field(tj, "/tightness", "rows", "the tightness rows"), "/tightness/rows", "rows");
    std::optional<RowKey> previous;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string path = child("/tightness/rows", i);
      const json& rj = r_.object(rows[i], path, "a tightness row");
      const RowKey k = key(rj, path);
      if (previous && !(*previous < k)) r_.fail(path, "tightness rows must be sorted like the rows, each once");
      previous = k;
      auto row = report.rows.find(k);
      if (row == report.rows.end()) r_.fail(path, "the tightness row has no row in /rows");
      row->second.tightness.resize(report.tightness_measures.size());
      const std::string worst_path = child(path, "worst");
      const json& worst = r_.object(r_.field(rj, path, "worst", "the worst entries"), worst_path, "measures");
      if (worst.empty()) r_.fail(worst_path, "expected at least one measure's entry");
      for (const auto& [name, ej] : worst.items()) {
        const std::string at = child(worst_path, name);
        auto m = std::find(report.tightness_measures.begin(), report.tightness_measures.end(), name);
        if (m == report.tightness_measures.end())
          r_.fail(at, fmt::format("\"{}\" is not one of /tightness/measures", name));
        r_.object(ej, at, "a tightness entry");
        TightnessEntry e;
        e.ratio = r_.rational_field(ej, at, "ratio");
        e.time = static_cast<std::uint32_t>(r_.natural_field(ej, at, "time", UINT32_MAX));
        e.reference = r_.rational_field(ej, at, "reference");
        if (e.reference.p == 0) r_.fail(child(at, "reference"), "expected a reference value > 0");
        // ratio = time / reference, compared exactly.
        if (static_cast<Uint128>(e.ratio.p) * e.reference.p != static_cast<Uint128>(e.time) * e.reference.q * e.ratio.q)
          r_.fail(child(at, "ratio"), fmt::format("{} is not time / reference = {} / {}", rational_text(e.ratio), e.time,
                                                  rational_text(e.reference)));
        if (!r_.field(ej, at, "value", "the ratio as a number").is_number())
          r_.fail(child(at, "value"), "expected the ratio as a number");
        e.instance = r_.string_field(ej, at, "instance", "the instance's spec");
        e.position = r_.natural_field(ej, at, "position");
        e.joint_moves = r_.joint_moves(r_.field(ej, at, "joint_moves", "the joint moves"), child(at, "joint_moves"),
                                       k.robots);
        row->second.tightness[static_cast<std::size_t>(m - report.tightness_measures.begin())] = std::move(e);
      }
    }
  }

  // The sums that tie claims, rows and the top level together.
  void totals() {
    const SweepReport& report = out_.report;
    const bool exhaustive = report.mode == "exhaustive";
    std::uint64_t searches = 0, states = 0, incomplete = 0;
    Count executions = 0;
    std::map<std::string, std::uint64_t> violations, decided;
    for (const auto& [k, row] : report.rows) {
      searches = add(r_, searches, row.instances, "/rows");
      states = add(r_, states, row.states, "/rows");
      incomplete = add(r_, incomplete, row.incomplete, "/rows");
      executions = add(r_, executions, row.executions, "/rows");
      for (const auto& [claim, count] : row.violations) violations[claim] = add(r_, violations[claim], count, "/rows");
      for (const auto& [claim, count] : row.decided) decided[claim] = add(r_, decided[claim], count, "/rows");
    }
    // A sampled report's searches are runs, its rows' instances instances.
    if (exhaustive && searches != report.searches)
      r_.fail("/searches", fmt::format("{}, but the rows add up to {}", report.searches, searches));
    if (states != report.states) r_.fail("/states", fmt::format("{}, but the rows add up to {}", report.states, states));
    if (executions != report.executions)
      r_.fail("/executions",
              fmt::format("{}, but the rows add up to {}", to_string(report.executions), to_string(executions)));
    if (incomplete > 0 && report.complete)
      r_.fail("/complete", fmt::format("true, but {} searches of the rows were stopped by a limit", incomplete));
    if (exhaustive) {
      // Every instance taken is searched with every robot count and variant.
      // (crash:f is not searched with k <= f robots).
      std::uint64_t per_instance = 0;
      for (const std::string& name : report.variants) {
        const std::optional<Rules> rules = parse_variant(name);
        for (std::size_t k : report.robots) per_instance += rules && rules->crash >= k ? 0 : 1;
      }
      const Uint128 expected = static_cast<Uint128>(report.instances) * per_instance;
      if (expected != report.searches)
        r_.fail("/searches", fmt::format("{}, but {} instances, {} robot counts and {} variants make {}",
                                         report.searches, report.instances, report.robots.size(),
                                         report.variants.size(), to_string(expected)));
    }
    for (std::size_t c = 0; c < report.claims.size(); ++c) {
      const ClaimTotals& t = report.claims[c];
      const std::string path = child("/claims", c);
      if (violations[t.id] != t.fails)
        r_.fail(child(path, "fails"), fmt::format("{}, but the rows count {} violations of \"{}\"", t.fails,
                                                  violations[t.id], t.id));
      if (decided[t.id] != add(r_, t.holds, t.fails, path))
        r_.fail(path, fmt::format("holds + fails = {}, but the rows count {} searches deciding \"{}\"",
                                  t.holds + t.fails, decided[t.id], t.id));
      if (exhaustive && t.instances > report.searches)
        r_.fail(child(path, "instances"), fmt::format("{} exceeds the {} searches", t.instances, report.searches));
    }
  }

  void checkpoint() {
    if (!j_.contains("checkpoint")) return;
    const json& cj = r_.object(j_["checkpoint"], "/checkpoint", "the checkpoint");
    const json& done =
        r_.array(r_.field(cj, "/checkpoint", "done", "[begin, end) ranges"), "/checkpoint/done", "ranges");
    PositionSet set;
    std::optional<std::uint64_t> previous_end;
    for (std::size_t i = 0; i < done.size(); ++i) {
      const std::string at = child("/checkpoint/done", i);
      const json& range = r_.array(done[i], at, "a range [begin, end)");
      if (range.size() != 2) r_.fail(at, "expected a range [begin, end)");
      const std::uint64_t begin = r_.natural(range[0], child(at, 0));
      const std::uint64_t end = r_.natural(range[1], child(at, 1));
      if (end <= begin || (previous_end && begin <= *previous_end))
        r_.fail(at, "expected ranges [begin, end) with begin < end, in order, neither overlapping nor touching");
      previous_end = end;
      set.insert_range(begin, end);
    }
    if (set.size() != out_.report.instances)
      r_.fail("/checkpoint/done",
              fmt::format("the ranges hold {} instances, but /instances is {}", set.size(), out_.report.instances));
    out_.done = std::move(set);
  }

  const json& j_;
  Reader r_;
  ReportParts parts_;
  ReadReport out_;
};

}  // namespace

ReadReport read_report(const nlohmann::json& report, std::string_view file, ReportParts parts) {
  return ReportReader(report, file, parts).read();
}

ReadReport read_report_text(std::string_view text, std::string_view file, ReportParts parts) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not JSON ({})", file, e.what()));
  }
  return read_report(j, file, parts);
}

ReadReport read_report(std::istream& in, std::string_view file, ReportParts parts) {
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the file", file));
  return read_report_text(text.str(), file, parts);
}

SweepCheckpoint read_checkpoint(const ReadReport& report, std::string_view file) {
  if (!report.done)
    throw InputError(fmt::format("{}: at /checkpoint: missing (this is a report, not a checkpoint written by "
                                 "--checkpoint)",
                                 file));
  return SweepCheckpoint{report.report, *report.done};
}

}  // namespace mrdfs::checker
