// `mrdfs generate SPEC... [--format dot|edges|graph6] [--count] [--out DIR]`:
// writes the instances that instance specs name (docs/instances.md), to
// standard output or one file per instance, or prints how many there are.
// Bad specs and files throw mrdfs::InputError, which main turns into exit 2.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::cli {

namespace {

struct GenerateOptions {
  std::vector<std::string> specs;
  std::string format = "edges";
  bool count = false;
  std::string out;
};

constexpr const char* kDescription =
    "Write the instances that the instance specs name, or count them.";

constexpr const char* kFooter = R"(DESCRIPTION
  Each SPEC names a set of rooted graphs in the instance language, e.g.
    trees:e=1..8               every rooted tree with 1 to 8 edges
    graphs:n=5,edges=7         every rooted connected graph on 5 vertices, 7 edges
    graphs:n=4..5,nontree      ... on 4 or 5 vertices that is not a tree
    nary:N=2,r=3               the full binary tree of radius 3
    wide:e=40,seed=1..100      100 random wide trees with 40 edges
    trees:e=5,index=17         the 18th tree with 5 edges (positions from 0)
    file:graph.dot             the graph in a file (DOT, graph6 or edge list)
  `mrdfs help instances` lists every family, parameter and flag. The specs'
  instances come spec after spec, smallest first within a spec, and are
  streamed: a large enumeration is never held in memory.

OUTPUT
  On standard output every instance is preceded by its name, a spec that
  names exactly it and replays it:
    edges   (default) "# NAME", then "root R" and one "u v" line per edge in
            port order; a blank line between instances.
    dot     "// NAME", then a Graphviz `graph` with the attribute root=R.
    graph6  one graph6 line per instance, nothing else; graph6 keeps neither
            the root nor the port order.
  With --out DIR, each instance goes to its own file DIR/NNNNNN-NAME.EXT
  (NNNNNN its position from 000000, NAME with characters other than letters,
  digits, '=', '.', '-' replaced by '_', EXT one of edges, dot, g6), and one
  summary line is printed.

EXAMPLES
  mrdfs generate trees:e=12 --count                 prints 12486
  mrdfs generate graphs:n=7 --count                 prints 4306
  mrdfs generate nary:N=2,r=3 --format dot | dot -Tsvg > tree.svg
  mrdfs generate graphs:n=4 --out instances/

EXIT STATUS
  0 the instances were written or counted; 2 a bad spec, a bad graph file,
  or an output directory that cannot be written (the message says which).
)";

std::string file_name(std::uint64_t position, const std::string& name, const std::string& extension) {
  std::string safe;
  for (char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '=' || c == '.' || c == '-';
    safe.push_back(keep ? c : '_');
  }
  char number[32];
  std::snprintf(number, sizeof number, "%06llu", static_cast<unsigned long long>(position));
  return std::string(number) + "-" + safe + "." + extension;
}

void write_instance(std::ostream& out, const generators::Instance& instance, const std::string& format,
                    bool with_name) {
  if (format == "dot") {
    if (with_name) out << "// " << instance.name << '\n';
    generators::write_dot(out, instance.graph);
  } else if (format == "graph6") {
    generators::write_graph6(out, instance.graph);
  } else {
    if (with_name) out << "# " << instance.name << '\n';
    generators::write_edge_list(out, instance.graph);
  }
}

void run_generate(const GenerateOptions& options) {
  generators::InstanceSource source = generators::InstanceSource::parse(options.specs);
  if (options.count) {
    std::cout << source.exact_count() << '\n';  // exact, of any size (trees:e=47 passes 2^64)
    return;
  }
  const std::string extension = options.format == "graph6" ? "g6" : options.format;
  generators::Instance instance;
  if (options.out.empty()) {
    bool first = true;
    while (source.next(instance)) {
      if (!first && options.format == "edges") std::cout << '\n';
      first = false;
      write_instance(std::cout, instance, options.format, true);
    }
    std::cout.flush();
    return;
  }
  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) throw InputError(options.out + ": cannot create the output directory (" + error.message() + ")");
  std::uint64_t written = 0;
  for (; source.next(instance); ++written) {
    const std::filesystem::path path =
        std::filesystem::path(options.out) / file_name(written, instance.name, extension);
    std::ofstream file(path);
    write_instance(file, instance, options.format, options.format != "graph6");
    if (!file) throw InputError(path.string() + ": cannot write the instance file");
  }
  std::cout << written << " instance" << (written == 1 ? "" : "s") << " written to " << options.out
            << '\n';
}

}  // namespace

void register_generate(CLI::App& app) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = app.add_subcommand("generate", kDescription);
  command->footer(kFooter);
  command->add_option("SPEC", options->specs, "instance specs (see `mrdfs help instances`)")
      ->required()
      ->type_name("SPEC");
  command->add_option("--format", options->format, "output format: edges (default), dot or graph6")
      ->check(CLI::IsMember({"edges", "dot", "graph6"}))
      ->type_name("FORMAT");
  CLI::Option* count =
      command->add_flag("--count", options->count, "print only the number of instances");
  command->add_option("--out", options->out, "write one file per instance into this directory")
      ->excludes(count)
      ->type_name("DIR");
  command->callback([options] { run_generate(*options); });
}

}  // namespace mrdfs::cli
