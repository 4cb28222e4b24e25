// The successor enumerator (see successors.hpp for the method).
#include "mrdfs/model/successors.hpp"

#include <algorithm>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

SuccessorEnumerator::SuccessorEnumerator(const Model& model, Enumeration how)
    : model_(model),
      how_(model.rules().interleaved || model.rules().mutation != Mutation::none ? Enumeration::literal : how),
      k_(model.robots()) {
  const std::size_t bytes = model.layout().bytes;
  post_.resize(bytes);
  out_.resize(bytes);
  joint_move_.resize(k_);
  arrival_port_.resize(k_);
  arrival_.resize(k_);
  groups_.reserve(k_);
  group_robots_.reserve(k_);
  odometer_.resize(k_ + 1);
  std::size_t max_degree = 0;
  for (Vertex v = 0; v < model.graph().vertex_count(); ++v)
    max_degree = std::max(max_degree, model.graph().degree(v));
  eligible_.resize(max_degree + 1);
  level_.resize(max_degree + 1);
  remaining_.resize(max_degree + 1);
  subset_.resize(max_degree + 1);
  assignment_.resize(k_);
  used_.resize(k_);
  allowed_.resize(max_degree + 1);
  faulted_.resize(bytes);
  travel_on_.assign(k_, 0);
  travellers_.reserve(k_);
  MRDFS_INVARIANT(!model.rules().async, "the step enumerator is for synchronous rules (async: EventEnumerator)");
}

bool SuccessorEnumerator::faults_possible(const std::uint8_t* world) const {
  const WorldLayout& L = model_.layout();
  if (L.phase(world) != Phase::running) return false;
  if (crash_budget(model_, world) > 0)
    for (std::size_t i = 0; i < k_; ++i)
      if (model_.live(world, i)) return true;
  return erasure_possible(model_, world);
}

void SuccessorEnumerator::find_travellers(const std::uint8_t* world) {
  travellers_.clear();
  if (model_.rules().durations != 0)
    for (std::size_t i = 0; i < k_; ++i)
      if (may_travel_on(model_, world, static_cast<RobotId>(i))) travellers_.push_back(static_cast<RobotId>(i));
  MRDFS_INVARIANT(travellers_.size() < 64, "more than 63 robots on their way at once");
}

void SuccessorEnumerator::set_travel_on(std::uint64_t mask) {
  std::fill(travel_on_.begin(), travel_on_.end(), 0);
  for (std::size_t b = 0; b < travellers_.size(); ++b)
    if (mask >> b & 1) travel_on_[travellers_[b]] = 1;
}

std::size_t SuccessorEnumerator::count(const std::uint8_t* world) {
  if (faults_possible(world)) return for_each(world, [](std::span<const Port>, std::span<const std::uint8_t>) {});
  find_travellers(world);
  std::size_t total = 0;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << travellers_.size()); ++mask) {
    set_travel_on(mask);
    if (!prepare(world)) return 0;
    std::size_t n = 1;
    for (const Group& g : groups_) n *= g.option_count;
    total += n;
  }
  return total;
}

bool SuccessorEnumerator::select(std::span<const Port> joint_move) {
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    bool found = false;
    for (std::uint32_t o = 0; o < g.option_count && !found; ++o) {
      const Port* option = options_.data() + g.first_option + o * g.robot_count;
      bool same = true;
      for (std::size_t j = 0; j < g.robot_count && same; ++j) {
        RobotId r = group_robots_[g.first_robot + j];
        same = arrival_[r] == Arrival::bounce || option[j] == joint_move[r];
      }
      if (same) {
        odometer_[gi] = o;
        found = true;
      }
    }
    if (!found) return false;
  }
  return true;
}

