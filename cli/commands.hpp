// The subcommands of `mrdfs`. Each lives in its own file and registers itself
// on the application; main.cpp lists them.
#pragma once

#include <CLI/CLI.hpp>

namespace mrdfs::cli {

// Thrown by a subcommand's callback to end the program with an exit status
// (0 holds / done, 1 counterexample, 2 bad input, 3 incomplete).
struct CommandResult {
  int exit_code;
};

void register_simulate(CLI::App& app);
void register_replay(CLI::App& app);
void register_generate(CLI::App& app);
void register_certify(CLI::App& app);
void register_verify(CLI::App& app);
void register_sample(CLI::App& app);
void register_prove(CLI::App& app);
void register_mutants(CLI::App& app);
void register_claims(CLI::App& app);
void register_findings(CLI::App& app);
void register_reproduce(CLI::App& app);
void register_report(CLI::App& app);
void register_merge(CLI::App& app);

}  // namespace mrdfs::cli
