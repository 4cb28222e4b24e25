// What the timed and the untimed search share (see engine.hpp).
#include "engine.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "mrdfs/checker/pool.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

Engine::Engine(const Model& model, std::span<const Property* const> properties, const SearchOptions& options)
    : model_(model),
      properties_(properties),
      options_(options),
      layout_(model, properties, options.exact_monitors) {
  for (std::size_t p = 0; p < properties.size(); ++p)
    if (layout_.slots[p].applies && properties[p]->observes_steps()) step_properties_.push_back(p);
  // Partial-order reduction (persistent_set()). Its independence argument
  // needs marks that only accumulate: not under erasures, nor under the
  // seeded faults that clear a record (retreat-forgets) or leave the root
  // again for ever (never-terminate); the other seeded faults keep it.
  // Under crash:f it is not used at all: before the budget is spent a crash
  // may come between any two events, and after it every world is also
  // reached straight from a fully expanded one by its crash, so it saved no
  // state and only lost the count (docs/checker.md). A claim whose event()
  // may read the whole world (EventFootprint::world) switches it off.
  const Mutation mutation = model.rules().mutation;
  por_ = model.rules().async && options.reductions.partial_order && model.rules().erase_finished == 0 &&
         model.rules().crash == 0 && mutation != Mutation::retreat_forgets && mutation != Mutation::never_terminate;
  for (std::size_t p : step_properties_) {
    const EventFootprint footprint = properties[p]->event_footprint();
    if (footprint == EventFootprint::world) por_ = false;
    if (footprint == EventFootprint::device) device_observers_.push_back(p);
  }
  // durations:D: a traversal takes up to D steps of time, so the default horizon is D times longer.
  horizon_ = options.limits.max_time != 0
                 ? options.limits.max_time
                 : (16 * std::uint64_t{model.graph().edge_count()} + 64) * model.rules().longest_traversal();
  const std::size_t workers = options.pool ? options.pool->workers() : std::max<std::size_t>(1, options.threads);
  contexts_.resize(std::max(workers, options.worker + 1));
}

Engine::~Engine() = default;

Engine::Context& Engine::context(std::size_t worker) {
  std::unique_ptr<Context>& slot = contexts_.at(worker);
  if (!slot) {
    slot = std::make_unique<Context>();
    if (model_.rules().async)
      slot->events = std::make_unique<EventEnumerator>(model_);
    else
      slot->steps = std::make_unique<SuccessorEnumerator>(model_, options_.enumeration);
    const bool automorphisms = options_.reductions.automorphisms;
    slot->canon = std::make_unique<Canonicalizer>(model_, layout_, properties_, options_.reductions.robot_symmetry,
                                                  automorphisms, options_.automorphism_generators);
    slot->full.resize(layout_.bytes);
    slot->canonical.resize(layout_.bytes);
    slot->scratch.resize(layout_.bytes);
  }
  return *slot;
}

void Engine::genesis_state(std::uint8_t* out) const {
  World g = model_.genesis();
  std::memset(out, 0, layout_.bytes);
  std::memcpy(out, g.data(), g.size());
  for (std::size_t p = 0; p < properties_.size(); ++p)
    if (layout_.slots[p].applies) properties_[p]->start(model_, out, layout_.monitor(out, p, exact()));
}

namespace {

constexpr std::uint8_t kArrives = 1, kEnters = 2;

// Where one robot may still act, whatever the others do (an
// over-approximation; Engine::persistent_set): the vertices where it may
// still be ready to choose, and the port slots through which it may still
// arrive (kArrives), and among them those through which it may enter a vertex
// from another (kEnters; a way back after a bounce, or a retreat into a
// vertex it left, is no entry). Without erasures (and under the seeded faults the reduction
// allows) marks only accumulate, so a port not eligible for the robot now
// never is again, and its retreat edges are fixed once it has visited.
class Reach {
 public:
  Reach(const Model& model, const std::uint8_t* w, std::size_t robot, std::uint8_t* choose, std::uint8_t* arrive)
      : model_(model), L_(model.layout()), g_(model.graph()), w_(w), robot_(robot), choose_(choose), arrive_(arrive) {
    std::memset(choose_, 0, L_.vertices);
    std::memset(arrive_, 0, L_.slots);
  }

