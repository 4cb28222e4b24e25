"""mrdfs-verify's reference model of Multi-Robot Depth-First Search (Brass et al.) in Python.

Simulate and replay executions under every reading (synchronous, async, crash:f,
erase-finished:m), certify traces, certify your own robots in process under every
announcement order, and run verify sweeps and the mutation analysis (docs/python.md).
Everything is the compiled module mrdfs._mrdfs (python/module.cpp); its types are in __init__.pyi beside this file (the package is typed: py.typed).
"""
from . import _mrdfs
from ._mrdfs import *  # noqa: F401,F403

__version__ = _mrdfs.__version__
__doc__ = _mrdfs.__doc__
__all__ = sorted(name for name in dir(_mrdfs) if not name.startswith("_"))

# The classes are known by the package's name (mrdfs.Execution, not mrdfs._mrdfs.Execution).
for _name in __all__:
    if isinstance(getattr(_mrdfs, _name), type):
        getattr(_mrdfs, _name).__module__ = __name__
del _name
