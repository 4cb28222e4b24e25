// Optimal-DPOR for live asynchronous certification (see live_reduction.hpp).
//
// The phases of one run, as the search drives them:
//  begin_run  the run replays the nodes up to the branch point, then takes
//             the first branch of that node's wakeup tree;
//  next       at a fresh node: follow the wakeup subtree inherited from the
//             branch, or else play the lowest robot that is awake;
//  end_run    reverse_races (the wakeup trees grow), add_crash_roots (the
//             roots to explore grow), backtrack (the deepest node with a
//             wakeup branch left is where the exploration's next run
//             branches), then choose_next_exploration: a root just found is
//             explored first; an exploration with nothing left is popped.
// Happens-before is kept with vector clocks over processes (a robot's events;
// a crash of robot r is process k + r); a resource is a robot or a vertex's
// device, and two events are dependent iff they share one.
#include "live_reduction.hpp"

#include <algorithm>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::live {

Reduction::Reduction(std::size_t robots, std::size_t vertices, std::size_t crash_budget)
    : robots_(robots), vertices_(vertices), crash_budget_(crash_budget) {
  MRDFS_INVARIANT(robots >= 1 && robots <= 64, "the reduction keeps its sleep sets in 64 bits");
  stack_.emplace_back();  // the search from the start, no crash
}

bool Reduction::dependent(const Step& a, const Step& b) {
  return a.robot == b.robot || (a.device != kNoDevice && a.device == b.device);
}

// A robot is a weak initial of a sequence after a point (WI in the J. ACM
// paper) iff its first event in the sequence depends on no earlier event of
// the sequence, or it has no event there and its next event depends on none.
bool Reduction::weak_initial(RobotId robot, Vertex device, const std::vector<Step>& sequence) const {
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (sequence[i].robot != robot) continue;
    for (std::size_t j = 0; j < i; ++j)
      if (dependent(sequence[j], sequence[i])) return false;
    return true;
  }
  if (device == kNoDevice) return false;
  const Step probe{robot, false, device};
  return std::none_of(sequence.begin(), sequence.end(), [&](const Step& s) { return dependent(probe, s); });
}

bool Reduction::begin_run() {
  if (done_) return false;
  run_.clear();
  inherited_.clear();
  return true;
}

std::optional<Order> Reduction::next(std::span<const Vertex> devices) {
  MRDFS_INVARIANT(devices.size() == robots_, "one device per robot");
  Exploration& x = stack_.back();
  const std::size_t position = run_.size();
  auto expected_of = [](const Step& s) { return s.asked ? std::optional<Step>(s) : std::nullopt; };
  if (position < x.root.size()) return Order{x.root[position].robot, x.root[position].crash, expected_of(x.root[position])};
  const std::size_t depth = position - x.root.size();
  auto take_branch = [&](Node& node) {
    Branch branch = std::move(node.wakeup.front());
    node.wakeup.erase(node.wakeup.begin());
    MRDFS_INVARIANT(devices[branch.robot] == branch.device, "a wakeup branch plays the event it was made for");
    node.chosen = branch.robot;
    node.played = true;
    inherited_ = std::move(branch.children);
    return Order{branch.robot, false, std::move(branch.expected)};
  };
  if (depth < x.nodes.size()) {
    Node& node = x.nodes[depth];
    MRDFS_INVARIANT(std::equal(devices.begin(), devices.end(), node.devices.begin()),
                    "a replayed point is the point it was");
    if (x.branch && depth == x.replay) {
      x.branch = false;
      return take_branch(node);
    }
    MRDFS_INVARIANT(depth < x.replay, "only the nodes before the branch are replayed");
    return Order{node.chosen, false, expected_of(x.last_run[position])};
  }
  Node node;
  node.devices.assign(devices.begin(), devices.end());
  if (depth > 0) {
    // Sleep' = the sleepers whose next events are independent of the one played.
    const Node& parent = x.nodes[depth - 1];
    const RobotId p = parent.chosen;
    for (std::size_t q = 0; q < robots_; ++q)
      if ((parent.sleep >> q & 1) && q != p && parent.devices[q] != parent.devices[p]) node.sleep |= std::uint64_t{1} << q;
  }
  node.wakeup = std::move(inherited_);
  inherited_.clear();
  if (!node.wakeup.empty()) {
    x.nodes.push_back(std::move(node));
    return take_branch(x.nodes.back());
  }
  // Any robot awake will do (the classes explored are the same); the one
  // that has played fewest events so far (then the lowest id) interleaves
  // the robots from the first run on, as a synchronous run would, where the
  // robots meet and most faults show.
  std::vector<std::size_t> played(robots_, 0);
  for (const Step& s : run_) ++played[s.robot];
  std::optional<RobotId> pick;
  for (std::size_t q = 0; q < robots_; ++q)
    if (devices[q] != kNoDevice && !(node.sleep >> q & 1) && (!pick || played[q] < played[*pick]))
      pick = static_cast<RobotId>(q);
  if (!pick) {
    x.nodes.push_back(std::move(node));  // blocked: every robot that can act sleeps
    return std::nullopt;
  }
  node.chosen = *pick;
  node.played = true;
  x.nodes.push_back(std::move(node));
  return Order{*pick, false, std::nullopt};
}

