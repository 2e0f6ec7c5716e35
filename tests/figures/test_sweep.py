"""`grangas figures SWEEP`: three MD runs (two e at one density, two densities at one e) and a
DSMC run feed all fifteen figures and Fig. 110 (approach speeds); Figs. 4-5 overlay MD and DSMC (the run's kind is summary.json's
"method"); every plotted number is the one in the run directories. report.html prints the
standard error beside the means and every warning of the runs' summaries."""
import html as html_lib
import json
import shutil

from figtest import ALL_FIGURES, args, check, check_figures, run, sweep_dir


def main():
    exe, work = args()
    out = work / "fig_sweep"
    shutil.rmtree(out, ignore_errors=True)
    stdout, _ = run([exe, "figures", sweep_dir(work), "--out", out])
    check_figures(out, ALL_FIGURES, stdout)
    for number, stem in ((4, "fig04_a2_vs_e"), (5, "fig05_sonine_vs_e")):
        side = json.loads((out / f"{stem}.json").read_text())
        labels = [s["label"] for s in side["series"] if s["kind"] == "data"]
        check(any("DSMC" in l for l in labels) and any("MD" in l for l in labels),
              f"Fig. {number} does not overlay MD and DSMC: {labels}")
        runs = {r["run"] for s in side["series"] if s["kind"] == "data" for r in s["y_from"]}
        check(any("dsmc" in r for r in runs), f"Fig. {number}: no DSMC source")
    # Figures other than 4-5 use the MD runs only.
    side = json.loads((out / "fig02_distribution.json").read_text())
    check(all("dsmc" not in r["run"] for s in side["series"] if s["kind"] == "data"
              for r in s["y_from"]), "Fig. 2 uses a DSMC run")
    html = (out / "report.html").read_text()
    check(html.count("data:image/png;base64,") == len(ALL_FIGURES), "report lacks figures")
    for text in ("a<sub>2</sub><sup>HS</sup>", "Enskog", "tail &beta;", "DSMC", "<h2>Warnings</h2>",
                 "guarded"):
        check(text in html, f"report lacks '{text}'")
    # Standard errors (blocking) and warnings, MD and DSMC alike, as summary.json has them.
    warned = 0
    for d in sorted(p for p in sweep_dir(work).iterdir() if (p / "summary.json").is_file()):
        s = json.loads((d / "summary.json").read_text())
        for key in ("temperature", "collision_frequency"):
            se, std = s[key]["se"], s[key]["std"]
            check(f"&plusmn; {se:.2g}" in html or f"</span>{se:.2g}" in html,
                  f"report lacks the standard error {se:.2g} of {d.name} {key}")
            check(f"std {std:.2g}" in html, f"report lacks the std {std:.2g} of {d.name} {key}")
        for w in s["warnings"]:
            check(html_lib.escape(w) in html, f"report lacks the warning '{w}' of {d.name}")
            warned += 1
    # 4 data sets are too few for a blocking plateau: every run has warnings.
    check(warned > 0, "no warning in the runs of 4 data sets")
    print("ok")


if __name__ == "__main__":
    main()
