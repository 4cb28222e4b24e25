// The tables and the summary of one run (see run_tables.hpp).
#include "mrdfs/certify/run_tables.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>
#include <string_view>

#include "mrdfs/model/bounds.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs {

void print_step_table_header(std::ostream& out, const Model& model) {
  out << fmt::format("{:>5}", "t");
  for (std::size_t i = 0; i < model.robots(); ++i) out << fmt::format("  {:<12}", fmt::format("robot {}", i));
  out << "  new finished marks\n";
}

void print_step_table_row(std::ostream& out, const Model& model, const StepRecord& record,
                          const std::uint8_t* w) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  out << fmt::format("{:>5}", record.time);
  for (std::size_t i = 0; i < model.robots(); ++i) {
    Vertex v = L.vertex(w, i);
    std::string cell;
    if (L.status(w, i) == RobotStatus::crashed) {
      cell = fmt::format("{} crashed", v);
    } else if (L.status(w, i) == RobotStatus::terminated) {
      // Without a clock (erase-finished) no finishing time is kept: a robot
      // terminates in the step in which it came back to the root.
      const bool now = model.rules().timed() ? L.finish_time(w, i) == record.time : record.moved[i] != kNoPort;
      cell = now ? fmt::format("{} done", v) : "-";
    } else if (i < record.arrival_port.size() && record.arrival_port[i] == kTravelling) {
      // durations:D: still on its way through its edge.
      cell = fmt::format("{}~{} p{} {}", v, g.target(v, L.next_port(w, i)).neighbour, L.next_port(w, i),
                         L.travelled(w, i));
    } else {
      Port p = L.next_port(w, i);
      char kind = 'e';
      if (record.arrival[i] == Arrival::bounce)
        kind = 'b';
      else if (choice_kind(model, w, static_cast<RobotId>(i), p) == Choice::retreat)
        kind = 'r';
      cell = fmt::format("{}>{} p{} {}", v, g.target(v, p).neighbour, p, kind);
    }
    out << fmt::format("  {:<12}", cell);
  }
  std::string marks;
  for (std::size_t i = 0; i < model.robots(); ++i) {
    if (record.arrival[i] != Arrival::bounce && record.arrival[i] != Arrival::return_) continue;
    Vertex v = L.vertex(w, i);
    std::string mark = fmt::format("{}:{}-{}", v, v, g.target(v, record.arrival_port[i]).neighbour);
    if (marks.find(mark) == std::string::npos) marks += (marks.empty() ? "" : " ") + mark;
  }
  out << "  " << marks << '\n';
}

void print_event_table_header(std::ostream& out) {
  out << fmt::format("{:>6}  {:>5}  {:<6}  {}\n", "event", "robot", "kind", "what");
}

void print_event_table_row(std::ostream& out, const Model& model, std::uint64_t n, const Event& e,
                           const std::uint8_t* before, const std::uint8_t* after) {
  const WorldLayout& L = model.layout();
  std::string what;
  switch (e.kind) {
    case EventKind::choose:
      what = e.port == kNoPort ? fmt::format("terminates at {}", L.vertex(before, e.robot))
                               : fmt::format("at {} takes port {} (to {})", L.vertex(before, e.robot), e.port,
                                             model.graph().target(L.vertex(before, e.robot), e.port).neighbour);
      break;
    case EventKind::arrive:
      what = fmt::format("{} > {}{}", L.vertex(before, e.robot), L.vertex(after, e.robot),
                         L.status(after, e.robot) == RobotStatus::active ? " (bounces back)" : "");
      break;
    case EventKind::crash: what = fmt::format("crashes at {}", L.vertex(before, e.robot)); break;
    case EventKind::erase: what = fmt::format("finished mark of port {} at {} erased", e.port, e.vertex); break;
  }
  out << fmt::format("{:>6}  {:>5}  {:<6}  {}\n", n, e.kind == EventKind::erase ? std::string("-") : std::to_string(e.robot),
                     event_kind_name(e.kind), what);
}

void print_fault_row(std::ostream& out, std::uint32_t t, const Event& e) {
  if (e.kind == EventKind::crash)
    out << fmt::format("  (before t = {}: robot {} crashes)\n", t, e.robot);
  else
    out << fmt::format("  (before t = {}: the finished mark of port {} at {} is erased)\n", t, e.port, e.vertex);
}

void print_step_with_faults(std::ostream& out, const Model& model, const StepRecord& record,
                            const std::uint8_t* world) {
  for (RobotId r : record.crashed) print_fault_row(out, record.time, Event{EventKind::crash, r, kNoPort, 0});
  if (record.erased_slot != kNoSlot) print_fault_row(out, record.time, erasure_of_slot(model.graph(), record.erased_slot));
  print_step_table_row(out, model, record, world);
}

