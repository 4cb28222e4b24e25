"""Builds the package mrdfs (python/) for `pip install .` (pyproject.toml, docs/python.md).

The compiled module mrdfs._mrdfs is the CMake target mrdfs_python of this project,
built by the project's own CMake build (`cmake --preset release`: the same flags,
compiler guard and libraries as the tested build) in a build tree of its own, then placed in the package
beside python/mrdfs's __init__.py, its stubs and py.typed. Nothing is downloaded:
CMake finds Debian's pybind11 and every library scripts/install-deps installs.
Environment: MRDFS_BUILD_DIR (default build/pip) is the CMake build tree,
CMAKE_BUILD_PARALLEL_LEVEL the jobs (default 2); a compiler launcher such as ccache
is taken from CMAKE_CXX_COMPILER_LAUNCHER; MRDFS_EXTENSION=FILE packages a module
already built for this interpreter instead of building one.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        if "MRDFS_EXTENSION" in os.environ:
            # A module already built for this interpreter (the test python.pip_install packages the release build's).
            shutil.copyfile(os.environ["MRDFS_EXTENSION"], target)
            return
        build = pathlib.Path(os.environ.get("MRDFS_BUILD_DIR", ROOT / "build" / "pip"))
        # The release preset's flags, in a tree of its own, without the tests and benchmarks.
        configure = ["cmake", "--preset", "release", "-B", str(build), f"-DPython_EXECUTABLE={sys.executable}",
                     "-DMRDFS_PYTHON=ON", "-DBUILD_TESTING=OFF", "-DMRDFS_BENCH=OFF"]
        subprocess.run(configure, check=True, cwd=ROOT)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "--target", ext.target, "--parallel", jobs], check=True)
        built = next((build / "python" / "mrdfs").glob("_mrdfs*.so"))
        shutil.copyfile(built, target)


def project_version():
    """The version of CMakeLists.txt's project(), which the module reports as __version__."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(mrdfs-verify VERSION ([0-9.]+)", text).group(1)


setup(
    version=project_version(),
    packages=["mrdfs"],
    package_dir={"": "python"},
    package_data={"mrdfs": ["__init__.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("mrdfs._mrdfs", "mrdfs_python")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
