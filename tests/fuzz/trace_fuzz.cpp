// Fuzzes the trace reader (certify/src/trace.cpp) and what runs on what it
// reads: read_trace returns or throws InputError; a trace it returns is
// certified (every claim of the paper evaluated if it conforms) and replayed
// with the one trace evaluator, which must not crash on any line the reader
// lets through, and certification and replay must agree on it. The reader
// reads format versions 1 and 2 (events, faults between steps, lassos); the
// corpus has seeds of each reading (async, crash:f, erase-finished:m, lassos).
#include <sstream>

#include "fuzz.hpp"
#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/properties/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  std::istringstream in(fuzz::text(data, size));
  Trace trace;
  try {
    trace = read_trace(in, "fuzz.jsonl");
  } catch (const InputError&) {
    return 0;
  }
  std::optional<Model> model;
  try {
    model.emplace(trace.header.graph, trace.header.robots, trace.header.rules);
  } catch (const InputError&) {
    return 0;
  }
  // Big worlds are legal but slow to fuzz: a resource guard of the target, not of the reader.
  if (model->layout().bytes > (1u << 20)) return 0;
  static const std::vector<const checker::Property*> claims =
      properties::properties_of(properties::parse_claims("all"));
  bool certified = false, replayed = false;
  try {
    TraceCertificate c = certify_trace(*model, trace, claims);
    certified = c.conforms;
  } catch (const ModelLimit&) {  // a departure counter past 255: the model's limit
    return 0;
  }
  try {
    replay_trace(*model, trace, "fuzz.jsonl");
    replayed = true;
  } catch (const InputError&) {
  }
  fuzz::require(certified == replayed, "certify and replay disagree about a trace");
  return 0;
}
