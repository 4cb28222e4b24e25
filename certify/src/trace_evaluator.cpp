// The trace evaluator (see trace_evaluator.hpp), certify_trace and
// replay_trace.
//
// A step line without recorded announcements is decided vertex by vertex:
// is there an announcement order in which every robot there may take the
// port the line gives it? Under the rules where announcements at a vertex
// change nothing but departure counts (every rule but `interleaved`, and the
// seeded faults most-used and others-entrances-eligible), a greedy search is
// complete: take any robot whose port is allowed now, until none is left.
// (If some order works and robot a's port p is allowed now, moving the first
// robot of that order that takes p, or a itself, to the front gives another
// order that works: raising p earlier keeps every other least-used port
// least used.) Under the others the robots are tried in increasing id, and
// if that fails the step is decided by the successor enumerator; only then
// is a whole world copied. Where no order works the culprit is the first
// robot, in increasing id, whose port is not allowed at the first such vertex.
#include "mrdfs/certify/trace_evaluator.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "mrdfs/certify/certify.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs {

namespace {

std::string moves_text(std::span<const Port> moves) {
  std::string s = "[";
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (i) s += ", ";
    s += moves[i] == kNoPort ? std::string("null") : moves[i] == kTravelling ? std::string("travel") : std::to_string(moves[i]);
  }
  return s + "]";
}

std::string times_text(std::span<const std::uint32_t> times) {
  std::string s = "[";
  for (std::size_t i = 0; i < times.size(); ++i) s += (i ? ", " : "") + std::to_string(times[i]);
  return s + "]";
}

// Rules under which the order of announcements at a vertex only matters
// through departure counts, so that the greedy search is complete.
bool order_only_counts(const Rules& rules) {
  return !rules.interleaved && rules.mutation != Mutation::most_used &&
         rules.mutation != Mutation::others_entrances_eligible;
}

constexpr const char* kTerminatedRule = "a robot that has terminated never moves again (SEMANTICS.md)";

}  // namespace

TraceEvaluator::TraceEvaluator(const Model& model, std::span<const checker::Property* const> properties)
    : model_(model), referee_(model), monitor_(model, properties, referee_.world()) {
  observes_steps_ = monitor_.observes_steps();
  if (!order_only_counts(model.rules()) && !model.rules().async) enumerator_.emplace(model);
  work_.assign(model.robots(), 0);
}

