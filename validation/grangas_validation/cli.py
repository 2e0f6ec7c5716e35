"""Command line of the reproduction of the paper (docs/reproduction/README.md):

    python3 -m grangas_validation collect RUN_DIRS_OR_TABLES... --out TABLE.csv
    python3 -m grangas_validation table --paper-set TABLE.csv [--density CSV ...]
            [--figure density_scan.png] --out table.md
    python3 -m grangas_validation transient RUN_DIRS... [--blocks 5] [--skip K] --out F.md
    python3 -m grangas_validation modes RUN_DIRS... --out F.md
    python3 -m grangas_validation runs TABLE.csv [--old-start POINT...] --out F.md
    python3 -m grangas_validation tables [--sources docs/reproduction/table_sources.json]

``collect`` flattens run directories (a ``grangas reproduce`` output such as the quick set or
the full set, a sweep) into a table, joined with the rows of any tables named among them; a
``grangas sweep`` sweep.csv is such a table already.
``table`` reads the paper-set table (the e sweep at 5 nu_0 and the density sweeps at e = 0.1
and 0.5) and the density-scan tables (MD at many nu, and DSMC rows), and writes the Markdown
(table.py).
``transient`` tells whether runs were steady over their data sets (transient.py).
``modes`` gives the energy of the box's longest waves in each run's final state (modes.py).
``runs`` writes a table's runs one per line (runs.py).
``tables`` regenerates every committed table that table_sources.json names from its sources
(table.md with the density-scan figure, table_full.md, the run table quoted in the README): the
one command behind docs/reproduction's statement tables, run from the repository root.
"""
import argparse
import json
import sys
from pathlib import Path

from grangas._core import core  # the exit codes of core/exit_codes.hpp

from grangas_validation.data import collect, read_table, write_table
from grangas_validation.density import density_figure
from grangas_validation.table import markdown

# Where the README's run table starts and ends (its header, and the blank line after the DSMC
# rows that follow it).
RUN_TABLE_HEAD, RUN_TABLE_DSMC = "| e | ν | N | a2 | a4 |", "| DSMC: e"


def statement_table(paper_set, density, out, figure=None):
    """Writes the statement table of the tables `paper_set` and `density` into `out` (and the
    density-scan figure into `figure`); returns the number of statements."""
    paper = read_table(paper_set)
    dens = [r for f in density for r in read_table(f)]
    text, lines = markdown(paper, dens, [paper_set, *density])
    if figure and density_figure(dens, paper, figure):
        text += f"\nDensity scan: ![a2 against density]({Path(figure).name})\n"
    Path(out).write_text(text)
    return len(lines)


def regenerate(sources):
    """Every table that `sources` (table_sources.json) names, from its tables."""
    from grangas_validation.runs import table as runs_table
    spec = json.loads(Path(sources).read_text())
    for entry in [dict(spec, out=spec.get("out", "docs/reproduction/table.md")),
                  *spec.get("also", [])]:
        n = statement_table(entry["paper_set"], entry["density"], entry["out"],
                            entry.get("figure"))
        print(f"{n} statements -> {entry['out']}")
    if "runs" in spec:
        r = spec["runs"]
        text = Path(r["in"]).read_text()
        a = text.index(RUN_TABLE_HEAD)
        b = text.index("\n\n", text.index(RUN_TABLE_DSMC, a)) + 1
        table = runs_table(read_table(r["table"]), r.get("old_start", []))
        Path(r["in"]).write_text(text[:a] + table + text[b:])
        print(f"run table of {r['table']} -> {r['in']}")


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m grangas_validation")
    sub = p.add_subparsers(dest="what", required=True)
    c = sub.add_parser("collect", help="run directories (and tables) -> table (CSV)")
    c.add_argument("dirs", nargs="+")
    c.add_argument("--out", required=True)
    t = sub.add_parser("table", help="tables -> the reproduction table (Markdown)")
    t.add_argument("--paper-set", required=True, help="table of the paper's state points")
    t.add_argument("--density", nargs="*", default=[], help="density-scan tables (MD, DSMC)")
    t.add_argument("--figure", help="also draw the density scan into this PNG")
    t.add_argument("--out", required=True)
    d = sub.add_parser("transient", help="run directories -> block means of T, a2, alpha")
    d.add_argument("dirs", nargs="+")
    d.add_argument("--blocks", type=int, default=5, help="blocks of data sets (default 5)")
    d.add_argument("--skip", type=int, help="also the numbers without the first SKIP data sets")
    d.add_argument("--out", required=True)
    o = sub.add_parser("modes", help="run directories -> energy of the longest waves (final state)")
    o.add_argument("dirs", nargs="+")
    o.add_argument("--out", required=True)
    r = sub.add_parser("runs", help="table -> one line per run (Markdown)")
    r.add_argument("table")
    r.add_argument("--old-start", nargs="*", default=[], help="points run from the old start")
    r.add_argument("--out", required=True)
    g = sub.add_parser("tables", help="regenerate every table table_sources.json names")
    g.add_argument("--sources", default="docs/reproduction/table_sources.json")
    a = p.parse_args(argv)
    if a.what == "tables":
        regenerate(a.sources)
        return core.EXIT_OK
    if a.what == "runs":
        from grangas_validation.runs import table as runs_table
        rows = read_table(a.table)
        Path(a.out).write_text(runs_table(rows, a.old_start))
        print(f"{len(rows)} runs -> {a.out}")
        return core.EXIT_OK
    if a.what == "modes":
        from grangas_validation.modes import table as modes_table
        Path(a.out).write_text(modes_table(a.dirs))
        print(f"{len(a.dirs)} runs -> {a.out}")
        return core.EXIT_OK
    if a.what == "transient":
        from grangas_validation.transient import table as transient_table
        Path(a.out).write_text(transient_table(a.dirs, a.blocks, a.skip))
        print(f"{len(a.dirs)} runs -> {a.out}")
        return core.EXIT_OK
    if a.what == "collect":
        rows = collect(a.dirs)
        if not rows:
            print(f"reproduction: no finished run in {', '.join(a.dirs)}", file=sys.stderr)
            return core.EXIT_INPUT_ERROR
        write_table(rows, a.out)
        print(f"{len(rows)} runs -> {a.out}")
        return core.EXIT_OK
    n = statement_table(a.paper_set, a.density, a.out, a.figure)
    print(f"{n} statements -> {a.out}")
    return core.EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
