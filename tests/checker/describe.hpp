// Everything a search reports, but its timing, as text: two searches that
// must agree field for field (split between ranks, or stopped and resumed
// from a checkpoint) are compared by it.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::test {

struct AllClaims {
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const checker::Property*> props = properties::properties_of(claims);
};

// States, counts, times, the largest execution, and every claim's verdict
// and counterexample move for move (joint moves, events, erasures, loop).
inline std::string describe(const checker::SearchResult& r, const AllClaims& s) {
  std::string out = fmt::format("complete={} stopped_by={} states={} executions={} final={} min={} max={} peak={}\n",
                                r.complete, r.stopped_by, r.summary.states, to_string(r.summary.executions),
                                r.summary.final_states, r.summary.min_exploration_time,
                                r.summary.max_exploration_time, r.peak_states);
  for (const auto& move : r.largest_execution) out += fmt::format("largest {}\n", fmt::join(move, ","));
  for (std::size_t p = 0; p < s.props.size(); ++p) {
    const checker::PropertyResult& pr = r.properties[p];
    out += fmt::format("{}: {}", s.claims[p]->id, checker::verdict_name(pr.verdict));
    if (pr.counterexample) {
      const checker::Counterexample& cx = *pr.counterexample;
      out += fmt::format(" t={} '{}' erasures={}", cx.time, cx.explanation, fmt::join(cx.erasures, ","));
      for (const auto& move : cx.joint_moves) out += fmt::format(" [{}]", fmt::join(move, ","));
      for (const Event& e : cx.events)
        out += fmt::format(" ({},{},{},{})", static_cast<int>(e.kind), e.robot, e.port, e.vertex);
      if (cx.loop_start) out += fmt::format(" loop from {}", *cx.loop_start);
    }
    out += '\n';
  }
  return out;
}

}  // namespace mrdfs::test
