// A deliberately naive enumerator of every asynchronous execution, to
// cross-check the untimed search: plain recursion over every interleaving, no
// merging, no reductions, and not the model's EventEnumerator. At each world
// it tries, for every robot, every event kind and every port (and "none"),
// keeping what mrdfs::check_event allows, and applies it with
// mrdfs::apply_event. Every execution is a sequence of events (robot, kind,
// port) from genesis until no robot can act; the set of them is collected, so
// "executions" is literally the number of distinct event sequences. Properties
// are evaluated along each execution through their interface, with exact
// monitors. For acyclic readings only (async, crash:f): a run that goes on for
// more than `limit` events is reported as such. Collecting the sequences
// (`collect`) costs memory per execution: only for small counts.
#pragma once

#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::test {

struct NaiveAsyncResult {
  Uint128 executions = 0;
  std::vector<checker::Verdict> verdicts;  // per property
  std::set<std::vector<std::tuple<int, int, int>>> sequences;  // (robot, kind, port) per event
  std::set<std::vector<std::pair<Vertex, Vertex>>> edge_sequences;  // k = 1: the directed edges traversed
  bool too_long = false;
};

class NaiveAsyncEnumerator {
 public:
  NaiveAsyncEnumerator(const Model& model, std::vector<const checker::Property*> properties, bool collect = false,
                       std::size_t limit = 4096)
      : model_(model), properties_(std::move(properties)), collect_(collect), limit_(limit) {}

  NaiveAsyncResult run() {
    failed_.assign(properties_.size(), false);
    std::vector<std::vector<std::uint8_t>> monitors;
    for (const checker::Property* p : properties_) {
      std::size_t bytes = 0;
      if (p->applies(model_))
        bytes = p->exact_shared_monitor_bytes(model_) + model_.robots() * p->exact_robot_monitor_bytes(model_);
      monitors.emplace_back(bytes, 0);
    }
    World genesis = model_.genesis();
    for (std::size_t p = 0; p < properties_.size(); ++p)
      if (properties_[p]->applies(model_)) properties_[p]->start(model_, genesis.data(), monitor(p, monitors[p]));
    recurse(genesis, monitors);
    NaiveAsyncResult r;
    r.executions = executions_;
    r.sequences = sequences_;
    r.edge_sequences = edges_;
    r.too_long = too_long_;
    checker::InstanceSummary summary;
    summary.executions = executions_;
    summary.final_states = executions_ > 0 ? 1 : 0;
    for (std::size_t p = 0; p < properties_.size(); ++p) {
      if (!properties_[p]->applies(model_)) {
        r.verdicts.push_back(checker::Verdict::not_applicable);
        continue;
      }
      bool fails = failed_[p] || !properties_[p]->over_all_executions(model_, summary);
      if (properties_[p]->quantifier() == checker::Quantifier::existential) fails = !properties_[p]->over_all_executions(model_, summary);
      r.verdicts.push_back(fails ? checker::Verdict::fails : checker::Verdict::holds);
    }
    return r;
  }

 private:
  checker::Monitor monitor(std::size_t p, std::vector<std::uint8_t>& bytes) const {
    const bool on = properties_[p]->applies(model_);
    const std::size_t shared = on ? properties_[p]->exact_shared_monitor_bytes(model_) : 0;
    const std::size_t per_robot = on ? properties_[p]->exact_robot_monitor_bytes(model_) : 0;
    return checker::Monitor{bytes.data(), bytes.data() + shared, per_robot, true};
  }

  // Every event check_event allows, found by trying all of them.
  std::vector<Event> events(const World& w) const {
    std::vector<Event> out;
    const Graph& g = model_.graph();
    const WorldLayout& L = model_.layout();
    for (std::size_t i = 0; i < model_.robots(); ++i) {
      const RobotId r = static_cast<RobotId>(i);
      for (std::size_t port = 0; port <= g.degree(L.vertex(w.data(), i)); ++port) {
        Event e{EventKind::choose, r, port == 0 ? kNoPort : static_cast<Port>(port - 1), 0};
        if (!check_event(model_, w.data(), e)) out.push_back(e);
      }
      Event arrive{EventKind::arrive, r, kNoPort, 0};
      if (!check_event(model_, w.data(), arrive)) out.push_back(arrive);
    }
    for (std::size_t i = 0; i < model_.robots(); ++i) {
      Event crash{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0};
      if (!check_event(model_, w.data(), crash)) out.push_back(crash);
    }
    return out;
  }

  void recurse(const World& world, const std::vector<std::vector<std::uint8_t>>& monitors) {
    if (sequence_.size() > limit_) {
      too_long_ = true;
      return;
    }
    std::vector<Event> possible = events(world);
    if (possible.empty()) {
      if (!model_.is_final(world.data())) throw std::logic_error("naive async: a world with no event is not final");
      ++executions_;
      if (collect_) {
        sequences_.insert(sequence_);
        edges_.insert(edge_sequence_);
      }
      for (std::size_t p = 0; p < properties_.size(); ++p) {
        if (!properties_[p]->applies(model_)) continue;
        std::vector<std::uint8_t> m = monitors[p];
        if (!properties_[p]->at_end(model_, world.data(), monitor(p, m))) failed_[p] = true;
      }
      return;
    }
    const WorldLayout& L = model_.layout();
    for (const Event& e : possible) {
      World next = world;
      apply_event(model_, next.data(), e);
      std::vector<std::vector<std::uint8_t>> next_monitors = monitors;
      for (std::size_t p = 0; p < properties_.size(); ++p) {
        if (!properties_[p]->applies(model_) || !properties_[p]->observes_steps()) continue;
        if (!properties_[p]->event(model_, world.data(), e, next.data(), monitor(p, next_monitors[p])))
          failed_[p] = true;
      }
      sequence_.push_back({e.robot, static_cast<int>(e.kind), e.port});
      const bool traversal = e.kind == EventKind::arrive;
      if (traversal)
        edge_sequence_.push_back({L.vertex(world.data(), e.robot), L.vertex(next.data(), e.robot)});
      recurse(next, next_monitors);
      if (traversal) edge_sequence_.pop_back();
      sequence_.pop_back();
    }
  }

  const Model& model_;
  std::vector<const checker::Property*> properties_;
  bool collect_;
  std::size_t limit_;
  std::vector<bool> failed_;
  Uint128 executions_ = 0;
  bool too_long_ = false;
  std::vector<std::tuple<int, int, int>> sequence_;
  std::vector<std::pair<Vertex, Vertex>> edge_sequence_;
  std::set<std::vector<std::tuple<int, int, int>>> sequences_;
  std::set<std::vector<std::pair<Vertex, Vertex>>> edges_;
};

}  // namespace mrdfs::test
