#!/usr/bin/env python3
"""grangas beside other event-driven hard-sphere codes, on one workload, in one alternating run.

The other codes are not built here: build them from their own sources following their own
instructions and pass their binaries (docs/performance.md, "Against other event-driven codes",
says why and how):

  --edmd PATH      the `md` binary of Smallenburg's EDMD, Single/ variant (env EDMD_MD)
  --dynamod PATH   DynamO's configuration generator (env DYNAMO_DYNAMOD)
  --dynarun PATH   DynamO's simulator (env DYNAMO_DYNARUN)

A code whose binary is not given is left out. grangas is imported from PYTHONPATH (the build
tree: PYTHONPATH=python:build/python) and runs on one thread, as the others do.

Workload (the same for every code): N = 4 C^3 hard spheres of diameter 1 and mass 1 (an fcc
lattice of C^3 cells, the start every code can make) at volume fraction nu in a periodic cube,
Maxwellian velocities at T = 1, restitution e (1: elastic; EDMD is elastic only), no forcing.
Every code runs from t = 0 to --until; the rate is measured from --warm (the lattice has melted)
to the end: collisions in that interval over the CPU seconds the process spent in it, read from
/proc at the code's own progress lines (grangas: process time around Engine.advance_to). Setup
and file output are not counted. The codes run one after another, in a rotated order, --rounds
times, so a busy spell of the host falls on all of them.

  PYTHONPATH=python:build/python python3 bench/compare/compare_codes.py \\
      --edmd ~/src/EDMD/Single/md --dynamod ~/src/DynamO/build/dynamod \\
      --dynarun ~/src/DynamO/build/dynarun --restitution 1 --rounds 3
"""
import argparse
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

TICK = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    """user + system CPU time of a running process (fields 14 and 15 of /proc/PID/stat)."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK


def box_length(n, nu):
    return (n * math.pi / (6 * nu)) ** (1 / 3)


def watch(cmd, cwd, parse, warm, until, log):
    """Runs cmd, stamping each progress line (parse(line) -> (sim_time, count) or None) with the
    process's CPU time; stops the process once sim_time >= until. Returns the stamps."""
    stamps = []
    with open(log, "w") as out:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, bufsize=1)
        for line in p.stdout:
            out.write(line)
            got = parse(line)
            if got is None:
                continue
            try:
                stamps.append((got[0], got[1], cpu_seconds(p.pid), time.monotonic()))
            except FileNotFoundError:
                break
            if got[0] >= until:
                p.terminate()
                break
        p.wait()
    return [s for s in stamps if s[0] >= warm - 1e-9]


def rate_of(stamps, fraction=1.0):
    """Collisions per CPU second and per wall second between the first and last stamp."""
    if len(stamps) < 2:
        raise RuntimeError("fewer than two progress lines inside the measured interval")
    (t0, c0, cpu0, w0), (t1, c1, cpu1, w1) = stamps[0], stamps[-1]
    coll = (c1 - c0) * fraction
    return {"collisions": coll, "cpu_s": cpu1 - cpu0, "wall_s": w1 - w0,
            "per_cpu_s": coll / max(cpu1 - cpu0, 1e-9), "per_wall_s": coll / max(w1 - w0, 1e-9),
            "sim_time": (t0, t1)}


def run_grangas(a, work):
    import grangas
    import numpy as np
    n = 4 * a.cells ** 3
    L = box_length(n, a.volume_fraction)
    cfg = grangas.Config(system={"n_particles": n, "box_length": L, "restitution": a.restitution},
                         forcing={"kind": "none"}, engine={"threads": 1},
                         run={"seed": a.seed})
    pos, vel = grangas.initial_state(cfg)
    eng = grangas.Engine(np.asarray(pos), np.asarray(vel), config=cfg)
    eng.advance_to(a.warm)
    c0, cpu0, w0 = eng.stats["collisions"], time.process_time(), time.monotonic()
    eng.advance_to(a.until)
    c1, cpu1, w1 = eng.stats["collisions"], time.process_time(), time.monotonic()
    coll = c1 - c0
    return {"collisions": coll, "cpu_s": cpu1 - cpu0, "wall_s": w1 - w0,
            "per_cpu_s": coll / (cpu1 - cpu0), "per_wall_s": coll / (w1 - w0),
            "sim_time": (a.warm, a.until), "T_end": eng.temperature()}


EDMD_LINE = re.compile(r"^Simtime: ([0-9.eE+-]+), Collisions: (\d+)")


def run_edmd(a, work):
    """EDMD reads init.sph (N, box, then 'a x y z radius' per sphere) from its working directory,
    draws Maxwellian velocities at T = 1 and prints a progress line every unit of time."""
    if a.restitution != 1:
        return None  # elastic only
    import grangas
    n = 4 * a.cells ** 3
    L = box_length(n, a.volume_fraction)
    pos = grangas.initial_state(grangas.Config(system={"n_particles": n, "box_length": L}))[0]
    d = os.path.join(work, "edmd")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "init.sph"), "w") as f:
        f.write(f"{n}\n{L:.12f} {L:.12f} {L:.12f}\n")
        for x, y, z in pos:
            f.write(f"a {x:.12f} {y:.12f} {z:.12f} 0.5\n")
    cmd = ["stdbuf", "-oL", os.path.abspath(a.edmd)]

    def parse(line):
        m = EDMD_LINE.match(line)
        return (float(m.group(1)), int(m.group(2))) if m else None
    return rate_of(watch(cmd, d, parse, a.warm, a.until, os.path.join(d, "md.log")))


