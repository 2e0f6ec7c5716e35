"""The reproduction table (validation/grangas_validation, docs/reproduction/README.md):
generated from the small committed fixture tables, its numbers are those the fixture implies
(worked out by hand below), and the committed docs/reproduction/table.md is exactly what the
committed tables give (so it cannot drift from the data)."""
import json
import math
import os
from pathlib import Path

import pytest

from grangas_validation import cli as reproduction
from grangas_validation.data import read_table
from grangas_validation.density import extrapolate, scan

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
PAPER = DATA / "paper_set.csv"
DENSITY = DATA / "density.csv"


def lines_of(tmp_path):
    out = tmp_path / "table.md"
    assert reproduction.main(["table", "--paper-set", str(PAPER), "--density", str(DENSITY),
                              "--figure", str(tmp_path / "scan.png"), "--out", str(out)]) == 0
    text = out.read_text()
    _, lines = reproduction.markdown(read_table(PAPER), read_table(DENSITY), [])
    return text, {ln["statement"].split(" (")[0][:40]: ln for ln in lines}, lines


def test_fixture_numbers(tmp_path):
    text, _, lines = lines_of(tmp_path)
    assert (tmp_path / "scan.png").stat().st_size > 10000
    # a2 = 0.004 at e = 0.7 and -0.0098 at 0.9: zero at 0.7 + 0.2 * 0.004 / 0.0138.
    cross = next(l for l in lines if "changes sign" in l["statement"])
    assert f"{0.7 + 0.2 * 0.004 / 0.0138:.3g}" in cross["grangas"] and cross["verdict"] == "agrees"
    # a4/a2 = 0.036/0.12 = 0.3.
    a4 = next(l for l in lines if "a4^MD is about 30 %" in l["statement"])
    assert "a4/a2 = 0.3 ±" in a4["grangas"] and a4["verdict"] == "agrees"
    # e = 0.9, a2 = -0.0098: 1 + a2 S2(c^2) = 0 at c = 4.1.
    neg = next(l for l in lines if "f^s(c) < 0" in l["statement"])
    assert "c = 4.1" in neg["grangas"] and neg["verdict"] == "agrees"
    # The fixture's boxes are 30 sigma: alpha cannot be compared with the paper's.
    alpha = next(l for l in lines if "0.2 < α < 0.3" in l["statement"])
    assert alpha["verdict"] == "not comparable"
    # Two densities at e = 0.5 in the paper set are too few for a slope: said so.
    assert any(l["verdict"] == "not comparable" and "e = 0.5" in l["statement"] for l in lines)
    assert "| **disagrees** |" in text and text.count("\n| ") == len(lines) + 1


def test_density_extrapolation_is_exact_on_a_quadratic():
    rows = read_table(DENSITY)
    assert all(r.get("status") == "ok" for r in rows)  # the pending point is dropped
    pts = scan(rows, 0.5)
    assert len(pts) == 6
    a0, s0, a1, _, chi, coef = extrapolate(pts)
    # Raw a2 = 0.014 + 0.05 nu + 0.1 nu^2 at N = 2000; the finite-N bias -2/(3N + 2) is removed.
    assert a0 == pytest.approx(0.014 + 2 / 6002, abs=1e-12)
    assert coef[1] == pytest.approx(0.05, abs=1e-9) and chi < 1e-12
    _, lines = reproduction.markdown([], rows, [])
    limit = next(l for l in lines if "ν → 0" in l["statement"])
    assert limit["verdict"] == "agrees"  # the DSMC row, 0.014 raw at N = 2000, is the limit
    few = next(l for l in lines if "few percent" in l["statement"])
    nu0 = 95495 * math.pi / (6.0 * 105.3 ** 3)
    excess = (0.05 * nu0 + 0.1 * nu0 ** 2) / (0.014 + 2 / 6002)
    assert f"{100 * excess:+.3g}" in few["grangas"] and few["verdict"] == "disagrees"


def test_committed_table_is_what_the_committed_tables_give(tmp_path):
    # table.md from the spec's tables, and every further table of its "also" list (the
    # full-scale set's table_full.md) from its own.
    spec_file = ROOT / "docs" / "reproduction" / "table_sources.json"
    if not spec_file.is_file():
        pytest.skip("no committed reproduction table yet")
    spec = json.loads(spec_file.read_text())
    entries = [dict(spec, out="docs/reproduction/table.md"), *spec.get("also", [])]
    cwd = os.getcwd()
    os.chdir(ROOT)  # the table names its sources relative to the repository
    try:
        for k, entry in enumerate(entries):
            out = tmp_path / f"table{k}.md"
            args = ["table", "--paper-set", entry["paper_set"], "--density", *entry["density"],
                    "--out", str(out)]
            if entry.get("figure"):
                args += ["--figure", str(tmp_path / Path(entry["figure"]).name)]
            assert reproduction.main(args) == 0
            committed = (ROOT / entry["out"]).read_text()
            assert out.read_text() == committed, f"{entry['out']} differs from its tables: " \
                "regenerate it with docs/reproduction/README.md's command"
    finally:
        os.chdir(cwd)


