// Synchronous runs are asynchronous runs (SEMANTICS.md, "async": "Every
// synchronous execution is one of them: all arrivals of a step, then the
// choices in announcement order"). The paper analyses lock-step robots and
// says that this is an "artifact of the analysis": whatever holds of every
// asynchronous run then holds of the synchronous ones.
//
// Reading encoded: per step of every synchronous execution, by induction. The
// asynchronous world of a synchronous world is the same bytes without the
// clock (time and finishing times 0): a robot that has chosen its edge is
// travelling through it. The step must then be a sequence of asynchronous
// events allowed by the async rules: the crashes before it, every moving
// robot's arrival, then the choices of the robots that must choose, one
// after another in an order that gives the step's joint move (one exists if
// any does: a robot whose port is least used now goes first); under
// `interleaved` each robot arrives and chooses in turn, in some order. The
// events must end in the asynchronous world of the world after the step.
// Under durations:D a robot still on its way (kTravelling) has no event in
// the step, and the time travelled is clock too: so every durations:D
// execution must be an asynchronous one as well.
// Holds: every step of every synchronous execution passes.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "claims.hpp"
#include "mrdfs/model/events.hpp"

namespace mrdfs::properties {
namespace {

// The asynchronous twin of a model, one per thread and instance.
const Model& async_twin(const Model& model) {
  thread_local std::unordered_map<const Model*, std::unique_ptr<Model>> twins;
  std::unique_ptr<Model>& twin = twins[&model];
  Rules rules = model.rules();
  rules.async = true;
  rules.interleaved = false;
  rules.durations = 0;
  if (!twin || twin->robots() != model.robots() || !(twin->rules() == rules) || !(twin->graph() == model.graph())) {
    twin = std::make_unique<Model>(model.graph(), model.robots(), rules);
  }
  return *twin;
}

// Writes the asynchronous world of a synchronous one.
void unclocked(const Model& sync, const Model& async, const std::uint8_t* w, std::uint8_t* out) {
  const WorldLayout& L = sync.layout();
  if (L.phase(w) == Phase::genesis) {
    World g = async.genesis();
    std::memcpy(out, g.data(), g.size());
    return;
  }
  std::memcpy(out, w, L.bytes);
  L.set_time(out, 0);
  L.set_erasures(out, 0);
  L.set_just_erased(out, false);
  for (std::size_t i = 0; i < L.robots; ++i) {
    L.set_finish_time(out, i, 0);
    L.set_travelled(out, i, 0);
  }
}

// Tries to order the choices (each robot arriving first under interleaved) so
// that they give joint_move; depth-first over the robots still to act.
bool order(const Model& async, std::vector<std::uint8_t>& w, std::vector<RobotId>& pending,
           std::span<const Port> joint_move, bool interleaved) {
  if (pending.empty()) return true;
  const WorldLayout& L = async.layout();
  Port allowed[256];
  for (std::size_t j = 0; j < pending.size(); ++j) {
    const RobotId r = pending[j];
    std::vector<std::uint8_t> saved = w;
    if (interleaved && arrive_event(async, w.data(), r) == Arrival::bounce) {
      if (L.next_port(w.data(), r) != joint_move[r]) {
        w = saved;
        continue;
      }
    } else {
      const std::size_t n = allowed_ports(async, w.data(), r, allowed);
      if (std::find(allowed, allowed + n, joint_move[r]) == allowed + n) {
        w = saved;
        continue;
      }
      choose_event(async, w.data(), r, joint_move[r]);
    }
    std::vector<RobotId> rest = pending;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(j));
    if (order(async, w, rest, joint_move, interleaved)) return true;
    w = saved;
    if (!interleaved) return false;  // greedy suffices: the least-used robot goes first
  }
  return false;
}

// Returns "" if the step is a sequence of async events, else why not.
std::string replay(const Model& sync, const std::uint8_t* before, std::span<const Port> joint_move,
                   const std::uint8_t* after) {
  const Model& async = async_twin(sync);
  const WorldLayout& L = sync.layout();
  std::vector<std::uint8_t> w(L.bytes), target(L.bytes);
  unclocked(sync, async, before, w.data());
  unclocked(sync, async, after, target.data());
  std::vector<RobotId> pending;
  if (L.phase(before) == Phase::genesis) {
    for (std::size_t i = 0; i < L.robots; ++i) pending.push_back(static_cast<RobotId>(i));
  } else {
    for (std::size_t i = 0; i < L.robots; ++i)
      if (joint_move[i] == kCrashed) {
        if (check_event(async, w.data(), Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0}))
          return fmt::format("robot {} crashes before the step, but async allows no crash there", i);
        crash_robot(async, w.data(), static_cast<RobotId>(i));
      }
    for (std::size_t i = 0; i < L.robots; ++i) {
      if (L.status(w.data(), i) != RobotStatus::active || joint_move[i] == kTravelling) continue;
      if (sync.rules().interleaved) {
        pending.push_back(static_cast<RobotId>(i));
      } else if (arrive_event(async, w.data(), static_cast<RobotId>(i)) != Arrival::bounce) {
        pending.push_back(static_cast<RobotId>(i));
      }
    }
  }
  // At genesis every robot is ready at the root: nobody arrives first.
  const bool arrivals_in_turn = sync.rules().interleaved && L.phase(before) != Phase::genesis;
  if (!order(async, w, pending, joint_move, arrivals_in_turn))
    return "no order of async choose events gives the joint move";
  if (std::memcmp(w.data(), target.data(), L.bytes) != 0)
    return "the async events end in another world than the synchronous step";
  return "";
}

std::string move_text(std::span<const Port> joint_move) {
  std::string out;
  for (Port p : joint_move)
    out += (out.empty() ? "" : ",") + (p == kNoPort      ? std::string("-")
                                       : p == kCrashed   ? std::string("crash")
                                       : p == kTravelling ? std::string("travel")
                                                          : std::to_string(p));
  return "(" + out + ")";
}

class SyncInAsync final : public checker::Property {
 public:
  std::string_view id() const override { return "sync-in-async"; }
  bool applies(const Model& model) const override { return !model.rules().async && model.rules().erase_finished == 0; }
  std::string not_applicable_reason(const Model& model) const override {
    return model.rules().async ? "the claim is about synchronous executions: the reading is async itself"
                               : "under erase-finished the erasures are the adversary's, between steps or events "
                                 "alike; the claim is checked without them";
  }
  bool observes_steps() const override { return true; }
  bool step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t* after,
            checker::Monitor) const override {
    return replay(model, before, joint_move, after).empty();
  }
  std::string explain_step(const Model& model, const std::uint8_t* before, std::span<const Port> joint_move,
                           const std::uint8_t* after, checker::ConstMonitor) const override {
    return fmt::format("the synchronous step at t = {} with joint move {} is no async run: {}",
                       model.layout().time(before), move_text(joint_move), replay(model, before, joint_move, after));
  }
};

}  // namespace

const checker::Property& sync_in_async_property() {
  static const SyncInAsync property;
  return property;
}

}  // namespace mrdfs::properties