bool SuccessorEnumerator::find(const std::uint8_t* world, std::span<const Port> joint_move, std::uint8_t* out,
                               std::uint32_t erased_slot) {
  if (!faults_possible(world)) {
    // Straight to the one successor: each group's option for its robots.
    faults_ = StepFaults{};
    if (erased_slot != kNoSlot || joint_move.size() != k_) return false;
    // The robots the joint move keeps on their way, if they may be.
    find_travellers(world);
    std::fill(travel_on_.begin(), travel_on_.end(), 0);
    for (std::size_t i = 0; i < k_; ++i)
      if (joint_move[i] == kTravelling) {
        if (std::find(travellers_.begin(), travellers_.end(), static_cast<RobotId>(i)) == travellers_.end())
          return false;
        travel_on_[i] = 1;
      }
    if (!prepare(world) || !select(joint_move)) return false;
    build(world);
    if (!std::equal(joint_move_.begin(), joint_move_.end(), joint_move.begin(), joint_move.end())) return false;
    std::copy(out_.begin(), out_.end(), out);
    return true;
  }
  bool found = false;
  for_each(world, [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
    if (!found && faults_.erased_slot == erased_slot &&
        std::equal(jm.begin(), jm.end(), joint_move.begin(), joint_move.end())) {
      std::copy(s.begin(), s.end(), out);
      found = true;
    }
  });
  return found;
}

bool SuccessorEnumerator::prepare(const std::uint8_t* world) {
  const WorldLayout& L = model_.layout();
  // The same world as last time (the equivalence claims and certification
  // ask about the successors of one world many times): nothing to redo.
  if (prepared_valid_ && std::equal(world, world + L.bytes, prepared_.begin()) && travel_on_ == prepared_travel_on_)
    return prepared_result_;
  prepared_valid_ = false;
  if (model_.is_final(world)) return false;
  std::copy(world, world + L.bytes, post_.begin());
  move_robots(model_, post_.data(), arrival_port_.data(), model_.rules().durations != 0 ? travel_on_.data() : nullptr);
  const bool interleaved = model_.rules().interleaved;

  // Members of a group: robots that announce (interleaved: every robot that
  // arrived, bouncers included, since their marks are order-dependent there).
  group_robots_.clear();
  for (std::size_t i = 0; i < k_; ++i) {
    RobotId r = static_cast<RobotId>(i);
    if (interleaved) {
      arrival_[i] = L.status(post_.data(), i) == RobotStatus::active && arrival_port_[i] != kTravelling
                        ? Arrival::first_visit
                        : Arrival::none;
      if (arrival_[i] != Arrival::none) group_robots_.push_back(r);
    } else {
      arrival_[i] = arrive(model_, post_.data(), r, arrival_port_[i]);
      if (announces(arrival_[i])) group_robots_.push_back(r);
    }
  }
  // Group by vertex (ascending), robots by id within a group: a stable
  // insertion sort, since std::stable_sort allocates and k is small.
  for (std::size_t a = 1; a < group_robots_.size(); ++a) {
    RobotId r = group_robots_[a];
    Vertex v = L.vertex(post_.data(), r);
    std::size_t b = a;
    for (; b > 0 && L.vertex(post_.data(), group_robots_[b - 1]) > v; --b) group_robots_[b] = group_robots_[b - 1];
    group_robots_[b] = r;
  }
  groups_.clear();
  options_.clear();
  for (std::size_t j = 0; j < group_robots_.size();) {
    Vertex v = L.vertex(post_.data(), group_robots_[j]);
    std::size_t end = j;
    while (end < group_robots_.size() && L.vertex(post_.data(), group_robots_[end]) == v) ++end;
    Group g{v, static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(end - j),
            static_cast<std::uint32_t>(options_.size()), 0};
    if (how_ == Enumeration::literal)
      literal_options(world, g);
    else
      fast_options(g);
    MRDFS_INVARIANT(g.option_count > 0, "a group of announcing robots has no option");
    groups_.push_back(g);
    j = end;
  }
  if (interleaved)
    for (std::size_t i = 0; i < k_; ++i)
      arrival_[i] = arrive(model_, post_.data(), static_cast<RobotId>(i), arrival_port_[i]);
  prepared_.assign(world, world + L.bytes);
  prepared_travel_on_ = travel_on_;
  prepared_valid_ = true;
  prepared_result_ = true;
  return true;
}

