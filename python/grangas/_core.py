"""The compiled module grangas._grangas and its exception types (src/python/module.cpp)."""
from . import _grangas as core

InputError = core.InputError  # bad input: a ValueError with the CLI's one-line message
InputError.__doc__ = """Bad input: a ValueError whose text is the CLI's one-line message (without
its ``grangas: error:`` prefix), naming the key, file or particle and the allowed range."""
CollapseError = core.CollapseError  # inelastic collapse the guard could not stop
CollapseError.__doc__ = """An inelastic collapse the collapse guard could not stop: 2^20 collisions
that advanced time by almost nothing (``engine.collapse_guard``, docs/collapse.md)."""
__version__ = core.__version__
build_info = core.build_info  # version, source commit, compiler: summary.json's "provenance"