std::optional<Departure> TraceEvaluator::step(const TraceStep& line) {
  MRDFS_INVARIANT(!spent_, "the evaluator is used after a departure");
  MRDFS_INVARIANT(line.moves.size() == model_.robots(), "a step line has one move per robot");
  MRDFS_INVARIANT(!model_.rules().async, "the reader gives async traces no step lines");
  const WorldLayout& L = model_.layout();
  const std::uint8_t* w = referee_.world();
  spent_ = true;  // until the line conforms
  const bool crashes = model_.rules().crash > 0;
  if (referee_.final())
    return Departure{line.time, 0, model_.graph().root(), "", "no further step", kTerminatedRule,
                     fmt::format("every robot has terminated{} by t = {}, but the trace goes on with t = {}",
                                 crashes ? " or crashed" : "", model_.exploration_time(w), line.time)};
  // The step lines count from t = 0 (without a clock, under erase-finished, too).
  const std::uint32_t now = static_cast<std::uint32_t>(referee_.steps());
  if (line.time != now)
    return Departure{line.time, 0, model_.graph().root(), "", fmt::format("t = {}", now),
                     "a trace has one step line per time step, from t = 0 (docs/trace-format.md)",
                     fmt::format("the step line says t = {}, but the model is at t = {} here", line.time, now)};
  for (std::size_t i = 0; i < model_.robots(); ++i)
    if (L.status(w, i) != RobotStatus::active && line.moves[i] != kNoPort) {
      if (L.status(w, i) == RobotStatus::crashed)
        return Departure{now, static_cast<RobotId>(i), L.vertex(w, i), "", "no move (null)",
                         "a robot that has crashed stops forever where it is (SEMANTICS.md, \"crash:f\")",
                         fmt::format("robot {} crashed at vertex {}, but at t = {} the trace has it take port {}", i,
                                     L.vertex(w, i), now, line.moves[i])};
      return Departure{now, static_cast<RobotId>(i), L.vertex(w, i), "", "no move (null)", kTerminatedRule,
                       fmt::format("robot {} terminated at vertex {} at t = {}, but at t = {} the trace has it "
                                   "take port {}",
                                   i, L.vertex(w, i), L.finish_time(w, i), now, line.moves[i])};
    }
  std::vector<RobotId> crashed(referee_.crashed_before_step().begin(), referee_.crashed_before_step().end());
  // durations:D: the robots the line keeps on their way ("travel").
  std::vector<std::uint8_t> travel_on;
  if (model_.rules().durations != 0)
    for (Port p : line.moves) travel_on.push_back(p == kTravelling ? 1 : 0);
  if (std::optional<RobotId> r = referee_.begin_step(travel_on))
    return Departure{now, *r, L.vertex(w, *r), "", "its arrival",
                     "a traversal takes 1 to D time units (SEMANTICS.md, \"durations:D\")",
                     fmt::format("robot {} is still on its way at t = {}, but its traversal has taken {} time units "
                                 "and durations:{} allows at most {}",
                                 *r, now, L.travelled(w, *r) + 1, model_.rules().durations,
                                 model_.rules().longest_traversal())};
  if (std::optional<Departure> d = line.choices ? recorded_step(line) : free_step(line)) return d;
  // The joint move the announcements gave must be the one the line records.
  std::span<const Port> made = referee_.joint_move();
  for (std::size_t i = 0; i < made.size(); ++i)
    if (made[i] != line.moves[i]) {
      const Vertex v = L.vertex(referee_.world(), i);
      return Departure{now, static_cast<RobotId>(i), v, "", port_words(made[i]),
                       "a step line's moves are the joint move its recorded announcements give "
                       "(docs/trace-format.md)",
                       fmt::format("at t = {} the recorded announcements give the joint move {}, but the trace "
                                   "records {}: robot {} at vertex {} announced {}, its move says {}",
                                   now, moves_text(made), moves_text(line.moves), i, v, port_words(made[i]),
                                   port_words(line.moves[i]))};
    }
  for (std::size_t i = 0; i < made.size(); ++i)
    if (referee_.record().moved[i] != kNoPort) ++work_[i];
  if (observes_steps_) {
    // As the search records it: a robot that crashed before the step is kCrashed in its joint move.
    std::vector<Port> move(made.begin(), made.end());
    for (RobotId r : crashed) move[r] = kCrashed;
    monitor_.step(faulted_ ? before_faults_.data() : referee_.previous(), move, referee_.world());
  }
  faulted_ = false;
  spent_ = false;
  return std::nullopt;
}

std::optional<Departure> TraceEvaluator::event(const TraceEvent& line) {
  MRDFS_INVARIANT(!spent_, "the evaluator is used after a departure");
  spent_ = true;  // until the line conforms
  const Event& e = line.event;
  const std::size_t bytes = model_.layout().bytes;
  if (!model_.rules().async) {
    MRDFS_INVARIANT(e.kind == EventKind::crash || e.kind == EventKind::erase, "the reader allows only faults here");
    if (!faulted_ && observes_steps_) before_faults_.assign(referee_.world(), referee_.world() + bytes);
    if (std::optional<Departure> d = referee_.fault(e)) return d;
    faulted_ = true;
    spent_ = false;
    return std::nullopt;
  }
  if (observes_steps_) before_.assign(referee_.world(), referee_.world() + bytes);
  if (std::optional<Departure> d = referee_.event(e)) return d;
  if (e.kind == EventKind::arrive) ++work_[e.robot];
  if (observes_steps_) monitor_.event(before_.data(), e, referee_.world());
  spent_ = false;
  return std::nullopt;
}