  // The robot stands ready at v.
  void ready_at(Vertex v) { mark_ready(v); }

  // The robot leaves (or is travelling from) a through port p.
  void travel(Vertex a, Port p) {
    const PortTarget& t = g_.target(a, p);
    const Vertex b = t.neighbour;
    arrive_[g_.first_slot(b) + t.back] = kArrives | kEnters;
    const Port entrance = L_.entrance(w_, robot_, b);
    const bool visited = entrance != kNotVisited;
    const bool bounce = model_.rules().algorithm == Algorithm::graph && visited && t.back != L_.last_left(w_, robot_, b);
    if (!bounce || model_.rules().mutation == Mutation::bounce_chooses) mark_ready(b);
    // A first visit is left again, for good, back through this edge; a
    // bounce comes back through it at once.
    if (!visited || bounce) {
      arrive_[g_.first_slot(a) + p] |= kArrives;
      mark_ready(a);
    }
    if (bounce) mark_ready(b);
  }

  // Closes the sets over every edge the robot may take from a vertex where
  // it may be ready: an edge eligible for it now, or its retreat edge (for
  // a vertex it has not visited yet, that is the edge it first arrives by,
  // whose other end is in the set already).
  void close() {
    while (!queue_.empty()) {
      const Vertex x = queue_.back();
      queue_.pop_back();
      const Port retreat = retreat_edge(x);
      for (Port p = 0; p < g_.degree(x); ++p) {
        if (p != retreat && !model_.eligible_for(w_, x, p, robot_)) continue;
        const PortTarget& t = g_.target(x, p);
        arrive_[g_.first_slot(t.neighbour) + t.back] = kArrives | kEnters;
        arrive_[g_.first_slot(x) + p] |= kArrives;  // back after a bounce, or after a retreat from there
        mark_ready(t.neighbour);
      }
    }
  }

 private:
  void mark_ready(Vertex v) {
    if (choose_[v]) return;
    choose_[v] = 1;
    queue_.push_back(v);
  }
  // The robot's retreat edge at x if it is fixed now, else kNoPort.
  Port retreat_edge(Vertex x) const {
    if (x == g_.root()) return kNoPort;
    if (model_.rules().algorithm == Algorithm::tree) {
      for (Port p = 0; p < g_.degree(x); ++p)
        if (L_.flags(w_, g_.first_slot(x) + p) & kVertexEntrance) return p;
      return kNoPort;
    }
    const Port e = L_.entrance(w_, robot_, x);
    return e < g_.degree(x) ? e : kNoPort;
  }

  const Model& model_;
  const WorldLayout& L_;
  const Graph& g_;
  const std::uint8_t* w_;
  std::size_t robot_;
  std::uint8_t* choose_;
  std::uint8_t* arrive_;
  std::vector<Vertex> queue_;
};

// What a robot's enabled events touch: nothing another robot may ever see (a
// retreat or a termination, forced for good), the device at its vertex (a
// choice among eligible edges), or its edge's far end (an arrival).
struct Footprint {
  enum Kind : std::uint8_t { none, choose, arrive } kind = none;
  Vertex vertex = 0;
  Port port = kNoPort;  // arrive: the port it arrives by
  std::size_t events = 1;
};

}  // namespace

