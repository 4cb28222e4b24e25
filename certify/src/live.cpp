// Live certification (see live.hpp).
//
// A check is a loop of runs, each played from the start against a fresh
// referee: the world's choices come from a scheduler (depth first, seeded
// random, PCT, or under async with `all` the optimal reduction of
// live_reduction.hpp), every answer is refereed at once, and a run that
// conforms adds its claims, coverage and final world. Where a run repeats
// part of an earlier run with the same history (a depth-first re-run of a
// prefix; the events a reversed race moves), each answer must be the one
// given then: otherwise the implementation contradicts itself, and the check
// departs with both runs named (Nondeterminism).
#include "mrdfs/certify/live.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <memory>
#include <numeric>
#include <random>

#include "live_reduction.hpp"
#include "mrdfs/checker/execution.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"

namespace mrdfs {

std::string orders_name(OrderSearch orders, std::uint32_t pct_depth) {
  switch (orders) {
    case OrderSearch::all: return "all";
    case OrderSearch::interleavings: return "interleavings";
    case OrderSearch::sample: return "sample";
    case OrderSearch::pct: return fmt::format("pct:{}", pct_depth);
  }
  MRDFS_UNREACHABLE("unknown order search");
}

std::optional<std::pair<OrderSearch, std::uint32_t>> parse_orders(std::string_view text) {
  if (text == "all") return std::pair{OrderSearch::all, 0u};
  if (text == "interleavings") return std::pair{OrderSearch::interleavings, 0u};
  if (text == "sample") return std::pair{OrderSearch::sample, 0u};
  if (text.substr(0, 4) != "pct:") return std::nullopt;
  const std::string_view digits = text.substr(4);
  std::uint32_t depth = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), depth);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || depth < 1 || depth > 1000)
    return std::nullopt;
  return std::pair{OrderSearch::pct, depth};
}

std::string_view verdict_word(LiveVerdict verdict) {
  switch (verdict) {
    case LiveVerdict::conforms: return "conforms";
    case LiveVerdict::sampled: return "sampled";
    case LiveVerdict::partial: return "partial";
    case LiveVerdict::nothing_checked: return "nothing checked";
    case LiveVerdict::departs: return "departs";
    case LiveVerdict::fails: return "fails";
  }
  MRDFS_UNREACHABLE("unknown verdict");
}

int exit_status(LiveVerdict verdict) {
  switch (verdict) {
    case LiveVerdict::conforms:
    case LiveVerdict::sampled: return 0;
    case LiveVerdict::departs:
    case LiveVerdict::fails: return 1;
    case LiveVerdict::partial:
    case LiveVerdict::nothing_checked: return 3;
  }
  MRDFS_UNREACHABLE("unknown verdict");
}

LiveVerdict LiveResult::verdict() const {
  if (departure) return LiveVerdict::departs;
  if (!conforms) return LiveVerdict::fails;
  if (interrupted || capped) return LiveVerdict::partial;
  if (sampled) return LiveVerdict::sampled;
  return exhaustive ? LiveVerdict::conforms : LiveVerdict::partial;
}

Observation observe(const Model& m, const std::uint8_t* w, std::uint64_t run, std::uint32_t time, RobotId robot,
                    Port arrival, const std::vector<RobotId>& here,
                    const std::vector<std::pair<RobotId, Port>>& announced) {
  const WorldLayout& L = m.layout();
  const Graph& g = m.graph();
  Observation o;
  o.run = run;
  o.time = time;
  o.robot = robot;
  o.vertex = L.vertex(w, robot);
  o.root = o.vertex == g.root();
  o.arrival_port = arrival;
  for (Port p = 0; p < g.degree(o.vertex); ++p) {
    std::size_t slot = g.first_slot(o.vertex) + p;
    o.ports.push_back({(L.flags(w, slot) & kFinished) != 0, L.departures(w, slot)});
  }
  for (std::size_t i = 0; i < m.robots(); ++i) {
    Port e = L.entrance(w, i, o.vertex);
    if (e != kNotVisited) o.visitors.push_back({static_cast<RobotId>(i), e, L.last_left(w, i, o.vertex)});
  }
  o.here = here;
  o.announced = announced;
  return o;
}

std::optional<std::string> live_refusal(const Rules& rules) {
  if (rules.erase_finished > 0)
    return "live certification does not take erase-finished (its runs need not end, so a run could not be told "
           "from an implementation that never stops); certify its traces instead";
  if (rules.durations > 0)
    return "live certification does not take durations:D (the protocol asks robots for decisions, and a "
           "traversal's duration is no robot's decision); certify its traces instead (trace format v2 records "
           "each traversal's duration)";
  return std::nullopt;
}