void TraceEvaluator::mark_loop() {
  loop_world_.assign(referee_.world(), referee_.world() + model_.layout().bytes);
}

std::optional<Departure> TraceEvaluator::close_loop(const TraceLoop& marker) {
  MRDFS_INVARIANT(!spent_ && !loop_world_.empty(), "a loop closes after its marker");
  const WorldLayout& L = model_.layout();
  const std::uint8_t* w = referee_.world();
  if (std::equal(loop_world_.begin(), loop_world_.end(), w)) return std::nullopt;
  spent_ = true;
  constexpr const char* rule =
      "a lasso's loop returns to the world where it began, so that it repeats forever (docs/trace-format.md)";
  for (std::size_t i = 0; i < model_.robots(); ++i) {
    const std::uint8_t* then = loop_world_.data();
    if (L.vertex(then, i) != L.vertex(w, i) || L.status(then, i) != L.status(w, i) ||
        L.next_port(then, i) != L.next_port(w, i))
      return Departure{0, static_cast<RobotId>(i), L.vertex(w, i), "", "", rule,
                       fmt::format("the loop that begins at line {} does not return to the world where it began: "
                                   "robot {} was at vertex {} there and is at vertex {} at its end",
                                   marker.line, i, L.vertex(then, i), L.vertex(w, i))};
  }
  const Graph& g = model_.graph();
  Vertex v = 0;
  for (Vertex u = 0; u < g.vertex_count(); ++u)
    for (Port p = 0; p < g.degree(u); ++p) {
      const std::size_t slot = g.first_slot(u) + p;
      if (L.flags(loop_world_.data(), slot) != L.flags(w, slot) ||
          L.departures(loop_world_.data(), slot) != L.departures(w, slot)) {
        v = u;
        u = static_cast<Vertex>(g.vertex_count() - 1);
        break;
      }
    }
  return Departure{0, 0, v, describe_device(model_, w, v), "", rule,
                   fmt::format("the loop that begins at line {} does not return to the world where it began: the "
                               "robots stand where they stood, but the devices (first at vertex {}) or the fault "
                               "budgets differ",
                               marker.line, v)};
}

std::optional<Departure> TraceEvaluator::recorded_step(const TraceStep& line) {
  const WorldLayout& L = model_.layout();
  const std::size_t k = model_.robots();
  const std::vector<Referee::Group>& groups = referee_.groups();
  const std::uint32_t now = L.time(referee_.world());
  auto misplaced = [&](RobotId r, Vertex listed, std::string why) {
    return Departure{now, r, listed, "", "", "the recorded announcements list each robot that must announce, once, "
                     "at its vertex (docs/trace-format.md)",
                     fmt::format("robot {} announces at vertex {} at t = {}, but {}", r, listed, now, why)};
  };
  auto why_not_here = [&](RobotId r, Vertex listed) -> std::string {
    if (r >= k) return fmt::format("there is no robot {} (k = {})", r, k);
    const std::uint8_t* w = referee_.world();
    if (L.status(w, r) != RobotStatus::active) return "it has terminated";
    if (L.vertex(w, r) != listed) return fmt::format("it stands at vertex {}", L.vertex(w, r));
    if (referee_.arrival(r) == Arrival::bounce)
      return "it bounced in and goes straight back without announcing (Algorithm 1 lines 2-3)";
    return "it is listed twice";
  };
  // The recorded announcements of each group, by vertex.
  std::vector<const VertexChoices*> recorded(groups.size(), nullptr);
  for (const VertexChoices& vc : *line.choices) {
    MRDFS_INVARIANT(vc.order.size() == vc.ports.size(), "the reader checks order and ports");
    auto g = std::lower_bound(groups.begin(), groups.end(), vc.vertex,
                              [](const Referee::Group& a, Vertex v) { return a.vertex < v; });
    if (g == groups.end() || g->vertex != vc.vertex) {
      if (vc.order.empty()) continue;
      return misplaced(vc.order[0], vc.vertex, why_not_here(vc.order[0], vc.vertex));
    }
    const std::size_t index = static_cast<std::size_t>(g - groups.begin());
    if (recorded[index] != nullptr)
      return misplaced(vc.order.empty() ? 0 : vc.order[0], vc.vertex,
                       fmt::format("vertex {} is listed twice in the announcements", vc.vertex));
    recorded[index] = &vc;
  }
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Referee::Group& g = groups[gi];
    for (RobotId b : g.bouncers) {
      referee_.turn(b);
      if (std::optional<Departure> d = referee_.take(b, line.moves[b])) return d;
    }
    if (const VertexChoices* vc = recorded[gi])
      for (std::size_t j = 0; j < vc->order.size(); ++j) {
        const RobotId r = vc->order[j];
        if (std::find(g.announcers.begin(), g.announcers.end(), r) == g.announcers.end() || referee_.decided(r))
          return misplaced(r, g.vertex, why_not_here(r, g.vertex));
        referee_.turn(r);
        if (std::optional<Departure> d = referee_.take(r, vc->ports[j])) return d;
      }
    for (RobotId r : g.announcers)
      if (!referee_.decided(r))
        return Departure{now, r, g.vertex, describe_device(model_, referee_.world(), g.vertex), "",
                         "the recorded announcements list each robot that must announce (docs/trace-format.md)",
                         fmt::format("robot {} at vertex {} at t = {} must announce, but no announcement lists it",
                                     r, g.vertex, now)};
  }
  referee_.end_step();
  return std::nullopt;
}

