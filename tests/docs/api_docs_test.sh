#!/usr/bin/env bash
# Builds the API reference from the code with warnings as errors (docs/api): the Python package
# grangas with Sphinx autodoc into BUILD/docs/api/python, the installed C++ headers with Doxygen
# (BUILD/docs/api/Doxyfile, WARN_AS_ERROR = YES) into BUILD/docs/api/cpp. Fails on any warning.
# Usage: api_docs_test.sh PYTHON SOURCE_DIR BUILD_DIR
set -euo pipefail
python=$1 src=$2 build=$3
out=$build/docs/api
rm -rf "$out/python" "$out/cpp" "$out/doctrees"
mkdir -p "$out/cpp"
"$python" -m sphinx -W --keep-going -q -b html -d "$out/doctrees" "$src/docs/api" "$out/python"
test -s "$out/python/python.html"
grep -q 'grangas.Config' "$out/python/python.html"  # autodoc found the package, not an empty page
doxygen "$out/Doxyfile"
test -s "$out/cpp/html/index.html"
# the engine's class page exists (not `ls | grep -q`: grep's early exit is ls's SIGPIPE,
# which pipefail turned into a failure now and then)
test -s "$out/cpp/html/classgrangas_1_1Engine.html"
echo "API reference: $out/python/index.html, $out/cpp/html/index.html"