namespace {

// An answer given in a run, to compare with a later run that repeats it.
struct Answer {
  Port port = kNoPort;
  std::uint64_t run = 0;
  std::uint32_t time = 0;
};

// The world's choices in a run: announcement orders and crashes (synchronous
// readings), or which event comes next (async).
class Scheduler {
 public:
  virtual ~Scheduler() = default;
  // Prepares the next run; returns false if there is none (every order tried).
  virtual bool begin_run() = 0;
  // Sync: puts `robots` (increasing id) in the order they announce.
  virtual void order(std::vector<RobotId>& /*robots*/) {}
  // Sync: returns the robots of `live` that crash before step `step` (at most budget).
  virtual std::vector<RobotId> crashes(std::uint32_t /*step*/, const std::vector<RobotId>& /*live*/,
                                       std::size_t /*budget*/) {
    return {};
  }
  // Async: returns the next event, given each robot's device (kNoDevice:
  // it cannot act) and whether it may crash; nullopt if the run is blocked.
  virtual std::optional<live::Order> next(std::span<const Vertex> devices, std::span<const bool> crashable) = 0;
  // The answer to the decision just asked must be this one (a repeated history), if any.
  virtual std::optional<Answer> expected() { return std::nullopt; }
  // Records the decision just made, and (async) the event just played.
  virtual void answered(const Answer& /*answer*/) {}
  virtual void played(const live::Step& /*step*/) {}
  // Ends the run.
  virtual void end_run(std::uint64_t /*events*/) {}
  // True iff begin_run() returning false means every order was tried.
  virtual bool exhausts() const { return true; }
};

// Every order, depth first: each choice point of a run records the option
// taken and how many there were, and the next run takes the next option at
// the last point with one left, replaying the choices before it.
class DepthFirst final : public Scheduler {
 public:
  bool begin_run() override {
    position_ = decision_ = 0;
    if (!started_) return started_ = true;
    // The last choice point with an option left.
    while (!trail_.empty() && trail_.back().first + 1 == trail_.back().second) trail_.pop_back();
    if (trail_.empty()) return false;
    ++trail_.back().first;
    branch_ = trail_.size() - 1;
    last_ = std::move(answers_);
    answers_.clear();
    return true;
  }
  void order(std::vector<RobotId>& robots) override {
    // One choice point per place in the order: m!, as m, m - 1, ..., 2 options.
    for (std::size_t i = 0; i + 1 < robots.size(); ++i)
      std::swap(robots[i], robots[i + choose(robots.size() - i)]);
  }
  std::vector<RobotId> crashes(std::uint32_t, const std::vector<RobotId>& live, std::size_t budget) override {
    // Every subset of at most `budget` robots: none first, then by size and ids.
    std::vector<std::vector<RobotId>> subsets{{}};
    for (std::size_t size = 1; size <= std::min(budget, live.size()); ++size) {
      std::vector<bool> pick(live.size(), false);
      std::fill(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(size), true);
      do {
        std::vector<RobotId> subset;
        for (std::size_t i = 0; i < live.size(); ++i)
          if (pick[i]) subset.push_back(live[i]);
        subsets.push_back(std::move(subset));
      } while (std::prev_permutation(pick.begin(), pick.end()));
    }
    return subsets[choose(subsets.size())];
  }
  std::optional<live::Order> next(std::span<const Vertex> devices, std::span<const bool> crashable) override {
    std::vector<live::Order> options;
    for (std::size_t r = 0; r < devices.size(); ++r)
      if (devices[r] != live::kNoDevice) options.push_back({static_cast<RobotId>(r), false, std::nullopt});
    for (std::size_t r = 0; r < crashable.size(); ++r)
      if (crashable[r]) options.push_back({static_cast<RobotId>(r), true, std::nullopt});
    return options[choose(options.size())];
  }
  std::optional<Answer> expected() override {
    if (decision_ < last_.size() && last_[decision_].second <= branch_) return last_[decision_].first;
    return std::nullopt;
  }
  void answered(const Answer& answer) override {
    answers_.push_back({answer, position_});
    ++decision_;
  }

 private:
  std::size_t choose(std::size_t options) {
    if (options <= 1) return 0;
    if (position_ < trail_.size()) {
      // A repeated history has the same choice points: the answers before it were compared.
      MRDFS_INVARIANT(trail_[position_].second == options, "a replayed choice point has its options");
      return static_cast<std::size_t>(trail_[position_++].first);
    }
    trail_.push_back({0, options});
    ++position_;
    return 0;
  }

