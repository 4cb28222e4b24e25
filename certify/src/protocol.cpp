// The live certification protocol's messages (see protocol.hpp and
// docs/certify-protocol.md).
#include "mrdfs/certify/protocol.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace mrdfs::protocol {

using nlohmann::json;

namespace {

json port_json(Port p) { return p == kNoPort ? json(nullptr) : json(p); }

[[noreturn]] void protocol_error(const std::string& what, std::string_view line) {
  throw ImplementationFailure(fmt::format("protocol error: {}, got {}", what, quoted(line)));
}

// Parses one answer line; a line that is not a JSON object is a protocol error.
json parse_object(std::string_view line, const std::string& expected) {
  json j = json::parse(line.begin(), line.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) protocol_error(expected + " (the answer is not valid JSON)", line);
  if (!j.is_object()) protocol_error(expected, line);
  return j;
}

}  // namespace

std::string quoted(std::string_view line) {
  constexpr std::size_t kMost = 200;
  if (line.size() <= kMost) return fmt::format("'{}'", line);
  return fmt::format("'{}...' ({} characters)", line.substr(0, kMost), line.size());
}

std::string hello_request() { return json{{"type", "hello"}, {"protocol", kVersion}}.dump(); }

std::string run_request(std::uint64_t run, std::size_t robots, const std::string& instance) {
  return json{{"type", "run"}, {"run", run}, {"robots", robots}, {"instance", instance}}.dump();
}

std::string decide_request(const Observation& o) {
  json ports = json::array();
  for (const auto& p : o.ports) ports.push_back({{"finished", p.finished}, {"departures", p.departures}});
  json visitors = json::array();
  for (const auto& v : o.visitors)
    visitors.push_back({{"robot", v.robot},
                        {"entrance", v.entrance == kNoEntrance ? json(nullptr) : json(v.entrance)},
                        {"last_left", port_json(v.last_left)}});
  json announced = json::array();
  for (const auto& [r, p] : o.announced) announced.push_back({{"robot", r}, {"port", port_json(p)}});
  return json{{"type", "decide"},
              {"run", o.run},
              {"t", o.time},
              {"robot", o.robot},
              {"vertex", o.vertex},
              {"root", o.root},
              {"degree", o.ports.size()},
              {"arrival_port", port_json(o.arrival_port)},
              {"ports", ports},
              {"visitors", visitors},
              {"here", o.here},
              {"announced", announced}}
      .dump();
}

std::string crash_request(std::uint64_t run, RobotId robot, std::uint32_t time) {
  return json{{"type", "crash"}, {"run", run}, {"robot", robot}, {"t", time}}.dump();
}

std::string end_request(std::uint64_t run) { return json{{"type", "end"}, {"run", run}}.dump(); }

std::string bye_request() { return json{{"type", "bye"}}.dump(); }

std::string parse_hello(std::string_view line) {
  const std::string expected = "the first answer must be {\"type\": \"hello\", \"name\": NAME}";
  json j = parse_object(line, expected);
  auto type = j.find("type");
  if (type == j.end() || *type != "hello") protocol_error(expected, line);
  auto name = j.find("name");
  if (name == j.end() || name->is_null()) return "";
  if (!name->is_string()) protocol_error("\"name\" in the hello answer must be a string", line);
  return name->get<std::string>();
}

void parse_ready(std::string_view line, std::uint64_t run) {
  const std::string expected = fmt::format("it must answer run {} with {{\"type\": \"ready\"}}", run);
  json j = parse_object(line, expected);
  auto type = j.find("type");
  if (type == j.end() || *type != "ready") protocol_error(expected, line);
}

Port parse_decision(std::string_view line, const Observation& asked) {
  const std::string what = fmt::format("robot {}'s decision at t = {} in run {}", asked.robot, asked.time, asked.run);
  const std::string expected = fmt::format("{}: expected {{\"port\": P}} or {{\"port\": null}}", what);
  json j = parse_object(line, expected);
  // Echoed fields, if any, must be those of the request: an answer to another request is a protocol error.
  auto echo = [&](const char* key, std::uint64_t value) {
    auto it = j.find(key);
    if (it == j.end()) return;
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() != value)
      protocol_error(fmt::format("{}: the answer's \"{}\" must be {}, the request's", what, key, value), line);
  };
  echo("robot", asked.robot);
  echo("t", asked.time);
  echo("run", asked.run);
  auto port = j.find("port");
  if (port == j.end()) protocol_error(expected, line);
  if (port->is_null()) return kNoPort;
  if (!port->is_number_unsigned() || port->get<std::uint64_t>() >= kMaxDegree)
    protocol_error(fmt::format("{}: \"port\" must be a port number (0..{}) or null", what, kMaxDegree - 1), line);
  return static_cast<Port>(port->get<std::uint64_t>());
}

bool echoes(std::string_view line, RobotId robot, std::uint32_t time, std::uint64_t run) {
  json j = json::parse(line.begin(), line.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return false;
  bool any = false;
  for (const auto& [key, value] : {std::pair<const char*, std::uint64_t>{"robot", robot}, {"t", time}, {"run", run}}) {
    auto it = j.find(key);
    if (it == j.end()) continue;
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() != value) return false;
    any = true;
  }
  return any;
}

}  // namespace mrdfs::protocol
