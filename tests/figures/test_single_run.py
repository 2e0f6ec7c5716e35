"""`grangas figures RUN`: one run feeds Figs. 1-4, 6, 9, 10, 12, 13 and 110 (approach speeds); the sweeps (5, 7, 8, 11,
14, 15) are reported by name with the reason and the command still succeeds; the plotted numbers
are those of results.h5 / summary.json. Also: a directory without runs is an input error."""
import shutil

from figtest import args, check, check_figures, run, sweep_dir

DRAWN = {1, 2, 3, 4, 6, 9, 10, 12, 13, 110}


def main():
    exe, work = args()
    out = work / "fig_single"
    shutil.rmtree(out, ignore_errors=True)
    stdout, _ = run([exe, "figures", sweep_dir(work) / "md_e0.5_nu0.214", "--out", out])
    index = check_figures(out, DRAWN, stdout)
    reasons = {e["number"]: e["reason"] for e in index["skipped"]}
    check("volume fraction" in reasons[7], f"Fig. 7 reason: {reasons[7]}")
    check((out / "report.html").is_file(), "no report.html")

    # Default --out is DIR/figures for one DIR; --only draws a subset.
    single = work / "single_copy"
    shutil.rmtree(single, ignore_errors=True)
    shutil.copytree(sweep_dir(work) / "md_e0.5_nu0.214", single)
    stdout, _ = run([exe, "figures", single, "--only", "1,2", "--no-report"])
    check((single / "figures" / "fig02_distribution.png").is_file(), "default --out not used")
    check(not (single / "figures" / "report.html").exists(), "--no-report ignored")

    empty = work / "empty_dir"
    empty.mkdir(exist_ok=True)
    _, stderr = run([exe, "figures", empty, "--out", work / "fig_empty"], expect=2)
    check("no finished run" in stderr, "no message for a directory without runs")
    print("ok")


if __name__ == "__main__":
    main()
