// Events: the moves of the readings beyond the synchronous model
// (SEMANTICS.md, "Beyond the synchronous model").
//
// Under `async` there are no steps. A run is a sequence of events, one robot
// at a time: choose(i) is step 3 for robot i alone, against the device as it is
// at that moment; arrive(i) is step 2 for i alone, after its travel through the
// edge it chose (a bounce sends it straight back, still travelling). Both are
// built from the synchronous rules of step.hpp (`announce`, `move_robot`,
// `arrive`), so there is no second copy of them. The faults are events too:
// crash(i) (crash:f) stops robot i forever where it is, and erase (an
// adversary's move under erase-finished:m) clears one finished mark.
//
// Under the synchronous readings the faults happen before a step, after the
// previous step's choices: `apply_faults` applies a set of crashes and at most
// one erasure, and the successor enumerator (successors.hpp) lists them with
// the step that follows.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

enum class EventKind : std::uint8_t { choose, arrive, crash, erase };

// Returns "choose", "arrive", "crash" or "erase".
const char* event_kind_name(EventKind kind);

// One event of an asynchronous run.
struct Event {
  EventKind kind = EventKind::choose;
  RobotId robot = 0;     // choose, arrive, crash: the robot
  Port port = kNoPort;   // choose: the port taken (kNoPort: terminate at root); erase: the port at `vertex`
  Vertex vertex = 0;     // erase: the vertex whose finished mark is cleared

  friend bool operator==(const Event&, const Event&) = default;
};

// A port slot's index: the finished mark an erasure clears.
inline constexpr std::uint32_t kNoSlot = 0xFFFFFFFFu;

// Returns the number of crashes still allowed in `world` (crash:f minus those made).
std::size_t crash_budget(const Model& model, const std::uint8_t* world);

// Returns true iff an erasure may be made in `world` (budget left, a finished
// mark to clear, and a robot still live to act after it).
bool erasure_possible(const Model& model, const std::uint8_t* world);

// Applies robot i's choose event: requires i to be ready and p to be one of
// allowed_ports(); announces p (Algorithm 1 lines 12-16) and sets i
// travelling through p (or terminated at root for kNoPort).
void choose_event(const Model& model, std::uint8_t* world, RobotId i, Port p);

// Applies robot i's arrive event: requires i to be travelling (active); moves it
// through its edge and applies its arrival (step 2). After a first visit or a
// return it is ready; after a bounce it is travelling back. Returns the kind.
Arrival arrive_event(const Model& model, std::uint8_t* world, RobotId i);

// Stops robot i forever where it is (requires i live and a crash left in the
// budget); its marks stay on the devices.
void crash_robot(const Model& model, std::uint8_t* world, RobotId i);

// Clears the finished mark of port p at v (requires it set and an erasure
// left); counts it against erase-finished:m unless m is inf.
void erase_mark(const Model& model, std::uint8_t* world, Vertex v, Port p);

// Returns nullopt if `event` may happen now in `world` (async), else a sentence
// naming the rule it breaks; the sentence for a choose comes from
// check_announcement, so replay and certification explain alike.
std::optional<std::string> check_event(const Model& model, const std::uint8_t* world, const Event& event);

// Applies a checked event in place (check_event returned nullopt).
void apply_event(const Model& model, std::uint8_t* world, const Event& event);

// The progress measure of the readings without a clock (docs/checker.md,
// "The progress measure"): a function of the world alone, invariant under
// robot renamings and automorphisms, that every event of `async` (and every
// step of the synchronous erase-finished:m) raises under the rules of
// SEMANTICS.md with finite fault budgets:
//   4 D + 5 C + E + sum over robots i of (s_i - 2 depth_i(anchor_i)) + 2 k n
// with D the departures summed over every port, C the crashes and E the
// erasures made, s_i robot i's leg (travelling out on an exploration 0,
// travelling back after a bounce 1, ready 3, retreating or terminated 4,
// crashed 0), anchor_i the vertex its leg started from (where it stands when
// ready) and depth_i the length of its chain of original entrance edges from
// there to the root. Erasures without a budget (erase-finished:inf) and
// seeded faults may leave it unchanged or lower it: the checker detects that
// on the transition where it happens and searches with the stored search.
std::uint32_t progress(const Model& model, const std::uint8_t* world);

