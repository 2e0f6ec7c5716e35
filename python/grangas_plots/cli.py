"""Command line of ``python3 -m grangas_plots figures`` (called by ``grangas figures`` and, after
its sweep, ``grangas reproduce``, which pass their own arguments through)."""
import argparse
import sys
from pathlib import Path


def _figures_parser(sub):
    p = sub.add_parser("figures", help="draw the paper's figures from run directories")
    p.add_argument("dirs", nargs="+", help="run directories, or directories containing them")
    p.add_argument("--out", "-o", help="figure directory (default: DIR/figures for one DIR)")
    p.add_argument("--format", default="png,pdf", help="comma-separated formats (png,pdf)")
    p.add_argument("--only", default="", help="comma-separated figure numbers to draw")
    p.add_argument("--no-report", action="store_true", help="do not write report.html")
    p.add_argument("--title", help="title of the report")
    p.add_argument("--quiet", "-q", action="store_true")
    return p


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(prog="grangas_plots")
    sub = parser.add_subparsers(dest="command", required=True)
    _figures_parser(sub)
    args = parser.parse_args(argv)
    from grangas_plots.figures import run_figures
    if args.out is None and len(args.dirs) != 1:
        parser.error("--out is required with more than one directory")
    out = Path(args.out) if args.out else Path(args.dirs[0]) / "figures"
    only = {int(x) for x in args.only.split(",") if x.strip()}
    formats = tuple(f.strip().lower() for f in args.format.split(",") if f.strip())
    if "png" not in formats:
        formats = ("png",) + formats  # the report embeds the PNGs
    return run_figures(args.dirs, out, formats, only, not args.no_report, args.title,
                       args.quiet)


if __name__ == "__main__":
    sys.exit(main())
