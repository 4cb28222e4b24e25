// Counterexamples as traces (see counterexample_trace.hpp). Each line is
// made from the counterexample and handed to one TraceEvaluator, the
// evaluator `mrdfs replay` and certification use, before it is written: the
// trace is checked line by line as it is made (a counterexample read from a
// report may be wrong; the departure names the rule it breaks), the world it
// reaches decides where crashes leave no step to write, and the end line is
// the evaluator's world and work. Nothing of the rules is repeated here.
#include "mrdfs/certify/counterexample_trace.hpp"

#include <fmt/format.h>

#include <memory>
#include <ostream>

#include "mrdfs/certify/trace.hpp"
#include "mrdfs/checker/draw.hpp"
#include "mrdfs/report/atomic_file.hpp"
#include "mrdfs/certify/trace_evaluator.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"

namespace mrdfs {

namespace {

// The lines of one counterexample, evaluated and then written to `out` (if given).
class LineWriter {
 public:
  LineWriter(const Model& model, std::ostream* out) : out_(out), evaluator_(model) {}

  void event(const Event& e) {
    ++line_;
    check(evaluator_.event(TraceEvent{e, 0, line_}));
    if (out_) write_trace_event(*out_, e);
  }
  // durations: each traversal's duration, on the line where it begins (durations:D).
  void step(const std::vector<Port>& move, std::vector<std::uint8_t> durations) {
    ++line_;
    TraceStep step{static_cast<std::uint32_t>(steps_++), move, std::nullopt, line_, std::move(durations)};
    check(evaluator_.step(step));
    if (out_) write_trace_step(*out_, step);
  }
  void loop() {
    ++line_;
    loop_line_ = line_;
    evaluator_.mark_loop();
    if (out_) write_trace_loop(*out_);
  }
  // Checks that the lasso's loop returns to the world at its marker.
  void close_loop() { check(evaluator_.close_loop(TraceLoop{0, 0, loop_line_})); }

  const TraceEvaluator& evaluator() const { return evaluator_; }

 private:
  void check(const std::optional<Departure>& d) const {
    if (d) throw InputError(fmt::format("line {} of its trace: {} ({})", line_, d->message, d->rule));
  }

  std::ostream* out_;
  TraceEvaluator evaluator_;
  std::size_t line_ = 1;  // the header
  std::size_t steps_ = 0;
  std::size_t loop_line_ = 0;
};

// Hands the counterexample's lines to `writer`, in trace order.
void write_lines(LineWriter& writer, const Model& model, const checker::Counterexample& cx) {
  if (model.rules().async) {
    for (std::size_t e = 0; e < cx.events.size(); ++e) {
      if (cx.loop_start == e) writer.loop();
      writer.event(cx.events[e]);
    }
  } else {
    const Graph& g = model.graph();
    const std::vector<std::vector<std::uint8_t>> durations =
        model.rules().durations != 0 ? traversal_durations(cx.joint_moves) : std::vector<std::vector<std::uint8_t>>{};
    for (std::size_t t = 0; t < cx.joint_moves.size(); ++t) {
      if (cx.loop_start == t) writer.loop();
      // The faults made before the step come first (trace format v2): the
      // robots marked kCrashed in its joint move, then the erasure.
      std::vector<Port> move = cx.joint_moves[t];
      bool faults = false;
      for (std::size_t i = 0; i < move.size(); ++i)
        if (move[i] == kCrashed) {
          writer.event(Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0});
          move[i] = kNoPort;
          faults = true;
        }
      const std::uint32_t erased = cx.erasures.empty() ? kNoSlot : cx.erasures[t];
      if (erased != kNoSlot) {
        if (erased >= g.slot_count())
          throw InputError(fmt::format("joint move {} erases port slot {}, but the graph has {}", t, erased,
                                       g.slot_count()));
        writer.event(erasure_of_slot(g, erased));
        faults = true;
      }
      // Crashes that stop the last robots leave a step that moves nobody:
      // the trace ends with the crash lines instead.
      if (faults && writer.evaluator().complete()) continue;
      writer.step(move, durations.empty() ? std::vector<std::uint8_t>{} : durations[t]);
    }
  }
  if (cx.loop_start) writer.close_loop();
}

}  // namespace

