// `mrdfs sample`: random executions of large instances, every chosen claim
// checked on every run (checker/sample.hpp).
//
// Where `mrdfs verify` searches every execution and so stops at a few dozen
// edges, sample draws --runs random executions per (instance, robot count,
// variant): at every vertex in every step a uniformly random announcement
// order and a uniformly random choice among the least-used eligible edges.
// The report has the format of verify's (docs/report-format.md) with mode
// "sampled"; a claim that holds there held on every run drawn, which is
// evidence, not a proof. Each failing claim's counterexample is its smallest
// failing run, written with its recorded announcements by --counterexamples so
// that `mrdfs replay` checks it step by step; the run's seed reproduces it
// with `mrdfs simulate --policy random --seed`. Exit status as verify's.
#include <unistd.h>

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <random>

#include "commands.hpp"
#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/checker/sample.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/report/sample_report.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/checker/long_run.hpp"
#include "options.hpp"
#include "output.hpp"
#include "sweep_runner.hpp"

namespace mrdfs::cli {
namespace {

struct SampleCommandOptions {
  std::vector<std::string> specs;
  std::string robots = "1..3";
  std::string runs;
  std::string seed;
  std::string variants = "canonical";
  std::string claims = "all";
  std::string jobs = "0";
  std::string json_out;
  std::string time_limit = "0";
  std::string max_steps = "0";
  std::string counterexamples_dir;
  bool progress = false;
};

void run_sample(const SampleCommandOptions& o) {
  if (o.specs.empty()) throw InputError("sample: give at least one instance spec (mrdfs help instances)");
  std::vector<const properties::Claim*> claims = properties::parse_claims(o.claims);
  std::vector<const checker::Property*> props = properties::properties_of(claims);
  std::vector<checker::ClaimLabel> labels = properties::labels_of(claims);

  checker::SampleOptions options;
  options.robots = parse_robots(o.robots);
  options.variants = parse_variants(o.variants);
  if (o.runs.empty()) throw InputError("--runs: required (the number of random runs per instance, robot count and variant)");
  options.runs = parse_count("--runs", o.runs);
  if (options.runs == 0) throw InputError("--runs 0: expected at least 1 run");
  if (o.seed.empty()) {
    std::random_device device;
    options.seed = (std::uint64_t{device()} << 32) ^ device();
  } else {
    options.seed = parse_count("--seed", o.seed);
  }
  options.max_steps = parse_count("--max-steps", o.max_steps);
  options.deadline = deadline_after(o.time_limit);
  options.jobs = parse_jobs(o.jobs);
  if (!o.counterexamples_dir.empty()) make_directory(o.counterexamples_dir);
  if (!o.json_out.empty()) check_output("--json", o.json_out);

  checker::InstanceFeed feed = instance_feed(o.specs);
  // SIGINT and SIGTERM stop the drawing; the runs drawn so far are reported.
  StopSignals signals;
  options.stop = &signals.flag();
  std::optional<ProgressLine> progress;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (o.progress || terminal) {
    const std::optional<std::uint64_t> total = checker::sample_run_total(shard_instance_count(o.specs, 0, 1), options);
    progress.emplace("sample", "runs", "steps", total, 0, terminal);
    options.progress = [&progress](std::uint64_t runs, std::uint64_t steps) { progress->update(runs, steps); };
  }

  // The seed reproduces the runs even if this one is killed.
  std::cout << checker::sample_seed_line(options.seed, options.runs) << std::flush;
  checker::SampleResult result = checker::sample(feed, props, options);
  if (progress) progress->finish();
  if (!result.report.all_instances_reached) result.report.sweep_instances = shard_instance_count(o.specs, 0, 1);
  const checker::SweepReport& report = result.report;

  checker::print_sample_table(std::cout, report, labels);
  const nlohmann::json j = checker::sample_json(report, labels, o.specs, options.seed, options.runs);
  if (!o.json_out.empty())
    write_file_atomically(o.json_out, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  for (std::size_t c = 0; c < report.claims.size(); ++c) {
    const checker::ClaimTotals& t = report.claims[c];
    if (!t.smallest) continue;
    const std::uint64_t seed = *result.counterexample_seeds[c];
    std::cout << checker::sample_reproduce_line(t, seed);
    if (!o.counterexamples_dir.empty())
      write_sampled_counterexample(o.counterexamples_dir + "/" + t.id + ".trace.jsonl", *t.smallest, seed);
  }
  if (checker::any_claim_fails(report)) throw CommandResult{1};
  if (!report.complete) {
    std::cout << "incomplete: stopped by " << report.stopped_by << "; the verdicts above cover the runs drawn\n";
    throw CommandResult{3};
  }
  throw CommandResult{0};
}

constexpr const char* kSampleDescription =
    "For every instance of the specs, every robot count of --robots and every rule variant,\n"
    "--runs executions are drawn: at every vertex in every step the robots announce in a\n"
    "uniformly random order and each takes a uniformly random one of the least-used eligible\n"
    "edges (the random policy of `mrdfs simulate`). Every chosen claim is evaluated on every\n"
    "run, per step, at its end, and over all executions with the run as the only execution\n"
    "(which decides claims about the largest exploration time). This is NOT exhaustive: a\n"
    "claim that 'holds' held on every run drawn; `mrdfs verify` checks every execution.\n"
    "\n"
    "The runs are fixed by --seed (printed; random if not given) and the command line, for any\n"
    "--jobs. The JSON report (--json) has the format of verify's with mode \"sampled\"; each\n"
    "failing claim's counterexample is its smallest failing run, with the command that\n"
    "reproduces it (mrdfs simulate --policy random --seed S).\n"
    "\n"
    "Some claims cost far more than a run on large instances (those that count every step's\n"
    "successors or compute the exact offline optimum; docs/sampling.md): leave them out there\n"
    "with --claims.\n"
    "\n"
    "Exit status: 0 every claim held on every run, 1 a claim failed on some run, 2 bad usage\n"
    "or input (--runs 0, k < 1, a bad spec), 3 incomplete (--time-limit, SIGINT or SIGTERM, or\n"
    "a run cut off at --max-steps; the partial report is still written).\n"
    "\n"
    "Examples:\n"
    "  mrdfs sample random-tree:e=300,seed=1..5 --robots 1..20 --runs 10 --seed 7 \\\n"
    "      --claims lemma1,theorem1,lemma4,theorem2 --json r.json\n"
    "  mrdfs sample graphs:n=5 --robots 2 --runs 20 --seed 3 --claims lemma2 --counterexamples cx\n"
    "  mrdfs replay cx/lemma2.trace.jsonl";

}  // namespace

void register_sample(CLI::App& app) {
  auto o = std::make_shared<SampleCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sample", "Check the paper's claims on random executions of large instances (not exhaustive)");
  cmd->footer(kSampleDescription);
  std::string claim_help = "Claims to check: 'all' or a comma-separated list of:";
  for (const properties::Claim& c : properties::claims())
    claim_help += fmt::format("\n  {:<17} [{}] {}", c.id, checker::scope_name(c.scope), c.statement);
  std::string variant_help_text = "Rule variants, comma-separated ('+' joins flags):";
  for (const RuleVariant& v : rule_variants()) variant_help_text += fmt::format("\n  {:<15} {}", v.name, v.summary);
  cmd->add_option("spec", o->specs, "Instance specs (mrdfs help instances), e.g. random-tree:e=300,seed=1..10")
      ->required();
  add_robots_option(*cmd, o->robots, "Robot counts: K, A..B or a comma-separated list")->capture_default_str();
  cmd->add_option("--runs", o->runs, "Random runs per (instance, robot count, variant), at least 1")
      ->required()
      ->type_name("N");
  cmd->add_option("--seed", o->seed, "Seed of the runs (default: random, printed)")->type_name("S");
  cmd->add_option("--variant", o->variants, variant_help_text)->capture_default_str();
  cmd->add_option("--claims", o->claims, claim_help)->capture_default_str();
  cmd->add_option("--jobs", o->jobs, fmt::format("Worker threads, 1 to {} (default 0: one per core)", checker::kMaxJobs));
  add_json_option(*cmd, o->json_out, "the report (docs/report-format.md, mode \"sampled\")");
  cmd->add_option("--time-limit", o->time_limit, "Stop drawing runs after this many seconds (0 or inf: no limit)");
  cmd->add_option("--max-steps", o->max_steps, "Cut a run off after this many steps (default 8e + 64)");
  cmd->add_option("--counterexamples", o->counterexamples_dir,
                  "Write each failing claim's smallest failing run as a trace (with its announcements,\n"
                  "for mrdfs replay) into this directory");
  cmd->add_flag("--progress", o->progress,
                "Report progress on stderr (runs done and in all, steps/s, memory, ETA) as plain lines\n"
                "every 10 s; on by default, rewritten in place, when stderr is a terminal");
  cmd->callback([o] { run_sample(*o); });
}

}  // namespace mrdfs::cli
