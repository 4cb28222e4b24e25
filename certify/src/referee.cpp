// The referee (see referee.hpp): one step at a time, robot by robot, with the
// model's own rules (move_robots, arrive, allowed_ports, check_announcement,
// announce) applied in place. What it adds is the bookkeeping of a step
// refereed decision by decision: who acts where, whose turn it is, what was
// announced in which order, and the words of a departure.
#include "mrdfs/certify/referee.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

std::string describe_device(const Model& model, const std::uint8_t* w, Vertex v) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  std::string s = fmt::format("device at vertex {}:", v);
  for (Port p = 0; p < g.degree(v); ++p) {
    std::size_t slot = g.first_slot(v) + p;
    s += fmt::format(" port {} (to {}): {}{} departure{}", p, g.target(v, p).neighbour,
                     (L.flags(w, slot) & kFinished) ? "finished, " : "", L.departures(w, slot),
                     L.departures(w, slot) == 1 ? "" : "s");
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.entrance(w, i, v) == p) s += fmt::format(", original entrance of robot {}", i);
    s += ";";
  }
  std::string visitors;
  for (std::size_t i = 0; i < model.robots(); ++i) {
    Port e = L.entrance(w, i, v);
    if (e == kNotVisited) continue;
    Port left = L.last_left(w, i, v);
    visitors += fmt::format(" robot {} (entered by {}, last left by {})", i,
                            e == kNoEntrance ? std::string("none: root") : "port " + std::to_string(e),
                            left == kNoPort ? std::string("none yet") : "port " + std::to_string(left));
  }
  s += visitors.empty() ? " no robot has been here" : " robots that have been here:" + visitors;
  return s;
}

std::string port_words(Port p) { return p == kNoPort ? "terminate" : "port " + std::to_string(p); }

std::string_view covered_rule_name(CoveredRule rule) {
  switch (rule) {
    case CoveredRule::first_visit: return "first-visit";
    case CoveredRule::return_: return "return";
    case CoveredRule::bounce: return "bounce";
    case CoveredRule::least_used: return "least-used";
    case CoveredRule::tie: return "least-used-tie";
    case CoveredRule::retreat: return "retreat";
    case CoveredRule::terminate: return "terminate";
  }
  MRDFS_UNREACHABLE("unknown rule");
}

std::string covered_rule_line(CoveredRule rule, Algorithm algorithm) {
  const bool tree = algorithm == Algorithm::tree;
  switch (rule) {
    case CoveredRule::first_visit: return tree ? "Algorithm 2 lines 3-4" : "Algorithm 1 lines 6-7";
    case CoveredRule::return_: return tree ? "Algorithm 2 lines 6-7" : "Algorithm 1 lines 9-10";
    case CoveredRule::bounce: return "Algorithm 1 lines 2-3";
    case CoveredRule::least_used: return tree ? "Algorithm 2 lines 9-10" : "Algorithm 1 lines 12-13";
    case CoveredRule::tie: return tree ? "Algorithm 2 line 10" : "Algorithm 1 line 13";
    case CoveredRule::retreat: return tree ? "Algorithm 2 line 12" : "Algorithm 1 line 15";
    case CoveredRule::terminate: return "SEMANTICS.md step 3";
  }
  MRDFS_UNREACHABLE("unknown rule");
}

std::string covered_rule_words(CoveredRule rule, Algorithm algorithm) {
  const std::string line = covered_rule_line(rule, algorithm);
  switch (rule) {
    case CoveredRule::first_visit: return "first visit: the original entrance edge is marked (" + line + ")";
    case CoveredRule::return_: return "return by the edge last left by: it is marked finished (" + line + ")";
    case CoveredRule::bounce: return "bounce: straight back through the edge it came by (" + line + ")";
    case CoveredRule::least_used: return "an eligible edge with the fewest departures (" + line + ")";
    case CoveredRule::tie: return "a tie among least-used eligible edges (" + line + ")";
    case CoveredRule::retreat: return "no eligible edge: back by the original entrance edge (" + line + ")";
    case CoveredRule::terminate: return "no eligible edge at the root: terminate (" + line + ")";
  }
  MRDFS_UNREACHABLE("unknown rule");
}

