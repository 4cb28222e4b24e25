// The referee of one execution: the one place where robots' decisions are
// checked against the model, for every route that certifies an
// implementation (a trace with or without its recorded announcements,
// `mrdfs replay`, and live certification).
//
// A step is refereed robot by robot, in one order, and that order is what
// names the culprit of a departure (docs/certify.md, "Who is blamed"):
// vertex by vertex in increasing order; at each vertex first the robots that
// bounced in (increasing id; they must go straight back, Algorithm 1 lines
// 2-3), then the robots that announce, in the recorded announcement order or,
// where none is recorded, in the order the world chooses. The first robot
// whose decision the model does not allow is blamed, and the device printed
// is the one it saw: every arrival of the step applied (under `interleaved`
// only those processed before it, and its own), and every announcement made
// before it.
//
// The referee works in place on one world, so a step costs what the model's
// rules cost (O(k + the degrees of the vertices where robots act)), never a
// copy of the world: certification is linear in the length of the execution.
// It keeps the world before the current step too, brought up to date by
// performing the previous step's announcements again, for the claims
// monitored per step and for trying a step again in another order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/model/events.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

// The first decision at which an implementation departs from the model.
struct Departure {
  // Where: the time of the decision under a clock (the step's announcements
  // happen at this time); the step's index under erase-finished (no clock: the
  // trace's step lines count from t = 0); the event's index under async.
  std::uint32_t time = 0;
  RobotId robot = 0;        // the culprit
  Vertex vertex = 0;        // where it decided
  std::string device;       // the device at `vertex` as the culprit saw it, in words (empty if none applies)
  std::string allowed;      // what the model allowed the culprit there, in words
  std::string rule;         // the rule broken, with the paper's line
  std::string message;      // one sentence a user can act on, naming time, robot and vertex
};

// Returns the device at v in world w, in words (finished marks, departures,
// each robot's original entrance and last-left edge).
std::string describe_device(const Model& model, const std::uint8_t* world, Vertex v);

// Returns "port P" or "terminate".
std::string port_words(Port p);

// The rules of Algorithm 1 (Algorithm 2 on trees) a decision can exercise:
// what certification's coverage counts (docs/certify.md, "Coverage").
enum class CoveredRule : std::uint8_t {
  first_visit,  // the decision after a first visit (Alg. 1 lines 6-7, Alg. 2 lines 3-4)
  return_,      // the decision after a return by the edge last left by (Alg. 1 lines 9-10, Alg. 2 lines 6-7)
  bounce,       // straight back through the edge it came by (Alg. 1 lines 2-3)
  least_used,   // an eligible edge with the fewest departures (Alg. 1 lines 12-13, Alg. 2 lines 9-10)
  tie,          // the same, with several least-used eligible edges to choose from (line 13 / 10)
  retreat,      // no eligible edge: back by the original entrance edge (Alg. 1 line 15, Alg. 2 line 12)
  terminate,    // no eligible edge at the root: terminate
};
inline constexpr std::size_t kCoveredRules = 7;

// Returns the rule's short name ("first-visit", "return", "bounce",
// "least-used", "least-used-tie", "retreat", "terminate").
std::string_view covered_rule_name(CoveredRule rule);
// Returns the rule in words with the paper's lines for `algorithm`.
std::string covered_rule_words(CoveredRule rule, Algorithm algorithm);
// Returns only the paper's lines ("Algorithm 1 lines 2-3"; SEMANTICS.md step 3 for terminate).
std::string covered_rule_line(CoveredRule rule, Algorithm algorithm);

// The number of decisions at which each rule was exercised.
struct Coverage {
  std::array<std::uint64_t, kCoveredRules> decisions{};
  std::uint64_t& operator[](CoveredRule rule) { return decisions[static_cast<std::size_t>(rule)]; }
  std::uint64_t operator[](CoveredRule rule) const { return decisions[static_cast<std::size_t>(rule)]; }
  void add(const Coverage& other) {
    for (std::size_t i = 0; i < kCoveredRules; ++i) decisions[i] += other.decisions[i];
  }
};

class Referee {
 public:
  // The robots that act at one vertex in the current step.
  struct Group {
    Vertex vertex = 0;
    std::vector<RobotId> bouncers;    // bounced in and must go straight back (never under interleaved)
    std::vector<RobotId> announcers;  // must announce, in increasing id (interleaved: every robot that moved here)
  };

  // Starts at the model's genesis world. Requires model to outlive the referee.
  explicit Referee(const Model& model);

  const Model& model() const { return model_; }
  // Returns the current world: between steps, the world after the last step;
  // during a step, the world as the next robot to decide sees it.
  const std::uint8_t* world() const { return world_.data(); }
  // Returns the world before the current step (between steps: before the last one).
  const std::uint8_t* previous() const { return previous_.data(); }
  // Returns true iff every robot has terminated (checked between steps).
  bool final() const { return model_.is_final(world_.data()); }
  // Returns the number of steps finished.
  std::uint64_t steps() const { return steps_; }