void Reduction::played(const Step& step) { run_.push_back(step); }

void Reduction::insert(Node& node, std::vector<Step> sequence) {
  // The last event of a reversed race is played in a new history: its answer
  // may differ, so it carries no expectation; every other one must repeat.
  const std::size_t last = sequence.size() - 1;
  std::vector<bool> expect(sequence.size(), true);
  expect[last] = false;
  std::vector<Branch>* level = &node.wakeup;
  while (true) {
    Branch* into = nullptr;
    for (Branch& branch : *level)
      if (weak_initial(branch.robot, branch.device, sequence)) {
        into = &branch;
        break;
      }
    if (into == nullptr) break;
    if (into->children.empty()) return;  // a leaf: the runs from it cover the sequence
    const auto first = std::find_if(sequence.begin(), sequence.end(),
                                    [&](const Step& s) { return s.robot == into->robot; });
    if (first != sequence.end()) {
      expect.erase(expect.begin() + (first - sequence.begin()));
      sequence.erase(first);
    }
    if (sequence.empty()) return;
    level = &into->children;
  }
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    Branch branch{sequence[i].robot, sequence[i].device,
                  expect[i] && sequence[i].asked ? std::optional<Step>(sequence[i]) : std::nullopt, {}};
    level->push_back(std::move(branch));
    level = &level->back().children;
  }
}

void Reduction::end_run() {
  Exploration& x = stack_.back();
  const std::vector<std::pair<std::size_t, std::size_t>> races = clocks_and_races();
  reverse_races(x, races);
  add_crash_roots(x);
  backtrack(x);
  x.last_run = std::move(run_);
  run_.clear();
  choose_next_exploration();
}

void Reduction::choose_next_exploration() {
  // A root found is explored before the search that found it goes on.
  while (!stack_.empty()) {
    Exploration& top = stack_.back();
    if (!top.pending.empty()) {
      Exploration child;
      child.root = std::move(top.pending.front());
      top.pending.pop_front();
      stack_.push_back(std::move(child));
      return;
    }
    if (!top.done) return;
    stack_.pop_back();
  }
  done_ = true;
}

std::size_t Reduction::process(const Step& s) const { return s.crash ? robots_ + s.robot : std::size_t{s.robot}; }

bool Reduction::happens_before(std::size_t i, std::size_t j) const {
  return clock_[j * 2 * robots_ + process(run_[i])] >= i + 1;
}

std::vector<std::pair<std::size_t, std::size_t>> Reduction::clocks_and_races() {
  const std::size_t root = stack_.back().root.size();
  // clock_[j * processes + q] = 1 + the position of the last event of process
  // q that happens before event j (or is j), 0 if none.
  const std::size_t n = run_.size(), processes = 2 * robots_;
  clock_.assign(n * processes, 0);
  std::vector<std::int64_t> last_on(robots_ + vertices_, -1);
  std::vector<std::pair<std::size_t, std::size_t>> races;
  for (std::size_t j = 0; j < n; ++j) {
    const Step& s = run_[j];
    std::int64_t direct[2] = {last_on[s.robot], s.device == kNoDevice ? -1 : last_on[robots_ + s.device]};
    if (direct[1] == direct[0]) direct[1] = -1;
    for (std::int64_t c : direct)
      if (c >= 0)
        for (std::size_t q = 0; q < processes; ++q)
          clock_[j * processes + q] =
              std::max(clock_[j * processes + q], clock_[static_cast<std::size_t>(c) * processes + q]);
    clock_[j * processes + process(s)] = static_cast<std::uint32_t>(j + 1);
    // A race: a direct predecessor of another process after the root that
    // does not happen before j through the other direct predecessor.
    if (j >= root)
      for (int a = 0; a < 2; ++a) {
        const std::int64_t i = direct[a], other = direct[1 - a];
        if (i < static_cast<std::int64_t>(root) || process(run_[static_cast<std::size_t>(i)]) == process(s))
          continue;
        if (other > i && happens_before(static_cast<std::size_t>(i), static_cast<std::size_t>(other))) continue;
        races.emplace_back(static_cast<std::size_t>(i), j);
      }
    last_on[s.robot] = static_cast<std::int64_t>(j);
    if (s.device != kNoDevice) last_on[robots_ + s.device] = static_cast<std::int64_t>(j);
  }
  return races;
}

