"""grangas.run on a full disk: one RuntimeError naming the file, and the interpreter exits normally.

The disk is tests/util/full_disk_shim.cpp (libgrangas_full_disk.so, preloaded into a child
interpreter; GRANGAS_FULL_DISK_SHIM names it): the files whose path contains the pattern get a
disk with no room, so each writer meets ENOSPC in turn (results.h5, final.h5, trajectory.h5, the
checkpoint). HDF5 cannot close a file whose metadata write failed, and its shutdown at the
interpreter's exit crashed on it (SIGSEGV): the child must exit with its own code. Then
grangas.resume with room finishes the run with the summary of an uninterrupted one.
"""
import json
import os
import subprocess
import sys
import textwrap

import pytest

import grangas
from conftest import TINY, strip_wall_clock

CHILD = textwrap.dedent("""
    import sys, grangas
    cfg = dict(TINY_TABLES)
    cfg["output"] = {"snapshots": True, "checkpoint_seconds": 0.01}
    try:
        grangas.run(cfg, out=sys.argv[1], progress=False)
    except RuntimeError as e:
        print(e)
        sys.exit(7)
    sys.exit(0)
""").replace("TINY_TABLES", repr(TINY))


def summary(path):
    return strip_wall_clock(json.loads((path / "summary.json").read_text()))


# Free bytes: 3000 lets HDF5 start results.h5 and final.h5 (their metadata then meets the full
# disk, the case that crashed); 160000 lets the trajectory's layout and first cuts fit.
@pytest.mark.parametrize("pattern, free, file", [("results.h5", 3000, "results.h5"),
                                                 ("final.h5", 3000, "final.h5"),
                                                 ("trajectory.h5", 0, "trajectory.h5.part"),
                                                 ("trajectory.h5", 160000, "trajectory.h5.part"),
                                                 ("checkpoint", 0, "checkpoint.bin")])
def test_full_disk_is_one_error_and_resumes(tmp_path, pattern, free, file):
    shim = os.environ.get("GRANGAS_FULL_DISK_SHIM")
    assert shim and os.path.exists(shim), "GRANGAS_FULL_DISK_SHIM must name the shim library"
    env = dict(os.environ)
    # After a sanitizer runtime the preload may already name (it must come first).
    env["LD_PRELOAD"] = ":".join(p for p in (env.get("LD_PRELOAD"), shim) if p)
    env["GRANGAS_TEST_FULL_DISK"] = f"{pattern}:{free}"
    out = tmp_path / "run"
    p = subprocess.run([sys.executable, "-c", CHILD, str(out)], env=env, capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 7, (p.returncode, p.stdout, p.stderr)
    assert p.stdout.startswith("no space left on ") and p.stdout.count("\n") == 1, p.stdout
    assert p.stdout.endswith(f" while writing {out / file}\n"), p.stdout
    assert "HDF5-DIAG" not in p.stderr, p.stderr
    assert not (out / "summary.json").exists()

    r = grangas.resume(out, progress=False)
    assert r.exit_code == 0
    cfg = dict(TINY)
    cfg["output"] = {"snapshots": True, "checkpoint_seconds": 0.01}
    ref = grangas.run(cfg, out=tmp_path / "ref", progress=False)
    assert ref.exit_code == 0
    assert summary(out) == summary(tmp_path / "ref")
    for f in ("results.h5", "final.h5", "trajectory.h5"):
        assert (out / f).exists(), f