  bool started_ = false;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> trail_;  // per choice point: the option taken, of how many
  std::size_t position_ = 0, decision_ = 0, branch_ = 0;
  // Per decision of the run (and of the last run): the answer and the choice points before it.
  std::vector<std::pair<Answer, std::size_t>> answers_, last_;
};

// The per-robot probability of a crash at one point of a sampled run: about
// one crash per run among k robots over the run's points.
bool sampled_crash(std::mt19937_64& rng, std::size_t robots, bool async) {
  return uniform_below(rng, (async ? 8 : 4) * robots) == 0;
}

// Seeded uniform random orders; the first run in increasing id, without crashes.
class Sample final : public Scheduler {
 public:
  Sample(std::uint64_t seed, std::uint64_t runs) : rng_(seed), runs_(runs) {}
  bool begin_run() override { return played_runs_++ < runs_; }
  bool exhausts() const override { return false; }
  void order(std::vector<RobotId>& robots) override {
    if (played_runs_ == 1) return;
    for (std::size_t i = robots.size(); i > 1; --i) std::swap(robots[i - 1], robots[uniform_below(rng_, i)]);
  }
  std::vector<RobotId> crashes(std::uint32_t, const std::vector<RobotId>& live, std::size_t budget) override {
    std::vector<RobotId> out;
    if (played_runs_ == 1) return out;
    for (RobotId r : live)
      if (out.size() < budget && sampled_crash(rng_, live.size(), false)) out.push_back(r);
    return out;
  }
  std::optional<live::Order> next(std::span<const Vertex> devices, std::span<const bool> crashable) override {
    std::vector<RobotId> acting;
    for (std::size_t r = 0; r < devices.size(); ++r)
      if (devices[r] != live::kNoDevice) acting.push_back(static_cast<RobotId>(r));
    if (played_runs_ == 1) return live::Order{acting.front(), false, std::nullopt};
    for (std::size_t r = 0; r < crashable.size(); ++r)
      if (crashable[r] && sampled_crash(rng_, devices.size(), true))
        return live::Order{static_cast<RobotId>(r), true, std::nullopt};
    return live::Order{acting[uniform_below(rng_, acting.size())], false, std::nullopt};
  }

 private:
  std::mt19937_64 rng_;
  std::uint64_t runs_, played_runs_ = 0;
};

// PCT (Burckhardt, Kothari, Musuvathi, Nagarakatte, "A randomized scheduler
// with probabilistic guarantees of finding bugs", ASPLOS 2010): each run
// gives the robots random distinct priorities d..d+k-1 and picks d - 1
// random change points among the run's n steps (decisions under the
// synchronous readings, events under async); the robot that acts is always
// the highest-priority one able to, and the one acting at the i-th change
// point drops to priority i. A bug of depth d is found by each run with
// probability at least 1/(k n^(d-1)). n is the longest run seen so far (at
// first 4ek). Under crash:f each run also crashes c robots, c drawn from
// 0..f, each at a random one of the n steps.
class Pct final : public Scheduler {
 public:
  Pct(std::uint64_t seed, std::uint64_t runs, std::uint32_t depth, std::size_t robots, std::size_t edges,
      std::size_t crash)
      : rng_(seed), runs_(runs), depth_(depth), robots_(robots), crash_(crash),
        longest_(std::max<std::uint64_t>(4 * edges * robots, 4)) {}
  bool begin_run() override {
    if (played_runs_++ >= runs_) return false;
    std::vector<std::uint32_t> rank(robots_);
    std::iota(rank.begin(), rank.end(), 0u);
    for (std::size_t i = robots_; i > 1; --i) std::swap(rank[i - 1], rank[uniform_below(rng_, i)]);
    priority_.resize(robots_);
    for (std::size_t r = 0; r < robots_; ++r) priority_[r] = depth_ + rank[r];
    change_.clear();
    for (std::uint32_t i = 1; i < depth_; ++i) change_.push_back(1 + uniform_below(rng_, longest_));
    planned_crashes_.clear();
    const std::uint64_t crashes = uniform_below(rng_, crash_ + 1);
    for (std::uint64_t c = 0; c < crashes; ++c)
      planned_crashes_.push_back({1 + uniform_below(rng_, longest_), static_cast<RobotId>(uniform_below(rng_, robots_))});
    steps_ = 0;
    return true;
  }
  bool exhausts() const override { return false; }
  void order(std::vector<RobotId>& robots) override {
    // Announcements one at a time, highest priority first; each is a step.
    std::vector<RobotId> left = robots;
    robots.clear();
    while (!left.empty()) {
      auto best = std::max_element(left.begin(), left.end(),
                                   [&](RobotId a, RobotId b) { return priority_[a] < priority_[b]; });
      robots.push_back(*best);
      step(*best);
      left.erase(best);
    }
  }
  std::vector<RobotId> crashes(std::uint32_t, const std::vector<RobotId>& live, std::size_t budget) override {
    std::vector<RobotId> out;
    for (auto& [at, robot] : planned_crashes_)
      if (at != 0 && at <= steps_ && out.size() < budget &&
          std::find(live.begin(), live.end(), robot) != live.end() &&
          std::find(out.begin(), out.end(), robot) == out.end()) {
        out.push_back(robot);
        at = 0;
      }
    return out;
  }
  std::optional<live::Order> next(std::span<const Vertex> devices, std::span<const bool> crashable) override {
    for (auto& [at, robot] : planned_crashes_)
      if (at != 0 && at <= steps_ + 1 && crashable[robot]) {
        at = 0;
        return live::Order{robot, true, std::nullopt};
      }
    RobotId best = 0;
    bool found = false;
    for (std::size_t r = 0; r < devices.size(); ++r)
      if (devices[r] != live::kNoDevice && (!found || priority_[r] > priority_[best])) {
        best = static_cast<RobotId>(r);
        found = true;
      }
    step(best);
    return live::Order{best, false, std::nullopt};
  }
  void end_run(std::uint64_t steps) override { longest_ = std::max(longest_, std::max<std::uint64_t>(steps, steps_)); }