namespace {

std::string paper_line(const Model& m, int graph_line, int tree_line) {
  return m.rules().algorithm == Algorithm::tree ? fmt::format("Algorithm 2 line {}", tree_line)
                                                : fmt::format("Algorithm 1 line {}", graph_line);
}

// The rule that robot r breaks by announcing p, where allowed[0..n) is what
// the model allows it (p is not among them).
std::string rule_broken(const Model& m, const std::uint8_t* w, RobotId r, Port p, const Port* allowed) {
  const Vertex v = m.layout().vertex(w, r);
  if (p != kNoPort && p >= m.graph().degree(v))
    return "a robot leaves by one of its vertex's ports (SEMANTICS.md, \"World\")";
  const bool some_eligible = allowed[0] != kNoPort && m.eligible_for(w, v, allowed[0], r);
  if (!some_eligible)
    return allowed[0] == kNoPort
               ? std::string("at the root with no eligible edge a robot terminates (SEMANTICS.md step 3)")
               : fmt::format("with no eligible edge a robot returns by its original entrance edge ({})",
                             paper_line(m, 15, 12));
  if (p == kNoPort || !m.eligible_for(w, v, p, r))
    return fmt::format("while some edge is eligible a robot takes an eligible edge ({})", paper_line(m, 12, 9));
  return fmt::format("least-used rule, {}", paper_line(m, 13, 10));
}

std::string allowed_words(const Model& m, const std::uint8_t* w, Vertex v, const Port* allowed, std::size_t n) {
  std::string s;
  for (std::size_t a = 0; a < n; ++a) {
    if (a) s += ", ";
    s += port_words(allowed[a]);
    if (allowed[a] != kNoPort && m.eligible(w, v, allowed[a])) {
      unsigned d = m.layout().departures(w, m.graph().first_slot(v) + allowed[a]);
      s += fmt::format(" ({} departure{})", d, d == 1 ? "" : "s");
    }
  }
  return s;
}

}  // namespace

Referee::Referee(const Model& model)
    : model_(model), world_(model.genesis()), previous_(world_), state_(model.robots(), State::idle),
      joint_move_(model.robots(), kNoPort), arrival_scratch_(model.robots()),
      ready_after_(model.robots(), Arrival::first_visit) {
  const std::size_t k = model.robots();
  record_.from.resize(k);
  record_.moved.resize(k);
  record_.arrival_port.resize(k);
  record_.arrival.resize(k);
}

void Referee::sync_previous() {
  if (!previous_behind_) return;
  if (copy_previous_) {
    previous_ = world_;
  } else {
    // The same announcements in the same order give the same world.
    std::optional<StepViolation> violation = perform_step(
        model_, previous_.data(), pending_choices_, nullptr,
        pending_travel_on_.empty() ? nullptr : pending_travel_on_.data());
    MRDFS_INVARIANT(!violation, "a refereed step does not perform again");
  }
  previous_behind_ = copy_previous_ = false;
}

std::uint32_t Referee::now() const {
  return static_cast<std::uint32_t>(model_.rules().async ? events_ : steps_);
}

std::string Referee::when() const {
  return model_.rules().async ? fmt::format("event {}", now()) : fmt::format("t = {}", now());
}

std::string Referee::reworded(std::string sentence, RobotId r, Vertex v) const {
  const std::string model_words = fmt::format("robot {} at vertex {} at t = {}", r, v, model_.layout().time(world()));
  if (sentence.rfind(model_words, 0) == 0)
    sentence.replace(0, model_words.size(), fmt::format("robot {} at vertex {} at {}", r, v, when()));
  return sentence;
}

void Referee::cover(RobotId r, Port p, Arrival arrival) {
  const std::uint8_t* w = world_.data();
  if (arrival == Arrival::bounce) {
    ++coverage_[CoveredRule::bounce];
    return;
  }
  ++coverage_[arrival == Arrival::return_ ? CoveredRule::return_ : CoveredRule::first_visit];
  switch (choice_kind(model_, w, r, p)) {
    case Choice::explore: {
      ++coverage_[CoveredRule::least_used];
      Port allowed[256];
      if (allowed_ports(model_, w, r, allowed) > 1) ++coverage_[CoveredRule::tie];
      break;
    }
    case Choice::retreat: ++coverage_[CoveredRule::retreat]; break;
    case Choice::terminate: ++coverage_[CoveredRule::terminate]; break;
  }
}