bool Engine::persistent_set(Context& c, const std::uint8_t* w) const {
  const WorldLayout& L = model_.layout();
  const Graph& g = model_.graph();
  const std::size_t k = L.robots, n = L.vertices, slots = L.slots;
  std::size_t live = 0;
  for (std::size_t i = 0; i < k; ++i) live += model_.live(w, i);
  if (live < 2) return false;
  c.persistent.assign(k, 0);
  c.may_choose.resize(k * n);
  c.may_arrive.resize(k * slots);
  c.conflicts.assign(k * k, 0);
  std::vector<Footprint> foot(k);
  Port allowed[256];
  for (std::size_t i = 0; i < k; ++i) {
    if (!model_.live(w, i)) continue;
    const RobotId r = static_cast<RobotId>(i);
    const Vertex at = L.vertex(w, i);
    Reach reach(model_, w, i, &c.may_choose[i * n], &c.may_arrive[i * slots]);
    Footprint& f = foot[i];
    if (L.status(w, i) == RobotStatus::ready) {
      f.events = allowed_ports(model_, w, r, allowed);
      if (f.events == 1 && choice_kind(model_, w, r, allowed[0]) != Choice::explore) {
        // No edge is eligible at v, and none becomes eligible again: the
        // choice is the same whatever the others do, and it writes only the
        // robot's own memory and its own "last left" (no claim reads them).
        f.kind = Footprint::none;
        if (allowed[0] != kNoPort) reach.travel(at, allowed[0]);
      } else {
        f.kind = Footprint::choose;
        f.vertex = at;
        reach.ready_at(at);
      }
    } else {
      const PortTarget& t = g.target(at, L.next_port(w, i));
      f.kind = Footprint::arrive;
      f.vertex = t.neighbour;
      f.port = t.back;
      reach.travel(at, L.next_port(w, i));
    }
    reach.close();
  }
  const bool unsound = options_.unsound_independence_for_tests;
  // conflicts[i * k + j]: an enabled event of i may not commute with some
  // event j may still make (and so j must be in any persistent set with i).
  for (std::size_t i = 0; i < k; ++i) {
    if (!model_.live(w, i) || foot[i].kind == Footprint::none) continue;
    const Vertex v = foot[i].vertex;
    bool observed = false;
    for (std::size_t p : device_observers_) observed = observed || properties_[p]->observes_device(model_, w, v);
    for (std::size_t j = 0; j < k; ++j) {
      if (j == i || !model_.live(w, j)) continue;
      const std::uint8_t* choose = &c.may_choose[j * n];
      const std::uint8_t* arrive = &c.may_arrive[j * slots] + g.first_slot(v);
      bool conflict = false;
      if (foot[i].kind == Footprint::choose) {
        // i reads v's eligible edges and their departures: j's choices there
        // change the departures, j's arrivals there through an edge
        // eligible for i change its eligibility.
        conflict = choose[v] != 0;
        for (Port y = 0; y < g.degree(v) && !conflict && !unsound; ++y)
          conflict = arrive[y] && (observed || model_.eligible_for(w, v, y, i));
      } else if (!unsound) {
        // i marks its arrival edge x at v (finished, or its entrance): only
        // j's choices at v read that, and only while x is eligible for j;
        // if j has not been at v yet and can first come only through x, x
        // is j's own entrance (never eligible for j) whenever j chooses at v.
        // Arrivals at one vertex commute (each reads its robot's own
        // records); a claim that reads v's device orders them all.
        const Port x = foot[i].port;
        bool only_through_x = L.entrance(w, j, v) == kNotVisited;
        bool arrives = false;
        for (Port y = 0; y < g.degree(v); ++y) {
          arrives = arrives || arrive[y] != 0;
          if (arrive[y] & kEnters) only_through_x = only_through_x && y == x;
        }
        conflict = (observed && (arrives || choose[v])) ||
                   (choose[v] && model_.eligible_for(w, v, x, j) && !only_through_x);
      }
      c.conflicts[i * k + j] = conflict;
    }
  }
  // The closure of each live robot under the conflicts; keep the one with
  // the fewest events (the lowest starting robot on ties).
  std::vector<std::uint8_t> in(k), best;
  std::size_t best_events = 0;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < k; ++start) {
    if (!model_.live(w, start)) continue;
    std::fill(in.begin(), in.end(), 0);
    in[start] = 1;
    stack.assign(1, start);
    std::size_t events = 0, members = 0;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      events += foot[i].events;
      ++members;
      for (std::size_t j = 0; j < k; ++j)
        if (c.conflicts[i * k + j] && !in[j]) {
          in[j] = 1;
          stack.push_back(j);
        }
    }
    if (members == live) continue;
    if (best.empty() || events < best_events) {
      best = in;
      best_events = events;
    }
  }
  if (best.empty()) return false;
  c.persistent = best;
  return true;
}