void SuccessorEnumerator::add_option(Group& group, const Port* ports) {
  options_.insert(options_.end(), ports, ports + group.robot_count);
  ++group.option_count;
}

void SuccessorEnumerator::fast_options(Group& group) {
  const WorldLayout& L = model_.layout();
  const Graph& g = model_.graph();
  const Vertex v = group.vertex;
  const RobotId* robots = group_robots_.data() + group.first_robot;
  const std::size_t m = group.robot_count;

  std::size_t e = 0;
  for (Port p = 0; p < g.degree(v); ++p)
    if (model_.eligible(post_.data(), v, p)) eligible_[e++] = p;

  eligible_count_ = e;
  if (e == 0) {  // Alg. 1 lines 14-15: every robot retreats (or terminates at root).
    for (std::size_t j = 0; j < m; ++j) assignment_[j] = retreat_port(model_, post_.data(), robots[j]);
    add_option(group, assignment_.data());
    return;
  }
  if (model_.rules().no_preference) {
    no_preference_options(group);
    return;
  }

  // Water filling: the largest level L with need(L) = sum max(0, L - c_p) <= m.
  unsigned level = 0x100;
  for (std::size_t q = 0; q < e; ++q)
    level = std::min<unsigned>(level, L.departures(post_.data(), g.first_slot(v) + eligible_[q]));
  std::size_t need = 0;
  while (true) {
    std::size_t next = 0;
    for (std::size_t q = 0; q < e; ++q) {
      unsigned c = L.departures(post_.data(), g.first_slot(v) + eligible_[q]);
      if (c < level + 1) next += level + 1 - c;
    }
    if (next > m) break;
    need = next;
    ++level;
  }
  const std::size_t rest = m - need;
  // Ports at the level after filling are the candidates for the `rest` extra picks.
  std::size_t candidates = 0;
  for (std::size_t q = 0; q < e; ++q) {
    unsigned c = L.departures(post_.data(), g.first_slot(v) + eligible_[q]);
    level_[q] = static_cast<std::uint8_t>(c <= level ? level - c : 0);  // base increments
    if (c <= level) subset_[candidates++] = static_cast<std::uint8_t>(q);
  }
  MRDFS_INVARIANT(rest < candidates, "water filling left more picks than candidate ports");

  // Every `rest`-subset of the candidates, as an index combination.
  std::uint8_t pick[256];
  for (std::size_t s = 0; s < rest; ++s) pick[s] = static_cast<std::uint8_t>(s);
  while (true) {
    for (std::size_t q = 0; q < e; ++q) remaining_[q] = level_[q];
    for (std::size_t s = 0; s < rest; ++s) ++remaining_[subset_[pick[s]]];
    water_fill_assign(group, 0);
    // Next combination of `rest` out of `candidates`.
    std::size_t s = rest;
    while (s > 0 && pick[s - 1] == candidates - rest + s - 1) --s;
    if (s == 0) break;
    ++pick[s - 1];
    for (std::size_t t = s; t < rest; ++t) pick[t] = static_cast<std::uint8_t>(pick[t - 1] + 1);
  }
}

// Every assignment of the group's robots (from robot_index on) to the
// multiset of ports given by remaining_.
void SuccessorEnumerator::water_fill_assign(Group& group, std::size_t robot_index) {
  if (robot_index == group.robot_count) {
    add_option(group, assignment_.data());
    return;
  }
  for (std::size_t q = 0; q < eligible_count_; ++q) {
    if (remaining_[q] == 0) continue;
    --remaining_[q];
    assignment_[robot_index] = eligible_[q];
    water_fill_assign(group, robot_index + 1);
    ++remaining_[q];
  }
}