 private:
  void step(RobotId robot) {
    ++steps_;
    for (std::size_t i = 0; i < change_.size(); ++i)
      if (change_[i] == steps_) priority_[robot] = static_cast<std::uint32_t>(i + 1);
  }

  std::mt19937_64 rng_;
  std::uint64_t runs_, played_runs_ = 0;
  std::uint32_t depth_;
  std::size_t robots_, crash_;
  std::uint64_t longest_, steps_ = 0;
  std::vector<std::uint32_t> priority_;
  std::vector<std::uint64_t> change_;
  std::vector<std::pair<std::uint64_t, RobotId>> planned_crashes_;
};

// Async, all: one run per equivalence class (live_reduction.hpp).
class Reduced final : public Scheduler {
 public:
  Reduced(const Model& model)
      : reduction_(model.robots(), model.graph().vertex_count(), model.rules().crash) {}
  bool begin_run() override { return reduction_.begin_run(); }
  std::optional<live::Order> next(std::span<const Vertex> devices, std::span<const bool>) override {
    std::optional<live::Order> order = reduction_.next(devices);
    if (order && order->expected) expected_ = Answer{order->expected->answer, order->expected->run, order->expected->index};
    else expected_.reset();
    return order;
  }
  std::optional<Answer> expected() override { return expected_; }
  void played(const live::Step& step) override { reduction_.played(step); }
  void end_run(std::uint64_t) override { reduction_.end_run(); }

 private:
  live::Reduction reduction_;
  std::optional<Answer> expected_;
};

// Adds one conforming run's verdicts to the tallies.
void tally(LiveResult& result, std::uint64_t run, const std::vector<checker::ExecutionVerdict>& verdicts) {
  for (std::size_t p = 0; p < verdicts.size(); ++p) {
    ClaimTally& tally = result.claims[p];
    if (verdicts[p].verdict != checker::Verdict::holds && verdicts[p].verdict != checker::Verdict::fails) continue;
    ++tally.runs;
    if (verdicts[p].verdict == checker::Verdict::fails && tally.fails++ == 0)
      tally.first_failure = fmt::format("run {}: {}", run, verdicts[p].explanation);
  }
}

// How a run ended.
enum class RunEnd : std::uint8_t { conforms, departs, fails, blocked };

// One check: the loop of runs and what they share.
class Check {
 public:
  Check(const Model& model, const std::string& instance, Implementation& implementation, const LiveOptions& options,
        Scheduler& scheduler)
      : model_(model), instance_(instance), impl_(implementation), options_(options), scheduler_(scheduler) {
    result_.instance = instance;
    result_.robots = model.robots();
    for (const checker::Property* property : options.properties)
      result_.claims.push_back({std::string(property->id()), 0, 0, {}});
  }

  LiveResult run_all() {
    while (true) {
      if (options_.stop && options_.stop()) {
        result_.interrupted = true;
        break;
      }
      const bool another = scheduler_.begin_run();
      if (!another) {
        result_.exhaustive = scheduler_.exhausts();
        break;
      }
      if (result_.runs >= options_.max_runs) {
        result_.capped = true;
        break;
      }
      const std::uint64_t run = options_.first_run + result_.runs;
      ++result_.runs;
      result_.run = run;
      RunEnd end = RunEnd::fails;
      try {
        end = model_.rules().async ? events(run) : steps(run);
      } catch (const ImplementationFailure& failure) {
        result_.failure = fmt::format("run {} on {} (k = {}): {}", run, instance_, model_.robots(), failure.what());
        return result_;
      } catch (const CertificationStopped&) {
        result_.interrupted = true;
        break;
      }
      if (end == RunEnd::departs || end == RunEnd::fails) return result_;
      if (end == RunEnd::blocked) ++result_.blocked_runs;
      if (options_.progress) options_.progress(result_.runs);
    }
    result_.sampled = !scheduler_.exhausts();
    result_.conforms = true;
    return result_;
  }

 private:
  // Asks the implementation for robot r's decision and checks it against an
  // earlier answer to the same history; returns nullopt after a contradiction.
  std::optional<Port> ask(const Observation& o) {
    ++result_.decisions;
    const Port answer = impl_.decide(o);
    if (std::optional<Answer> before = scheduler_.expected(); before && before->port != answer) {
      contradiction(o, *before, answer);
      return std::nullopt;
    }
    scheduler_.answered(Answer{answer, o.run, o.time});
    return answer;
  }

