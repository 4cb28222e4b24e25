// Fuzzes the live protocol's answer parsers (certify/src/protocol.cpp): each
// returns or throws ImplementationFailure, whatever line an implementation
// writes; a decision it returns is a port number or kNoPort.
#include "fuzz.hpp"
#include "mrdfs/certify/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrdfs;
  const std::string line = fuzz::text(data, size);
  Observation asked;
  asked.run = 3;
  asked.time = 2;
  asked.robot = 1;
  asked.vertex = 4;
  asked.ports = {{false, 0}, {true, 1}};
  try {
    protocol::parse_hello(line);
  } catch (const ImplementationFailure&) {
  }
  try {
    protocol::parse_ready(line, 3);
  } catch (const ImplementationFailure&) {
  }
  try {
    const Port p = protocol::parse_decision(line, asked);
    fuzz::require(p == kNoPort || p < kMaxDegree, "a decision that is not a port");
  } catch (const ImplementationFailure&) {
  }
  return 0;
}
