// Counterexamples as traces (see counterexample_trace.hpp). The model's
// enumerators replay each joint move (with its faults) or event; nothing of
// the rules is repeated here.
#include "mrdfs/checker/counterexample_trace.hpp"

#include <ostream>

#include "mrdfs/checker/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs {

namespace {

// Replays the counterexample, writing its lines to `out` (if given).
World replay_counterexample(const Model& model, const checker::Counterexample& cx, std::ostream* out) {
  World world = model.genesis();
  World next(model.layout().bytes);
  if (model.rules().async) {
    EventEnumerator enumerator(model);
    for (std::size_t e = 0; e < cx.events.size(); ++e) {
      if (out && cx.loop_start == e) write_trace_loop(*out);
      MRDFS_INVARIANT(enumerator.find(world.data(), cx.events[e], next.data()),
                      "a counterexample's event is not possible");
      world.swap(next);
      if (out) write_trace_event(*out, cx.events[e]);
    }
    return world;
  }
  SuccessorEnumerator enumerator(model);
  World faulted;
  std::size_t steps = 0;
  // durations:D: each traversal's duration, recorded on the line where it begins.
  const std::vector<std::vector<std::uint8_t>> durations =
      model.rules().durations != 0 ? traversal_durations(cx.joint_moves) : std::vector<std::vector<std::uint8_t>>{};
  for (std::size_t t = 0; t < cx.joint_moves.size(); ++t) {
    const std::vector<Port>& move = cx.joint_moves[t];
    const std::uint32_t erased = cx.erasures.empty() ? kNoSlot : cx.erasures[t];
    MRDFS_INVARIANT(enumerator.find(world.data(), move, next.data(), erased),
                    "a counterexample's joint move is not a successor");
    if (out) {
      if (cx.loop_start == t) write_trace_loop(*out);
      StepFaults faults;
      for (std::size_t i = 0; i < move.size(); ++i)
        if (move[i] == kCrashed) {
          faults.crashed.push_back(static_cast<RobotId>(i));
          write_trace_event(*out, Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0});
        }
      if (erased != kNoSlot) {
        faults.erased_slot = erased;
        write_trace_event(*out, erasure_of_slot(model.graph(), erased));
      }
      // Crashes that stop the last robots leave a step that moves nobody:
      // the trace ends with the crash lines instead.
      faulted = world;
      apply_faults(model, faulted.data(), faults);
      const bool nobody_moves = !faults.empty() && model.is_final(faulted.data());
      if (!nobody_moves) {
        TraceStep step;
        step.time = static_cast<std::uint32_t>(steps++);
        for (Port p : move) step.moves.push_back(p == kCrashed ? kNoPort : p);
        if (!durations.empty()) step.durations = durations[t];
        write_trace_step(*out, step);
      }
    }
    world.swap(next);
  }
  return world;
}

}  // namespace

World counterexample_world(const Model& model, const checker::Counterexample& cx) {
  return replay_counterexample(model, cx, nullptr);
}

World write_counterexample_trace(std::ostream& out, const Model& model, const checker::Counterexample& cx,
                                 const std::string& policy) {
  write_trace_header(out, TraceHeader{model.graph(), model.robots(), model.rules(), policy});
  World world = replay_counterexample(model, cx, &out);
  if (!cx.loop_start && model.is_final(world.data())) {
    if (model.rules().timed()) {
      std::vector<std::uint32_t> finish;
      for (std::size_t i = 0; i < model.robots(); ++i) finish.push_back(model.layout().finish_time(world.data(), i));
      write_trace_end(out, model.exploration_time(world.data()), finish);
    } else {
      // Untimed: the end line gives each robot's work (its edge traversals).
      std::vector<std::uint64_t> work(model.robots(), 0);
      if (model.rules().async) {
        for (const Event& e : cx.events)
          if (e.kind == EventKind::arrive) ++work[e.robot];
      } else {
        // A port announced at t is traversed in step t + 1, unless the robot crashes before it.
        const auto& moves = cx.joint_moves;
        for (std::size_t t = 0; t + 1 < moves.size(); ++t)
          for (std::size_t i = 0; i < moves[t].size(); ++i)
            if (moves[t][i] != kNoPort && moves[t][i] != kCrashed && moves[t + 1][i] != kCrashed) ++work[i];
      }
      write_trace_work_end(out, work);
    }
  }
  return world;
}

}  // namespace mrdfs
