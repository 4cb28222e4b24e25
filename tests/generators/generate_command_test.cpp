// Unit tests of `mrdfs generate` (cli/generate_command.cpp), run in-process on
// a CLI11 application with only that subcommand: counts, the output formats,
// files in --out, and bad specs as InputError (exit 2 in main).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {
namespace {

using ::testing::HasSubstr;

// Runs `mrdfs <arguments>` and returns what it printed on standard output.
std::string run(const std::string& arguments) {
  CLI::App app{"mrdfs"};
  app.require_subcommand(1);
  cli::register_generate(app);
  ::testing::internal::CaptureStdout();
  try {
    app.parse(arguments, false);
  } catch (...) {
    ::testing::internal::GetCapturedStdout();
    throw;
  }
  return ::testing::internal::GetCapturedStdout();
}

TEST(GenerateCommand, CountsTreesAndGraphs) {
  EXPECT_EQ(run("generate trees:e=12 --count"), "12486\n");
  EXPECT_EQ(run("generate graphs:n=7 --count"), "4306\n");
  EXPECT_EQ(run("generate trees:e=1..3 cycle:n=3..4 --count"), "9\n");
}

TEST(GenerateCommand, WritesEdgeListsSeparatedByBlankLinesWithNames) {
  EXPECT_EQ(run("generate trees:e=2 star:n=1"),
            "# trees:e=2,index=0\nroot 0\n0 1\n1 2\n\n"
            "# trees:e=2,index=1\nroot 0\n0 1\n0 2\n\n"
            "# star:n=1\nroot 0\n0 1\n");
}

TEST(GenerateCommand, WritesDotAndGraph6) {
  const std::string dot = run("generate nary:N=2,r=1 --format dot");
  EXPECT_EQ(dot, "// nary:N=2,r=1\ngraph G {\nroot=0;\n0;\n1;\n2;\n0--1 ;\n0--2 ;\n}\n");
  std::istringstream back(dot);
  EXPECT_EQ(read_dot(back, "stdout"), star(2));
  EXPECT_EQ(run("generate graphs:n=3 --format graph6"), "BW\nBW\nBw\n");
}

TEST(GenerateCommand, OutWritesOneReadableFilePerInstance) {
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / "generate-out";
  std::filesystem::remove_all(out);
  EXPECT_EQ(run("generate graphs:n=3 nary:N=2,r=2 --format dot --out " + out.string()),
            "4 instances written to " + out.string() + "\n");
  const std::filesystem::path tree = out / "000003-nary_N=2_r=2.dot";
  ASSERT_TRUE(std::filesystem::exists(out / "000000-graphs_n=3_index=0.dot"));
  ASSERT_TRUE(std::filesystem::exists(tree));
  EXPECT_EQ(read_graph_file(tree.string()), full_nary_tree(2, 2));
  run("generate path:n=3 --out " + out.string());
  EXPECT_EQ(read_graph_file((out / "000000-path_n=3.edges").string()), path(3));
}

TEST(GenerateCommand, BadSpecsThrowInputErrorAndBadOptionsAParseError) {
  try {
    run("generate trees:e=1..x");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "trees:e=1..x: 'x' is not a number (expected e=N or e=A..B)");
  }
  EXPECT_THROW(run("generate trees:e=3 --format svg"), CLI::ValidationError);
  EXPECT_THROW(run("generate trees:e=3 --count --out x"), CLI::ExcludesError);
  EXPECT_THROW(run("generate"), CLI::RequiredError);
}

TEST(GenerateCommand, HelpExplainsSpecsFormatsAndExitStatus) {
  CLI::App app{"mrdfs"};
  cli::register_generate(app);
  const std::string help = app.get_subcommand("generate")->help();
  for (const char* part : {"SPEC", "--format", "--count", "--out", "DESCRIPTION", "OUTPUT", "EXAMPLES",
                           "EXIT STATUS", "mrdfs help instances", "graph6"})
    EXPECT_THAT(help, HasSubstr(part));
}

}  // namespace
}  // namespace mrdfs::generators