Label Engine::label_of(Context& c, const std::uint8_t* state, std::uint32_t ordinal, bool reduce) {
  Label label;
  bool found = false;
  std::vector<std::uint8_t> raw;
  expand(c, state, reduce, nullptr, [&](std::uint32_t o, const std::uint8_t*, std::span<const std::uint8_t>) {
    if (o != ordinal) return;
    label = c.label;
    raw = c.full;
    found = true;
  });
  MRDFS_INVARIANT(found, "reading a counterexample back: no successor with that ordinal");
  c.full = raw;
  return label;
}

Label Engine::concrete_label(const Symmetry& frame, const std::uint8_t* rep, const std::uint8_t* after,
                             const Label& label) const {
  const Symmetry back = inverse(frame);
  Label out = label;
  if (model_.rules().async) {
    out.event = map_event(model_, back, rep, label.event);
  } else {
    out.joint_move = map_joint_move(model_, back, after, label.joint_move);
    out.erased = map_slot(back, label.erased);
  }
  return out;
}

Engine::ConcretePath Engine::read_back(
    std::size_t steps, const std::function<bool(std::size_t, std::uint32_t, const std::uint8_t*)>& next,
                                       std::optional<std::uint32_t> last_ordinal, bool last_reduce) {
  Context& c = context(options_.worker);
  ConcretePath path;
  std::vector<std::uint8_t> genesis(layout_.bytes), rep(layout_.bytes);
  genesis_state(genesis.data());
  Symmetry frame;
  c.canon->canonicalize_tracked(genesis.data(), rep.data(), frame);
  if (frame.vertex_to.empty()) frame = compose(frame, identity_symmetry(model_));
  path.representatives.push_back(rep);
  path.frames.push_back(frame);
  std::vector<Label> rep_labels;
  std::vector<std::vector<std::uint8_t>> raws;  // each representative's successor on the path
  for (std::size_t s = 0; s < steps; ++s) {
    std::optional<std::uint32_t> chosen;
    expand(c, path.representatives[s].data(), false, nullptr,
           [&](std::uint32_t o, const std::uint8_t* canonical, std::span<const std::uint8_t>) {
             if (!chosen && next(s, o, canonical)) chosen = o;
           });
    MRDFS_INVARIANT(chosen.has_value(), "reading a counterexample back: no successor reaches the next state");
    Label label = label_of(c, path.representatives[s].data(), *chosen, false);
    raws.push_back(c.full);
    Symmetry g;
    c.canon->canonicalize_tracked(c.full.data(), rep.data(), g);
    path.frames.push_back(compose(g, path.frames[s]));
    path.representatives.push_back(rep);
    rep_labels.push_back(std::move(label));
  }
  std::vector<std::uint8_t> after;
  if (last_ordinal) {
    rep_labels.push_back(label_of(c, path.representatives.back().data(), *last_ordinal, last_reduce));
    after = c.full;  // the violating successor of the last representative, not canonical
    raws.push_back(after);
  }
  // Concrete states: X_s = frames[s]^-1 (representative s).
  auto concrete = [&](std::size_t s) {
    std::vector<std::uint8_t> x(layout_.bytes);
    c.canon->apply(inverse(path.frames[s]), path.representatives[s].data(), x.data());
    return x;
  };
  for (std::size_t s = 0; s < rep_labels.size(); ++s)
    path.labels.push_back(concrete_label(path.frames[s], path.representatives[s].data(), raws[s].data(), rep_labels[s]));
  if (last_ordinal) {
    path.before = concrete(steps);
    path.last.resize(layout_.bytes);
    c.canon->apply(inverse(path.frames[steps]), after.data(), path.last.data());
  } else {
    path.last = concrete(steps);
    path.before = steps > 0 ? concrete(steps - 1) : path.last;
  }
  return path;
}

