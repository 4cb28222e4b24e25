// The messages of live certification (docs/certify-protocol.md, version 2):
// the JSON Lines requests the suite writes to an implementation, and the
// parsers of its answers. The transport (a subprocess's stdin and stdout,
// time-outs) is certify/src/subprocess_implementation.cpp; keeping the parsers here
// lets them be tested and fuzzed without a process.
//
// Every parser either returns what the answer says or throws
// ImplementationFailure with a message that begins "protocol error:", says
// what was expected, and quotes the line (shortened if long).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "mrdfs/certify/live.hpp"

namespace mrdfs::protocol {

// Version 2 added the crash message (crash:f) and the decide message's
// "t" under async as the index of the event decided.
inline constexpr int kVersion = 2;

// Returns the request line (without its newline) of each message.
std::string hello_request();
std::string run_request(std::uint64_t run, std::size_t robots, const std::string& instance);
std::string decide_request(const Observation& observation);
std::string crash_request(std::uint64_t run, RobotId robot, std::uint32_t time);
std::string end_request(std::uint64_t run);
std::string bye_request();

// Returns the name in a hello answer ({"type": "hello", "name": NAME}; empty
// if it gives none). Throws ImplementationFailure if `line` is not one.
std::string parse_hello(std::string_view line);

// Returns normally iff `line` is {"type": "ready"}, the answer to run `run`;
// throws ImplementationFailure otherwise.
void parse_ready(std::string_view line, std::uint64_t run);

// Returns the port of a decide answer ({"port": P} with P in 0..253, or
// {"port": null}: kNoPort, terminate). An answer may repeat the request's
// "robot", "t" and "run"; if it does they must be the request's. Throws
// ImplementationFailure otherwise.
Port parse_decision(std::string_view line, const Observation& asked);

// Returns true iff `line` is an object that repeats at least one of "robot",
// "t" and "run", each of them as given (an answer to that request).
bool echoes(std::string_view line, RobotId robot, std::uint32_t time, std::uint64_t run);

// Returns `line` quoted for a message: at most 200 characters.
std::string quoted(std::string_view line);

}  // namespace mrdfs::protocol