// The faults made before one synchronous step: the robots that crash, and at
// most one finished mark cleared (erased_slot = kNoSlot: none).
struct StepFaults {
  std::vector<RobotId> crashed;
  std::uint32_t erased_slot = kNoSlot;
  bool empty() const { return crashed.empty() && erased_slot == kNoSlot; }
};

// Applies `faults` to a running synchronous world before its step. Requires
// the robots live, within the crash budget, and the slot finished.
void apply_faults(const Model& model, std::uint8_t* world, const StepFaults& faults);

// Every event possible in an asynchronous world, with its successor.
class EventEnumerator {
 public:
  // Requires model to outlive the enumerator and model.rules().async.
  explicit EventEnumerator(const Model& model);

  // Calls visit(event, successor) once per event possible in `world`: for
  // each robot in id order its choose events (one per allowed port) or its
  // arrive event; then each live robot's crash (budget permitting); then each
  // erasure (budget permitting, one per point: not right after another).
  // Returns the number of events.
  template <class Visit>
  std::size_t for_each(const std::uint8_t* world, Visit&& visit);

  // Returns true and writes the successor into `out` iff `event` is possible.
  bool find(const std::uint8_t* world, const Event& event, std::uint8_t* out);

 private:
  const Model& model_;
  std::vector<std::uint8_t> out_;
  std::vector<Port> allowed_;
};

// A seeded random asynchronous run (or synchronous faults): which robot acts
// next, its tie, and whether a crash or an erasure happens, all drawn from
// `rng` uniformly among the possible events. Requires a world that is not
// final; returns the event made.
Event random_event(const Model& model, std::uint8_t* world, std::mt19937_64& rng);

// Draws the faults before one synchronous step from `rng`: each live robot
// crashes with probability 1/(4k) while the budget lasts, and an erasure
// happens with probability 1/4 where possible.
StepFaults random_faults(const Model& model, const std::uint8_t* world, std::mt19937_64& rng);

template <class Visit>
std::size_t EventEnumerator::for_each(const std::uint8_t* world, Visit&& visit) {
  const WorldLayout& L = model_.layout();
  const std::size_t bytes = L.bytes, k = L.robots;
  std::size_t count = 0;
  auto emit = [&](const Event& event) {
    std::copy(world, world + bytes, out_.begin());
    apply_event(model_, out_.data(), event);
    ++count;
    visit(event, std::span<const std::uint8_t>(out_.data(), bytes));
  };
  for (std::size_t i = 0; i < k; ++i) {
    const RobotId r = static_cast<RobotId>(i);
    const RobotStatus s = L.status(world, i);
    if (s == RobotStatus::ready) {
      std::size_t n = allowed_ports(model_, world, r, allowed_.data());
      for (std::size_t a = 0; a < n; ++a) emit(Event{EventKind::choose, r, allowed_[a], 0});
    } else if (s == RobotStatus::active) {
      emit(Event{EventKind::arrive, r, kNoPort, 0});
    }
  }
  if (crash_budget(model_, world) > 0)
    for (std::size_t i = 0; i < k; ++i)
      if (model_.live(world, i)) emit(Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0});
  if (erasure_possible(model_, world)) {
    const Graph& g = model_.graph();
    for (Vertex v = 0; v < g.vertex_count(); ++v)
      for (Port p = 0; p < g.degree(v); ++p)
        if (L.flags(world, g.first_slot(v) + p) & kFinished) emit(Event{EventKind::erase, 0, p, v});
  }
  return count;
}

}  // namespace mrdfs
