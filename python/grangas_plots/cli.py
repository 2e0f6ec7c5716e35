"""Command line of ``python3 -m grangas_plots`` (called by ``grangas figures`` and
``grangas reproduce``, which pass their own arguments through)."""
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


def _reproduce_parser(sub):
    p = sub.add_parser("reproduce", help="run the paper's example configurations, then draw")
    p.add_argument("--exe", required=True, help="the grangas executable to launch runs with")
    p.add_argument("--manifest", required=True, help="examples/paper/<set>.json")
    p.add_argument("--out", "-o", required=True, help="output directory")
    p.add_argument("--jobs", "-j", type=int, default=2, help="runs at a time (default 2)")
    p.add_argument("--dry-run", action="store_true", help="list what would run, run nothing")
    p.add_argument("--no-figures", action="store_true", help="only run, do not draw")
    return p


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(prog="grangas_plots")
    sub = parser.add_subparsers(dest="command", required=True)
    _figures_parser(sub)
    _reproduce_parser(sub)
    args = parser.parse_args(argv)
    if args.command == "figures":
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
    from grangas_plots.reproduce import run_reproduce
    return run_reproduce(args)


if __name__ == "__main__":
    sys.exit(main())