  void contradiction(const Observation& o, const Answer& before, Port answer) {
    impl_.check_unasked(true);
    const std::string at = model_.rules().async ? "event" : "t =";
    result_.nondeterminism = Nondeterminism{o.robot, o.vertex, before.run, o.run, before.time, o.time, before.port, answer};
    result_.departure = Departure{
        o.time, o.robot, o.vertex, "", fmt::format("{} (its answer in run {})", port_words(before.port), before.run),
        "an implementation answers the same to the same history (docs/certify.md, \"Nondeterminism\")",
        fmt::format("robot {} at vertex {} answered {} at {} {} of run {}, but {} at {} {} of run {}, having observed "
                    "the same things (the same history): the implementation is nondeterministic, or its robots "
                    "share what MR-DFS robots cannot, so it cannot be certified over every order",
                    o.robot, o.vertex, port_words(answer), at, o.time, o.run, port_words(before.port), at, before.time,
                    before.run)};
  }

  RunEnd depart(Departure departure) {
    // A late answer nobody asked for explains a wrong one: that is a protocol error.
    impl_.check_unasked(true);
    result_.departure = std::move(departure);
    return RunEnd::departs;
  }

  void conformed(std::uint64_t run, const Referee& referee, checker::ExecutionMonitor& monitor, std::uint64_t length) {
    impl_.end_run(run);
    impl_.check_unasked(false);
    tally(result_, run, monitor.finish(referee.world(), true, length));
    result_.coverage.add(referee.coverage());
    if (options_.final_world) options_.final_world({referee.world(), model_.layout().bytes});
  }

  // One synchronous run.
  RunEnd steps(std::uint64_t run) {
    const std::size_t k = model_.robots();
    const std::uint64_t max_steps = 8 * model_.graph().edge_count() + 16;
    impl_.start_run(run, k, instance_);
    Referee referee(model_);
    checker::ExecutionMonitor monitor(model_, options_.properties, referee.world());
    const bool observes_steps = monitor.observes_steps();
    std::vector<Port> move;
    World before_faults;
    while (!referee.final()) {
      if (referee.steps() > max_steps) {
        result_.failure = fmt::format("run {} on {} (k = {}): the robots have not all terminated after {} steps",
                                      run, instance_, k, max_steps);
        return RunEnd::fails;
      }
      // Crashes after the last step's choices, before the next step's move.
      // The claims see the world before them as the world before the step
      // (the search's successors are the faults and the step together).
      std::vector<RobotId> crashed;
      if (model_.rules().crash > 0 && referee.steps() > 0)
        if (const std::size_t budget = crash_budget(model_, referee.world()); budget > 0) {
          std::vector<RobotId> live;
          for (std::size_t i = 0; i < k; ++i)
            if (model_.live(referee.world(), i)) live.push_back(static_cast<RobotId>(i));
          crashed = scheduler_.crashes(referee.now(), live, budget);
          if (!crashed.empty() && observes_steps) before_faults.assign(referee.world(), referee.world() + model_.layout().bytes);
          for (RobotId r : crashed) {
            std::optional<Departure> refused = referee.fault(Event{EventKind::crash, r, kNoPort, 0});
            MRDFS_INVARIANT(!refused, "the world crashes only robots that can crash");
            impl_.crashed(run, r, referee.now());
            ++result_.crashes;
          }
          if (referee.final()) break;
        }
      referee.begin_step();
      for (const Referee::Group& g : referee.groups()) {
        std::vector<RobotId> here = g.bouncers;
        here.insert(here.end(), g.announcers.begin(), g.announcers.end());
        std::sort(here.begin(), here.end());
        std::vector<std::pair<RobotId, Port>> announced;
        // Robots that bounced are asked first; the others in the order the world chooses.
        std::vector<RobotId> order = g.announcers;
        scheduler_.order(order);
        std::vector<RobotId> sequence = g.bouncers;
        sequence.insert(sequence.end(), order.begin(), order.end());
        for (RobotId r : sequence) {
          referee.turn(r);
          const std::optional<Port> answer = ask(
              observe(model_, referee.world(), run, referee.now(), r, referee.arrival_port(r), here, announced));
          if (!answer) return RunEnd::departs;
          if (std::optional<Departure> departure = referee.take(r, *answer)) return depart(std::move(*departure));
          if (referee.arrival(r) != Arrival::bounce) announced.push_back({r, *answer});
        }
      }
      referee.end_step();
      ++result_.steps;
      if (observes_steps) {
        // As the search records it: a robot that crashed before the step is kCrashed in its joint move.
        move.assign(referee.joint_move().begin(), referee.joint_move().end());
        for (RobotId r : crashed) move[r] = kCrashed;
        monitor.step(crashed.empty() ? referee.previous() : before_faults.data(), move, referee.world());
      }
    }
    scheduler_.end_run(referee.steps());
    conformed(run, referee, monitor, referee.steps());
    return RunEnd::conforms;
  }

