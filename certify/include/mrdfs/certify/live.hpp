// Live certification: the suite plays the world (graph, devices, clock) and
// asks an implementation, robot by robot, where each robot goes, given only
// what a robot can observe there. Every answer is checked against the moves
// the model allows at that moment, and the orders the world can choose are
// tried by re-running from the start (a stateless search: the
// implementation's memory is its own and is never copied):
//  - synchronous readings: every announcement order at every vertex and step,
//    and under crash:f every set of robots that crash before every step,
//    depth first;
//  - async: one run per equivalence class of event orders (optimal dynamic
//    partial-order reduction: live_reduction.hpp), and under crash:f every
//    crash point of every class;
//  - or seeded samples: uniform random orders, or PCT (probabilistic
//    concurrency testing, Burckhardt et al. 2010).
// docs/certify-protocol.md describes the same exchange as JSON Lines, and
// docs/certify.md what a certificate guarantees.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/certify/referee.hpp"

namespace mrdfs {

// What robot `robot` observes when it must decide at `vertex` at time `time`
// (under async: `time` is the index of the event in the run, a label for
// messages that no robot can observe and none may decide by).
struct Observation {
  std::uint64_t run = 0;
  std::uint32_t time = 0;
  RobotId robot = 0;
  Vertex vertex = 0;
  bool root = false;
  Port arrival_port = kNoPort;  // the port it came in by (kNoPort: the start at root)
  struct PortState {
    bool finished;
    std::uint8_t departures;
  };
  std::vector<PortState> ports;  // the device: one entry per port of the vertex
  struct Visitor {
    RobotId robot;
    Port entrance;   // kNoEntrance at the root
    Port last_left;  // kNoPort if it never left by a DFS move
  };
  std::vector<Visitor> visitors;                   // the device: robots that have been here
  std::vector<RobotId> here;                       // robots deciding at this vertex this step
  std::vector<std::pair<RobotId, Port>> announced; // announcements already made here this step
};

// Returns what robot `robot` observes at its vertex in `world` (the device
// there, and `arrival` as its arrival port), with the rest as given: the
// run, the time, the robots deciding there and the announcements made there.
Observation observe(const Model& model, const std::uint8_t* world, std::uint64_t run, std::uint32_t time,
                    RobotId robot, Port arrival, const std::vector<RobotId>& here,
                    const std::vector<std::pair<RobotId, Port>>& announced);

// An implementation failed in a way that is not a wrong move: it crashed,
// timed out, or broke the protocol (an answer that is not one, or a line
// nobody asked for).
class ImplementationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Certification was asked to stop (LiveOptions::stop) while it waited for an
// answer; the check in progress ends as interrupted.
class CertificationStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An MR-DFS implementation to certify (in-process, or a subprocess speaking
// docs/certify-protocol.md).
class Implementation {
 public:
  virtual ~Implementation() = default;
  virtual std::string name() const = 0;
  // Starts a run with k robots: every robot's memory is reset.
  virtual void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) = 0;
  // Returns the port the observing robot takes (kNoPort: it terminates).
  // Throws ImplementationFailure if the implementation cannot answer.
  virtual Port decide(const Observation& observation) = 0;
  // Tells the implementation that robot `robot` is gone (crash:f): it crashed
  // at time `time` (under async: before event `time`) of run `run`, is never
  // asked again in this run, and the others go on without it. An MR-DFS robot
  // cannot observe another's crash: the others must decide as before.
  virtual void crashed(std::uint64_t /*run*/, RobotId /*robot*/, std::uint32_t /*time*/) {}
  // Ends the run.
  virtual void end_run(std::uint64_t run) = 0;
  // Throws ImplementationFailure if the implementation has written an answer
  // nobody asked for; with `wait`, after giving it a moment to write one. The
  // certification asks this at the end of every run, and (waiting) before it
  // reports a departure, which a late extra answer would explain.
  virtual void check_unasked(bool /*wait*/) {}
};

// How the world picks announcement orders (under async: event orders, the
// interleavings) and crash points across runs.
enum class OrderSearch : std::uint8_t {
  all,            // every order: sync every announcement order and crash set, depth first;
                  // async one run per equivalence class of event orders (optimal DPOR)
  interleavings,  // every order without reduction, depth first (async: every interleaving; for comparison)
  sample,         // the first run in increasing robot id, then seeded uniform random orders
  pct,            // seeded PCT (Burckhardt et al. 2010) with bug depth LiveOptions::pct_depth
};

// Returns "all", "interleavings", "sample" or "pct:D".
std::string orders_name(OrderSearch orders, std::uint32_t pct_depth);

// Parses --orders / orders=: all, interleavings, sample or pct:D (D from 1 to
// 1000). Returns nullopt for anything else.
std::optional<std::pair<OrderSearch, std::uint32_t>> parse_orders(std::string_view text);

// Everything certify_live takes besides the model and the implementation.
struct LiveOptions {
  OrderSearch orders = OrderSearch::all;
  std::uint32_t pct_depth = 3;          // OrderSearch::pct: the bug depth D (>= 1)
  std::uint64_t max_runs = 1000;        // per instance and k (>= 1)
  std::uint64_t seed = 1;               // sample and pct
  std::uint64_t first_run = 1;          // the number of the first run (runs are numbered across checks)
  std::span<const checker::Property* const> properties;  // evaluated on every conforming run
  // Polled between runs and while an answer is awaited: true stops the check
  // (it ends as interrupted, and its runs so far count).
  std::function<bool()> stop;
  // Called after every run with the number of runs of this check so far.
  std::function<void(std::uint64_t runs)> progress;
  // Called with the final world of every run that conforms (tests).
  std::function<void(std::span<const std::uint8_t>)> final_world;
};

// A certificate's verdict (docs/certify.md, "Verdicts"), the same words in
// the CLI, the C++ API and the Python module.
enum class LiveVerdict : std::uint8_t {
  conforms,         // at least one check ran, every check was exhaustive, and every run conformed
  sampled,          // at least one check ran, every run played conformed, and orders were sampled as asked
  partial,          // no run departed, but some check stopped early (max_runs, or asked to stop)
  nothing_checked,  // no check ran
  departs,          // some decision was not the model's (or the implementation contradicted itself)
  fails,            // the implementation failed (crash, time-out, protocol error, no termination)
};

// Returns "1 run", "2 runs", ...: a count and its noun, for the summaries.
std::string counted(std::uint64_t n, std::string_view noun);

// Returns "conforms", "sampled", "partial", "nothing checked", "departs" or "fails".
std::string_view verdict_word(LiveVerdict verdict);
// Returns the exit status of the verdict: 0 conforms and sampled, 1 departs
// and fails, 3 partial and nothing checked.
int exit_status(LiveVerdict verdict);

// One claim of the paper over the conforming runs of one instance and k.
struct ClaimTally {
  std::string id;
  std::uint64_t runs = 0;    // conforming runs on which it was decided (held or failed)
  std::uint64_t fails = 0;   // of those, the runs on which it failed
  std::string first_failure; // "run R: why", for the first failing run
};

// An implementation that answered differently to the same history: the
// same robot, having observed the same things in two runs, decided otherwise.
struct Nondeterminism {
  RobotId robot = 0;
  Vertex vertex = 0;
  std::uint64_t first_run = 0, second_run = 0;
  std::uint32_t first_time = 0, second_time = 0;  // where in each run (t, or the event's index under async)
  Port first_answer = kNoPort, second_answer = kNoPort;
};

struct LiveResult {
  std::string instance;
  std::size_t robots = 0;
  bool conforms = false;      // every decision of every run played was allowed, and every run terminated
  bool exhaustive = false;    // every order (async: every equivalence class) was tried
  bool capped = false;        // stopped at max_runs with orders left
  bool interrupted = false;   // stopped by LiveOptions::stop
  bool sampled = false;       // orders were sampled (sample, pct)
  std::uint64_t runs = 0, steps = 0, decisions = 0;
  std::uint64_t events = 0;            // async: the events refereed (steps stays 0)
  std::uint64_t crashes = 0;           // crashes the world made (crash:f)
  std::uint64_t blocked_runs = 0;      // async, all: runs the reduction abandoned (none if it is optimal)
  std::uint64_t run = 0;               // the run that departed or failed
  std::optional<Departure> departure;  // the first wrong move (or the contradiction, with nondeterminism)
  std::optional<Nondeterminism> nondeterminism;
  std::string failure;                 // a crash, time-out, protocol error, or no termination
  std::vector<ClaimTally> claims;      // each property given, over the conforming runs
  Coverage coverage;                   // the rules the conforming runs exercised