def test_run_table_lines_are_the_table_rows(tmp_path):
    # One line per run, sorted by (k nu_0, e); ± is the table's se, or std/sqrt(M) without one.
    out = tmp_path / "runs.md"
    assert reproduction.main(["runs", str(PAPER), "--old-start", "e0.5_5nu0",
                              "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0].endswith("| start |")
    rows = [ln for ln in lines[2:] if ln.startswith("| 0.1 | 5ν₀") or ln.startswith("| 0.5 | 5ν₀")]
    assert rows[0] == ("| 0.1 | 5ν₀ | 8,000 | 0.1200 ± 0.0020 | 0.0360 ± 0.0010 | "
                       "0.900 ± 0.100 | — | 0.150 / 0.330 | new |")
    assert rows[1].startswith("| 0.5 | 5ν₀ | 8,000 | 0.0200 ± 0.0010 |") and rows[1].endswith("| old |")
    ks = [int(ln.split(" | ")[1].removesuffix("ν₀")) for ln in lines[2:] if ln.startswith("| ")]
    assert ks == sorted(ks)
    out2 = tmp_path / "runs2.md"
    reproduction.main(["runs", str(PAPER), "--out", str(out2)])
    assert "start" not in out2.read_text()  # no old-start point, no column


def test_committed_run_table_is_in_the_readme(tmp_path):
    # docs/reproduction/README.md quotes the run table that its committed table gives, verbatim.
    spec = json.loads((ROOT / "docs" / "reproduction" / "table_sources.json").read_text())
    entry = spec["runs"]
    out = tmp_path / "runs.md"
    assert reproduction.main(["runs", str(ROOT / entry["table"]), "--old-start",
                              *entry.get("old_start", []), "--out", str(out)]) == 0
    assert out.read_text() in (ROOT / entry["in"]).read_text(), \
        f"{entry['in']}'s run table differs from {entry['table']}: regenerate it (its README)"


def _fake_run(root, name, a2, e=0.5):
    d = root / name
    d.mkdir(parents=True)
    (d / "summary.json").write_text(json.dumps({
        "status": "ok", "restitution": e, "volume_fraction": 0.2141, "n_particles": 1000,
        "samples": 20, "sonine": {"a2": {"mean": a2, "se": 0.001}}, "ignored": {"x": 1}}))
    return d


def test_collect_joins_run_directories_and_earlier_tables(tmp_path):
    # Runs of two days: the first day's table plus the second day's run directories; a run
    # directory replaces the table's row of the same point, and unkept keys are dropped.
    _fake_run(tmp_path / "day1", "e0.5_1nu0", 0.029)
    _fake_run(tmp_path / "day1", "e0.1_1nu0", 0.069, e=0.1)
    first = tmp_path / "day1.csv"
    assert reproduction.main(["collect", str(tmp_path / "day1"), "--out", str(first)]) == 0
    _fake_run(tmp_path / "day2", "e0.5_5nu0", 0.040)
    _fake_run(tmp_path / "day2", "e0.1_1nu0", 0.070, e=0.1)  # a rerun of a day-1 point
    both = tmp_path / "both.csv"
    assert reproduction.main(["collect", str(first), str(tmp_path / "day2"),
                              "--out", str(both)]) == 0
    rows = {r["point"]: r for r in read_table(both)}
    assert sorted(rows) == ["e0.1_1nu0", "e0.5_1nu0", "e0.5_5nu0"]
    assert rows["e0.5_1nu0"].num("sonine.a2.mean") == 0.029  # kept from the table
    assert rows["e0.1_1nu0"].num("sonine.a2.mean") == 0.070  # replaced by the rerun
    assert rows["e0.5_5nu0"].num("restitution") == 0.5 and "ignored.x" not in rows["e0.5_5nu0"]


def test_density_slope_verdicts():
    # A slope claimed positive: "agrees" above +2 se, "disagrees" below -2 se, and "not
    # resolved" in between (a slope of 1.5 se neither confirms nor contradicts the claim).
    from grangas_validation.claims import density_slopes
    from grangas_validation.data import Row

    def rows(slope):
        return [Row({"method": "md", "restitution": "0.1", "volume_fraction": str(nu),
                     "sonine.a2.mean": str(0.06 + slope * nu), "sonine.a2.se": "0.001",
                     "sonine.a4.mean": "0.01", "sonine.a4.se": "0.001"})
                for nu in (0.05, 0.10, 0.15)]

    # Three equal errors 0.001 at nu = 0.05, 0.10, 0.15: se of the slope = 0.001 / sqrt(0.005).
    se = 0.001 / math.sqrt(0.005)
    for slope, want in ((3 * se, "agrees"), (-3 * se, "disagrees"), (1.5 * se, "not resolved"),
                        (-1.5 * se, "not resolved")):
        a2 = next(l for l in density_slopes(rows(slope)) if "a2^MD" in l["statement"]
                  and "e = 0.1" in l["statement"])
        assert a2["verdict"] == want, (slope / se, a2)


def test_alpha_verdict_weighs_whether_alpha_was_still_drifting():
    from grangas_validation.claims import NU_MAIN, alpha_range
    from grangas_validation.data import Row

    def run(e, first, second, se=0.01):
        return Row({"point": f"e{e}_5nu0", "method": "md", "restitution": str(e),
                    "volume_fraction": str(NU_MAIN), "box_length": "105.3",
                    "correlation.alpha": str((first + second) / 2),
                    "correlation.alpha_err": "0.005", "correlation.alpha_chi2_dof": "1",
                    "correlation.alpha_first_half": str(first),
                    "correlation.alpha_first_half_se": str(se),
                    "correlation.alpha_second_half": str(second),
                    "correlation.alpha_second_half_se": str(se)})
    # Above the band but still falling (0.6 -> 0.4, 14 sigma): the runs cannot tell.
    falling = [run(0.1, 0.6, 0.4), run(0.5, 0.55, 0.38)]
    ln = alpha_range(falling)
    assert ln["verdict"] == "not resolved" and "fell from the first half to the second in 2 of 2" \
        in ln["grangas"]
    # A steady run above the band (0.38 in both halves) contradicts the claim, and is named.
    ln = alpha_range(falling + [run(0.9, 0.38, 0.38)])
    assert ln["verdict"] == "disagrees" and "steady and outside: e = 0.9, 5ν₀" in ln["grangas"]
    # Every run steady and inside 0.2-0.3 (within 2 se): agrees; one still drifting, even into
    # the band, leaves it open; so does a run without per-set data.
    assert alpha_range([run(0.1, 0.26, 0.25), run(0.9, 0.25, 0.25)])["verdict"] == "agrees"
    assert alpha_range([run(0.1, 0.5, 0.31), run(0.9, 0.25, 0.25)])["verdict"] == "not resolved"
    bare = run(0.3, 0.25, 0.25)
    for k in ("correlation.alpha_first_half_se", "correlation.alpha_second_half_se"):
        bare[k] = "nan"
    ln = alpha_range([run(0.9, 0.25, 0.25), bare])
    assert ln["verdict"] == "not resolved" and "steadiness unknown" in ln["grangas"]
    # Halves known to ±0.04 each (0.057 on their difference): no power to call the run steady,
    # so its alpha outside the band does not make the claim "disagree".
    ln = alpha_range([run(0.9, 0.40, 0.40, se=0.04)])
    assert ln["verdict"] == "not resolved" and "steadiness unknown" in ln["grangas"]
    assert alpha_range([run(0.9, 0.40, 0.40, se=0.03)])["verdict"] == "disagrees"
    # Drift within 2 sigma is no drift: 0.40 vs 0.38 with se 0.01 each (1.4 sigma).
    assert alpha_range([run(0.9, 0.40, 0.38)])["verdict"] == "disagrees"


def test_tables_regenerates_the_committed_tables_unchanged(tmp_path):
    # `python3 -m grangas_validation tables`, the one command behind docs/reproduction's
    # statement tables, run on a copy: every file it writes comes out as committed; and it does
    # rewrite them (a stale table.md and run table are replaced).
    import shutil
    repo = tmp_path / "repo"
    shutil.copytree(ROOT / "docs" / "reproduction", repo / "docs" / "reproduction")
    here = repo / "docs" / "reproduction"
    (here / "table.md").write_text("stale\n")
    readme = (here / "README.md").read_text()
    stale = readme.replace("| 0.1 | 1ν₀ | 95,495 |", "| 0.1 | 1ν₀ | 1 |", 1)
    assert stale != readme
    (here / "README.md").write_text(stale)
    cwd = os.getcwd()
    os.chdir(repo)  # the sources are named relative to the repository
    try:
        assert reproduction.main(["tables"]) == 0
    finally:
        os.chdir(cwd)
    for name in ("table.md", "table_full.md", "README.md", "density_scan.png"):
        assert (here / name).read_bytes() == (ROOT / "docs" / "reproduction" / name).read_bytes(), name