std::optional<RobotId> Referee::begin_step(std::span<const std::uint8_t> travel_on) {
  MRDFS_INVARIANT(!in_step_, "a step is already in progress");
  MRDFS_INVARIANT(!final(), "every robot has terminated");
  sync_previous();
  const WorldLayout& L = model_.layout();
  const std::size_t k = model_.robots();
  std::uint8_t* w = world_.data();
  travel_on_.assign(travel_on.begin(), travel_on.end());
  for (std::size_t i = 0; i < travel_on_.size(); ++i)
    if (travel_on_[i] != 0 && !may_travel_on(model_, w, static_cast<RobotId>(i))) return static_cast<RobotId>(i);
  const bool running = L.phase(w) == Phase::running;
  for (std::size_t i = 0; i < k; ++i) {
    record_.from[i] = L.vertex(w, i);
    record_.moved[i] = running && L.status(w, i) == RobotStatus::active && (travel_on_.empty() || !travel_on_[i])
                           ? L.next_port(w, i)
                           : kNoPort;
  }
  move_robots(model_, w, record_.arrival_port.data(), travel_on_.empty() ? nullptr : travel_on_.data());
  const bool interleaved = model_.rules().interleaved;
  for (std::size_t i = 0; i < k; ++i)
    record_.arrival[i] =
        interleaved ? Arrival::none : arrive(model_, w, static_cast<RobotId>(i), record_.arrival_port[i]);
  // Groups by increasing vertex; robots in increasing id within each.
  std::vector<RobotId> active;
  for (std::size_t i = 0; i < k; ++i) {
    state_[i] = State::idle;
    if (L.status(w, i) == RobotStatus::active && record_.arrival_port[i] != kTravelling)
      active.push_back(static_cast<RobotId>(i));
  }
  std::stable_sort(active.begin(), active.end(),
                   [&](RobotId a, RobotId b) { return L.vertex(w, a) < L.vertex(w, b); });
  groups_.clear();
  for (RobotId r : active) {
    const Vertex v = L.vertex(w, r);
    if (groups_.empty() || groups_.back().vertex != v) groups_.push_back(Group{v, {}, {}});
    (record_.arrival[r] == Arrival::bounce ? groups_.back().bouncers : groups_.back().announcers).push_back(r);
    state_[r] = State::acting;
  }
  record_.choices.clear();
  has_turn_ = false;
  in_step_ = true;
  return std::nullopt;
}

void Referee::turn(RobotId r) {
  MRDFS_INVARIANT(in_step_ && r < state_.size() && state_[r] == State::acting,
                  "a robot's turn comes once per step, only if it acts");
  if (model_.rules().interleaved) {
    MRDFS_INVARIANT(!has_turn_ || state_[turn_] == State::decided,
                    "under interleaved a robot decides before the next one arrives");
    record_.arrival[r] = arrive(model_, world_.data(), r, record_.arrival_port[r]);
  }
  state_[r] = State::turned;
  turn_ = r;
  has_turn_ = true;
}

bool Referee::allows(RobotId r, Port p) const {
  MRDFS_INVARIANT(state_[r] == State::turned, "only a robot whose turn it is decides");
  if (record_.arrival[r] == Arrival::bounce) return p == record_.arrival_port[r];
  Port allowed[256];
  const std::size_t n = allowed_ports(model_, world_.data(), r, allowed);
  return std::find(allowed, allowed + n, p) != allowed + n;
}

std::optional<Departure> Referee::take(RobotId r, Port p) {
  MRDFS_INVARIANT(state_[r] == State::turned, "only a robot whose turn it is decides");
  const WorldLayout& L = model_.layout();
  std::uint8_t* w = world_.data();
  const Vertex v = L.vertex(w, r);
  auto depart = [&](std::string allowed, std::string rule, std::string message) {
    return Departure{now(), r, v, describe_device(model_, w, v), std::move(allowed), std::move(rule),
                     std::move(message)};
  };
  auto record = [&] {
    if (record_.choices.empty() || record_.choices.back().vertex != v) record_.choices.push_back({v, {}, {}});
    record_.choices.back().order.push_back(r);
    record_.choices.back().ports.push_back(p);
  };
  if (record_.arrival[r] == Arrival::bounce) {
    const Port back = record_.arrival_port[r];
    if (p != back)
      return depart(port_words(back) + " (straight back)",
                    "a bounce goes straight back through the edge it came by (Algorithm 1 lines 2-3)",
                    fmt::format("robot {} at vertex {} at {} bounced in through port {} (not the edge it "
                                "last left by) and must go straight back through it, but {}",
                                r, v, when(), back,
                                p == kNoPort ? std::string("terminated") : "took port " + std::to_string(p)));
    cover(r, p, Arrival::bounce);
    if (model_.rules().interleaved) record();
    state_[r] = State::decided;
    return std::nullopt;
  }
  if (std::optional<std::string> refusal = check_announcement(model_, w, r, p)) {
    Port allowed[256];
    const std::size_t n = allowed_ports(model_, w, r, allowed);
    return depart(allowed_words(model_, w, v, allowed, n), rule_broken(model_, w, r, p, allowed),
                  reworded(*refusal, r, v));
  }
  cover(r, p, record_.arrival[r]);
  announce(model_, w, r, p);
  record();
  state_[r] = State::decided;
  return std::nullopt;
}