  // Starts the next step: every active robot moves (SEMANTICS.md step 1)
  // and, except under interleaved, every arrival is applied (step 2).
  // durations:D: the robots with travel_on[i] != 0 stay on their way instead
  // (they neither arrive nor act; empty: none). Returns the first robot the
  // rules do not allow to travel on (its traversal would last more than D),
  // and then starts no step. Requires !final() and no step in progress.
  std::optional<RobotId> begin_step(std::span<const std::uint8_t> travel_on = {});
  // Returns the groups of the step in progress, by increasing vertex.
  const std::vector<Group>& groups() const { return groups_; }
  // Returns the port robot r arrived through in this step (kNoPort at time 0).
  Port arrival_port(RobotId r) const { return record_.arrival_port[r]; }
  // Returns how robot r's arrival was classified (Arrival::none before its turn under interleaved).
  Arrival arrival(RobotId r) const { return record_.arrival[r]; }

  // Gives robot r its turn to decide: under interleaved its arrival is applied
  // now. Requires r to act in this step, not to have decided, and (under
  // interleaved) the robot before it to have decided.
  void turn(RobotId r);
  // Returns true iff the model allows robot r, whose turn it is, to take p now.
  bool allows(RobotId r, Port p) const;
  // Robot r, whose turn it is, takes p (kNoPort: terminates). Returns nullopt
  // and performs the decision if the model allows it; otherwise returns the
  // departure and leaves the world as it was before the decision.
  std::optional<Departure> take(RobotId r, Port p);
  // Returns true iff robot r has decided in this step.
  bool decided(RobotId r) const { return state_[r] == State::decided; }

  // Ends the step in progress. Requires every acting robot to have decided.
  void end_step();
  // Abandons the step in progress and begins it again from the world before it.
  void restart_step();
  // Ends the step in progress with `successor`, a successor of previous()
  // found by other means (the successor enumerator), instead of decisions.
  void adopt(std::span<const std::uint8_t> successor);

  // Async (SEMANTICS.md, "async"): applies one event in place if the model
  // allows it now (the model's check_event and apply_event), else returns the
  // departure, naming the robot and the rule, and leaves the world as it was.
  // A choose is refereed as take() referees an announcement (the device, what
  // was allowed, the paper's line). Requires an async model.
  std::optional<Departure> event(const Event& event);
  // After event(): the arrival port and kind of the last arrive event (a
  // bounce leaves the robot travelling back through that port).
  Port event_arrival_port() const { return event_arrival_port_; }
  Arrival event_arrival() const { return event_arrival_; }
  // After an arrive event that was a bounce: returns nullopt if robot r's
  // answer p is the way back (Algorithm 1 lines 2-3), else the departure
  // (live certification asks a robot that bounces in; a trace has no line for
  // it, the bounce being part of the arrival).
  std::optional<Departure> bounce_answer(RobotId r, Port p);
  // Returns the number of events applied.
  std::uint64_t events() const { return events_; }

  // The synchronous readings with faults: a crash or an erasure made between
  // two steps, after the last step's choices (time 0's included) and before
  // the next step's move (SEMANTICS.md, "crash:f", "erase-finished:m"); at
  // most one erasure per point. Same contract as event(). Requires a
  // synchronous model and no step in progress.
  std::optional<Departure> fault(const Event& event);
  // The robots that crashed since the last step (they are kCrashed in the
  // next step's joint move as the search records it).
  std::span<const RobotId> crashed_before_step() const { return crashed_before_step_; }

  // The last finished step: its joint move (kNoPort: terminated) and its record
  // (choices in the order the robots decided; none after adopt()).
  std::span<const Port> joint_move() const { return joint_move_; }
  const StepRecord& record() const { return record_; }

  // Returns where the referee is, as a departure names it: the step's index
  // (the time, under a clock) or, under async, the number of events so far.
  std::uint32_t now() const;
  // Returns now() in words: "t = 3" or "event 5".
  std::string when() const;
  // Returns the rules exercised by the decisions accepted so far.
  const Coverage& coverage() const { return coverage_; }

 private:
  enum class State : std::uint8_t { idle, acting, turned, decided };

  void sync_previous();
  // Counts robot r's decision p (allowed, not yet performed) in coverage_.
  void cover(RobotId r, Port p, Arrival arrival);
  // The model's sentence for a refused decision of robot r at v, with its
  // "at t = T" replaced by when() where there is no clock.
  std::string reworded(std::string sentence, RobotId r, Vertex v) const;

  const Model& model_;
  World world_, previous_;
  // How previous_ catches up with world_ at the next begin_step(): by the
  // recorded choices (pending_choices_), or by a copy (after adopt()).
  bool previous_behind_ = false, copy_previous_ = false;
  StepChoices pending_choices_;
  // durations:D: who travels on in the step in progress, and in the last one.
  std::vector<std::uint8_t> travel_on_, pending_travel_on_;
  std::uint64_t steps_ = 0;
  bool in_step_ = false;
  std::vector<Group> groups_;
  std::vector<State> state_;
  RobotId turn_ = 0;
  bool has_turn_ = false;
  StepRecord record_;
  std::vector<Port> joint_move_;
  std::vector<Port> arrival_scratch_;
  std::uint64_t events_ = 0;
  Port event_arrival_port_ = kNoPort;
  Arrival event_arrival_ = Arrival::none;
  std::vector<RobotId> crashed_before_step_;
  bool erased_before_step_ = false;
  Coverage coverage_;
  std::vector<Arrival> ready_after_;  // async: how each ready robot last arrived (first visit or return)
};

}  // namespace mrdfs
