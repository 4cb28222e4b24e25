// The help text of the instance language, written from the family table so
// that it cannot disagree with the parser (`mrdfs help instances`).
#include <string>

#include "family_table.hpp"
#include "mrdfs/generators/instances.hpp"

namespace mrdfs::generators {

namespace {

std::string range_text(const ParameterInfo& p) {
  std::string text = std::to_string(p.min) + "..";
  text += p.max == UINT64_MAX ? std::string("2^64-1") : std::to_string(p.max);
  if (p.default_range) {
    const Range& d = *p.default_range;
    text += "; default " + (d.first == d.last ? std::to_string(d.first)
                                              : (d.first == p.min && d.last == p.max)
                                                    ? std::string("any")
                                                    : std::to_string(d.first) + ".." + std::to_string(d.last));
  } else {
    text += "; required";
  }
  return text;
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.resize(width, ' ');
  return text;
}

// Fills `text` into lines of at most 79 columns, the first after `first`, the
// others indented to first's width.
std::string wrapped(const std::string& first, std::string_view text) {
  constexpr std::size_t kWidth = 79;
  std::string out = first, line_start_indent(first.size(), ' ');
  std::size_t column = first.size();
  bool line_empty = true;
  while (!text.empty()) {
    const std::size_t space = text.find(' ');
    const std::string_view word = text.substr(0, space);
    text = space == std::string_view::npos ? std::string_view() : text.substr(space + 1);
    if (!line_empty && column + 1 + word.size() > kWidth) {
      out += "\n" + line_start_indent;
      column = line_start_indent.size();
      line_empty = true;
    }
    if (!line_empty) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    line_empty = false;
  }
  return out + "\n";
}

std::string make_help() {
  std::string help =
      "INSTANCE SPECS\n"
      "  An instance spec names the graphs a command runs on. Several specs may be\n"
      "  given; their instances come spec after spec, smallest first within a spec.\n"
      "\n"
      "    SPEC  := FAMILY[:ITEM,ITEM,...]\n"
      "    ITEM  := NAME=N        one value\n"
      "           | NAME=A..B     every value from A to B (both included)\n"
      "           | FLAG          a condition, for graphs\n"
      "           | index=I       only the instance at position I (from 0) of what\n"
      "                           the rest of the spec names\n"
      "\n"
      "  Every instance has a name, a spec naming exactly it (trees:e=5,index=17,\n"
      "  graphs:n=5,index=40, wide:e=40,radius=3,seed=7): give it to replay the\n"
      "  instance. Trees are rooted at 0; a vertex's port 0 is its parent edge, its\n"
      "  other ports lead to its children in increasing label. Other graphs list\n"
      "  each vertex's neighbours in increasing label. docs/generators.md gives the\n"
      "  orders and the definitions of the random families.\n"
      "\n"
      "FAMILIES\n";
  for (const FamilyInfo& family : family_table()) {
    help += wrapped("  " + padded(std::string(family.name), 13),
                    std::string(family.summary) + "; size = " + std::string(family.size_measure));
    for (const ParameterInfo& p : family.parameters)
      help += wrapped("      " + padded(std::string(p.name) + "=N|A..B", 18),
                      std::string(p.meaning) + " (" + range_text(p) + ")");
    for (const FlagInfo& f : family.flags)
      help += wrapped("      " + padded(std::string(f.name), 18), f.meaning);
    std::string examples;
    for (std::string_view example : family.examples) examples += std::string(examples.empty() ? "" : " ") + std::string(example);
    help += wrapped("      e.g. ", examples);
  }
  help +=
      "\n"
      "GRAPH FILES\n"
      "  DOT: an undirected `graph` whose node ids are 0..n-1, edges in port order,\n"
      "  the root as the graph attribute root=R (default 0):\n"
      "      graph G { root=0; 0 -- 1; 1 -- 2; 2 -- 0; }\n"
      "  Edge list: one `u v` per line in port order, `#` comments, and an optional\n"
      "  first line `root R` (default 0). graph6 (.g6): one graph, root 0.\n";
  return help;
}

}  // namespace

std::string_view instance_language_help() {
  static const std::string help = make_help();
  return help;
}

}  // namespace mrdfs::generators