  // Returns this check's verdict (nothing_checked is for certificates of
  // several checks).
  LiveVerdict verdict() const;
};

// Returns why live certification does not take these rules, or nullopt if it
// does: erase-finished (its runs need not end, so a run could not be told
// from an implementation that never stops).
std::optional<std::string> live_refusal(const Rules& rules);

// Certifies `implementation` on one instance: runs it under the orders
// options.orders chooses (at most options.max_runs runs), refereeing every
// decision. Under async the suite chooses the interleaving instead: at each
// point which robot's event comes next (and, under crash:f, which robot
// crashes), and asks a robot to decide only when its choose event is
// scheduled, or when it bounces in on an arrive event (it must answer the
// way back). Every decision is refereed (referee.hpp: the same checks,
// culprit and device as a trace), and it evaluates options.properties on
// every run that conforms (checker::ExecutionMonitor, as for a trace). An
// implementation that answers differently to the same history (a re-run of
// the same prefix, or, under async, the same events in another order of one
// class) departs: the result names both runs (nondeterminism). Throws
// InputError for rules live_refusal() refuses, max_runs 0, a PCT depth of 0,
// or more than 64 robots under async with orders all; throws nothing for a
// misbehaving implementation: that is the result.
LiveResult certify_live(const Model& model, const std::string& instance, Implementation& implementation,
                        const LiveOptions& options = {});

// A certificate over many instance x k checks, with the one verdict and
// summary that the CLI, the C++ API and the Python module all give.
struct LiveCertificate {
  struct Claim {
    std::string id;
    std::uint64_t runs = 0, fails = 0;
    std::string first_failure;  // "INSTANCE (k = K) run R: why"
  };