  // One asynchronous run: the world chooses the interleaving.
  RunEnd events(std::uint64_t run) {
    const std::size_t k = model_.robots();
    const WorldLayout& L = model_.layout();
    const Graph& g = model_.graph();
    const std::uint64_t max_events = 16 * g.edge_count() * k + 64;
    impl_.start_run(run, k, instance_);
    Referee referee(model_);
    checker::ExecutionMonitor monitor(model_, options_.properties, referee.world());
    const bool observes = monitor.observes_steps();
    World before;
    std::vector<Port> arrived(k, kNoPort);  // the port each ready robot arrived by (kNoPort: the start at root)
    std::vector<Vertex> devices(k);
    std::unique_ptr<bool[]> crashable_flags(new bool[k]());
    std::span<bool> crashable(crashable_flags.get(), k);
    while (!model_.is_final(referee.world())) {
      const std::uint8_t* w = referee.world();
      if (referee.events() >= max_events) {
        result_.failure = fmt::format("run {} on {} (k = {}): the robots have not all terminated after {} events",
                                      run, instance_, k, max_events);
        return RunEnd::fails;
      }
      const bool budget = crash_budget(model_, w) > 0;
      for (std::size_t r = 0; r < k; ++r) {
        const RobotStatus s = L.status(w, r);
        devices[r] = s == RobotStatus::ready    ? L.vertex(w, r)
                     : s == RobotStatus::active ? g.target(L.vertex(w, r), L.next_port(w, r)).neighbour
                                                : live::kNoDevice;
        crashable[r] = budget && model_.live(w, r);
      }
      const std::optional<live::Order> order = scheduler_.next(devices, crashable);
      if (!order) {
        impl_.end_run(run);
        scheduler_.end_run(referee.events());
        return RunEnd::blocked;
      }
      const RobotId r = order->robot;
      const auto index = static_cast<std::uint32_t>(referee.events());
      live::Step step{r, order->crash, order->crash ? live::kNoDevice : devices[r]};
      step.run = run;
      step.index = index;
      Event e{order->crash ? EventKind::crash : L.status(w, r) == RobotStatus::ready ? EventKind::choose
                                                                                        : EventKind::arrive,
              r, kNoPort, 0};
      if (e.kind == EventKind::choose) {
        const std::optional<Port> answer = ask(observe(model_, w, run, index, r, arrived[r], {r}, {}));
        if (!answer) return RunEnd::departs;
        e.port = *answer;
        step.asked = true;
        step.answer = *answer;
        step.terminates = *answer == kNoPort;
      }
      if (observes) before.assign(w, w + L.bytes);
      if (std::optional<Departure> departure = referee.event(e)) {
        MRDFS_INVARIANT(e.kind == EventKind::choose, "the world plays only events that can happen");
        return depart(std::move(*departure));
      }
      ++result_.events;
      if (e.kind == EventKind::crash) {
        impl_.crashed(run, r, index);
        ++result_.crashes;
      }
      if (e.kind == EventKind::arrive) {
        arrived[r] = referee.event_arrival_port();
        if (referee.event_arrival() == Arrival::bounce) {
          // The bounce is part of the arrival: the robot is asked now and must go straight back.
          const std::optional<Port> answer =
              ask(observe(model_, referee.world(), run, index, r, referee.event_arrival_port(), {r}, {}));
          if (!answer) return RunEnd::departs;
          step.asked = true;
          step.answer = *answer;
          if (std::optional<Departure> departure = referee.bounce_answer(r, *answer))
            return depart(std::move(*departure));
        }
      }
      if (observes) monitor.event(before.data(), e, referee.world());
      scheduler_.played(step);
    }
    scheduler_.end_run(referee.events());
    conformed(run, referee, monitor, referee.events());
    return RunEnd::conforms;
  }

  const Model& model_;
  const std::string& instance_;
  Implementation& impl_;
  const LiveOptions& options_;
  Scheduler& scheduler_;
  LiveResult result_;
};

}  // namespace

LiveResult certify_live(const Model& model, const std::string& instance, Implementation& impl,
                        const LiveOptions& options) {
  if (std::optional<std::string> refusal = live_refusal(model.rules()))
    throw InputError(fmt::format("{}: {}", model.rules().variant_name(), *refusal));
  if (options.max_runs == 0) throw InputError("max_runs 0: expected at least 1 run per instance and k");
  if (options.orders == OrderSearch::pct && options.pct_depth == 0)
    throw InputError("pct:0: expected a bug depth of at least 1");
  const bool reduced = model.rules().async && options.orders == OrderSearch::all;
  if (reduced && model.robots() > 64)
    throw InputError(fmt::format("{} robots: the reduction of event orders (orders all under async) takes at most "
                                 "64; sample the orders instead",
                                 model.robots()));
  std::unique_ptr<Scheduler> scheduler;
  switch (options.orders) {
    case OrderSearch::all:
      if (reduced) {
        scheduler = std::make_unique<Reduced>(model);
        break;
      }
      [[fallthrough]];
    case OrderSearch::interleavings: scheduler = std::make_unique<DepthFirst>(); break;
    case OrderSearch::sample: scheduler = std::make_unique<Sample>(options.seed, options.max_runs); break;
    case OrderSearch::pct:
      scheduler = std::make_unique<Pct>(options.seed, options.max_runs, options.pct_depth, model.robots(),
                                        model.graph().edge_count(), model.rules().crash);
      break;
  }
  return Check(model, instance, impl, options, *scheduler).run_all();
}

