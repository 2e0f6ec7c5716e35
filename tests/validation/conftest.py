"""Shared fixture of the validation tests: the CLI executable (GRANGAS_EXE, set by CMake)."""
import os

import pytest


@pytest.fixture
def exe():
    path = os.environ.get("GRANGAS_EXE")
    assert path and os.access(path, os.X_OK), "GRANGAS_EXE must name the grangas executable"
    return path