  Rules rules;
  LiveOptions options;  // as given (properties and callbacks are not kept beyond the call)
  std::uint64_t instances = 0;          // instances streamed
  std::uint64_t dropped = 0;            // of those, not checked: not trees, under Algorithm 2
  std::string first_dropped;            // the first of them
  std::vector<std::size_t> skipped_robots;  // numbers of robots not checked: crash:f needs k >= f + 1
  std::uint64_t checks = 0, exhaustive_checks = 0, capped_checks = 0, conforming_checks = 0;
  std::uint64_t runs = 0, steps = 0, events = 0, decisions = 0, crashes = 0, blocked_runs = 0;
  bool interrupted = false;
  Coverage coverage;
  std::vector<Claim> claims;
  std::optional<LiveResult> bad;  // the check that departed or failed; certification stops there

  // Adds one check's result (a departing or failing one becomes `bad`).
  void add(const LiveResult& result);
  // Returns true iff at least one check ran.
  bool checked() const { return checks > 0; }
  // Returns true iff at least one check ran and every check tried every order.
  bool exhaustive() const { return checks > 0 && exhaustive_checks == checks; }
  LiveVerdict verdict() const;
  // Returns the rules of coverage never exercised, in words.
  std::vector<std::string> never_reached() const;
  // Returns one line that says what was checked and found (docs/certify.md,
  // "The summary"); `max_runs_option` names the cap as the caller spells it
  // ("--max-runs" or "max_runs").
  std::string summary(std::string_view max_runs_option) const;
};

// The instances of a certification: stores the next one's name and graph
// and returns true, or returns false at the end.
using InstanceStream = std::function<bool(std::string& name, Graph& graph)>;

// Certifies `implementation` on every instance of `next` with each k of
// `robots` under `rules`, stopping at the first check that departs or fails
// or when options.stop says so. Under Algorithm 2 the instances that are not
// trees are dropped, and under crash:f the k <= f are skipped (both named in
// the certificate). Runs are numbered across the checks from
// options.first_run. `after_check` is called after every check with the
// certificate so far and that check's result. Throws InputError as
// certify_live does, before any run.
LiveCertificate certify_live_instances(
    const InstanceStream& next, std::span<const std::size_t> robots, const Rules& rules,
    Implementation& implementation, const LiveOptions& options = {},
    const std::function<void(const LiveCertificate&, const LiveResult&)>& after_check = {});

// The reference robots: MR-DFS written from the robot's point of view (own
// memory of entrance and last-left edges; the device for finished marks,
// departures and others' entrances), breaking ties by the lowest port.
// Certified in the tests; a template for users' own implementations.
class ReferenceImplementation final : public Implementation {
 public:
  std::string name() const override { return "reference robots (lowest port among ties)"; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  Port decide(const Observation& observation) override;
  void end_run(std::uint64_t) override {}

 private:
  struct Memory {
    std::vector<std::pair<Vertex, Port>> entrance;   // vertex -> original entrance
    std::vector<std::pair<Vertex, Port>> last_left;  // vertex -> edge last left by on a DFS move
  };
  std::vector<Memory> robots_;
};

}  // namespace mrdfs
