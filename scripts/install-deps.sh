#!/usr/bin/env bash
# Installs grangas's build and test dependencies from Debian 12 packages only.
# Idempotent: skips apt entirely when every package is already present.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev librandom123-dev
  libhdf5-dev libfftw3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev  # mpirun sweeps and replicas on ranks (docs/sweep.md), MPI plugin
  clang-14 libclang-rt-14-dev  # the libFuzzer targets of scripts/fuzz.sh (-fsanitize=fuzzer)
  python3-numpy python3-matplotlib python3-h5py
  python3-mdanalysis
  # the Python package grangas (docs/python.md): bindings, its readers' targets, its tests
  pybind11-dev python3-pybind11 python3-dev python3-tqdm python3-pandas python3-xarray
  python3-gsd python3-ase python3-pytest python3-nbclient python3-nbformat python3-ipykernel
  python3-h5netcdf  # xarray's default engine for results.h5 (tests/python/test_xarray.py)
  python3-ipywidgets  # the run's progress bar as a widget in Jupyter (tests/python/test_notebook.py)
  chromium  # headless browser of tests/figures/test_report_chromium.py (report.html renders)
  python3-sphinx doxygen  # the API reference, built with warnings as errors (ctest docs.api)
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
