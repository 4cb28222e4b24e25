// Certification of a trace written by another implementation: is every line
// of it what the reference model does? At the first departure, the
// explanation names the step, the robot, the vertex, the device's contents as
// that robot saw them, what the model allowed and the rule broken
// (docs/certify.md states who is blamed and what "conforms" guarantees).
// Certification and `mrdfs replay` evaluate traces with the same
// TraceEvaluator (trace_evaluator.hpp).
#pragma once

#include <span>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/certify/trace_evaluator.hpp"

namespace mrdfs {

// Checks every line of `trace` against `model`, and evaluates `properties` on
// the execution if it conforms (certificate.claims: a claim that fails there
// is a finding about the paper, not about the implementation). Never throws
// for a departing trace: the departure is the result.
TraceCertificate certify_trace(const Model& model, const Trace& trace,
                               std::span<const checker::Property* const> properties = {});

}  // namespace mrdfs