void LiveCertificate::add(const LiveResult& r) {
  ++checks;
  runs += r.runs;
  steps += r.steps;
  events += r.events;
  decisions += r.decisions;
  crashes += r.crashes;
  blocked_runs += r.blocked_runs;
  if (r.exhaustive) ++exhaustive_checks;
  if (r.capped) ++capped_checks;
  if (r.interrupted) interrupted = true;
  coverage.add(r.coverage);
  for (const ClaimTally& c : r.claims) {
    auto it = std::find_if(claims.begin(), claims.end(), [&](const Claim& x) { return x.id == c.id; });
    if (it == claims.end()) it = claims.insert(claims.end(), Claim{c.id, 0, 0, {}});
    it->runs += c.runs;
    if (c.fails > 0 && it->fails == 0) it->first_failure = fmt::format("{} (k = {}) {}", r.instance, r.robots, c.first_failure);
    it->fails += c.fails;
  }
  if (r.conforms && !r.interrupted) ++conforming_checks;
  if (!r.conforms && !bad) bad = r;
}

LiveVerdict LiveCertificate::verdict() const {
  if (bad) return bad->verdict();
  if (checks == 0) return LiveVerdict::nothing_checked;
  if (interrupted || capped_checks > 0) return LiveVerdict::partial;
  if (exhaustive()) return LiveVerdict::conforms;
  const bool sampling = options.orders == OrderSearch::sample || options.orders == OrderSearch::pct;
  return sampling ? LiveVerdict::sampled : LiveVerdict::partial;
}

std::vector<std::string> LiveCertificate::never_reached() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kCoveredRules; ++i)
    if (coverage.decisions[i] == 0) out.push_back(covered_rule_words(static_cast<CoveredRule>(i), rules.algorithm));
  return out;
}

