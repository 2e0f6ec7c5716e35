"""`grangas reproduce`: runs the points of a manifest (examples/paper/quick.json or full.json)
into an output directory, at most --jobs at a time, then draws the figures and the report.

Resuming: a point whose directory OUT/<name> holds a summary.json with status "ok" is done and
skipped, provided its config.toml is the one the manifest's configuration resolves to (checked
with `grangas run CONFIG --dry-run`; a different one is reported and not used, never
overwritten). Each run is written into OUT/<name>.partial and renamed to OUT/<name> when it
succeeds, so OUT/<name> only ever holds finished runs; a failed run is kept as OUT/<name>.failed
with its output in OUT/<name>.failed/reproduce.out. An interrupted `run` (Ctrl-C: the runs
checkpoint and exit 130, docs/restart.md) stays in OUT/<name>.partial and the next call
continues it with `grangas run --resume` when its configuration is unchanged. Optional points
whose command the executable lacks (`grangas dsmc` before it exists) are skipped with a note.
With --jobs K > 1 each `run` gets cores / K engine threads (`--threads`), as `grangas sweep -j K`
gives its points, unless its configuration sets engine.threads: K runs of all cores each would
oversubscribe the machine. The results do not depend on it (docs/performance.md).
"""
import functools
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

from grangas_plots.figures import run_figures

EXIT_OK, EXIT_FAILURE, EXIT_INPUT = 0, 1, 2


def _summary_ok(run_dir):
    try:
        return json.loads((run_dir / "summary.json").read_text()).get("status") == "ok"
    except (OSError, ValueError):
        return False


