"""`pip install .` of the package mrdfs (pyproject.toml, setup.py, docs/python.md), offline
and with Debian's build backend and pybind11, into a fresh root: the files land in the
directory where the interpreter finds its packages (sysconfig's purelib, on sys.path),
with the stubs and py.typed; the package imports from there and runs; its metadata's
version is the module's; and mypy finds its types there (PEP 561) where Debian's mypy is
installed. Run by ctest:

    python3 pip_install.py SOURCE WORK [EXTENSION]

python.pip_install packages the release build's module (EXTENSION); the slow test
python.pip_install_build lets setup.py build it with CMake, as a user's `pip install .`
does. Prints 'N passed, N failed'; exits 1 on a failure."""
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig

source, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
extension = sys.argv[3] if len(sys.argv) > 3 else None
passed = failed = 0


def check(condition, what):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
root = work / "root"
env = dict(os.environ, MRDFS_BUILD_DIR=str(work / "build"), PIP_NO_CACHE_DIR="1")
env.pop("PYTHONPATH", None)
if extension:
    env["MRDFS_EXTENSION"] = extension
# setup.py's build/ and egg-info stay out of the checkout: pip builds from a copy of it.
checkout = work / "checkout"
shutil.copytree(source, checkout, ignore=shutil.ignore_patterns("build", "node_modules", ".git", "*.egg-info"))
run = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-deps",
                      "--root", str(root), "."], cwd=checkout, env=env, capture_output=True, text=True)
check(run.returncode == 0, "pip install failed:\n" + run.stdout[-3000:] + run.stderr[-3000:])

# Where the interpreter finds the packages pip installs (Debian: /usr/local/lib/python3.11/dist-packages).
site = sysconfig.get_path("purelib")
check(site in sys.path, f"{site} is on the interpreter's sys.path")
installed = root / site.lstrip("/") / "mrdfs"
for name in ("__init__.py", "__init__.pyi", "py.typed"):
    check((installed / name).is_file(), f"{installed / name} is installed")
check(len(list(installed.glob("_mrdfs*.so"))) == 1, f"the compiled module is installed in {installed}")

use = dict(os.environ, PYTHONPATH=str(installed.parent))
probe = subprocess.run([sys.executable, "-c",
                        "import importlib.metadata, mrdfs\n"
                        "print(mrdfs.__file__)\n"
                        "print(importlib.metadata.version('mrdfs') == mrdfs.__version__)\n"
                        "print(mrdfs.simulate('path:n=2', 1, variant='async'))"],
                       env=use, cwd=work, capture_output=True, text=True)
lines = probe.stdout.splitlines()
check(probe.returncode == 0 and len(lines) == 3, "the installed package imports and runs: " + probe.stderr)
if len(lines) == 3:
    check(lines[0] == str(installed / "__init__.py"), f"mrdfs is imported from {lines[0]}")
    check(lines[1] == "True", "the metadata's version is the module's __version__")
    check(lines[2] == "<mrdfs.Execution path:n=2 k=1 async: complete, work 4>", lines[2])

try:
    import mypy  # noqa: F401
except ImportError:
    print("mypy is not installed (Debian's python3-mypy, scripts/install-deps): the PEP 561 check is skipped")
else:
    (work / "user.py").write_text("import mrdfs\nt: int = mrdfs.simulate('path:n=2', 1).exploration_time\n")
    typed = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(work / "cache"),
                            "user.py"], env=use, cwd=work, capture_output=True, text=True)
    check(typed.returncode == 1 and 'expression has type "Optional[int]"' in typed.stdout
          and "missing library stubs" not in typed.stdout,
          "mypy reads the installed package's types (py.typed): " + typed.stdout)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