void SuccessorEnumerator::no_preference_options(Group& group) {
  const Vertex v = group.vertex;
  std::size_t e = 0;
  for (Port p = 0; p < model_.graph().degree(v); ++p)
    if (model_.eligible(post_.data(), v, p)) eligible_[e++] = p;
  const std::size_t m = group.robot_count;
  std::uint32_t digit[256] = {};
  while (true) {
    for (std::size_t j = 0; j < m; ++j) assignment_[j] = eligible_[digit[j]];
    add_option(group, assignment_.data());
    std::size_t j = 0;
    for (; j < m; ++j) {
      if (++digit[j] < e) break;
      digit[j] = 0;
    }
    if (j == m) break;
  }
}

void SuccessorEnumerator::literal_options(const std::uint8_t* /*world*/, Group& group) {
  const std::size_t bytes = model_.layout().bytes;
  const std::size_t m = group.robot_count;
  // Two worlds per depth: after the robot's arrival, after its announcement.
  if (stack_.size() < 2 * (m + 1) * bytes) stack_.resize(2 * (m + 1) * bytes);
  std::copy(post_.begin(), post_.end(), stack_.begin());
  std::fill(used_.begin(), used_.end(), 0);
  literal_recurse(group, 0);
}

void SuccessorEnumerator::literal_recurse(Group& group, std::size_t depth) {
  const std::size_t m = group.robot_count;
  if (depth == m) {
    // Keep each distinct assignment once.
    const Port* first = options_.data() + group.first_option;
    for (std::uint32_t o = 0; o < group.option_count; ++o)
      if (std::equal(assignment_.begin(), assignment_.begin() + static_cast<std::ptrdiff_t>(m),
                     first + o * m))
        return;
    add_option(group, assignment_.data());
    return;
  }
  const std::size_t bytes = model_.layout().bytes;
  std::uint8_t* here = stack_.data() + 2 * depth * bytes;
  std::uint8_t* arrived = here + bytes;
  std::uint8_t* next = here + 2 * bytes;
  const bool interleaved = model_.rules().interleaved;
  const RobotId* robots = group_robots_.data() + group.first_robot;
  for (std::size_t j = 0; j < m; ++j) {
    if (used_[j]) continue;
    used_[j] = 1;
    RobotId r = robots[j];
    std::copy(here, here + bytes, arrived);
    if (interleaved && arrive(model_, arrived, r, arrival_port_[r]) == Arrival::bounce) {
      assignment_[j] = model_.layout().next_port(arrived, r);
      std::copy(arrived, arrived + bytes, next);
      literal_recurse(group, depth + 1);
    } else {
      Port allowed[256];
      std::size_t n = allowed_ports(model_, arrived, r, allowed);
      for (std::size_t a = 0; a < n; ++a) {
        std::copy(arrived, arrived + bytes, next);
        announce(model_, next, r, allowed[a]);
        assignment_[j] = allowed[a];
        literal_recurse(group, depth + 1);
      }
    }
    used_[j] = 0;
  }
}

void SuccessorEnumerator::build(const std::uint8_t* /*world*/) {
  const WorldLayout& L = model_.layout();
  std::copy(post_.begin(), post_.end(), out_.begin());
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    const Port* option = options_.data() + g.first_option + odometer_[gi] * g.robot_count;
    for (std::size_t j = 0; j < g.robot_count; ++j) {
      RobotId r = group_robots_[g.first_robot + j];
      if (arrival_[r] == Arrival::bounce) continue;  // interleaved: its move is forced
      announce(model_, out_.data(), r, option[j]);
    }
  }
  for (std::size_t i = 0; i < k_; ++i)
    joint_move_[i] = L.status(out_.data(), i) != RobotStatus::active ? kNoPort
                     : arrival_port_[i] == kTravelling                 ? kTravelling
                                                                       : L.next_port(out_.data(), i);
}

}  // namespace mrdfs