bool TraceEvaluator::try_order(const Referee::Group& g, std::span<const RobotId> order, std::span<const Port> moves) {
  for (RobotId b : g.bouncers) {
    referee_.turn(b);
    if (!referee_.allows(b, moves[b]) || referee_.take(b, moves[b])) return false;
  }
  for (RobotId r : order) {
    referee_.turn(r);
    if (!referee_.allows(r, moves[r]) || referee_.take(r, moves[r])) return false;
  }
  return true;
}

bool TraceEvaluator::greedy(const Referee::Group& g, std::span<const Port> moves, std::vector<RobotId>& order) {
  order.clear();
  for (RobotId b : g.bouncers) {
    referee_.turn(b);
    if (!referee_.allows(b, moves[b]) || referee_.take(b, moves[b])) return false;
  }
  std::vector<RobotId> pending = g.announcers;
  for (RobotId r : pending) referee_.turn(r);  // no arrival happens at a turn outside interleaved
  while (!pending.empty()) {
    std::size_t kept = 0;
    for (RobotId r : pending) {
      if (referee_.allows(r, moves[r])) {
        MRDFS_INVARIANT(!referee_.take(r, moves[r]), "an allowed decision is taken");
        order.push_back(r);
      } else {
        pending[kept++] = r;
      }
    }
    if (kept == pending.size()) return false;
    pending.resize(kept);
  }
  return true;
}

void TraceEvaluator::redo(std::size_t groups, std::span<const Port> moves,
                          const std::vector<std::vector<RobotId>>& found) {
  for (std::size_t gi = 0; gi < groups; ++gi)
    MRDFS_INVARIANT(try_order(referee_.groups()[gi], found[gi], moves), "an order that worked works again");
}

std::optional<Departure> TraceEvaluator::blame(std::size_t group_index, std::span<const Port> moves,
                                               const std::vector<std::vector<RobotId>>& found) {
  referee_.restart_step();
  redo(group_index, moves, found);
  const Referee::Group& g = referee_.groups()[group_index];
  for (RobotId b : g.bouncers) {
    referee_.turn(b);
    if (std::optional<Departure> d = referee_.take(b, moves[b])) return d;
  }
  for (RobotId r : g.announcers) {
    referee_.turn(r);
    if (std::optional<Departure> d = referee_.take(r, moves[r])) return d;
  }
  MRDFS_UNREACHABLE("no announcement order allows the moves, but increasing id does");
}

