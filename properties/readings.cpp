// Which claims make sense under which reading (see claims.hpp, Needs). The
// reasons are what the report prints for a claim that does not apply.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {

std::string outside_reading(const Model& model, unsigned needs) {
  const Rules& rules = model.rules();
  if ((needs & kClock) && !rules.timed())
    return rules.async ? "a claim about time steps and t_c needs a clock, and async has none (its claims measure work)"
                       : "a claim about time steps and t_c needs a clock, and erase-finished has none (runs may not end)";
  if ((needs & kNoCrash) && rules.crash > 0)
    return "a claim of the fault-free algorithm: under crash:f robots stop where they are and never finish "
           "(crash-tolerance is the claim there)";
  if ((needs & kDurations) && rules.durations == 0)
    return "the scaled reading multiplies the claim's bound by D of durations:D, and this reading has no durations "
           "(the claim's literal reading is checked here)";
  if ((needs & kNoErasure) && rules.erase_finished > 0)
    return "a claim of the fault-free algorithm: under erase-finished an adversary changes the marks it relies on "
           "(termination and erasure-nontermination are the claims there)";
  return "";
}

std::string scale_words(const Model& model, TimeReading reading) {
  return reading == TimeReading::scaled ? fmt::format("{} * ", model.rules().longest_traversal()) : std::string();
}

std::string not_applicable(const Model& model, unsigned needs, const std::string& scope) {
  std::string reading = outside_reading(model, needs);
  return reading.empty() ? scope : reading;
}

}  // namespace mrdfs::properties
