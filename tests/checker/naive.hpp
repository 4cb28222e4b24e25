// A deliberately naive enumerator of all executions, independent of the
// checker and of the model's SuccessorEnumerator, to cross-check both.
//
// No merging, no reductions: plain recursion over every execution. At each
// step it classifies the robots with the model's move/arrive rules (step 1-2
// of SEMANTICS.md) to learn who announces where, then, at each vertex, tries
// every announcement order and, for each robot in turn, every port of the
// vertex (and "none"), keeping a prefix only if mrdfs::perform_step accepts
// it (the step is refused naming a robot of the prefix iff the prefix breaks
// a rule; a refusal naming another robot only says the rest is missing).
// Distinct local assignments (robot -> port) are kept once; the product over
// vertices is performed with perform_step, and every resulting joint-move
// sequence is collected in a set, so "executions" is literally the number of
// distinct joint-move sequences to termination. Properties are evaluated
// through their interface along each execution, with their own monitors.
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/step.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::test {

struct NaiveResult {
  Uint128 executions = 0;
  std::uint32_t min_exploration_time = 0;
  std::uint32_t max_exploration_time = 0;
  std::vector<checker::Verdict> verdicts;  // per property
  // Per property: the least time of a violating world (the world after a
  // violating step, or a violating final world); 0 if none.
  std::vector<std::uint32_t> first_violation;
  std::size_t distinct_sequences = 0;      // size of the set of joint-move sequences
  std::set<std::vector<Port>> sequences;   // the joint moves of each execution, concatenated
};

class NaiveEnumerator {
 public:
  NaiveEnumerator(const Model& model, std::vector<const checker::Property*> properties)
      : model_(model), properties_(std::move(properties)) {}

  // Returns counts, times and verdicts over every execution of the model.
  NaiveResult run() {
    const std::size_t k = model_.robots();
    failed_.assign(properties_.size(), false);
    first_violation_.assign(properties_.size(), 0);
    std::vector<std::vector<std::uint8_t>> monitors;
    for (const checker::Property* p : properties_) {
      std::size_t bytes = 0;
      if (p->applies(model_)) bytes = p->exact_shared_monitor_bytes(model_) + k * p->exact_robot_monitor_bytes(model_);
      monitors.emplace_back(bytes, 0);
    }
    World genesis = model_.genesis();
    for (std::size_t p = 0; p < properties_.size(); ++p)
      if (properties_[p]->applies(model_)) properties_[p]->start(model_, genesis.data(), monitor(p, monitors[p]));
    sequence_.clear();
    recurse(genesis, monitors);
    NaiveResult r;
    r.executions = executions_;
    r.min_exploration_time = min_;
    r.max_exploration_time = max_;
    r.distinct_sequences = sequences_.size();
    r.sequences = sequences_;
    r.first_violation = first_violation_;
    checker::InstanceSummary summary;
    summary.executions = executions_;
    summary.min_exploration_time = min_;
    summary.max_exploration_time = max_;
    for (std::size_t p = 0; p < properties_.size(); ++p) {
      if (!properties_[p]->applies(model_)) {
        r.verdicts.push_back(checker::Verdict::not_applicable);
        continue;
      }
      bool fails = failed_[p];
      if (!fails && !properties_[p]->over_all_executions(model_, summary)) {
        // The witness of a failure over all executions is one of its extreme times.
        fails = true;
        const bool least = properties_[p]->over_all_witness() == checker::Property::Witness::least_time;
        r.first_violation[p] = least ? min_ : max_;
      }
      r.verdicts.push_back(fails ? checker::Verdict::fails : checker::Verdict::holds);
    }
    return r;
  }

 private:
  checker::Monitor monitor(std::size_t p, std::vector<std::uint8_t>& bytes) const {
    // One execution at a time: its monitors are exact.
    std::size_t shared = properties_[p]->applies(model_) ? properties_[p]->exact_shared_monitor_bytes(model_) : 0;
    std::size_t per_robot = properties_[p]->applies(model_) ? properties_[p]->exact_robot_monitor_bytes(model_) : 0;
    return checker::Monitor{bytes.data(), bytes.data() + shared, per_robot, true};
  }

  void recurse(const World& world, const std::vector<std::vector<std::uint8_t>>& monitors) {
    const WorldLayout& L = model_.layout();
    if (model_.is_final(world.data())) {
      std::uint32_t t = model_.exploration_time(world.data());
      if (executions_ == 0 || t < min_) min_ = t;
      if (executions_ == 0 || t > max_) max_ = t;
      ++executions_;
      sequences_.insert(sequence_);
      for (std::size_t p = 0; p < properties_.size(); ++p) {
        if (!properties_[p]->applies(model_)) continue;
        std::vector<std::uint8_t> m = monitors[p];
        if (!properties_[p]->at_end(model_, world.data(), monitor(p, m))) violated(p, L.time(world.data()));
      }
      return;
    }
    // Who announces where (steps 1-2 on a copy).
    World post = world;
    std::vector<Port> arrival(model_.robots());
    move_robots(model_, post.data(), arrival.data());
    std::map<Vertex, std::vector<RobotId>> groups;
    for (std::size_t i = 0; i < model_.robots(); ++i) {
      RobotId r = static_cast<RobotId>(i);
      if (model_.rules().interleaved) {
        if (L.status(post.data(), i) == RobotStatus::active) groups[L.vertex(post.data(), i)].push_back(r);
      } else if (announces(arrive(model_, post.data(), r, arrival[i]))) {
        groups[L.vertex(post.data(), i)].push_back(r);
      }
    }
    // Every distinct local assignment per vertex.
    std::vector<std::vector<VertexChoices>> options;
    for (const auto& [v, robots] : groups) {
      std::map<std::vector<Port>, VertexChoices> distinct;
      VertexChoices prefix{v, {}, {}};
      local(world, robots, prefix, distinct);
      std::vector<VertexChoices> list;
      for (auto& [key, choice] : distinct) list.push_back(choice);
      if (list.empty()) throw std::logic_error("naive: a vertex has no valid announcement");
      options.push_back(std::move(list));
    }
    // The product over vertices.
    std::vector<std::size_t> odometer(options.size(), 0);
    while (true) {
      StepChoices choices;
      for (std::size_t g = 0; g < options.size(); ++g) choices.push_back(options[g][odometer[g]]);
      World next = world;
      if (perform_step(model_, next.data(), choices)) throw std::logic_error("naive: product step refused");
      std::vector<Port> move(model_.robots(), kNoPort);
      for (std::size_t i = 0; i < model_.robots(); ++i)
        if (L.status(next.data(), i) == RobotStatus::active) move[i] = L.next_port(next.data(), i);
      std::vector<std::vector<std::uint8_t>> next_monitors = monitors;
      for (std::size_t p = 0; p < properties_.size(); ++p) {
        if (!properties_[p]->applies(model_) || !properties_[p]->observes_steps()) continue;
        if (!properties_[p]->step(model_, world.data(), move, next.data(), monitor(p, next_monitors[p])))
          violated(p, L.time(next.data()));
      }
      sequence_.insert(sequence_.end(), move.begin(), move.end());
      recurse(next, next_monitors);
      sequence_.resize(sequence_.size() - move.size());
      std::size_t g = 0;
      for (; g < options.size(); ++g) {
        if (++odometer[g] < options[g].size()) break;
        odometer[g] = 0;
      }
      if (g == options.size()) break;
    }
  }

  void violated(std::size_t p, std::uint32_t time) {
    if (!failed_[p] || time < first_violation_[p]) first_violation_[p] = time;
    failed_[p] = true;
  }

  // Extends `prefix` at one vertex by every robot not yet in it and every port.
  void local(const World& world, const std::vector<RobotId>& robots, VertexChoices& prefix,
             std::map<std::vector<Port>, VertexChoices>& distinct) {
    if (prefix.order.size() == robots.size()) {
      std::vector<Port> key(model_.robots(), kNoPort);
      for (std::size_t j = 0; j < prefix.order.size(); ++j) key[prefix.order[j]] = prefix.ports[j];
      distinct.emplace(key, prefix);
      return;
    }
    const std::size_t degree = model_.graph().degree(prefix.vertex);
    for (RobotId r : robots) {
      if (std::find(prefix.order.begin(), prefix.order.end(), r) != prefix.order.end()) continue;
      // "None" (terminate) first: when it is allowed nothing else is
      // (SEMANTICS.md step 3: a robot terminates only if no edge is
      // eligible at the root), so the other ports are not tried then. (It
      // also avoided an out-of-bounds read in the model's refusal text, since
      // fixed: docs/checker.md.)
      for (std::size_t port = 0; port <= degree; ++port) {
        Port p = port == 0 ? kNoPort : static_cast<Port>(port - 1);
        prefix.order.push_back(r);
        prefix.ports.push_back(p);
        World scratch = world;
        std::optional<StepViolation> refusal = perform_step(model_, scratch.data(), {prefix});
        bool valid = !refusal || std::find(prefix.order.begin(), prefix.order.end(), refusal->robot) == prefix.order.end();
        if (valid) local(world, robots, prefix, distinct);
        prefix.order.pop_back();
        prefix.ports.pop_back();
        if (valid && p == kNoPort) break;
      }
    }
  }

  const Model& model_;
  std::vector<const checker::Property*> properties_;
  std::vector<bool> failed_;
  std::vector<std::uint32_t> first_violation_;
  Uint128 executions_ = 0;
  std::uint32_t min_ = 0, max_ = 0;
  std::vector<Port> sequence_;
  std::set<std::vector<Port>> sequences_;
};

}  // namespace mrdfs::test
