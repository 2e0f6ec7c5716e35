#!/usr/bin/env bash
# tests/install/test_install.sh BUILD_DIR [PYTHON PYTHON_DIR] — installs the build into a
# temporary prefix and, from a directory outside the source tree, runs the installed `grangas run`
# on a tiny config and `grangas figures` on its output; with PYTHON (the interpreter CMake found)
# and PYTHON_DIR (GRANGAS_PYTHON_INSTALL_DIR, relative to the prefix) imports the installed
# package grangas from PREFIX/PYTHON_DIR only and runs, analyzes and compares a small run; then
# builds and runs a consumer project (tests/install/consumer) against the installed CMake package
# grangas::grangas, after checking that the package names no absolute path of this machine.
# Other checks of the installed tree can be appended; $PREFIX and $WORK are the prefix and the
# scratch directory. GRANGAS_PYTHON_ENV (VAR=value words, empty unless the build is sanitized) is
# the environment of every Python interpreter that loads the compiled module.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
PY=${2:-}
PYDIR=${3:-}
read -r -a PYENV <<< "${GRANGAS_PYTHON_ENV:-}"
WORK=$(mktemp -d /tmp/grangas-install-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
PREFIX=$WORK/prefix
cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log"
test -x "$PREFIX/bin/grangas"
test -f "$PREFIX/share/grangas/python/grangas_plots/__main__.py"
test -f "$PREFIX/share/grangas/examples/paper/quick.toml"
# The reproduction of the paper (validation/) is research code, not part of the product.
if find "$PREFIX" -name 'grangas_validation' -o -name 'reproduction*.py' | grep -q .; then
  echo "install: validation code was installed" >&2; exit 1
fi
cd "$WORK"   # outside the source and build trees
unset GRANGAS_PLOTS_PATH GRANGAS_EXAMPLES_PATH
"$PREFIX/bin/grangas" run --set system.n_particles=500 --set run.data_sets=4 --quiet --out run
test -f run/summary.json && test -f run/results.h5
# The installed share/grangas/python comes before the source tree in the lookup order.
env "${PYENV[@]}" MPLBACKEND=Agg "$PREFIX/bin/grangas" figures run --out figs > figures.log 2>&1 || {
  cat figures.log; exit 1; }
ls figs | grep -q . || { echo "no figures written"; exit 1; }
# The Python package, from the prefix alone: PYTHONPATH names only PREFIX/PYDIR, the working
# directory is outside both trees, and grangas and its compiled core must come from the prefix.
if [ -n "$PY" ]; then
  test -f "$PREFIX/$PYDIR/grangas/__init__.py"
  test -f "$PREFIX/$PYDIR/grangas/py.typed"   # PEP 561: the package's type hints are used
  ls "$PREFIX/$PYDIR"/grangas/_grangas*.so > /dev/null
  env -u PYTHONHOME "${PYENV[@]}" PYTHONPATH="$PREFIX/$PYDIR" PYTHONNOUSERSITE=1 PYTHONDONTWRITEBYTECODE=1 \
    PREFIX="$PREFIX" GRANGAS="$PREFIX/bin/grangas" "$PY" - > python.log 2>&1 <<'PYEOF' || {
import json, os, subprocess
import grangas
prefix = os.path.realpath(os.environ["PREFIX"]) + os.sep
for f in [grangas.__file__, grangas._grangas.__file__, *grangas.__path__]:
    assert os.path.realpath(f).startswith(prefix), f"{f} is not under {prefix}"
print("grangas", grangas.__version__, "from", grangas.__file__)
cfg = grangas.Config(system={"n_particles": 256}, output={"snapshots": True},
                     run={"data_sets": 3, "equilibration": 5, "data_set_interval": 5, "seed": 3},
                     measure={"threads": 1})
r = grangas.run(cfg, out="pyrun", progress=False)
assert r.summary["n_particles"] == 256 and r.summary["data_sets"] == 3, r.summary
# The installed CLI on the same config gives the same physics (wall-clock fields aside).
subprocess.run([os.environ["GRANGAS"], "run", "pyrun/config.toml", "--out", "clirun", "-q"],
               check=True)
cli = json.loads(open("clirun/summary.json").read())
for key in ("sonine", "temperature", "collision_frequency", "pressure"):
    assert r.summary[key] == cli[key], key
a = grangas.analyze("pyrun", out="pyrun-analysis", speed_bin=0.2)
assert a.summary["analysis"]["frames"] == 3 and a.config["measure.speed_bin"] == 0.2
print("a2 =", r.summary["sonine"]["a2"]["mean"], "theory",
      grangas.theory.a2_hs(r.config["system.restitution"]))
PYEOF
    cat python.log; exit 1; }
  cat python.log
fi
# The CMake package names imported targets, never a library by its absolute path (relocatable).
if grep -nE '(^|[[:space:]";:<>])/[^[:space:]";<>]*\.(so|a)([^[:alnum:]_.]|$)' \
     "$PREFIX"/lib/cmake/grangas/*.cmake; then
  echo "the installed CMake package records absolute library paths"; exit 1
fi
# The C++ API: a consumer project finds the installed CMake package and links grangas::grangas.
test -f "$PREFIX/include/grangas/grangas.hpp" && test -f "$PREFIX/lib/cmake/grangas/grangasConfig.cmake"
test ! -e "$PREFIX/include/io/h5_file.hpp"   # private headers stay private
# Every project header an installed header includes is installed too (src/api's list is closed).
for h in $(cd "$PREFIX/include" && find . -name '*.hpp'); do
  for inc in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$PREFIX/include/$h"); do
    test -f "$PREFIX/include/$inc" || { echo "$h includes $inc, which is not installed"; exit 1; }
  done
done
# docs/cpp_api.md's table of libraries is exactly what lib/ holds.
DOCS=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/docs/cpp_api.md
installed=$(cd "$PREFIX" && find lib -name '*.a' -o -name '*.so' | grep -v dist-packages | sort)
documented=$(sed -n 's/^| `\(lib\/[^`]*\.\(a\|so\)\)` |.*/\1/p' "$DOCS" | sort)
[ "$installed" = "$documented" ] || {
  echo "docs/cpp_api.md lists"; echo "$documented"; echo "but lib/ holds"; echo "$installed"; exit 1; }
# Relocatable: the consumer is built against the prefix moved elsewhere after installing.
mv "$PREFIX" "$WORK/moved" && PREFIX=$WORK/moved
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/consumer
# A CXX-only project (the consumer's default): find_package(grangas) needs no C compiler.
cmake -S "$SRC" -B consumer -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release \
  > consumer.log 2>&1 && cmake --build consumer >> consumer.log 2>&1 || { cat consumer.log; exit 1; }
if grep -q '^CMAKE_C_COMPILER:' consumer/CMakeCache.txt; then
  echo "the consumer enabled C: it must be a CXX-only project"; exit 1
fi
./consumer/consumer
# With C enabled the package takes HDF5 from FindHDF5 instead: configuring must succeed too.
cmake -S "$SRC" -B consumer-c -DCONSUMER_LANGUAGES="C;CXX" -DCMAKE_PREFIX_PATH="$PREFIX" \
  > consumer-c.log 2>&1 || { cat consumer-c.log; exit 1; }
if [ -n "$PY" ]; then   # the Python run above wrote snapshots: analyze them from C++ too
  ./consumer/consumer pyrun cpp-analysis
  cmp cpp-analysis/summary.json pyrun-analysis/summary.json   # same call, same bytes
fi
echo "install test: ok ($PREFIX)"
