#!/usr/bin/env bash
# tests/install/install_test.sh BUILD_DIR — installs the build into a temporary prefix and, from a
# directory outside the source tree, runs the installed `grangas run` on a tiny config and
# `grangas figures` on its output, then builds and runs a consumer project (tests/install/consumer)
# against the installed CMake package grangas::grangas. Other checks of the installed tree (e.g. `import grangas`)
# can be appended below; $PREFIX and $WORK are the prefix and the scratch directory.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
WORK=$(mktemp -d /tmp/grangas-install-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
PREFIX=$WORK/prefix
cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log"
test -x "$PREFIX/bin/grangas"
test -f "$PREFIX/share/grangas/python/grangas_plots/__main__.py"
test -f "$PREFIX/share/grangas/examples/paper/quick.json"
cd "$WORK"   # outside the source and build trees
unset GRANGAS_PLOTS_PATH GRANGAS_EXAMPLES_PATH
"$PREFIX/bin/grangas" run --set system.n_particles=500 --set run.data_sets=4 --quiet --out run
test -f run/summary.json && test -f run/results.h5
# The installed share/grangas/python comes before the source tree in the lookup order.
MPLBACKEND=Agg "$PREFIX/bin/grangas" figures run --out figs > figures.log 2>&1 || {
  cat figures.log; exit 1; }
ls figs | grep -q . || { echo "no figures written"; exit 1; }
# The C++ API: a consumer project finds the installed CMake package and links grangas::grangas.
test -f "$PREFIX/include/grangas/grangas.hpp" && test -f "$PREFIX/lib/cmake/grangas/grangasConfig.cmake"
test ! -e "$PREFIX/include/io/h5_file.hpp"   # private headers stay private
# Every project header an installed header includes is installed too (src/api's list is closed).
for h in $(cd "$PREFIX/include" && find . -name '*.hpp'); do
  for inc in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$PREFIX/include/$h"); do
    test -f "$PREFIX/include/$inc" || { echo "$h includes $inc, which is not installed"; exit 1; }
  done
done
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/consumer
cmake -S "$SRC" -B consumer -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release \
  > consumer.log 2>&1 && cmake --build consumer >> consumer.log 2>&1 || { cat consumer.log; exit 1; }
./consumer/consumer
echo "install test: ok ($PREFIX)"