namespace {

// The rule an event breaks when check_event refuses it (the choose case is
// refereed as an announcement).
std::string event_rule(const Model& m, const Event& e) {
  switch (e.kind) {
    case EventKind::choose:
      return "a robot chooses only when it is ready at a vertex (SEMANTICS.md, \"async\": choose(i))";
    case EventKind::arrive:
      return "a robot arrives only while it is travelling (SEMANTICS.md, \"async\": arrive(i))";
    case EventKind::crash:
      if (m.rules().crash == 0)
        return "only a crash:f reading lets robots crash, and this trace's rules have none (SEMANTICS.md, "
               "\"crash:f\")";
      return fmt::format("crash:{}: at most {} robots crash, each one that has neither terminated nor crashed "
                         "(SEMANTICS.md, \"crash:f\")",
                         m.rules().crash, m.rules().crash);
    case EventKind::erase:
      if (m.rules().erase_finished == 0)
        return "only an erase-finished:m reading lets the adversary clear finished marks, and this trace's rules "
               "have none (SEMANTICS.md, \"erase-finished:m\")";
      return "erase-finished:m: the adversary clears a set finished mark, at most m times in a run and once per "
             "point, while some robot is left to act (SEMANTICS.md, \"erase-finished:m\")";
  }
  MRDFS_UNREACHABLE("unknown event kind");
}

}  // namespace

std::optional<Departure> Referee::event(const Event& e) {
  MRDFS_INVARIANT(model_.rules().async && !in_step_, "events are refereed under async only");
  const WorldLayout& L = model_.layout();
  const Graph& g = model_.graph();
  std::uint8_t* w = world_.data();
  const bool has_robot = e.kind != EventKind::erase && e.robot < model_.robots();
  const Vertex v = e.kind == EventKind::erase ? e.vertex : has_robot ? L.vertex(w, e.robot) : g.root();
  if (std::optional<std::string> refusal = check_event(model_, w, e)) {
    if (e.kind == EventKind::choose && has_robot && L.status(w, e.robot) == RobotStatus::ready) {
      Port allowed[256];
      const std::size_t n = allowed_ports(model_, w, e.robot, allowed);
      return Departure{now(), e.robot, v, describe_device(model_, w, v), allowed_words(model_, w, v, allowed, n),
                       rule_broken(model_, w, e.robot, e.port, allowed), reworded(*refusal, e.robot, v)};
    }
    return Departure{now(), e.robot, v,
                     e.kind == EventKind::erase && v < g.vertex_count() ? describe_device(model_, w, v) : "", "",
                     event_rule(model_, e), *refusal};
  }
  event_arrival_ = Arrival::none;
  event_arrival_port_ = kNoPort;
  bool first_visit = false;
  if (e.kind == EventKind::arrive) {
    const PortTarget& target = g.target(v, L.next_port(w, e.robot));
    event_arrival_port_ = target.back;
    first_visit = L.entrance(w, e.robot, target.neighbour) == kNotVisited;
  }
  if (e.kind == EventKind::choose) cover(e.robot, e.port, ready_after_[e.robot]);
  apply_event(model_, w, e);
  if (e.kind == EventKind::arrive) {
    event_arrival_ = L.status(w, e.robot) == RobotStatus::active ? Arrival::bounce
                     : first_visit                               ? Arrival::first_visit
                                                                 : Arrival::return_;
    if (event_arrival_ != Arrival::bounce) ready_after_[e.robot] = event_arrival_;
  }
  ++events_;
  return std::nullopt;
}

