// Optimal dynamic partial-order reduction for live asynchronous
// certification (live.hpp, OrderSearch::all under async).
//
// The algorithm is Optimal-DPOR of Abdulla, Aronis, Jonsson and Sagonas
// ("Optimal dynamic partial order reduction", POPL 2014; "Source sets: a
// foundation for optimal dynamic partial order reduction", J. ACM 64(4),
// 2017, Algorithm 2): a stateless depth-first search of runs that keeps, at
// every point of the current run, a sleep set (the robots whose runs from
// there are already explored) and a wakeup tree (the beginnings of runs
// still to explore there). At the end of each run every race, two dependent
// events of different robots with no event between them in the
// happens-before order, is reversed: the run that plays, from the point
// before the first event, the events that do not depend on it and then the
// second is inserted into that point's wakeup tree, unless a sleeping robot
// would begin an equivalent run. The result: exactly one run per equivalence
// class of event orders (Mazurkiewicz traces), and no run abandoned.
//
// The processes are the robots; a robot's next event is a function of its
// own history (choose at its vertex, or arrive at the vertex its edge leads
// to), so its footprint is known before it is played. Two events are
// dependent when they are the same robot's or touch the same vertex's device
// (SEMANTICS.md, "async": every rule reads and writes only the device where
// the robot is, and the robot's own state). No robot's event enables or
// disables another's, so the paper's theorems apply as they are.
//
// Crashes (crash:f) are not processes of the reduction: a crash of robot r
// after its n-th event commutes with every event but r's, so its class is
// fixed by the causal past of r's n-th event (the events that happen before
// it). Every run the search plays yields, for each robot r still able to
// crash and each n, the root "that causal past, then r crashes"; each
// distinct root (as a trace: the order of the events on each robot and each
// device) is explored once, by the same reduction with the root as a fixed
// prefix. Each class with crashes has exactly one root, so the whole search
// is one run per class with crashes too. The roots a run yields are explored
// at once, before the run's own search goes on (a stack of explorations), so
// that a fault that shows only after a crash is found early.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::live {

// The device an event touches when it touches none (a crash).
inline constexpr Vertex kNoDevice = 0xFFFFFFFFu;

// One event of a run as the reduction sees it.
struct Step {
  RobotId robot = 0;
  bool crash = false;
  Vertex device = kNoDevice;  // the vertex whose device it touches (kNoDevice: a crash)
  bool asked = false;         // the implementation was asked (a choose, or the way back of a bounce)
  Port answer = kNoPort;      // what it answered
  bool terminates = false;    // a choose that terminated the robot
  std::uint64_t run = 0;      // the run it was played in, and its index there
  std::uint32_t index = 0;
};

// The reduction's order for the next event of a run.
struct Order {
  RobotId robot = 0;
  bool crash = false;
  // The same event played before with the same history: the implementation
  // must answer as it did then.
  std::optional<Step> expected;
};

class Reduction {
 public:
  // Requires 1 <= robots <= 64.
  Reduction(std::size_t robots, std::size_t vertices, std::size_t crash_budget);

  // Prepares the next run. Returns false once every class is explored.
  bool begin_run();
  // Returns the event to play next, given for each robot the device its next
  // event touches (kNoDevice: the robot cannot act). Returns nullopt if every
  // robot that can act is asleep (the run is sleep-set blocked: by the
  // theory, never). Requires some robot to be able to act.
  std::optional<Order> next(std::span<const Vertex> devices);
  // Records the event just played, the one next() ordered.
  void played(const Step& step);
  // Ends the run: reverses its races, adds its crash roots, backtracks.
  void end_run();

  // Returns the number of crash roots found and explored so far.
  std::uint64_t roots() const { return roots_seen_.size(); }

 private:
  // A node of a wakeup tree: a robot's next event, with the answer it must repeat.
  struct Branch {
    RobotId robot = 0;
    Vertex device = kNoDevice;
    std::optional<Step> expected;
    std::vector<Branch> children;
  };
  // A point of the current run after the root: what each robot would do
  // there, who sleeps, what is still to explore, and who was played.
  struct Node {
    std::vector<Vertex> devices;
    std::uint64_t sleep = 0;
    std::vector<Branch> wakeup;
    RobotId chosen = 0;
    bool played = false;
  };

  // One search with a fixed prefix (a root): its nodes, where its next run
  // branches, and the roots its runs yielded that are still to explore.
  struct Exploration {
    std::vector<Step> root;
    std::vector<Node> nodes;            // nodes[i]: the point before the run's (root + i)-th event
    std::vector<Step> last_run;         // its last run, which the next one replays
    std::size_t replay = 0;             // the nodes the next run replays before it branches
    bool branch = false;                // the next run branches at nodes[replay]
    bool done = false;                  // no run of it is left
    std::deque<std::vector<Step>> pending;
  };

  static bool dependent(const Step& a, const Step& b);
  bool weak_initial(RobotId robot, Vertex device, const std::vector<Step>& sequence) const;
  std::size_t process(const Step& step) const;
  bool happens_before(std::size_t i, std::size_t j) const;
  // The phases of end_run.
  std::vector<std::pair<std::size_t, std::size_t>> clocks_and_races();
  void reverse_races(Exploration& x, const std::vector<std::pair<std::size_t, std::size_t>>& races);
  void add_crash_roots(Exploration& x);
  void backtrack(Exploration& x);
  void choose_next_exploration();
  // Inserts `sequence` into the node's wakeup tree (J. ACM 2017, insert_[E](v, wut)).
  void insert(Node& node, std::vector<Step> sequence);
  std::string trace_key(const std::vector<Step>& steps) const;

  std::size_t robots_, vertices_, crash_budget_;
  std::vector<Exploration> stack_;    // the search of the empty root, then nested crash roots
  std::unordered_set<std::string> roots_seen_;
  std::vector<Step> run_;             // the run being played
  std::vector<std::uint32_t> clock_;  // the vector clocks of run_ (end_run)
  std::vector<Branch> inherited_;     // the wakeup subtree of the branch taken, for the next fresh node
  bool done_ = false;
};

}  // namespace mrdfs::live