Counterexample Engine::counterexample_of(const ConcretePath& path, std::optional<std::size_t> loop_start) const {
  Counterexample cx;
  const bool erasing = model_.rules().erase_finished != 0;
  for (const Label& l : path.labels) {
    if (model_.rules().async) {
      cx.events.push_back(l.event);
    } else {
      cx.joint_moves.push_back(l.joint_move);
      if (erasing) cx.erasures.push_back(l.erased);
    }
  }
  cx.loop_start = loop_start;
  cx.time = model_.rules().timed() ? model_.layout().time(path.last.data())
                                   : static_cast<std::uint32_t>(path.labels.size());
  return cx;
}

bool Engine::concretely_fair(const Counterexample& cx) const {
  if (!model_.rules().async || !cx.loop_start) return true;
  World w = model_.genesis();
  std::vector<std::uint8_t> acts(model_.robots(), 0), live(model_.robots(), 0);
  for (std::size_t e = 0; e < cx.events.size(); ++e) {
    if (e == *cx.loop_start)
      for (std::size_t i = 0; i < model_.robots(); ++i) live[i] = model_.live(w.data(), i);
    const Event& event = cx.events[e];
    if (e >= *cx.loop_start && event.kind != EventKind::erase) acts[event.robot] = 1;
    apply_event(model_, w.data(), event);
  }
  for (std::size_t i = 0; i < model_.robots(); ++i)
    if (live[i] && !acts[i]) return false;
  return true;
}

std::string Engine::explain(std::size_t p, const ConcretePath& path, bool at_step) const {
  const Property& property = *properties_[p];
  if (!at_step) return property.explain_end(model_, path.last.data(), layout_.monitor(path.last.data(), p, exact()));
  const Label& l = path.labels.back();
  if (model_.rules().async)
    return property.explain_event(model_, path.before.data(), l.event, path.last.data(),
                                  layout_.monitor(path.before.data(), p, exact()));
  return property.explain_step(model_, path.before.data(), l.joint_move, path.last.data(),
                               layout_.monitor(path.before.data(), p, exact()));
}

bool Engine::needs_exact_rerun(std::size_t p) const {
  if (exact()) return false;
  const Property& property = *properties_[p];
  return property.shared_monitor_bytes(model_) + property.robot_monitor_bytes(model_) != 0 ||
         property.exact_shared_monitor_bytes(model_) != property.shared_monitor_bytes(model_) ||
         property.exact_robot_monitor_bytes(model_) != property.robot_monitor_bytes(model_);
}

std::optional<Counterexample> Engine::exact_counterexample(std::size_t p) const {
  SearchOptions o = options_;
  o.exact_monitors = true;
  o.stop_at_first_violation = true;
  o.record_largest = false;
  const Property* one[] = {properties_[p]};
  SearchResult r = search(model_, one, o);
  if (r.properties[0].verdict == Verdict::fails) return r.properties[0].counterexample;
  if (r.properties[0].verdict == Verdict::holds) return std::nullopt;
  Counterexample cx;
  cx.explanation = "the search found a violation, but reading the execution back stopped at a limit (" +
                   r.stopped_by + ")";
  return cx;
}

