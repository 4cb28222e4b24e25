// A counterexample of a report replayed through the model: the instance it
// runs on (the graph the report records, or the one its spec names in
// reports written before graphs were recorded), every world of its execution,
// and its violating world drawn as DOT.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/trace.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::findings {

// Returns the graph of a report's counterexample: its "graph" field if
// present, else the instance its "instance" spec names. Throws InputError
// naming `source` if neither gives a graph.
Graph counterexample_graph(const nlohmann::json& counterexample, const std::string& source);

// Returns "5 vertices, root 4, edges 0-2, 0-3, ..." for the pages.
std::string edges_text(const Graph& graph);

// A counterexample and its execution through the model.
struct ReplayedCounterexample {
  Model model;
  Replay replay;
  // Per step line (the announcements at time t = 0, 1, ...): its record and
  // the world after it, as the replay observed them.
  std::vector<StepRecord> records;
  std::vector<World> worlds;
};

// Replays the joint moves of a report's counterexample of `claim`, checking
// each against the model (replay_trace); throws InputError naming the claim,
// the instance and the step that does not replay, or a bad variant.
ReplayedCounterexample replay_counterexample(const nlohmann::json& counterexample, const std::string& claim);

// Returns the violating (last) world of the counterexample of `claim` as a
// DOT drawing titled with the claim, the instance, k, the variant and the time.
std::string counterexample_dot(const nlohmann::json& counterexample, const std::string& claim);

}  // namespace mrdfs::findings