namespace {

std::string rational_and_value(const Rational& r) {
  if (r.p % r.q == 0) return std::to_string(r.p / r.q);
  return fmt::format("{}/{} ({:.2f})", r.p, r.q, r.value());
}

}  // namespace

void print_summary(std::ostream& out, const Model& model, const RunSummary& s) {
  const Graph& g = model.graph();
  const std::size_t e = g.edge_count(), r = g.radius(), k = model.robots();
  out << fmt::format("instance: {} vertices, e = {} edges, radius r = {}, {}; k = {} robots; rules: "
                     "Algorithm {}, {}\n",
                     g.vertex_count(), e, r, g.is_tree() ? "a tree" : "not a tree", k,
                     static_cast<int>(model.rules().algorithm), model.rules().variant_name());
  if (!s.complete) {
    out << fmt::format("incomplete: stopped after {} steps with robots still active\n", s.steps);
    return;
  }
  out << fmt::format("exploration time t_c = {}\n", s.exploration_time);
  out << "finishing times:";
  for (std::size_t i = 0; i < k; ++i) out << fmt::format(" r{}={}", i, s.finish_times[i]);
  out << "\nmultiplicity (distinct robots per edge):";
  for (EdgeId id = 0; id < e; ++id)
    out << fmt::format(" {}-{}:{}", g.edge(id).u, g.edge(id).v, s.multiplicity[id]);
  out << '\n';
  Rational lower = lower_bound(e, r, k, g.is_tree());
  out << fmt::format("lower bound max({}e/k, 2r) = {}\n", g.is_tree() ? "2" : "", rational_and_value(lower));
  out << fmt::format("single-robot DFS 2e = {}\n", 2 * e);
  if (g.is_tree()) {
    if (auto t2 = theorem2_bound(e, r, k))
      out << fmt::format("Theorem 2 min(2e, 2e/k + (2/k)C(k+r,k-1)) = {}\n", rational_and_value(*t2));
    if (k == 2) out << fmt::format("Theorem 3 e + r = {}\n", theorem3_bound(e, r));
  }
}

std::string summary_json(const Model& model, const RunSummary& s, const std::string& policy) {
  const Graph& g = model.graph();
  const std::size_t e = g.edge_count(), r = g.radius(), k = model.robots();
  nlohmann::json bounds;
  Rational lower = lower_bound(e, r, k, g.is_tree());
  bounds["lower"] = lower.value();
  bounds["single_robot_dfs"] = 2 * e;
  if (g.is_tree()) {
    if (auto t2 = theorem2_bound(e, r, k)) bounds["theorem2"] = t2->value();
    if (k == 2) bounds["theorem3"] = theorem3_bound(e, r);
  }
  nlohmann::json j = {
      {"complete", s.complete},
      {"vertices", g.vertex_count()},
      {"edges", e},
      {"radius", r},
      {"tree", g.is_tree()},
      {"robots", k},
      {"algorithm", static_cast<int>(model.rules().algorithm)},
      {"variant", model.rules().variant_name()},
      {"policy", policy},
      {"exploration_time", s.complete ? nlohmann::json(s.exploration_time) : nlohmann::json(nullptr)},
      {"finish_times", s.finish_times},
      {"multiplicity", s.multiplicity},
      {"moves", s.moves},
      {"steps", s.steps},
      {"bounds", bounds},
  };
  return j.dump(2);
}

void print_run_summary(std::ostream& out, const Model& model, const RunRecord& run, const std::string& policy) {
  if (!model.rules().async) {
    print_summary(out, model, run.summary);
    return;
  }
  std::uint64_t total = 0;
  for (std::uint64_t w : run.work) total += w;
  out << fmt::format("{} ({}): {} after {} events; work (edge traversals) per robot:", model.rules().variant_name(),
                     policy, run.complete ? "every robot has terminated or crashed" : "stopped", run.events);
  for (std::size_t i = 0; i < run.work.size(); ++i)
    out << fmt::format(" {}{}", run.work[i], run.status[i] == RobotStatus::crashed ? " (crashed)" : "");
  out << fmt::format(", total {}; 2e = {}\n", total, 2 * model.graph().edge_count());
}

std::string run_json(const Model& model, const RunRecord& run) {
  if (!model.rules().async) return summary_json(model, run.summary, run.policy);
  std::uint64_t total = 0;
  for (std::uint64_t w : run.work) total += w;
  nlohmann::json j = {{"reading", model.rules().variant_name()}, {"complete", run.complete},
                      {"events", run.events},                     {"work", run.work},
                      {"total_work", total},                      {"multiplicity", run.multiplicity}};
  std::vector<std::string> status;
  for (RobotStatus st : run.status)
    status.push_back(st == RobotStatus::terminated ? "terminated" : st == RobotStatus::crashed ? "crashed" : "live");
  j["status"] = status;
  return j.dump();
}

}  // namespace mrdfs