std::optional<Departure> TraceEvaluator::free_step(const TraceStep& line) {
  std::span<const Port> moves = line.moves;
  const std::size_t groups = referee_.groups().size();
  std::vector<std::vector<RobotId>> found(groups);
  if (!enumerator_) {
    for (std::size_t gi = 0; gi < groups; ++gi)
      if (!greedy(referee_.groups()[gi], moves, found[gi])) return blame(gi, moves, found);
    referee_.end_step();
    return std::nullopt;
  }
  // Increasing id first: the common case, in place.
  std::size_t gi = 0;
  for (; gi < groups; ++gi) {
    const Referee::Group& g = referee_.groups()[gi];
    if (!try_order(g, g.announcers, moves)) break;
    found[gi] = g.announcers;
  }
  if (gi == groups) {
    referee_.end_step();
    return std::nullopt;
  }
  // Some other order, perhaps: the enumerator decides, from the world before the step.
  World successor(model_.layout().bytes);
  if (enumerator_->find(referee_.previous(), moves, successor.data())) {
    referee_.adopt(successor);
    return std::nullopt;
  }
  // No order works at some vertex: find the first such vertex, trying every
  // order at each (at most 8! per vertex; beyond, increasing id decides).
  for (; gi < groups; ++gi) {
    std::vector<RobotId> order = referee_.groups()[gi].announcers;
    bool works = false;
    std::size_t tries = 0;
    do {
      referee_.restart_step();
      redo(gi, moves, found);
      works = try_order(referee_.groups()[gi], order, moves);
    } while (!works && ++tries < 40320 && std::next_permutation(order.begin(), order.end()));
    if (!works) return blame(gi, moves, found);
    found[gi] = order;
  }
  MRDFS_UNREACHABLE("the enumerator refuses a joint move that announcement orders give");
}

std::optional<Departure> TraceEvaluator::end(const TraceEnd& line) {
  MRDFS_INVARIANT(!spent_, "the evaluator is used after a departure");
  const WorldLayout& L = model_.layout();
  const std::uint8_t* w = referee_.world();
  spent_ = true;
  constexpr const char* rule = "the end line records how the execution ended (docs/trace-format.md)";
  for (std::size_t i = 0; i < model_.robots(); ++i)
    if (model_.live(w, i))
      return Departure{L.time(w), static_cast<RobotId>(i), L.vertex(w, i), "", "", rule,
                       fmt::format("the end line says the execution is over, but robot {} has not terminated "
                                   "(it is at vertex {} at t = {})",
                                   i, L.vertex(w, i), L.time(w))};
  if (!model_.rules().timed()) {
    MRDFS_INVARIANT(line.work.size() == model_.robots(), "the reader checks work");
    for (std::size_t i = 0; i < work_.size(); ++i)
      if (line.work[i] != work_[i])
        return Departure{0, static_cast<RobotId>(i), L.vertex(w, i), "",
                         fmt::format("work [{}]", fmt::join(work_, ", ")), rule,
                         fmt::format("the end line's work [{}] says robot {} traversed {} edges, but it traversed {}",
                                     fmt::join(line.work, ", "), i, line.work[i], work_[i])};
    spent_ = false;
    return std::nullopt;
  }
  MRDFS_INVARIANT(line.finish_times.size() == model_.robots(), "the reader checks finish_times");
  std::vector<std::uint32_t> finish(model_.robots());
  for (std::size_t i = 0; i < finish.size(); ++i) finish[i] = L.finish_time(w, i);
  for (std::size_t i = 0; i < finish.size(); ++i)
    if (line.finish_times[i] != finish[i])
      return Departure{L.time(w), static_cast<RobotId>(i), L.vertex(w, i), "",
                       fmt::format("finish_times {}", times_text(finish)), rule,
                       fmt::format("the end line's finish_times {} say robot {} finished at {}, but it "
                                   "terminated at t = {} (finish_times {})",
                                   times_text(line.finish_times), i, line.finish_times[i], finish[i],
                                   times_text(finish))};
  const std::uint32_t tc = model_.exploration_time(w);
  if (line.exploration_time != tc) {
    std::size_t last = static_cast<std::size_t>(std::max_element(finish.begin(), finish.end()) - finish.begin());
    return Departure{L.time(w), static_cast<RobotId>(last), L.vertex(w, last), "",
                     fmt::format("exploration_time {}", tc), rule,
                     fmt::format("the end line says exploration_time {}, but the last robot (robot {}) "
                                 "terminated at t = {}",
                                 line.exploration_time, last, tc)};
  }
  spent_ = false;
  return std::nullopt;
}

