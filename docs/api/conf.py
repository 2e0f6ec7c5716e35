# Sphinx configuration of the Python API reference (docs/api/python.md explains it). Built by the
# ctest `docs.api` with warnings as errors: sphinx-build -W -b html docs/api BUILD/docs/api/python,
# with PYTHONPATH reaching python/ and the compiled module in BUILD/python.
import grangas

project = "grangas"
author = "The grangas developers"
copyright = "The grangas developers"
version = release = grangas.__version__
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon"]
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_member_order = "bysource"
napoleon_numpy_docstring = True
napoleon_google_docstring = False
html_theme = "alabaster"
exclude_patterns = ["_build"]
nitpicky = False
