// The certification that `mrdfs certify` runs, in the pieces a front end
// puts together (the command; a C++ or Python caller): one trace file judged
// and printed, the live certificate as JSON, the JUnit of either, and SIGHUP
// stopping a live check as SIGINT and SIGTERM do (StopSignals, long_run.hpp).
// The verdicts, their words and the summary lines are those of certify.hpp
// and live.hpp; this file gives them the shape of docs/certify.md's
// certificate (format "mrdfs-certificate", version 2).
#pragma once

#include <signal.h>

#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/certify/live.hpp"
#include "mrdfs/certify/referee.hpp"
#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs {

// The suite's name and version, as a certificate names it ("mrdfs-verify 0.1.0").
std::string suite_version();

// Catches SIGHUP (the terminal went away) while it lives: the first sets
// raised() and says on stderr that the check stops (the partial certificate
// follows); the handler is reset, so a second ends the process at once.
class HangupSignal {
 public:
  HangupSignal();
  ~HangupSignal();
  HangupSignal(const HangupSignal&) = delete;
  HangupSignal& operator=(const HangupSignal&) = delete;
  bool raised() const;

 private:
  struct sigaction previous_ {};
};

// Returns a departure as the certificate's JSON object (time, robot, vertex,
// device, allowed, rule, message).
nlohmann::json departure_json(const Departure& departure);

// Prints what a departure's robot saw, what the model allowed and the rule
// broken, one line each, indented by two spaces.
void print_departure(std::ostream& out, const Departure& departure);

// What a live certification was asked, for its certificate.
struct LiveRequest {
  std::string implementation;       // the name on the certificate
  std::string command;              // --exec
  std::vector<std::string> instances;  // the instance specs
  std::string robots;               // as given ("1..3")
  bool started = false;             // the implementation answered hello
};

// Returns the live certificate (docs/certify.md, "The certificate").
nlohmann::json live_certificate_json(const LiveRequest& request, const LiveCertificate& certificate);

// The rules a trace must be certified against when --variant or --algorithm
// is given: the header's must be these (a header without "rules" takes them).
struct AskedRules {
  std::optional<Rules> rules;
  bool variant = false, algorithm = false;
};

// One trace's verdict in a batch.
struct TraceVerdict {
  std::string verdict;  // conforms, departs, incomplete, unreadable
  std::string failure;  // for JUnit
  nlohmann::json json;  // its entry of the certificate's "traces"
  std::size_t steps = 0;
};

// Certifies the trace file at `path` against the rules asked (or its
// header's), evaluating `claims` on it if it conforms, and prints its verdict
// to `out` (the departure, or why it is unreadable, also to `err`). Never
// throws for a bad file: "unreadable" is its verdict.
TraceVerdict certify_trace_file(const std::string& path, std::span<const checker::Property* const> claims,
                                const AskedRules& asked, std::ostream& out, std::ostream& err);

// A batch of trace files certified together (`mrdfs certify TRACE...`): the
// verdict of each, and what the batch's certificate, JUnit and summary say.
struct TraceBatch {
  std::vector<std::string> paths;
  std::map<std::string, std::size_t> count;  // traces per verdict
  std::size_t steps = 0;                     // lines checked, over every trace
  std::string junit_cases;
  nlohmann::json traces = nlohmann::json::array();

  // The batch's verdict by precedence (docs/certify.md): a departure, then an
  // unreadable trace, then an incomplete one, else "conforms"; with no trace
  // at all, "nothing checked".
  std::string verdict() const;
  // The exit code of that verdict: 1 departs, 2 unreadable, 3 incomplete or nothing checked, 0 conforms.
  int exit_code() const;
  // The last line `mrdfs certify` prints ("N traces: ... conform, ...; M steps checked").
  std::string summary() const;
  // Returns the number of traces whose verdict is `verdict`.
  std::size_t traces_with(const std::string& verdict) const;
  // Returns the JUnit XML of the batch, named `suite`: a case per trace, failed unless it conforms.
  std::string junit_xml(const std::string& suite) const;
};

// Certifies every trace file of `paths` in order (certify_trace_file, which
// prints each verdict to `out` and `err`) and gathers the batch.
TraceBatch certify_trace_files(const std::vector<std::string>& paths,
                               std::span<const checker::Property* const> claims, const AskedRules& asked,
                               std::ostream& out, std::ostream& err);

// Returns the certificate of a batch of traces (docs/certify.md, "The certificate").
nlohmann::json trace_certificate_json(const TraceBatch& batch, const std::string& implementation,
                                      const AskedRules& asked);

// Prints what a live certification found: its departure (with the model's
// view of it) or its failure, and each claim that fails on conforming runs (a
// finding about the paper, not a departure).
void print_live_findings(std::ostream& out, const LiveCertificate& certificate);

// The JUnit cases of a live certification, one per instance and k, gathered
// as the checks end.
struct LiveJUnit {
  std::string cases;
  std::size_t failed = 0, skipped = 0;

  // Adds the case of one finished check (`max_runs`: the cap it may have stopped at).
  void add(const LiveResult& result, std::uint64_t max_runs);
  // Returns the JUnit XML of the whole certification, named `suite`.
  std::string xml(const std::string& suite, const LiveCertificate& certificate) const;
};

// Returns a JUnit test case: passed, failed (`failure`), or skipped
// (`skipped`: not checked to the end).
std::string junit_case(const std::string& name, const std::string& failure, const std::string& skipped = "");

// Returns the JUnit XML of a certification: one test suite of `cases`.
std::string junit_suite(const std::string& suite, std::size_t tests, std::size_t failures, std::size_t skipped,
                        const std::string& cases);

}  // namespace mrdfs
