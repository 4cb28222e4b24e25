// The independent side of the tests of live certification's order search
// (certify/src/live_reduction.hpp): robots whose memory can be copied, with
// seeded faults, and an enumeration of their asynchronous runs that does not
// use the reduction, the referee or the live driver, only the model's events
// (check_event, apply_event). It gives
//  - every final world and whether any decision departs, by a depth-first
//    search of every event order that merges equal states (world and every
//    robot's memory);
//  - the number of equivalence classes of runs (Mazurkiewicz traces under
//    the dependency "same robot or same vertex's device", a crash of robot r
//    an event of r, two crashes dependent while one would use up the
//    budget), by counting the runs of a depth-first search with sleep sets
//    and no other reduction (Godefroid 1996: it explores exactly one run per
//    trace), memoised on (state, sleep set).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mrdfs/certify/live.hpp"
#include "mrdfs/model/events.hpp"

namespace mrdfs::test {

// The robots' seeded faults: each breaks one rule of Algorithm 1 from the
// robot's point of view (none: the reference robots, lowest port among ties).
enum class Fault : std::uint8_t {
  none,
  highest_port,               // the highest eligible port, ignoring least-used (line 13)
  most_used,                  // the most-used eligible port (line 13 inverted)
  terminate_anywhere,         // with no eligible edge, terminates even away from the root (line 15)
  no_bounce,                  // never goes straight back on a bounce (lines 2-3)
  others_entrances_eligible,  // only its own entrance counts as ineligible (line 12)
  ignores_finished,           // finished edges count as eligible (line 12)
  literal_bounce,             // a bounce sets "last left" (line 2 read literally)
  quits_on_crash,             // once a peer is lost, terminates where it stands (crash:f)
};

inline const std::vector<Fault>& all_faults() {
  static const std::vector<Fault> faults{Fault::highest_port,   Fault::most_used,
                                         Fault::terminate_anywhere, Fault::no_bounce,
                                         Fault::others_entrances_eligible, Fault::ignores_finished,
                                         Fault::literal_bounce, Fault::quits_on_crash};
  return faults;
}

inline const char* fault_name(Fault f) {
  switch (f) {
    case Fault::none: return "none";
    case Fault::highest_port: return "highest-port";
    case Fault::most_used: return "most-used";
    case Fault::terminate_anywhere: return "terminate-anywhere";
    case Fault::no_bounce: return "no-bounce";
    case Fault::others_entrances_eligible: return "others-entrances-eligible";
    case Fault::ignores_finished: return "ignores-finished";
    case Fault::literal_bounce: return "literal-bounce";
    case Fault::quits_on_crash: return "quits-on-crash";
  }
  return "?";
}

// MR-DFS from the robot's point of view (its own memory; the device where it
// stands), with one fault; copyable, so that the enumeration can branch.
class TestRobots final : public Implementation {
 public:
  explicit TestRobots(Fault fault = Fault::none) : fault_(fault) {}
  std::string name() const override { return std::string("test robots, fault ") + fault_name(fault_); }
  void start_run(std::uint64_t, std::size_t robots, const std::string&) override {
    memory_.assign(robots, Memory{});
    peer_lost_ = false;
  }
  void crashed(std::uint64_t, RobotId, std::uint32_t) override { peer_lost_ = true; }
  void end_run(std::uint64_t) override {}

  Port decide(const Observation& o) override {
    Memory& me = memory_.at(o.robot);
    const Vertex v = o.vertex;
    if (fault_ == Fault::quits_on_crash && peer_lost_) return kNoPort;
    auto entrance = me.entrance.find(v);
    if (entrance == me.entrance.end()) {  // first visit (lines 6-7)
      entrance = me.entrance.emplace(v, o.arrival_port == kNoPort ? kNoEntrance : o.arrival_port).first;
    } else {
      auto left = me.last_left.find(v);
      const bool bounce = left == me.last_left.end() || left->second != o.arrival_port;
      if (bounce && fault_ != Fault::no_bounce) {  // lines 2-3
        if (fault_ == Fault::literal_bounce) me.last_left[v] = o.arrival_port;
        return o.arrival_port;
      }
    }
    std::vector<Port> eligible;  // line 12
    for (Port p = 0; p < o.ports.size(); ++p) {
      if (o.ports[p].finished && fault_ != Fault::ignores_finished) continue;
      bool entrance_edge = false;
      for (const Observation::Visitor& visitor : o.visitors)
        if (visitor.entrance == p && (fault_ != Fault::others_entrances_eligible || visitor.robot == o.robot))
          entrance_edge = true;
      if (!entrance_edge) eligible.push_back(p);
    }
    Port choice = kNoPort;
    if (!eligible.empty()) {  // line 13
      choice = eligible.front();
      for (Port p : eligible) {
        const int d = o.ports[p].departures, best = o.ports[choice].departures;
        if (fault_ == Fault::highest_port) choice = p;
        else if (fault_ == Fault::most_used ? d > best : d < best) choice = p;
      }
    } else if (!o.root && fault_ != Fault::terminate_anywhere) {
      choice = entrance->second;  // line 15
    }
    if (choice != kNoPort) me.last_left[v] = choice;
    return choice;
  }

  // Returns every robot's memory as a key.
  std::string memory() const {
    std::string key(1, peer_lost_ ? '1' : '0');
    for (const Memory& m : memory_) {
      for (const auto& [v, p] : m.entrance) key += std::to_string(v) + ":" + std::to_string(p) + ",";
      key += '|';
      for (const auto& [v, p] : m.last_left) key += std::to_string(v) + ":" + std::to_string(p) + ",";
      key += '/';
    }
    return key;
  }

