// The subcommands of `mrdfs`. Each lives in its own file and registers itself
// on the application; main.cpp lists them.
#pragma once

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace mrdfs::cli {

// Thrown by a subcommand's callback to end the program with an exit status
// (0 holds / done, 1 counterexample, 2 bad input, 3 incomplete).
struct CommandResult {
  int exit_code;
};

// Returns the "Exit status:" section of a subcommand's help: the codes this
// command exits with, one a line, each with what it means here (within the
// contract of README: 0 holds or finished, 1 a counterexample or failed
// certification, 2 bad usage or input, 3 incomplete).
inline std::string exit_status(std::initializer_list<std::pair<int, std::string_view>> codes) {
  std::string text = "Exit status:";
  for (const auto& [code, meaning] : codes) text += "\n  " + std::to_string(code) + "  " + std::string(meaning);
  return text;
}

void register_simulate(CLI::App& app);
void register_replay(CLI::App& app);
void register_generate(CLI::App& app);
void register_certify(CLI::App& app);
void register_verify(CLI::App& app);
void register_sample(CLI::App& app);
void register_prove(CLI::App& app);
// `mrdfs prove linear-bound`, a subcommand of prove (linear_bound_command.cpp).
void register_linear_bound(CLI::App& prove);
void register_mutants(CLI::App& app);
void register_claims(CLI::App& app);
void register_findings(CLI::App& app);
void register_reproduce(CLI::App& app);
void register_report(CLI::App& app);
void register_merge(CLI::App& app);

}  // namespace mrdfs::cli