World counterexample_world(const Model& model, const checker::Counterexample& cx) {
  LineWriter writer(model, nullptr);
  write_lines(writer, model, cx);
  const std::uint8_t* w = writer.evaluator().referee().world();
  return World(w, w + model.layout().bytes);
}

World write_counterexample_trace(std::ostream& out, const Model& model, const checker::Counterexample& cx,
                                 const std::string& policy) {
  write_trace_header(out, TraceHeader{model.graph(), model.robots(), model.rules(), policy});
  LineWriter writer(model, &out);
  write_lines(writer, model, cx);
  const std::uint8_t* w = writer.evaluator().referee().world();
  if (!cx.loop_start && model.is_final(w)) {
    if (model.rules().timed()) {
      std::vector<std::uint32_t> finish;
      for (std::size_t i = 0; i < model.robots(); ++i) finish.push_back(model.layout().finish_time(w, i));
      write_trace_end(out, model.exploration_time(w), finish);
    } else {
      // Untimed: the end line gives each robot's work (its edge traversals).
      write_trace_work_end(out, writer.evaluator().work());
    }
  }
  return World(w, w + model.layout().bytes);
}

void write_counterexample_files(const std::string& dir, const std::string& claim,
                                const checker::FoundCounterexample& found, const std::string& policy) {
  Model model(found.graph, found.robots, found.rules);
  const checker::Counterexample& cx = found.counterexample;
  World world;
  write_file_atomically(dir + "/" + claim + ".trace.jsonl",
                        [&](std::ostream& out) { world = write_counterexample_trace(out, model, cx, policy); });
  const std::string when = cx.loop_start ? fmt::format("a lasso looping from {} {}", model.rules().async ? "event" : "step", *cx.loop_start)
                           : model.rules().async ? fmt::format("after {} events", cx.events.size())
                                                 : fmt::format("t = {}", cx.time);
  write_file_atomically(dir + "/" + claim + ".dot", [&](std::ostream& out) {
    write_world_dot(out, model, world.data(),
                    fmt::format("{} fails on {}, k = {}, {}, {}: {}", claim, found.instance, found.robots,
                                found.rules.variant_name(), when, cx.explanation));
  });
}

void write_sampled_counterexample(const std::string& path, const checker::FoundCounterexample& found,
                                  std::uint64_t seed) {
  Model model(found.graph, found.robots, found.rules);
  std::unique_ptr<Policy> policy = make_policy("random", seed);
  const WorldLayout& L = model.layout();
  AtomicFile file(path);
  TraceHeader header;
  header.graph = found.graph;
  header.robots = found.robots;
  header.rules = found.rules;
  header.policy = fmt::format("mrdfs sample: random(seed={}), counterexample to {}", seed, found.instance);
  write_trace_header(file.stream(), header);
  World world = model.genesis();
  StepRecord record;
  // durations:D: each traversal's duration, on the line where it begins.
  const std::vector<std::vector<std::uint8_t>> durations = traversal_durations(found.counterexample.joint_moves);
  for (std::size_t t = 0; t < found.counterexample.joint_moves.size(); ++t) {
    policy_step(model, world.data(), *policy, record);
    TraceStep step{record.time, joint_move_of(model, record, world.data()), record.choices};
    if (found.rules.durations != 0) step.durations = durations[t];
    MRDFS_INVARIANT(step.moves == found.counterexample.joint_moves[t],
                    "a sampled run drawn again from its seed took another joint move");
    write_trace_step(file.stream(), step);
  }
  if (model.is_final(world.data())) {
    std::vector<std::uint32_t> finish;
    for (std::size_t i = 0; i < found.robots; ++i) finish.push_back(L.finish_time(world.data(), i));
    write_trace_end(file.stream(), model.exploration_time(world.data()), finish);
  }
  file.commit();
}

}  // namespace mrdfs