std::uint64_t resident_memory() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::optional<std::uint64_t> parse_memory_size(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [at, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || at == text.data() || !std::isfinite(value) || value <= 0) return std::nullopt;
  double unit = 1;
  if (at != end) {
    constexpr std::string_view kUnits = "KMGT";
    const std::size_t u = kUnits.find(static_cast<char>(*at & ~0x20));
    if (u == std::string_view::npos || at + 1 != end) return std::nullopt;
    unit = std::pow(1024.0, static_cast<double>(u + 1));
  }
  const double bytes = value * unit;
  if (bytes < 1 || bytes > 9.0e18) return std::nullopt;
  return static_cast<std::uint64_t>(bytes);
}

bool Engine::memory_exceeded() {
  const std::uint64_t limit = options_.limits.max_memory;
  if (limit == 0) return false;
  // Reading /proc costs a system call: at most once every 10 ms per search.
  const std::int64_t now = std::chrono::steady_clock::now().time_since_epoch().count();
  std::int64_t due = next_memory_check_.load(std::memory_order_relaxed);
  if (now < due || !next_memory_check_.compare_exchange_strong(due, now + 10'000'000)) return memory_over_;
  memory_over_ = resident_memory() > limit;
  return memory_over_;
}

bool Engine::limit_hit(std::uint64_t states_stored, std::uint64_t depth) {
  const SearchLimits& limits = options_.limits;
  const char* why = nullptr;
  if (limits.max_states != 0 && states_stored > limits.max_states)
    why = "max-states";
  else if (memory_exceeded())
    why = "max-memory";
  else if (limits.deadline && std::chrono::steady_clock::now() > *limits.deadline)
    why = "time-limit";
  else if (limits.stop && limits.stop->load(std::memory_order_relaxed))
    why = "interrupted";
  else if (model_.rules().timed() && depth > horizon_)
    why = "step-limit";
  if (!why) return false;
  std::lock_guard<std::mutex> guard(stop_lock_);
  if (stopped_by_.empty()) stopped_by_ = why;
  return true;
}

void Engine::assemble(SearchResult& result, std::vector<Seen>& seen, bool complete,
                      const std::function<std::optional<Counterexample>(std::size_t, const Seen&)>& read_seen,
                      const std::function<std::optional<Counterexample>(Property::Witness)>& witness) {
  result.complete = complete;
  result.stopped_by = stopped_by_;
  result.reductions = options_.reductions;
  result.properties.resize(properties_.size());
  const bool any_final = result.summary.final_states > 0 || result.summary.nonterminating;
  for (std::size_t p = 0; p < properties_.size(); ++p) {
    PropertyResult& r = result.properties[p];
    const Property& property = *properties_[p];
    if (!layout_.slots[p].applies) {
      r.verdict = Verdict::not_applicable;
      r.not_applicable_reason = property.not_applicable_reason(model_);
      continue;
    }
    // A fair lasso found in the part of a space searched before a limit is
    // a run of the semantics: it decides the claims whose witness it is.
    const bool decided = complete || (result.summary.nonterminating && property.over_all_witness() == Property::Witness::lasso);
    if (property.quantifier() == Quantifier::existential) {
      if (decided && property.over_all_executions(model_, result.summary)) {
        r.verdict = Verdict::holds;
        r.counterexample = witness(property.over_all_witness());
        if (r.counterexample) r.counterexample->explanation = property.explain_over_all(model_, result.summary);
      } else {
        r.verdict = complete ? Verdict::fails : Verdict::unknown;
      }
      continue;
    }
    if (seen[p].found) {
      if (std::optional<Counterexample> cx = read_seen(p, seen[p])) {
        r.verdict = Verdict::fails;
        r.counterexample = std::move(cx);
        continue;
      }
      seen[p].found = false;  // not confirmed in exact mode: no violation
    }
    if (decided && any_final && !property.over_all_executions(model_, result.summary)) {
      r.verdict = Verdict::fails;
      r.counterexample = witness(property.over_all_witness());
      if (r.counterexample) r.counterexample->explanation = property.explain_over_all(model_, result.summary);
      continue;
    }
    r.verdict = complete ? Verdict::holds : Verdict::unknown;
  }
}

}  // namespace mrdfs::checker