DYNAMO_LINE = re.compile(r"Events (\d+)k, t ([0-9.eE+-]+)")


def run_dynamo(a, work):
    """dynamod packs N = 4 C^3 spheres on an fcc lattice at n sigma^3 = 6 nu / pi with
    restitution e (mode 0, --f1), T rescaled to 1, zero momentum; dynarun runs to --until and
    prints a line every --print-events events (collisions and cell transitions); the
    collisions' share of the events comes from its output.xml."""
    d = os.path.join(work, "dynamo")
    os.makedirs(d, exist_ok=True)
    density = 6 * a.volume_fraction / math.pi
    subprocess.run([os.path.abspath(a.dynamod), "-m", "0", "-C", str(a.cells), "-d",
                    f"{density:.10f}", "--f1", str(a.restitution), "-r", "1", "-Z", "-s",
                    str(a.seed), "-o", "start.xml"], cwd=d, check=True,
                   stdout=subprocess.DEVNULL)
    cmd = ["stdbuf", "-oL", os.path.abspath(a.dynarun), "start.xml", "-f", str(a.until), "-p",
           str(a.print_events), "-o", "end.xml", "--out-data-file", "output.xml"]

    def parse(line):
        m = DYNAMO_LINE.search(line)
        return (float(m.group(2)), 1000 * int(m.group(1))) if m else None
    stamps = watch(cmd, d, parse, a.warm, float("inf"), os.path.join(d, "dynarun.log"))
    with open(os.path.join(d, "output.xml")) as f:
        xml = f.read()
    m = re.search(r'<Duration[^>]*\bEvents="(\d+)"[^>]*TwoParticleEvents="(\d+)"', xml)
    if not m:
        raise RuntimeError("no <Duration Events TwoParticleEvents> in DynamO's output.xml")
    return rate_of(stamps, int(m.group(2)) / int(m.group(1)))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--edmd", default=os.environ.get("EDMD_MD"))
    p.add_argument("--dynamod", default=os.environ.get("DYNAMO_DYNAMOD"))
    p.add_argument("--dynarun", default=os.environ.get("DYNAMO_DYNARUN"))
    p.add_argument("--cells", type=int, default=49, help="fcc cells per side: N = 4 C^3 "
                   "(49: N = 470,596, the nearest to the paper's 477,500)")
    p.add_argument("--volume-fraction", type=float, default=0.214)
    p.add_argument("--restitution", type=float, default=1.0)
    p.add_argument("--warm", type=float, default=1.0, help="time not measured (melting)")
    p.add_argument("--until", type=float, default=5.0, help="end of the measured interval")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--print-events", type=int, default=200000)
    p.add_argument("--workdir", help="keep the inputs and logs here (default: a temporary dir)")
    a = p.parse_args()

    codes = [("grangas", run_grangas)]
    if a.edmd:
        codes.append(("EDMD", run_edmd))
    if a.dynamod and a.dynarun:
        codes.append(("DynamO", run_dynamo))
    n = 4 * a.cells ** 3
    print(f"workload: N = {n}, nu = {a.volume_fraction}, L = {box_length(n, a.volume_fraction):.4f},"
          f" e = {a.restitution}, T0 = 1, measured from t = {a.warm} to {a.until}; "
          f"{a.rounds} rounds, order rotated; host {os.uname().nodename}, "
          f"{os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}", flush=True)
    work = a.workdir or tempfile.mkdtemp(prefix="grangas_compare_")
    results = {name: [] for name, _ in codes}
    for r in range(a.rounds):
        order = codes[r % len(codes):] + codes[:r % len(codes)]
        for name, fn in order:
            res = fn(a, os.path.join(work, f"round{r}"))
            if res is None:
                print(f"round {r + 1}: {name}: cannot run this workload (elastic only)")
                continue
            results[name].append(res)
            print(f"round {r + 1}: {name:8s} {res['per_cpu_s']:12,.0f} collisions per CPU s "
                  f"{res['per_wall_s']:12,.0f} per wall s  ({res['collisions']:,.0f} collisions, "
                  f"t = {res['sim_time'][0]:g}..{res['sim_time'][1]:g}, {res['cpu_s']:.1f} CPU s; "
                  f"load {os.getloadavg()[0]:.1f})", flush=True)
    print("\n| code | collisions per CPU s (median, min–max) | per wall s (median) | runs |")
    print("|---|---|---|---|")
    for name, rs in results.items():
        if not rs:
            continue
        cpu = [x["per_cpu_s"] for x in rs]
        wall = [x["per_wall_s"] for x in rs]
        print(f"| {name} | {statistics.median(cpu):,.0f} ({min(cpu):,.0f}–{max(cpu):,.0f}) | "
              f"{statistics.median(wall):,.0f} | {len(rs)} |")
    if not a.workdir:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
