// The deterministic policies and the policy-driven step (see policy.hpp).
#include "mrdfs/model/policy.hpp"

#include <algorithm>
#include <array>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  MRDFS_INVARIANT(n > 0, "uniform_below(0)");
  // Rejection sampling: unbiased and independent of the standard library.
  const std::uint64_t limit = (~std::uint64_t{0} / n) * n;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}

namespace {

class FirstPolicy final : public Policy {
 public:
  std::string name() const override { return "first"; }
  void order(const Model&, const std::uint8_t*, Vertex, std::span<RobotId>) override {}
  Port pick(const Model&, const std::uint8_t*, RobotId, std::span<const Port> allowed) override {
    return allowed.front();
  }
};

class RandomPolicy final : public Policy {
 public:
  explicit RandomPolicy(std::uint64_t seed) : rng_(seed), seed_(seed) {}
  std::string name() const override { return "random(seed=" + std::to_string(seed_) + ")"; }
  void order(const Model&, const std::uint8_t*, Vertex, std::span<RobotId> robots) override {
    for (std::size_t i = robots.size(); i > 1; --i)
      std::swap(robots[i - 1], robots[uniform_below(rng_, i)]);
  }
  Port pick(const Model&, const std::uint8_t*, RobotId, std::span<const Port> allowed) override {
    return allowed[uniform_below(rng_, allowed.size())];
  }
  // Each traversal's duration uniform in 1..D: having travelled j units, the
  // traversal ends now with probability 1/(D - j), the chance that a uniform
  // duration is j + 1 given that it is more than j.
  bool travel_on(const Model& model, const std::uint8_t* world, RobotId r) override {
    const unsigned travelled = model.layout().travelled(world, r);
    if (travelled >= model.rules().durations) return false;  // only a seeded fault lets it get this far
    return uniform_below(rng_, model.rules().durations - travelled) != 0;
  }

 private:
  std::mt19937_64 rng_;
  std::uint64_t seed_;
};

class HomogeneousPolicy final : public Policy {
 public:
  std::string name() const override { return "homogeneous"; }
  void order(const Model&, const std::uint8_t*, Vertex, std::span<RobotId>) override {
    taken_.fill(0);
  }
  Port pick(const Model&, const std::uint8_t*, RobotId, std::span<const Port> allowed) override {
    Port best = allowed.front();
    for (Port p : allowed)
      if (p != kNoPort && taken_[p] < taken_[best]) best = p;
    if (best != kNoPort) ++taken_[best];
    return best;
  }

 private:
  std::array<std::uint32_t, 256> taken_{};
};

constexpr std::array<std::string_view, 3> kPolicyNames{"first", "random", "homogeneous"};

}  // namespace

std::span<const std::string_view> policy_names() { return kPolicyNames; }

std::unique_ptr<Policy> make_policy(std::string_view name, std::uint64_t seed) {
  if (name == "first") return std::make_unique<FirstPolicy>();
  if (name == "random") return std::make_unique<RandomPolicy>(seed);
  if (name == "homogeneous") return std::make_unique<HomogeneousPolicy>();
  return nullptr;
}

std::vector<Port> joint_move_of(const Model& model, const StepRecord& record, const std::uint8_t* w) {
  const WorldLayout& L = model.layout();
  std::vector<Port> move(L.robots, kNoPort);
  for (std::size_t i = 0; i < L.robots; ++i)
    if (L.status(w, i) == RobotStatus::active)
      move[i] = i < record.arrival_port.size() && record.arrival_port[i] == kTravelling ? kTravelling
                                                                                        : L.next_port(w, i);
  for (RobotId r : record.crashed) move[r] = kCrashed;
  return move;
}

void policy_step(const Model& model, std::uint8_t* w, Policy& policy, StepRecord& record) {
  const WorldLayout& L = model.layout();
  const std::size_t k = L.robots;
  record.from.resize(k);
  record.moved.resize(k);
  record.arrival_port.resize(k);
  record.arrival.assign(k, Arrival::none);
  // durations:D: the policy says which traversals go on.
  std::vector<std::uint8_t> travel_on(k, 0);
  for (std::size_t i = 0; i < k; ++i) {
    record.from[i] = L.vertex(w, i);
    record.moved[i] = L.status(w, i) == RobotStatus::active ? L.next_port(w, i) : kNoPort;
    const RobotId r = static_cast<RobotId>(i);
    if (may_travel_on(model, w, r) && policy.travel_on(model, w, r)) {
      travel_on[i] = 1;
      record.moved[i] = kNoPort;  // its traversal does not end in this step
    }
  }
  if (L.phase(w) == Phase::genesis) std::fill(record.moved.begin(), record.moved.end(), kNoPort);
  move_robots(model, w, record.arrival_port.data(), travel_on.data());
  record.time = L.time(w);
  const bool interleaved = model.rules().interleaved;

  // The robots that take part in announcing, grouped by vertex.
  std::vector<RobotId> members;
  members.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    RobotId r = static_cast<RobotId>(i);
    if (L.status(w, i) != RobotStatus::active || record.arrival_port[i] == kTravelling) continue;
    if (interleaved) {
      members.push_back(r);
      continue;
    }
    record.arrival[i] = arrive(model, w, r, record.arrival_port[i]);
    if (announces(record.arrival[i])) members.push_back(r);
  }
  std::stable_sort(members.begin(), members.end(),
                   [&](RobotId a, RobotId b) { return L.vertex(w, a) < L.vertex(w, b); });
  record.choices.clear();
  Port allowed[256];
  for (std::size_t j = 0; j < members.size();) {
    std::size_t end = j;
    Vertex v = L.vertex(w, members[j]);
    while (end < members.size() && L.vertex(w, members[end]) == v) ++end;
    VertexChoices vc;
    vc.vertex = v;
    vc.order.assign(members.begin() + static_cast<std::ptrdiff_t>(j),
                    members.begin() + static_cast<std::ptrdiff_t>(end));
    policy.order(model, w, v, vc.order);
    for (RobotId r : vc.order) {
      if (interleaved) {
        record.arrival[r] = arrive(model, w, r, record.arrival_port[r]);
        if (record.arrival[r] == Arrival::bounce) {
          vc.ports.push_back(L.next_port(w, r));
          continue;
        }
      }
      std::size_t n = allowed_ports(model, w, r, allowed);
      Port p = policy.pick(model, w, r, std::span<const Port>(allowed, n));
      MRDFS_INVARIANT(std::find(allowed, allowed + n, p) != allowed + n,
                      "a policy picked a port outside the allowed ones");
      announce(model, w, r, p);
      vc.ports.push_back(p);
    }
    record.choices.push_back(std::move(vc));
    j = end;
  }
}

}  // namespace mrdfs
