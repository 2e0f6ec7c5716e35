"""The compiled module grangas._grangas and its exception types (src/python/module.cpp)."""
from . import _grangas as core

InputError = core.InputError  # bad input: a ValueError with the CLI's one-line message
CollapseError = core.CollapseError  # inelastic collapse the guard could not stop
__version__ = core.__version__
build_info = core.build_info  # version, source commit, compiler: summary.json's "provenance"
