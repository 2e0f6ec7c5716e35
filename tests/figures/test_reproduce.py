"""`grangas reproduce --manifest M`: runs the points of a (tiny) manifest, draws the figures and
the report, and on a second call skips the finished points (resume); a point left in
<name>.partial with checkpoints is continued with `grangas run --resume`; a point whose directory
holds a run of another configuration is reported and not overwritten; an optional point whose
command the executable lacks is skipped."""
import json
import os
import shutil

from figtest import args, check, run


def write_manifest(folder):
    folder.mkdir(parents=True, exist_ok=True)
    runs = []
    for i, e in enumerate((0.3, 0.8)):
        (folder / f"p{i}.toml").write_text(
            f"[system]\nn_particles = 300\nvolume_fraction = 0.2\nrestitution = {e}\n"
            f"[run]\nseed = {i + 1}\ndata_sets = 3\n")
        runs.append({"name": f"p{i}", "command": "run", "config": f"p{i}.toml"})
    runs.append({"name": "other", "command": "no-such-command", "config": "p0.toml",
                 "optional": True})
    (folder / "tiny.json").write_text(json.dumps({"set": "tiny", "runs": runs}))
    return folder / "tiny.json"


def main():
    exe, work = args()
    manifest = write_manifest(work / "repro_manifest")
    out = work / "repro"
    shutil.rmtree(out, ignore_errors=True)

    stdout, _ = run([exe, "reproduce", "--manifest", manifest, "--out", out, "--dry-run"])
    check("0 done earlier, 2 to run" in stdout and not (out / "p0").exists(), "dry run")

    stdout, _ = run([exe, "reproduce", "--manifest", manifest, "--out", out, "--jobs", 2])
    check("0 done earlier, 2 to run" in stdout, "first call did not run both points")
    # Two runs at once share the cores: each gets cores / 2 engine threads, not all of them.
    per_run = max(1, len(os.sched_getaffinity(0)) // 2)
    check(f"p0: run p0.toml, {per_run} engine thread" in stdout,
          "with --jobs 2 a run was not given cores / 2 engine threads")
    check("other: skipped" in stdout, "optional point with an unknown command not skipped")
    for name in ("p0", "p1"):
        summary = json.loads((out / name / "summary.json").read_text())
        check(summary["status"] == "ok", f"{name} did not finish")
        check(not (out / f"{name}.partial").exists(), f"{name}.partial left behind")
    check((out / "figures" / "report.html").is_file(), "no report")
    check((out / "figures" / "fig04_a2_vs_e.png").is_file(), "no Fig. 4")
    stamp = (out / "p0" / "summary.json").stat().st_mtime_ns

    stdout, _ = run([exe, "reproduce", "--manifest", manifest, "--out", out])
    check("2 done earlier, 0 to run" in stdout, "second call did not resume")
    check((out / "p0" / "summary.json").stat().st_mtime_ns == stamp, "a finished run was redone")

    # A point whose run was left in <name>.partial (here: run there by hand, so it holds its
    # final checkpoint) is resumed, not started again.
    (manifest.parent / "p2.toml").write_text((manifest.parent / "p0.toml").read_text()
                                            .replace("seed = 1", "seed = 9"))
    spec = json.loads(manifest.read_text())
    spec["runs"].append({"name": "p2", "command": "run", "config": "p2.toml"})
    manifest.write_text(json.dumps(spec))
    run([exe, "run", manifest.parent / "p2.toml", "--out", out / "p2.partial", "--quiet"])
    stdout, _ = run([exe, "reproduce", "--manifest", manifest, "--out", out, "--no-figures"])
    check("p2: resuming from its checkpoint" in stdout, "the .partial run was not resumed")
    check(json.loads((out / "p2" / "summary.json").read_text())["status"] == "ok", "p2 not done")

    # Another configuration under the same name: reported, not overwritten, exit code 1.
    cfg = manifest.parent / "p1.toml"
    cfg.write_text(cfg.read_text().replace("data_sets = 3", "data_sets = 4"))
    _, stderr = run([exe, "reproduce", "--manifest", manifest, "--out", out, "--no-figures"],
                    expect=1)
    check("another configuration" in stderr, "changed configuration not reported")
    check(json.loads((out / "p1" / "summary.json").read_text())["samples"] == 3,
          "the earlier run was overwritten")
    print("ok")


if __name__ == "__main__":
    main()
