// Certifies SpreadingRobots in-process against mrdfs-verify's reference model:
//
//   certify_my_robots [--robots A..B] [SPEC...]
//
// on every instance of the SPECs (the instance language of docs/instances.md;
// default: every rooted tree up to 8 edges, trees:e=1..8) with k = A..B robots
// (default 1..2), under every announcement order the world can choose.
// mrdfs::certify_live plays the world and checks every decision at once
// against the moves the model allows; it re-runs the instance from the start
// for each combination of orders, and these grow like (k!)^steps: with k = 3,
// trees:e=3 alone takes 283,428 runs, so the default stops at k = 2.
//
// Exit status as the suite's (mrdfs::exit_status of the certificate's
// verdict): 0 conforms, 1 a departure or failure (printed with the run, time,
// robot, vertex, device and rule), 2 bad input, 3 partial (an instance had
// more orders than kMaxRuns runs) or nothing checked.
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <mrdfs/certify/live.hpp>
#include <mrdfs/generators/instances.hpp>
#include <mrdfs/model/errors.hpp>

#include "spreading_robots.hpp"

namespace {

constexpr std::uint64_t kMaxRuns = 10'000'000;  // per instance and k

int certify(const std::vector<std::string>& specs, std::size_t min_robots, std::size_t max_robots) {
  auto source = mrdfs::generators::InstanceSource::parse(specs);
  mrdfs::generators::Instance instance{"", 0, "", mrdfs::Graph::from_edges(1, {})};
  auto next = [&](std::string& name, mrdfs::Graph& graph) {
    if (!source.next(instance)) return false;
    name = instance.name;
    graph = instance.graph;
    return true;
  };
  std::vector<std::size_t> robots;
  for (std::size_t k = min_robots; k <= max_robots; ++k) robots.push_back(k);
  SpreadingRobots implementation;
  mrdfs::LiveOptions options;  // every announcement order (orders all), at most kMaxRuns runs per instance and k
  options.max_runs = kMaxRuns;
  const mrdfs::LiveCertificate certificate =
      mrdfs::certify_live_instances(next, robots, mrdfs::Rules{}, implementation, options);
  if (certificate.bad && certificate.bad->departure) {
    const mrdfs::Departure& d = *certificate.bad->departure;
    std::cout << "DEPARTS from the model: " << d.message << "\n  " << d.device << "\n  the model allowed: " << d.allowed
              << "\n";
  } else if (certificate.bad) {
    std::cout << "FAILED: " << certificate.bad->failure << "\n";
  }
  // The verdict and summary are the suite's: "conforms" only if at least one
  // check ran and every one tried every order.
  std::cout << implementation.name() << ": " << certificate.summary("kMaxRuns") << "\n";
  return mrdfs::exit_status(certificate.verdict());
}

// Parses K or A..B (1 <= A <= B <= 254).
std::pair<std::size_t, std::size_t> parse_robots(const std::string& text) {
  const std::size_t dots = text.find("..");
  try {
    std::size_t used = 0;
    const std::string first = text.substr(0, dots), last = dots == std::string::npos ? first : text.substr(dots + 2);
    const unsigned long a = std::stoul(first, &used);
    if (used != first.size()) throw std::invalid_argument(text);
    const unsigned long b = std::stoul(last, &used);
    if (used != last.size() || a < 1 || b < a || b > 254) throw std::invalid_argument(text);
    return {a, b};
  } catch (const std::logic_error&) {
    throw mrdfs::InputError("--robots " + text + ": expected K or A..B with 1 <= A <= B <= 254");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> specs;
  std::pair<std::size_t, std::size_t> robots{1, 2};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string argument = argv[i];
      if (argument != "--robots")
        specs.push_back(argument);
      else if (i + 1 < argc)
        robots = parse_robots(argv[++i]);
      else
        throw mrdfs::InputError("--robots: expected K or A..B after it");
    }
    if (specs.empty()) specs = {"trees:e=1..8"};
    return certify(specs, robots.first, robots.second);
  } catch (const mrdfs::InputError& error) {
    std::cerr << "certify_my_robots: error: " << error.what() << "\n";
    return 2;
  }
}