std::vector<checker::ExecutionVerdict> TraceEvaluator::claims() {
  MRDFS_INVARIANT(!spent_, "claims are evaluated only on a conforming trace");
  spent_ = true;
  return monitor_.finish(referee_.world(), complete(), referee_.steps());
}

TraceCertificate evaluate_trace(const Model& model, const Trace& trace,
                                std::span<const checker::Property* const> properties, const StepObserver& observe,
                                const EventObserver& observe_event) {
  TraceCertificate c;
  TraceEvaluator evaluator(model, properties);
  World before;
  // The lines in the order they were read: before step s, the events whose steps_before is s.
  std::size_t next_event = 0;
  bool marked = false;
  auto at_loop = [&] {
    if (trace.loop && !marked && trace.loop->steps == c.steps_checked && trace.loop->events == c.events_checked) {
      evaluator.mark_loop();
      marked = true;
    }
  };
  auto events_until = [&](std::size_t steps_before) -> bool {
    for (; next_event < trace.events.size() && trace.events[next_event].steps_before <= steps_before; ++next_event) {
      at_loop();
      const TraceEvent& line = trace.events[next_event];
      if (observe_event) before.assign(evaluator.referee().world(), evaluator.referee().world() + model.layout().bytes);
      if (std::optional<Departure> d = evaluator.event(line)) {
        c.departure = std::move(d);
        c.departure_line = line.line;
        return false;
      }
      ++c.events_checked;
      if (observe_event) observe_event(line.event, before.data(), evaluator.referee().world());
    }
    return true;
  };
  for (const TraceStep& step : trace.steps) {
    if (!events_until(c.steps_checked)) return c;
    at_loop();
    if (std::optional<Departure> d = evaluator.step(step)) {
      c.departure = std::move(d);
      c.departure_line = step.line;
      return c;
    }
    ++c.steps_checked;
    if (observe) observe(evaluator.referee().record(), evaluator.referee().world());
  }
  if (!events_until(trace.steps.size())) return c;
  if (trace.loop) {
    MRDFS_INVARIANT(marked, "the reader puts a loop marker before a line");
    if (std::optional<Departure> d = evaluator.close_loop(*trace.loop)) {
      c.departure = std::move(d);
      c.departure_line = trace.loop->line;
      return c;
    }
    c.lasso = true;
  }
  if (trace.end)
    if (std::optional<Departure> d = evaluator.end(*trace.end)) {
      c.departure = std::move(d);
      c.departure_line = trace.end->line;
      return c;
    }
  c.conforms = true;
  c.complete = evaluator.complete();
  c.claims = evaluator.claims();
  c.last.assign(evaluator.referee().world(), evaluator.referee().world() + model.layout().bytes);
  return c;
}

TraceCertificate certify_trace(const Model& model, const Trace& trace,
                               std::span<const checker::Property* const> properties) {
  return evaluate_trace(model, trace, properties);
}

Replay replay_trace(const Model& model, const Trace& trace, const std::string& source, const StepObserver& observe,
                    const EventObserver& observe_event) {
  Replay replay;
  TraceCertificate c = evaluate_trace(model, trace, {}, observe, observe_event);
  if (c.departure)
    throw InputError(fmt::format("{}:{}: {} ({})", source, c.departure_line, c.departure->message,
                                 c.departure->rule));
  replay.complete = c.complete;
  replay.lasso = c.lasso;
  replay.steps = c.steps_checked;
  replay.events = c.events_checked;
  replay.last = std::move(c.last);
  return replay;
}

}  // namespace mrdfs