std::optional<Departure> Referee::bounce_answer(RobotId r, Port p) {
  MRDFS_INVARIANT(model_.rules().async && event_arrival_ == Arrival::bounce, "a bounce answer follows a bounce");
  const Port back = event_arrival_port_;
  if (p == back) {
    ++coverage_[CoveredRule::bounce];
    return std::nullopt;
  }
  // The bounce was the last event: it is named by its own index.
  const std::uint32_t index = now() - 1;
  const Vertex v = model_.layout().vertex(world(), r);
  return Departure{index, r, v, describe_device(model_, world(), v), port_words(back) + " (straight back)",
                   "a bounce goes straight back through the edge it came by (Algorithm 1 lines 2-3)",
                   fmt::format("robot {} at vertex {} at event {} bounced in through port {} (not the edge it last "
                               "left by) and must go straight back through it, but {}",
                               r, v, index, back,
                               p == kNoPort ? std::string("terminated") : "took port " + std::to_string(p))};
}

std::optional<Departure> Referee::fault(const Event& e) {
  MRDFS_INVARIANT(!model_.rules().async && !in_step_, "faults between steps are for the synchronous readings");
  MRDFS_INVARIANT(e.kind == EventKind::crash || e.kind == EventKind::erase, "a fault is a crash or an erasure");
  const WorldLayout& L = model_.layout();
  std::uint8_t* w = world_.data();
  const Vertex v = e.kind == EventKind::erase ? e.vertex : e.robot < model_.robots() ? L.vertex(w, e.robot) : 0;
  auto depart = [&](std::string message) {
    return Departure{steps_ == 0 ? 0 : static_cast<std::uint32_t>(steps_ - 1), e.robot, v, "", "",
                     event_rule(model_, e), std::move(message)};
  };
  const std::string what = e.kind == EventKind::crash ? fmt::format("robot {} cannot crash", e.robot)
                                                      : std::string("no erasure is possible");
  if (L.phase(w) != Phase::running)
    return depart(what + " before time 0's announcements: faults come after a step's choices (time 0's included) "
                         "and before the next step's move");
  if (e.kind == EventKind::erase && erased_before_step_)
    return depart("a second erasure before the same step: at most one erasure per point");
  if (std::optional<std::string> refusal = check_event(model_, w, e)) return depart(*refusal);
  sync_previous();
  StepFaults faults;
  if (e.kind == EventKind::crash) {
    faults.crashed.push_back(e.robot);
    crashed_before_step_.push_back(e.robot);
  } else {
    faults.erased_slot = static_cast<std::uint32_t>(model_.graph().first_slot(e.vertex) + e.port);
    erased_before_step_ = true;
  }
  apply_faults(model_, w, faults);
  previous_ = world_;  // the next step starts from the world after its faults
  ++events_;
  return std::nullopt;
}

void Referee::end_step() {
  MRDFS_INVARIANT(in_step_, "no step is in progress");
  const WorldLayout& L = model_.layout();
  for (std::size_t i = 0; i < state_.size(); ++i) {
    MRDFS_INVARIANT(state_[i] == State::idle || state_[i] == State::decided, "a robot has not decided");
    joint_move_[i] = L.status(world_.data(), i) != RobotStatus::active ? kNoPort
                     : record_.arrival_port[i] == kTravelling         ? kTravelling
                                                                      : L.next_port(world_.data(), i);
  }
  record_.time = L.time(world_.data());
  crashed_before_step_.clear();
  erased_before_step_ = false;
  pending_choices_ = record_.choices;
  pending_travel_on_ = travel_on_;
  previous_behind_ = true;
  copy_previous_ = false;
  in_step_ = false;
  ++steps_;
}

void Referee::restart_step() {
  MRDFS_INVARIANT(in_step_, "no step is in progress");
  world_ = previous_;
  in_step_ = false;
  begin_step(std::vector<std::uint8_t>(travel_on_));
}

void Referee::adopt(std::span<const std::uint8_t> successor) {
  MRDFS_INVARIANT(in_step_ && successor.size() == world_.size(), "a successor of the world before the step");
  std::copy(successor.begin(), successor.end(), world_.begin());
  // The arrivals, for the record (they do not depend on the order).
  World scratch = previous_;
  std::vector<Arrival> arrivals(model_.robots());
  move_robots(model_, scratch.data(), arrival_scratch_.data(), travel_on_.empty() ? nullptr : travel_on_.data());
  for (std::size_t i = 0; i < arrivals.size(); ++i)
    arrivals[i] = arrive(model_, scratch.data(), static_cast<RobotId>(i), arrival_scratch_[i]);
  record_.arrival = std::move(arrivals);
  record_.choices.clear();
  for (std::size_t i = 0; i < state_.size(); ++i)
    if (state_[i] != State::idle) state_[i] = State::decided;
  end_step();
  copy_previous_ = true;
}

}  // namespace mrdfs