void Reduction::reverse_races(Exploration& x, const std::vector<std::pair<std::size_t, std::size_t>>& races) {
  // v = notdep(e, E).e', inserted at pre(E, e) unless a sleeping robot is a
  // weak initial of it (J. ACM 2017, Algorithm 2, lines 2-6).
  const std::size_t n = run_.size();
  std::vector<char> tainted(robots_ + vertices_);
  auto touches = [&](const Step& s) { return tainted[s.robot] || (s.device != kNoDevice && tainted[robots_ + s.device]); };
  auto taint = [&](const Step& s) {
    tainted[s.robot] = 1;
    if (s.device != kNoDevice) tainted[robots_ + s.device] = 1;
  };
  for (const auto& [i, j] : races) {
    std::fill(tainted.begin(), tainted.end(), 0);
    taint(run_[i]);
    std::vector<Step> sequence;
    for (std::size_t m = i + 1; m < n; ++m) {
      if (touches(run_[m]))
        taint(run_[m]);  // happens after e
      else
        sequence.push_back(run_[m]);
    }
    sequence.push_back(run_[j]);
    Node& node = x.nodes[i - x.root.size()];
    bool covered = false;
    for (std::size_t q = 0; q < robots_ && !covered; ++q)
      covered = (node.sleep >> q & 1) && weak_initial(static_cast<RobotId>(q), node.devices[q], sequence);
    if (!covered) insert(node, std::move(sequence));
  }
}

void Reduction::add_crash_roots(Exploration& x) {
  const std::vector<Step>& root = x.root;
  std::size_t crashes = 0;
  std::uint64_t crashed = 0;
  for (const Step& s : root)
    if (s.crash) {
      ++crashes;
      crashed |= std::uint64_t{1} << s.robot;
    }
  if (crashes >= crash_budget_) return;
  const std::size_t n = run_.size();
  for (std::size_t r = 0; r < robots_; ++r) {
    if (crashed >> r & 1) continue;
    std::vector<std::size_t> own;  // robot r's events
    for (std::size_t j = 0; j < n; ++j)
      if (run_[j].robot == r && !run_[j].crash) own.push_back(j);
    std::size_t from = 0;  // it crashes after `count` of its events, at least those of the root
    while (from < own.size() && own[from] < root.size()) ++from;
    const std::size_t to = !own.empty() && run_[own.back()].terminates ? own.size() - 1 : own.size();
    for (std::size_t count = from; count <= to; ++count) {
      std::vector<Step> prefix(root.begin(), root.end());
      if (count > 0 && own[count - 1] >= root.size()) {
        const std::size_t cut = own[count - 1];
        for (std::size_t i = root.size(); i <= cut; ++i)
          if (i == cut || happens_before(i, cut)) prefix.push_back(run_[i]);
      }
      prefix.push_back(Step{static_cast<RobotId>(r), true, kNoDevice});
      if (roots_seen_.insert(trace_key(prefix)).second) x.pending.push_back(std::move(prefix));
    }
  }
}

void Reduction::backtrack(Exploration& x) {
  // The deepest node with a wakeup branch left is where the next run
  // branches; with none, the exploration is done.
  while (!x.nodes.empty() && !x.nodes.back().played) x.nodes.pop_back();
  for (std::size_t d = x.nodes.size(); d-- > 0;) {
    Node& node = x.nodes[d];
    node.sleep |= std::uint64_t{1} << node.chosen;
    if (!node.wakeup.empty()) {
      x.nodes.resize(d + 1);
      x.replay = d;
      x.branch = true;
      return;
    }
  }
  x.nodes.clear();
  x.branch = false;
  x.done = true;
}

std::string Reduction::trace_key(const std::vector<Step>& steps) const {
  // A trace is fixed by the order of the events on each resource (the
  // projection lemma): one list of process ids per robot and per device.
  std::vector<std::string> on(robots_ + vertices_);
  for (const Step& s : steps) {
    const char process = static_cast<char>(s.crash ? robots_ + s.robot : s.robot);
    on[s.robot] += process;
    if (s.device != kNoDevice) on[robots_ + s.device] += process;
  }
  std::string key;
  for (const std::string& list : on) {
    key += list;
    key += '\xff';
  }
  return key;
}

}  // namespace mrdfs::live
