"""validation/assemble_full.sh, the exact commands behind the committed full-scale
tables: on a copy of docs/reproduction and validation/ and two tiny runs named like full-scale points, its
`tables` step joins the runs into full_table.csv, regenerates table_full.md, the README's run
table (the verbatim-quote test then passes on the copy), the transient and mode tables and the
figures."""
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import grangas
from grangas_validation import cli as reproduction
from grangas_validation.data import read_table

ROOT = Path(__file__).resolve().parents[2]


def test_tables_step_regenerates_everything_from_the_runs(exe, tmp_path):
    repo = tmp_path / "repo"
    shutil.copytree(ROOT / "docs" / "reproduction", repo / "docs" / "reproduction")
    shutil.copytree(ROOT / "validation", repo / "validation",
                    ignore=shutil.ignore_patterns("__pycache__"))
    cfg = {"system": {"n_particles": 500, "restitution": 0.5, "volume_fraction": 0.2},
           "run": {"data_sets": 8, "equilibration": 5, "data_set_interval": 5, "seed": 4},
           "measure": {"threads": 1, "correlations": True}}
    runs = tmp_path / "runs"
    grangas.run(cfg, out=runs / "e0.5_5nu0", progress=False)
    subprocess.run([exe, "dsmc", runs / "e0.5_5nu0" / "config.toml", "--out",
                    runs / "dsmc_e0.5_5nu0", "-q"], check=True)
    # The script runs from the copy's root: the paths it inherits must not be relative.
    path = os.pathsep.join(os.path.abspath(d) for d in os.environ.get("PYTHONPATH", "").split(
        os.pathsep) if d)
    env = dict(os.environ, PYTHON=sys.executable, PYTHONPATH=path)
    exe = os.path.abspath(exe)
    # The output root of `run`, as `reproduce --full` leaves it: the script finds the runs.
    p = subprocess.run(["bash", str(repo / "validation/assemble_full.sh"), "tables", exe,
                        str(runs)],
                       cwd=repo, env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    here = repo / "docs" / "reproduction"
    rows = {(r.method, r["point"]): r for r in read_table(here / "full_table.csv")}
    mine = json.loads((runs / "e0.5_5nu0" / "summary.json").read_text())
    # The run replaced the committed row of its point; the other points are kept.
    assert float(rows[("md", "e0.5_5nu0")]["sonine.a2.mean"]) == mine["sonine"]["a2"]["mean"]
    assert math.isfinite(rows[("md", "e0.5_5nu0")].num("correlation.alpha_second_half_se"))
    assert len(rows) >= len(read_table(ROOT / "docs/reproduction/full_table.csv"))
    # table_full.md is the statement table of the joined table, as the drift test makes it.
    made = tmp_path / "table_full.md"
    dens = [str(here / "density_scan" / f) for f in ("scan_e0.5.csv", "scan_e0.1.csv", "dsmc.csv")]
    reproduction.main(["table", "--paper-set", str(here / "full_table.csv"), "--density", *dens,
                       "--out", str(made)])
    strip = lambda t: t.split("\n", 2)[2]  # the sources line names the paths
    assert strip(made.read_text()) == strip((here / "table_full.md").read_text())
    # The README quotes the regenerated run table verbatim.
    spec = json.loads((here / "table_sources.json").read_text())["runs"]
    out = tmp_path / "runs.md"
    assert reproduction.main(["runs", str(here / "full_table.csv"), "--old-start",
                              *spec.get("old_start", []), "--out", str(out)]) == 0
    assert out.read_text() in (here / "README.md").read_text()
    assert "| e0.5_5nu0 |" in (here / "transient_5nu0.md").read_text()
    assert "e0.5_5nu0" in (here / "modes_5nu0.md").read_text()
    assert list((here / "full_figures").glob("*.png"))
    # Nothing that is not a run directory: one clear line, exit 2, nothing touched.
    before = (here / "full_table.csv").read_text()
    p = subprocess.run(["bash", str(repo / "validation/assemble_full.sh"), "tables", exe,
                        str(tmp_path / "nothing")], cwd=repo, env=env, capture_output=True,
                       text=True)
    assert p.returncode == 2 and "no run directory" in p.stderr
    assert (here / "full_table.csv").read_text() == before
