"""`grangas reproduce --sweep S`: the paper's runs are a sweep of listed points (MD and, by the
method axis, DSMC), run by `grangas sweep`'s driver and then drawn: a dry run writes nothing;
the first call runs every point (the DSMC point with the DSMC solver, overlaid on the MD in
Fig. 4) and draws the figures and the report; a second call skips the finished points; a point
left without its summary (interrupted) is continued from its checkpoint to the same numbers;
a directory holding another sweep is refused (exit 2) and not touched."""
import json
import shutil

from figtest import args, check, run


def write_sweep(folder, data_sets=3):
    folder.mkdir(parents=True, exist_ok=True)
    text = (f"[base.system]\nn_particles = 300\nvolume_fraction = 0.2\n"
            f"[base.run]\ndata_sets = {data_sets}\n")
    for i, e in enumerate((0.3, 0.8)):
        text += f'[points."p{i}"]\n"system.restitution" = {e}\n"run.seed" = {i + 1}\n'
    text += '[points."dsmc_p0"]\nmethod = "dsmc"\n"system.restitution" = 0.3\n"run.seed" = 1\n'
    (folder / "tiny.toml").write_text(text)
    return folder / "tiny.toml"


def physics(path):
    s = json.loads(path.read_text())
    for k in ("wall_seconds", "events_per_second", "collisions_per_second"):
        s.get("events", {}).pop(k, None)
    s.pop("provenance", None)
    return s


def main():
    exe, work = args()
    sweep = write_sweep(work / "repro_sweep")
    out = work / "repro"
    shutil.rmtree(out, ignore_errors=True)

    stdout, _ = run([exe, "reproduce", "--sweep", sweep, "--out", out, "--dry-run"])
    check("3 points into" in stdout and "0 done earlier, 3 to run" in stdout, "dry run")
    check("would run dsmc_p0 (dsmc)" in stdout, "dry run does not list the DSMC point")
    check(not out.exists(), "a dry run wrote something")

    stdout, _ = run([exe, "reproduce", "--sweep", sweep, "--out", out, "--jobs", 2])
    check("0 done earlier, 3 to run, 2 at a time" in stdout, "first call did not run every point")
    for name in ("p0", "p1", "dsmc_p0"):
        summary = json.loads((out / name / "summary.json").read_text())
        check(summary["status"] == "ok", f"{name} did not finish")
    check(json.loads((out / "dsmc_p0" / "summary.json").read_text())["method"] == "dsmc",
          "the DSMC point did not run the DSMC solver")
    check((out / "sweep.csv").is_file(), "no sweep table")
    check((out / "figures" / "report.html").is_file(), "no report")
    side = json.loads((out / "figures" / "fig04_a2_vs_e.json").read_text())
    labels = [s["label"] for s in side["series"] if s["kind"] == "data"]
    check(any("DSMC" in l for l in labels) and any("MD" in l for l in labels),
          f"Fig. 4 does not overlay MD and DSMC: {labels}")
    stamp = (out / "p0" / "summary.json").stat().st_mtime_ns

    stdout, _ = run([exe, "reproduce", "--sweep", sweep, "--out", out])
    check("3 done earlier, 0 to run" in stdout, "second call did not resume")
    check((out / "p0" / "summary.json").stat().st_mtime_ns == stamp, "a finished run was redone")

    # A point without its summary (as an interrupted one leaves it: checkpoints only) is
    # continued from its final checkpoint, to the same numbers.
    before = physics(out / "p1" / "summary.json")
    (out / "p1" / "summary.json").unlink()
    stdout, _ = run([exe, "reproduce", "--sweep", sweep, "--out", out, "--no-figures"])
    check("2 done earlier, 1 to run" in stdout, "the unfinished point was not taken up")
    check(physics(out / "p1" / "summary.json") == before, "the continued point differs")

    # Another sweep into the same directory: refused, exit 2, the earlier runs kept.
    other = write_sweep(work / "repro_other", data_sets=4)
    _, stderr = run([exe, "reproduce", "--sweep", other, "--out", out, "--no-figures"], expect=2)
    check("another sweep" in stderr, "a changed sweep was not reported")
    check(json.loads((out / "p1" / "summary.json").read_text())["samples"] == 3,
          "the earlier run was overwritten")
    print("ok")


if __name__ == "__main__":
    main()