std::string counted(std::uint64_t n, std::string_view noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

std::string LiveCertificate::summary(std::string_view max_runs_option) const {
  const bool async = rules.async;
  const std::string orders_word = async ? "event order" : "announcement order";
  const std::string done = fmt::format("{}, {}, {}", counted(runs, "run"),
                                       async ? counted(events, "event") : counted(steps, "step"),
                                       counted(decisions, "decision"));
  std::string dropped_words;
  if (dropped > 0)
    dropped_words = fmt::format("; {} dropped: not trees, and Algorithm 2 is for trees only (the first: {})",
                                counted(dropped, "instance"), first_dropped);
  if (!skipped_robots.empty()) {
    std::string ks;
    for (std::size_t k : skipped_robots) ks += (ks.empty() ? "" : ", ") + std::to_string(k);
    dropped_words += fmt::format("; k = {} skipped (crash:{} needs k >= {})", ks, rules.crash, rules.crash + 1);
  }
  const LiveVerdict v = verdict();
  if (v == LiveVerdict::nothing_checked && interrupted)
    return fmt::format("NOTHING CHECKED: interrupted before the first check ended ({} streamed)",
                       counted(instances, "instance"));
  if (v == LiveVerdict::nothing_checked)
    return fmt::format("NOTHING CHECKED: no instance x k check in scope ({} streamed{})",
                       counted(instances, "instance"), dropped_words);
  if (bad)
    return fmt::format("{} in run {} on {} (k = {}), after {} ({}){}", bad->departure ? "DEPARTS" : "FAILS", bad->run,
                       bad->instance, bad->robots, counted(conforming_checks, "conforming instance x k check"), done,
                       dropped_words);
  std::string how;
  const std::string crash_words = rules.crash > 0 ? " and crash point" : "";
  if (options.orders == OrderSearch::sample)
    how = fmt::format("{}s{} sampled ({} per instance and k, seed {})", orders_word, crash_words.empty() ? "" : crash_words + "s",
                      counted(options.max_runs, "run"), options.seed);
  else if (options.orders == OrderSearch::pct)
    how = fmt::format("{}s{} sampled by PCT of depth {} ({} per instance and k, seed {})", orders_word,
                      crash_words.empty() ? "" : crash_words + "s", options.pct_depth, counted(options.max_runs, "run"),
                      options.seed);
  else if (capped_checks == 0 && !interrupted)
    how = async && options.orders == OrderSearch::all
              ? fmt::format("every {}{} tried, one run per equivalence class", orders_word, crash_words)
              : fmt::format("every {}{} tried", orders_word, crash_words);
  else if (capped_checks == checks)
    how = fmt::format("not every {} tried: every check stopped at {} {} with orders left", orders_word,
                      max_runs_option, options.max_runs);
  else if (capped_checks > 0)
    how = fmt::format("every {} tried on {} of {}; the other {} stopped at {} {} with orders left", orders_word,
                      checks - capped_checks, counted(checks, "check"), capped_checks, max_runs_option,
                      options.max_runs);
  if (interrupted) how += std::string(how.empty() ? "" : "; ") + "interrupted: the last check stopped early";
  std::string never_words;
  for (std::size_t i = 0; i < kCoveredRules; ++i)
    if (coverage.decisions[i] == 0) {
      const auto rule = static_cast<CoveredRule>(i);
      never_words += fmt::format("{}{} ({})", never_words.empty() ? "" : ", ", covered_rule_name(rule),
                                 covered_rule_line(rule, rules.algorithm));
    }
  const std::string head = v == LiveVerdict::conforms  ? "conforms on"
                           : v == LiveVerdict::sampled ? "sampled: conforms on"
                                                       : "PARTIAL: conforms on";
  return fmt::format("{} {} ({}); {}{}{}", head, counted(checks, "instance x k check"), done, how,
                     never_words.empty() ? "" : "; never reached: " + never_words, dropped_words);
}

LiveCertificate certify_live_instances(
    const InstanceStream& next, std::span<const std::size_t> robots, const Rules& rules,
    Implementation& implementation, const LiveOptions& options,
    const std::function<void(const LiveCertificate&, const LiveResult&)>& after_check) {
  if (std::optional<std::string> refusal = live_refusal(rules))
    throw InputError(fmt::format("{}: {}", rules.variant_name(), *refusal));
  if (options.max_runs == 0) throw InputError("max_runs 0: expected at least 1 run per instance and k");
  LiveCertificate certificate;
  certificate.rules = rules;
  certificate.options = options;
  certificate.options.properties = {};
  certificate.options.stop = nullptr;
  certificate.options.progress = nullptr;
  certificate.options.final_world = nullptr;
  LiveOptions check = options;
  std::vector<std::size_t> ks;
  for (std::size_t k : robots)
    (rules.crash >= k ? certificate.skipped_robots : ks).push_back(k);
  std::string name;
  Graph graph = Graph::from_edges(1, {});
  while (!certificate.bad && !certificate.interrupted && next(name, graph)) {
    ++certificate.instances;
    if (rules.algorithm == Algorithm::tree && !graph.is_tree()) {
      if (certificate.dropped++ == 0) certificate.first_dropped = name;
      continue;
    }
    for (std::size_t k : ks) {
      if (options.stop && options.stop()) {
        certificate.interrupted = true;
        break;
      }
      check.first_run = options.first_run + certificate.runs;
      const LiveResult result = certify_live(Model(graph, k, rules), name, implementation, check);
      certificate.add(result);
      if (after_check) after_check(certificate, result);
      if (certificate.bad || certificate.interrupted) break;
    }
  }
  return certificate;
}

void ReferenceImplementation::start_run(std::uint64_t, std::size_t robots, const std::string&) {
  robots_.assign(robots, Memory{});
}

Port ReferenceImplementation::decide(const Observation& o) {
  Memory& me = robots_.at(o.robot);
  auto find = [](std::vector<std::pair<Vertex, Port>>& list, Vertex v) -> Port* {
    for (auto& [u, p] : list)
      if (u == v) return &p;
    return nullptr;
  };
  Port* entrance = find(me.entrance, o.vertex);
  if (entrance == nullptr) {  // first visit (Algorithm 1 lines 6-7)
    me.entrance.push_back({o.vertex, o.arrival_port == kNoPort ? kNoEntrance : o.arrival_port});
    entrance = &me.entrance.back().second;
  } else {
    Port* left = find(me.last_left, o.vertex);
    if (left == nullptr || *left != o.arrival_port) return o.arrival_port;  // bounce (lines 2-3)
  }
  // Eligible: not finished and nobody's original entrance (line 12); fewest departures (line 13).
  Port best = kNoPort;
  for (Port p = 0; p < o.ports.size(); ++p) {
    if (o.ports[p].finished) continue;
    bool someones_entrance = std::any_of(o.visitors.begin(), o.visitors.end(),
                                         [&](const Observation::Visitor& v) { return v.entrance == p; });
    if (someones_entrance) continue;
    if (best == kNoPort || o.ports[p].departures < o.ports[best].departures) best = p;
  }
  if (best == kNoPort) best = o.root ? kNoPort : *entrance;  // line 15, or terminate at root
  if (best != kNoPort) {
    Port* left = find(me.last_left, o.vertex);
    if (left)
      *left = best;
    else
      me.last_left.push_back({o.vertex, best});
  }
  return best;
}

}  // namespace mrdfs
