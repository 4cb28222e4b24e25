"""check_layout.py fails where it should: on a tree of its own making with an
upward include, a cycle inside a library, and a domain type in cli/."""
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

CHECK = Path(__file__).with_name("check_layout.py")
LIBRARIES = ["model", "generators", "checker", "certify", "report", "proofs", "properties", "experiments",
             "findings", "html", "python", "cli"]


def run(root, what):
    return subprocess.run([sys.executable, str(CHECK), str(root), what], capture_output=True, text=True)


class CheckLayoutTest(unittest.TestCase):
    def tree(self, files):
        folder = tempfile.TemporaryDirectory()
        self.addCleanup(folder.cleanup)
        root = Path(folder.name)
        for library in LIBRARIES:
            (root / library).mkdir()
        for name, text in files.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        return root

    def test_a_layered_tree_passes(self):
        root = self.tree({"certify/include/mrdfs/certify/trace.hpp": '#include "mrdfs/checker/search.hpp"\n',
                          "checker/include/mrdfs/checker/search.hpp": "#pragma once\n",
                          "cli/main.cpp": "struct VerifyOptions {\n};\nstruct CommandResult;\n"})
        self.assertEqual(run(root, "includes").returncode, 0)
        self.assertEqual(run(root, "cli-types").returncode, 0)

    def test_an_upward_include_fails(self):
        root = self.tree({"checker/src/sweep.cpp": '#include "mrdfs/report/report.hpp"\n',
                          "report/include/mrdfs/report/report.hpp": "#pragma once\n"})
        result = run(root, "includes")
        self.assertEqual(result.returncode, 1)
        self.assertIn("checker/src/sweep.cpp:1: includes mrdfs/report/report.hpp", result.stdout)

    def test_a_cycle_inside_a_library_fails(self):
        root = self.tree({"checker/src/a.hpp": '#include "b.hpp"\n', "checker/src/b.hpp": '#include "a.hpp"\n'})
        result = run(root, "includes")
        self.assertEqual(result.returncode, 1)
        self.assertIn("files include each other in a cycle", result.stdout)

    def test_a_domain_type_in_cli_fails(self):
        root = self.tree({"cli/certify_command.cpp": "namespace {\nclass HangupSignal {\n};\n}\n"})
        result = run(root, "cli-types")
        self.assertEqual(result.returncode, 1)
        self.assertIn("cli/certify_command.cpp:2: class HangupSignal", result.stdout)


if __name__ == "__main__":
    unittest.main()