def _has_command(exe, command, cache):
    if command not in cache:
        rc = subprocess.run([exe, command, "--help"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL).returncode
        cache[command] = rc == 0
    return cache[command]


# Exit codes of a run stopped by SIGINT / SIGTERM after writing a checkpoint.
_INTERRUPTED = (130, 143)


def _resolved_config(exe, point):
    """The config.toml that `COMMAND CONFIG` would write (its --dry-run output)."""
    return _dry_run(exe, point["command"], str(point["config_path"]))


@functools.lru_cache(maxsize=None)
def _dry_run(exe, command, config):
    # Once per configuration and call of reproduce: the plan, the resume check and the engine
    # threads each ask, and the files do not change while it runs.
    res = subprocess.run([exe, command, config, "--dry-run"], capture_output=True, text=True)
    if res.returncode != 0:
        raise ValueError(res.stderr.strip() or f"exit code {res.returncode}")
    return res.stdout


def _resumable(exe, point, partial):
    """True if `partial` holds checkpoints of this very configuration (only `run` resumes)."""
    if point["command"] != "run" or not any(partial.glob("**/checkpoint*.bin")):
        return False
    try:
        return (partial / "config.toml").read_text() == _resolved_config(exe, point)
    except (OSError, ValueError):
        return False


def _engine_threads(exe, point, jobs):
    """Engine threads of one `run` among `jobs` at once: cores / jobs, or 0 (the run's own
    choice) for one job at a time, another command, or a configuration that sets them."""
    if jobs <= 1 or point["command"] != "run":
        return 0
    try:
        config = tomllib.loads(_resolved_config(exe, point))
    except (ValueError, tomllib.TOMLDecodeError):
        return 0
    if config.get("engine", {}).get("threads", 0):
        return 0
    return max(1, len(os.sched_getaffinity(0)) // jobs)


class Job:
    """One running point: `exe COMMAND CONFIG --out OUT/<name>.partial --quiet`, with
    `--threads T` when T > 0 (see _engine_threads); the .out log starts with the command."""

    def __init__(self, exe, point, out, threads=0):
        self.point, self.out = point, out
        self.partial = out / f"{point['name']}.partial"
        self.resumed = _resumable(exe, point, self.partial)
        if self.resumed:
            cmd = [exe, "run", "--resume", str(self.partial), "--quiet"]
        else:
            shutil.rmtree(self.partial, ignore_errors=True)
            cmd = [exe, point["command"], str(point["config_path"]), "--out", str(self.partial),
                   "--quiet"]
        self.threads = threads
        if threads:
            cmd += ["--threads", str(threads)]
        self.log_path = out / f"{point['name']}.out"
        self.log = open(self.log_path, "a" if self.resumed else "w")
        self.log.write("$ " + " ".join(map(str, cmd)) + "\n")
        self.log.flush()
        self.start = time.monotonic()
        self.proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL)

    def finish(self):
        """Moves the run into place; returns (ok, message)."""
        self.log.close()
        rc = self.proc.returncode
        final = self.out / self.point["name"]
        seconds = time.monotonic() - self.start
        if rc == 0 and _summary_ok(self.partial):
            self.partial.rename(final)
            self.log_path.unlink(missing_ok=True)
            summary = json.loads((final / "summary.json").read_text())
            a2 = (summary.get("sonine", {}).get("a2") or {}).get("mean")
            extra = f", a2 = {a2:.4f}" if isinstance(a2, float) else ""
            return True, f"done in {seconds:.0f} s{extra}"
        if rc in _INTERRUPTED and self.partial.exists():
            return False, (f"interrupted (exit code {rc}) after {seconds:.0f} s; kept in "
                           f"{self.partial} to resume")
        failed = self.out / f"{self.point['name']}.failed"
        shutil.rmtree(failed, ignore_errors=True)
        if self.partial.exists():
            self.partial.rename(failed)
        else:
            failed.mkdir()
        shutil.move(str(self.log_path), failed / "reproduce.out")
        tail = (failed / "reproduce.out").read_text().strip().splitlines()[-3:]
        return False, (f"FAILED (exit code {rc}) after {seconds:.0f} s; kept in {failed}: " +
                       " | ".join(tail))

    def stop(self):
        """After Ctrl-C: the run got the SIGINT too and checkpoints at its next boundary
        (docs/restart.md); wait for it, and kill it only on a second Ctrl-C."""
        try:
            self.proc.wait()
        except KeyboardInterrupt:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


def _plan(exe, manifest, base, out, log):
    """Splits the manifest into (done, todo, skipped, conflicts)."""
    done, todo, skipped, conflicts = [], [], [], []
    commands = {}
    for point in manifest["runs"]:
        point = dict(point, config_path=(base / point["config"]).resolve())
        name = point["name"]
        if not _has_command(exe, point["command"], commands):
            if point.get("optional"):
                skipped.append(f"{name}: skipped, this grangas has no '{point['command']}' command")
                continue
            conflicts.append(f"{name}: this grangas has no '{point['command']}' command")
            continue
        final = out / name
        if final.exists():
            if not _summary_ok(final):
                conflicts.append(f"{name}: {final} exists but holds no finished run; remove it")
                continue
            try:
                want = _resolved_config(exe, point)
            except ValueError as err:
                conflicts.append(f"{name}: {point['config_path']}: {err}")
                continue
            have = (final / "config.toml").read_text() if (final / "config.toml").exists() else ""
            if want is not None and want != have:
                conflicts.append(f"{name}: {final} was run with another configuration than "
                                 f"{point['config_path']}; remove it or choose another --out")
                continue
            done.append(point)
        else:
            todo.append(point)
    return done, todo, skipped, conflicts


def _run_all(exe, todo, out, jobs, log):
    """Runs the points, at most `jobs` at a time; returns (finished points, failure lines)."""
    pending, running, finished, failures = list(todo), [], [], []
    total, started = len(todo), 0
    try:
        while pending or running:
            while pending and len(running) < jobs:
                point = pending.pop(0)
                started += 1
                job = Job(exe, point, out, _engine_threads(exe, point, jobs))
                how = "resuming from its checkpoint" if job.resumed else \
                    f"{point['command']} {point['config_path'].name}"
                if job.threads:
                    how += f", {job.threads} engine thread{'s' if job.threads > 1 else ''}"
                log(f"[{started}/{total}] {point['name']}: {how}")
                running.append(job)
            time.sleep(0.2)
            for job in [j for j in running if j.proc.poll() is not None]:
                running.remove(job)
                ok, message = job.finish()
                log(f"      {job.point['name']}: {message}")
                if ok:
                    finished.append(job.point)
                elif job.point.get("optional"):
                    log(f"      ({job.point['name']} is optional: the figures go on without it)")
                else:
                    failures.append(f"{job.point['name']}: {message}")
    except KeyboardInterrupt:
        if running:
            print("grangas reproduce: interrupted; waiting for the running points to write a "
                  "checkpoint (Ctrl-C again to kill them)", file=sys.stderr)
        for job in running:
            job.stop()
        raise
    return finished, failures


def run_reproduce(args):
    log = print
    exe = args.exe
    manifest_path = Path(args.manifest)
    try:
        manifest = json.loads(manifest_path.read_text())
    except (OSError, ValueError) as err:
        print(f"grangas reproduce: error: {manifest_path}: {err}", file=sys.stderr)
        return EXIT_INPUT
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = max(1, args.jobs)
    done, todo, skipped, conflicts = _plan(exe, manifest, manifest_path.parent, out, log)
    log(f"grangas reproduce ({manifest.get('set', manifest_path.stem)}): "
        f"{len(done) + len(todo)} runs into {out}: {len(done)} done earlier, {len(todo)} to run, "
        f"{jobs} at a time")
    for line in skipped:
        log(f"  {line}")
    for line in conflicts:
        print(f"grangas reproduce: {line}", file=sys.stderr)
    if args.dry_run:
        for point in todo:
            log(f"  would run {point['name']}: {exe} {point['command']} {point['config_path']} "
                f"--out {out / point['name']}")
        return EXIT_OK
    t0 = time.monotonic()
    try:
        finished, failures = _run_all(exe, todo, out, jobs, log)
    except KeyboardInterrupt:
        print("grangas reproduce: interrupted; finished runs are kept, rerun to resume",
              file=sys.stderr)
        return 130
    log(f"runs finished in {time.monotonic() - t0:.0f} s")
    status = EXIT_FAILURE if failures or conflicts else EXIT_OK
    for line in failures:
        print(f"grangas reproduce: {line}", file=sys.stderr)
    ready = [out / p["name"] for p in done + finished]
    if args.no_figures:
        return status
    if not ready:
        print("grangas reproduce: error: no finished run to draw", file=sys.stderr)
        return EXIT_FAILURE
    title = f"grangas reproduce ({manifest.get('set', manifest_path.stem)})"
    fig_status = run_figures(ready, out / "figures", title=title)
    if fig_status == EXIT_OK:
        log(f"report: {out / 'figures' / 'report.html'}")
    return status if fig_status == EXIT_OK else fig_status
