#!/bin/bash
# The full-scale set (docs/reproduction/README.md): its runs, then everything committed from them.
#   bash validation/assemble_full.sh run GRANGAS_EXE OUT [-j K]   # runs, resuming (hours)
#   bash validation/assemble_full.sh tables GRANGAS_EXE RUN_DIR...  # tables and figures
# `run` is `grangas reproduce --full` without figures. `tables` joins the committed
# full_table.csv with the run directories given (a newer run directory replaces its point's
# row: the set was run on different days and machines),
# then regenerates table_full.md, the README's run table, transient_5nu0.md, modes_5nu0.md and
# full_figures/. Run from the repository root; PYTHON (default /usr/bin/python3) needs numpy,
# h5py and matplotlib, and PYTHONPATH must reach python/ and the built grangas module (the
# package grangas_validation beside this script is added to it).
set -eu
export PYTHONPATH="$(cd "$(dirname "$0")" && pwd)${PYTHONPATH:+:$PYTHONPATH}"
what=$1 exe=$2
shift 2
py=${PYTHON:-/usr/bin/python3}
here=docs/reproduction
case $what in
  run)
    out=$1
    shift
    nice -n 19 "$exe" reproduce --full --no-figures -o "$out" "$@"
    ;;
  tables)
    # Run directories: each argument that holds a summary.json, or the ones just below it
    # (the output root of `run`).
    dirs=()
    for d in "$@"; do
      if [ -f "$d/summary.json" ]; then dirs+=("$d"); continue; fi
      found=0
      for s in "$d"/*/summary.json; do [ -f "$s" ] && dirs+=("$(dirname "$s")") && found=1; done
      [ $found = 1 ] || { echo "$0: no run directory in $d" >&2; exit 2; }
    done
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    p="$py -m grangas_validation"
    $p collect $here/full_table.csv "${dirs[@]}" --out $here/full_table.csv
    # table_full.md, and the run table quoted in README.md (both checked verbatim by
    # validation.test_table), from the tables table_sources.json names.
    $p tables --sources $here/table_sources.json
    at5=()
    for d in "${dirs[@]}"; do case $(basename "$d") in e*_5nu0) at5+=("$d") ;; esac; done
    if [ ${#at5[@]} -gt 0 ]; then
      $p transient "${at5[@]}" --skip 25 --out $here/transient_5nu0.md
      $p modes "${at5[@]}" --out $here/modes_5nu0.md
    fi
    # The figures from links to every run directory, drawn aside and then put in place, so
    # that a failure leaves the committed ones alone.
    mkdir "$tmp/runs"
    for d in "${dirs[@]}"; do ln -s "$(cd "$d" && pwd)" "$tmp/runs/$(basename "$d")"; done
    "$exe" figures "$tmp/runs" --out "$tmp/figures" --format png --no-report
    rm -rf $here/full_figures
    mv "$tmp/figures" $here/full_figures
    ;;
  *)
    echo "usage: $0 run GRANGAS_EXE OUT [-j K] | tables GRANGAS_EXE RUN_DIR..." >&2
    exit 2
    ;;
esac
