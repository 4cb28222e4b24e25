#!/usr/bin/env python3
"""The layout is the architecture (docs/design.md, "The layout"): checks it
from the sources, so that a change that breaks it fails a test.

    check_layout.py SOURCE includes    no include runs from a lower library to a
                                       higher one (the table LIBRARIES below),
                                       and no cycle of includes, between the
                                       libraries or between the files of one
    check_layout.py SOURCE cli-types   cli/ defines no domain type: its only
                                       struct, class or enum definitions are
                                       option aggregates named *Options and
                                       CommandResult, the exit code main() ends with

Each prints what is wrong, file and line, and exits 1; 0 when the layout holds.
"""
import re
import sys
from pathlib import Path

# The libraries, each with those it may include (directly; docs/design.md
# draws the same graph). A library may always include its own headers.
LIBRARIES = {
    "model": set(),
    "generators": {"checker", "model"},
    "checker": {"model"},
    "certify": {"report", "checker", "model"},
    "report": {"checker", "model"},
    "proofs": {"model"},
    "properties": {"certify", "report", "checker", "model"},
    "experiments": {"proofs", "properties", "report", "checker", "generators", "model"},
    "findings": {"properties", "certify", "report", "checker", "generators", "model"},
    "html": {"findings", "properties", "certify", "report", "checker", "generators", "model"},
    "python": {"properties", "certify", "report", "checker", "generators", "model"},
    "cli": {"experiments", "html", "findings", "proofs", "properties", "certify", "report", "checker",
            "generators", "model"},
}

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h"}


def sources(root, library):
    folder = root / library
    return sorted(p for p in folder.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


def resolve(root, library, including, name):
    """Returns the file an include names, or None for a header of another
    project or a generated one."""
    local = (including.parent / name).resolve()
    if local.is_file():
        return local
    if name.startswith("mrdfs/"):
        owner = name.split("/")[1]
        for candidate in (root / owner / "include" / name, root / owner / "rc" / "include" / name):
            if candidate.is_file():
                return candidate.resolve()
    return None


def library_of(root, path):
    try:
        return path.relative_to(root).parts[0]
    except ValueError:
        return None


def find_cycle(graph):
    """Returns one cycle of the directed graph (a list of nodes), or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for succ in sorted(graph.get(node, ())):
            if state.get(succ) == "open":
                return stack[stack.index(succ):] + [succ]
            if succ not in state:
                cycle = visit(succ)
                if cycle:
                    return cycle
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def check_includes(root):
    problems = []
    library_graph = {name: set() for name in LIBRARIES}
    file_graph = {}
    for library in LIBRARIES:
        if not (root / library).is_dir():
            problems.append(f"{library}/: the folder is missing")
            continue
        for path in sources(root, library):
            node = path.resolve()
            file_graph.setdefault(node, set())
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                name = match.group(1)
                target = resolve(root, library, path, name)
                if target is None:  # another project's header, or a generated one (html/assets.hpp)
                    continue
                owner = library_of(root, target)
                if owner != library:
                    library_graph[library].add(owner)
                    if owner not in LIBRARIES[library]:
                        problems.append(f"{path.relative_to(root)}:{number}: includes {name}: {library}/ may "
                                        f"include only {', '.join(sorted(LIBRARIES[library])) or 'itself'}")
                else:
                    file_graph[node].add(target)
    cycle = find_cycle(library_graph)
    if cycle:
        problems.append("the libraries include each other in a cycle: " + " -> ".join(cycle))
    cycle = find_cycle(LIBRARIES)
    if cycle:
        problems.append("the table LIBRARIES of check_layout.py has a cycle: " + " -> ".join(cycle))
    cycle = find_cycle(file_graph)
    if cycle:
        problems.append("files include each other in a cycle: " + " -> ".join(str(p.relative_to(root))
                                                                                for p in cycle))
    files = len(file_graph)
    return problems, f"{files} files of {len(LIBRARIES)} libraries: no upward include, no cycle"


# A definition (not a forward declaration) of a struct, class or enum.
TYPE_DEFINITION = re.compile(r"^\s*(?:template\s*<[^>]*>\s*)?(struct|class|enum(?:\s+class)?|union)\s+"
                             r"(?:\[\[[^\]]*\]\]\s*)?([A-Za-z_]\w*)\b([^;]*)$")
ALLOWED_TYPE = re.compile(r"^(?:\w*Options|CommandResult)$")


def check_cli_types(root):
    problems = []
    count = 0
    for path in sources(root, "cli"):
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            code = line.split("//", 1)[0]
            match = TYPE_DEFINITION.match(code)
            if not match:
                continue
            count += 1
            kind, name = match.group(1), match.group(2)
            if not ALLOWED_TYPE.match(name):
                problems.append(f"{path.relative_to(root)}:{number}: {kind} {name}: cli/ defines no domain type "
                                f"(only *Options and CommandResult); it belongs in the library that does the work")
    return problems, f"cli/: {count} type definitions, each an option aggregate or CommandResult"


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("includes", "cli-types"):
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(sys.argv[1]).resolve()
    problems, summary = (check_includes if sys.argv[2] == "includes" else check_cli_types)(root)
    for problem in problems:
        print(problem)
    if problems:
        return 1
    print(summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
