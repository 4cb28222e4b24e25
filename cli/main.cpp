// The `mrdfs` command: subcommands, one exit-code contract (README):
// 0 every checked claim holds / the run finished, 1 a counterexample or failed
// certification, 2 bad usage or input, 3 incomplete (a limit was hit).
#include <iostream>

#include "commands.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/rules.hpp"

namespace {

constexpr const char* kExitCodes =
    "Exit status:\n"
    "  0  every checked claim holds, or the requested run finished\n"
    "  1  a counterexample was found, or certification failed\n"
    "  2  bad usage or bad input (the message names what and where)\n"
    "  3  incomplete: a limit was hit; the partial report is still written\n"
    "verify, sample, merge: when several apply, 2 (refused before any work), then 1 (a\n"
    "counterexample stands however the run ended), then 3.\n";

void register_help(CLI::App& app) {
  auto topic = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("help", "Explain a topic: instances, variants, exit-codes");
  cmd->add_option("topic", *topic, "instances | variants | exit-codes")->required();
  cmd->footer(mrdfs::cli::exit_status({{0, "the topic was printed"}, {2, "an unknown topic, or bad usage"}}));
  cmd->callback([topic] {
    if (*topic == "instances") {
      std::cout << mrdfs::generators::instance_language_help();
    } else if (*topic == "variants") {
      for (const mrdfs::RuleVariant& v : mrdfs::rule_variants())
        std::cout << v.name << "\n    " << v.summary << "\n";
    } else if (*topic == "exit-codes") {
      std::cout << kExitCodes;
    } else {
      throw mrdfs::InputError("help " + *topic + ": unknown topic (expected instances, variants or exit-codes)");
    }
    throw mrdfs::cli::CommandResult{0};
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "mrdfs-verify: checks the Multi-Robot Depth-First Search algorithm (Brass, Cabrera-Mora,\n"
      "Gasparri, Xiao) against its reference semantics (SEMANTICS.md), the way a model checker\n"
      "checks a protocol.",
      "mrdfs"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mrdfs-verify ") + MRDFS_VERSION);
  mrdfs::cli::register_verify(app);
  mrdfs::cli::register_sample(app);
  mrdfs::cli::register_claims(app);
  mrdfs::cli::register_findings(app);
  mrdfs::cli::register_simulate(app);
  mrdfs::cli::register_replay(app);
  mrdfs::cli::register_generate(app);
  mrdfs::cli::register_certify(app);
  mrdfs::cli::register_prove(app);
  mrdfs::cli::register_mutants(app);
  mrdfs::cli::register_reproduce(app);
  mrdfs::cli::register_report(app);
  mrdfs::cli::register_merge(app);
  register_help(app);
  // The list of all exit codes is the top-level help's only: set after the
  // subcommands, which CLI11 gives their parent's footer when they are made,
  // and whose help gives their own codes.
  app.footer(kExitCodes);
  try {
    // The first word that is not an option names the command: one that is
    // none is named (CLI11 would only say that a subcommand is required).
    if (argc > 1 && argv[1][0] != '-') {
      std::string names;
      bool known = false;
      for (const CLI::App* command : app.get_subcommands({})) {
        names += (names.empty() ? "" : ", ") + command->get_name();
        known = known || command->check_name(argv[1]);
      }
      if (!known)
        throw mrdfs::InputError(std::string("'") + argv[1] + "' is not a command (expected one of " + names + ")");
    }
    app.parse(argc, argv);
  } catch (const mrdfs::cli::CommandResult& result) {
    return result.exit_code;
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const mrdfs::InputError& e) {
    std::cerr << "mrdfs: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mrdfs: internal error (please report it): " << e.what() << '\n';
    return 4;
  }
  return 0;
}