 private:
  struct Memory {
    std::map<Vertex, Port> entrance, last_left;
  };
  Fault fault_;
  std::vector<Memory> memory_;
  bool peer_lost_ = false;
};

// What enumerating every asynchronous run of robots on a model found.
struct Enumeration {
  std::set<World> finals;       // the final worlds of the runs that conform
  bool departs = false;         // some decision of some run is not the model's
  std::uint64_t classes = 0;    // equivalence classes of the runs (counted only if none departs)
  std::size_t states = 0;       // distinct states visited
};

// The enumeration (see the file's comment); `count` asks for the classes.
class AsyncEnumeration {
 public:
  AsyncEnumeration(const Model& model, Fault fault) : model_(model), fault_(fault) {}

  Enumeration run(bool count) {
    State start{model_.genesis(), TestRobots(fault_), std::vector<Port>(model_.robots(), kNoPort)};
    start.robots.start_run(1, model_.robots(), "");
    reach(start);
    result_.states = seen_.size();
    if (count && !result_.departs) result_.classes = classes(start, 0);
    return result_;
  }

 private:
  struct State {
    World world;
    TestRobots robots;
    std::vector<Port> arrived;  // each ready robot's arrival port (kNoPort: the start)
    std::string key() const {
      return std::string(world.begin(), world.end()) + robots.memory() +
             std::string(arrived.begin(), arrived.end());
    }
  };

  // Processes: robot r is r, its crash is k + r.
  bool enabled(const State& s, std::size_t p) const {
    const std::size_t k = model_.robots();
    if (p < k) {
      const RobotStatus status = model_.layout().status(s.world.data(), p);
      return status == RobotStatus::ready || status == RobotStatus::active;
    }
    return crash_budget(model_, s.world.data()) > 0 && model_.live(s.world.data(), p - k);
  }

  Vertex device(const State& s, std::size_t p) const {
    const WorldLayout& L = model_.layout();
    const std::uint8_t* w = s.world.data();
    if (L.status(w, p) == RobotStatus::ready) return L.vertex(w, p);
    return model_.graph().target(L.vertex(w, p), L.next_port(w, p)).neighbour;
  }

  bool independent(const State& s, std::size_t p, std::size_t q) const {
    const std::size_t k = model_.robots();
    if (p % k == q % k) return false;  // the same robot
    if (p < k && q < k) return device(s, p) != device(s, q);
    if (p >= k && q >= k) return crash_budget(model_, s.world.data()) >= 2;
    return true;
  }

  // Plays process p; nullopt if the robot's decision departs.
  std::optional<State> step(const State& s, std::size_t p) const {
    const std::size_t k = model_.robots();
    State next = s;
    std::uint8_t* w = next.world.data();
    const WorldLayout& L = model_.layout();
    if (p >= k) {
      const RobotId r = static_cast<RobotId>(p - k);
      apply_event(model_, w, Event{EventKind::crash, r, kNoPort, 0});
      next.robots.crashed(1, r, 0);
      return next;
    }
    const RobotId r = static_cast<RobotId>(p);
    if (L.status(w, r) == RobotStatus::ready) {
      const Port answer = next.robots.decide(observe(model_, w, 1, 0, r, next.arrived[r], {r}, {}));
      const Event e{EventKind::choose, r, answer, 0};
      if (check_event(model_, w, e)) return std::nullopt;
      apply_event(model_, w, e);
      return next;
    }
    const Vertex from = L.vertex(w, r);
    const Port back = model_.graph().target(from, L.next_port(w, r)).back;
    apply_event(model_, w, Event{EventKind::arrive, r, kNoPort, 0});
    next.arrived[r] = back;
    if (L.status(w, r) == RobotStatus::active) {  // a bounce: asked, it must go straight back
      const Port answer = next.robots.decide(observe(model_, w, 1, 0, r, back, {r}, {}));
      if (answer != back) return std::nullopt;
    }
    return next;
  }

  void reach(const State& start) {
    std::vector<State> stack{start};
    seen_.insert(start.key());
    while (!stack.empty()) {
      State s = std::move(stack.back());
      stack.pop_back();
      if (model_.is_final(s.world.data())) {
        result_.finals.insert(s.world);
        continue;
      }
      for (std::size_t p = 0; p < 2 * model_.robots(); ++p) {
        if (!enabled(s, p)) continue;
        std::optional<State> next = step(s, p);
        if (!next) {
          result_.departs = true;
          continue;
        }
        if (seen_.insert(next->key()).second) stack.push_back(std::move(*next));
      }
    }
  }

  std::uint64_t classes(const State& s, std::uint64_t sleep) {
    if (model_.is_final(s.world.data())) return 1;
    const std::string key = s.key() + "#" + std::to_string(sleep);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    std::uint64_t total = 0, explored = 0;
    for (std::size_t p = 0; p < 2 * model_.robots(); ++p) {
      if (!enabled(s, p) || (sleep >> p & 1)) continue;
      std::uint64_t child_sleep = 0;
      for (std::size_t q = 0; q < 2 * model_.robots(); ++q)
        if (((sleep | explored) >> q & 1) && enabled(s, q) && independent(s, p, q)) child_sleep |= std::uint64_t{1} << q;
      total += classes(*step(s, p), child_sleep);
      explored |= std::uint64_t{1} << p;
    }
    memo_.emplace(key, total);
    return total;
  }

  const Model& model_;
  Fault fault_;
  Enumeration result_;
  std::unordered_set<std::string> seen_;
  std::unordered_map<std::string, std::uint64_t> memo_;
};

}  // namespace mrdfs::test
