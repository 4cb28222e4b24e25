"""The type stubs of the package mrdfs (python/mrdfs/__init__.pyi) against the module:
every public name of the module is in the stubs and every name of the stubs in the module,
class by class and attribute by attribute; the marker py.typed ships beside them; and
mypy's stubtest (Debian's python3-mypy) finds nothing but pybind11's own doings
(python/stubtest-allowlist.txt). Run by ctest (python.module)."""
import ast
import inspect
import os
import pathlib
import subprocess
import sys

import pytest

import mrdfs

PACKAGE = pathlib.Path(mrdfs.__file__).parent
SOURCE = pathlib.Path(os.environ.get("MRDFS_SOURCE", pathlib.Path(__file__).parents[2]))


def stub_names():
    """The stubs' public names: functions and classes, and per class its attributes."""
    tree = ast.parse((PACKAGE / "__init__.pyi").read_text())
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
            names.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
    return names, members


def test_every_name_of_the_module_is_in_the_stubs_and_back():
    names, members = stub_names()
    assert names == set(mrdfs.__all__)
    for name, declared in members.items():
        runtime = getattr(mrdfs, name)
        if issubclass(runtime, Exception):
            continue
        attributes = {a for a, v in inspect.getmembers(runtime) if not a.startswith("_")}
        assert declared == attributes, name


def test_the_stubs_are_shipped_with_the_marker_beside_the_module():
    assert (PACKAGE / "py.typed").exists()
    assert (PACKAGE / "__init__.pyi").read_text() == (SOURCE / "python" / "mrdfs" / "__init__.pyi").read_text()
    assert mrdfs.Execution.__module__ == "mrdfs" and mrdfs.InputError.__module__ == "mrdfs"


def test_mypy_stubtest_finds_the_stubs_true_to_the_module():
    pytest.importorskip("mypy", reason="Debian's python3-mypy is not installed (scripts/install-deps)")
    env = dict(os.environ, PYTHONPATH=str(PACKAGE.parent))
    run = subprocess.run([sys.executable, "-m", "mypy.stubtest", "mrdfs", "--allowlist",
                          str(SOURCE / "python" / "stubtest-allowlist.txt")], capture_output=True, text=True, env=env)
    assert run.returncode == 0, run.stdout + run.stderr


def test_a_user_s_code_type_checks_against_the_stubs(tmp_path):
    pytest.importorskip("mypy", reason="Debian's python3-mypy is not installed (scripts/install-deps)")
    good = tmp_path / "good.py"
    good.write_text("import mrdfs\n"
                    "x = mrdfs.simulate('path:n=2', 1, variant='async')\n"
                    "t: int | None = x.exploration_time\n"
                    "w: list[int] = x.work\n")
    bad = tmp_path / "bad.py"
    bad.write_text("import mrdfs\n"
                   "x = mrdfs.simulate('path:n=2', 1)\n"
                   "t: int = x.exploration_time\n")
    env = dict(os.environ, PYTHONPATH=str(PACKAGE.parent), MYPYPATH=str(PACKAGE.parent))
    def mypy(path):
        return subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path / "cache"),
                               str(path)], capture_output=True, text=True, env=env, cwd=tmp_path)
    run = mypy(good)
    assert run.returncode == 0, run.stdout
    run = mypy(bad)
    assert run.returncode == 1 and 'Incompatible types in assignment (expression has type "Optional[int]"' in run.stdout, run.stdout
