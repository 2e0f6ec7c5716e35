"""Ctrl-C inside a long Engine.advance_to and Simulation.run: KeyboardInterrupt within 0.2 s of
the signal, with a state that continues bit for bit.

The latency is measured in the child's own clock from the signal's arrival: Python's C-level
handler writes to the wakeup fd at once, a watcher thread (free to run: the engine releases the
GIL) stamps it, and the main thread stamps the KeyboardInterrupt. The engine asks for signals
every 2^14 events and at most every 10 ms (src/python/interrupt.hpp); at the child's measured
event rate R (printed; ~1e6 to 1e7 events/s here, less under ASan and load) that is
2^14 / R + 10 ms, a few tens of ms even at 1e6 events/s: 0.2 s leaves a margin of several
times. Without the checks the call runs its full 1e5 tau (minutes) and the parent's 60 s wait
fails the test.
"""
import json
import os
import select
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import grangas
from conftest import TINY

CHILD = r"""
import json, os, signal, sys, threading, time
import grangas
arrived = []
r, w = os.pipe()
os.set_blocking(w, False)
signal.set_wakeup_fd(w)

def watch():
    while True:
        os.read(r, 1)
        arrived.append(time.monotonic())

threading.Thread(target=watch, daemon=True).start()
cfg = {"system": {"n_particles": 2000, "restitution": 0.8}, "engine": {"threads": 1}}
for kind in ("engine", "simulation"):
    if kind == "engine":
        obj = grangas.Engine.from_config(cfg)
        go = lambda: obj.advance_to(1e5 * obj.plan["collision_time"])
        stats = lambda: obj.stats
    else:
        obj = grangas.Simulation(cfg)
        obj.operations.append(grangas.Logger(1.0))
        go = lambda: obj.run(time=1e5)
        stats = lambda: obj.state.stats
    n0 = len(arrived)
    t0 = time.monotonic()
    print("ready", flush=True)
    try:
        go()
        out = {"kind": kind, "error": "not interrupted"}
    except KeyboardInterrupt:
        t1 = time.monotonic()
        while len(arrived) == n0 and time.monotonic() < t1 + 5:
            time.sleep(0.001)  # the watcher may not have run yet (it stamps later: conservative)
        s = stats()
        events = s["collisions"] + s["cell_crossings"] + s["stale_events"] + s["kick_events"]
        out = {"kind": kind, "latency": t1 - arrived[n0], "events_per_second": events / (t1 - t0)}
    print(json.dumps(out), flush=True)
"""


def test_ctrl_c_stops_advance_to_and_run_within_0_2_s():
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD], stdin=subprocess.DEVNULL,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        results = []
        for _ in range(2):
            assert p.stdout.readline().strip() == "ready", p.stderr.read()
            time.sleep(0.5)  # deep inside the event loop by now
            p.send_signal(signal.SIGINT)
            ready, _, _ = select.select([p.stdout], [], [], 60.0)  # readline alone would block
            assert ready, "no KeyboardInterrupt within 60 s"
            line = p.stdout.readline()
            results.append(json.loads(line))
        for r in results:
            assert "error" not in r, r
            assert r["latency"] < 0.2, r
            assert r["events_per_second"] > 0, r
    finally:
        p.kill()
        p.wait()


def test_an_interrupted_advance_continues_bit_for_bit():
    # An interrupt between events leaves the state as the event loop had it; the next call
    # completes the same target. The interrupt is a KeyboardInterrupt raised by a SIGALRM
    # handler at the first alarm, 10 ms in: the ~1e5 collisions and 1e3 global kicks of 100 tau
    # at N = 1000 take ~0.5 s here, so even a machine 20 times faster is still inside them.
    cfg = grangas.Config(TINY, system={"n_particles": 1000}, engine={"threads": 1})
    a = grangas.Engine.from_config(cfg)
    b = grangas.Engine.from_config(cfg)
    t_end = 100 * a.plan["collision_time"]
    calls = []

    def handler(signum, frame):
        calls.append(1)
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, 0.01, 0.01)
    try:
        a.advance_to(t_end)
        interrupted = False
    except KeyboardInterrupt:
        interrupted = True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert interrupted and calls, "100 tau at N = 1000 take longer than 10 ms"
    assert a.time < t_end
    mid = a.snapshot()
    assert np.all(np.isfinite(mid.positions)) and a.min_pair_distance() > 1 - 1e-9
    state = a.save_state()  # the interrupted state saves and continues too
    c = grangas.Engine.from_state(a.config, state, pending=t_end)
    with pytest.raises(grangas.InputError, match="interrupted"):
        a.advance_to(a.time)  # before the interrupted target
    a.advance_to(t_end)
    b.advance_to(t_end)
    c.advance_to(t_end)
    for x in (a, c):
        assert np.array_equal(x.snapshot().positions, b.snapshot().positions)
        assert x.stats == b.stats
