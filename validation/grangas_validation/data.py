"""Tables of runs for the reproduction table (docs/reproduction/README.md).

A *table* is a CSV with one row per run and the numbers of its summary.json flattened to dotted
names (``sonine.a2.mean``, ``tail.beta``, ...), as ``grangas sweep`` writes sweep.csv
(docs/sweep.md). ``collect(dirs)`` makes one from run directories (a ``grangas reproduce``
output, a sweep), so that a committed table, not the run directories, is what the reproduction
table is generated from. Rows of any such CSV are read back by ``read_table``.
"""
import csv
import json
import math
from pathlib import Path

import numpy as np

# Columns kept by collect (the reproduction table needs no others); a prefix keeps a subtree.
KEEP = ("point", "method", "status", "restitution", "volume_fraction", "n_particles",
        "samples", "data_sets", "box_length", "temperature.", "collision_frequency.",
        "sonine.", "tail.", "correlation.", "theory.a2_", "theory.a3_", "collapse.guarded",
        "collapse.tc_fraction", "provenance.")


def _flatten(summary):
    """The summary's numbers flattened as sweep.csv has them (grangas.sweep.summary_numbers,
    the C++ of the sweep table), integers written as integers, and its text fields."""
    from grangas.sweep import summary_numbers

    out = {k: int(v) if v.is_integer() and abs(v) < 2 ** 53 else v
           for k, v in summary_numbers(summary).items()}
    out.update({k: summary[k] for k in ("method", "status") if isinstance(summary.get(k), str)})
    for k, v in (summary.get("provenance") or {}).items():
        if isinstance(v, str):
            out[f"provenance.{k}"] = v
    return out


def _kept(name):
    return any(name == k or (k.endswith(".") and name.startswith(k)) or
               (k.endswith("_") and name.startswith(k)) for k in KEEP)


def _run_dirs(root, depth=3):
    root = Path(root)
    if (root / "summary.json").is_file():
        yield root
    elif depth > 0 and root.is_dir():
        for sub in sorted(p for p in root.iterdir() if p.is_dir()):
            yield from _run_dirs(sub, depth - 1)


def alpha_jackknife(r, sets, window):
    """(alpha, its standard error) of the mean over data sets of the curves `sets`
    (M x shells), fitted as the summary is (transient.alpha_of_sets). The fit's
    own error assumes independent shells and data sets; the delete-one jackknife over data sets
    does not assume independent shells. Data sets are correlated through the slow shear modes,
    so the jackknife error is multiplied by sqrt(2 tau_int), tau_int from the blocking analysis
    of alpha fitted to each set alone, detrended (4-8 sets in the full-scale runs). chi2/dof is
    10-100 there: the curve is not a pure power law over the window, a systematic that neither
    error contains."""
    from grangas import measure
    from grangas_validation.transient import alpha_of_sets, power_law

    def alpha(c):
        return alpha_of_sets(r, c, window)[0]
    sets, r = np.asarray(sets, float), np.asarray(r, float)
    n = len(sets)
    jack = np.array([alpha(np.delete(sets, i, axis=0)) for i in range(n)])
    # tau_int of alpha fitted to each data set alone (weights: the spread of each shell over
    # the sets), with its linear trend removed: a drift (what the halves are compared for)
    # would otherwise pass for correlation and hide itself in the error.
    spread = np.std(sets, axis=0, ddof=1)
    y = np.array([power_law(r, c, spread, *window)[0] for c in sets])
    k = np.arange(n, dtype=float)
    ok = np.isfinite(y)
    tau = 0.5
    if ok.sum() >= 8:
        y = y[ok] - np.polyval(np.polyfit(k[ok], y[ok], 1), k[ok])
        tau = max(0.5, measure.blocking(y)["tau_int"])
    se = math.sqrt((n - 1) / n * np.sum((jack - jack.mean()) ** 2) * 2 * tau)
    return alpha(sets), float(se)


def _alpha_halves(run):
    """alpha over the first and over the second half of the data sets (results.h5), each with
    its jackknife standard error: whether the long-range correlations were still building up.
    Empty without per-set correlations."""
    if not (run / "results.h5").is_file():
        return {}
    from grangas_validation.transient import per_set
    d = per_set(run)
    m = len(d["T"])
    if "par" not in d or m < 8:
        return {}
    out = {}
    for name, (a, b) in (("first_half", (0, m // 2)), ("second_half", (m // 2, m))):
        alpha, se = alpha_jackknife(d["r"], d["par"][a:b], d["window"])
        if math.isfinite(alpha) and math.isfinite(se):
            out[f"correlation.alpha_{name}"] = alpha
            out[f"correlation.alpha_{name}_se"] = se
    return out


def collect(dirs):
    """Rows (dicts) of the finished runs (status ok) at or below dirs, sorted by name. An entry
    of dirs that is a CSV table (an earlier collect's) contributes its ok rows, so that runs
    made on different days (and machines) join one table; a run directory replaces a table's
    row of the same point and method."""
    rows = {}
    for d in dirs:
        if Path(d).is_file() and str(d).endswith(".csv"):
            for r in read_table(d):
                row = {k: v for k, v in r.items() if v not in ("", None)}
                row.setdefault("method", "md")
                rows[(row["method"], row["point"])] = row
            continue
        for run in _run_dirs(d):
            s = json.loads((run / "summary.json").read_text())
            if s.get("status", "ok") != "ok":
                continue
            row = {k: v for k, v in _flatten(s).items() if _kept(k)}
            row["point"] = run.name.removesuffix(".out")
            row.setdefault("method", "md")
            if row["method"] == "md":  # the DSMC has no positions, so no correlations
                row.update(_alpha_halves(run))
            rows[(row["method"], row["point"])] = row
    return [rows[k] for k in sorted(rows)]


def write_table(rows, path):
    cols = sorted({k for r in rows for k in r}, key=lambda k: (k != "point", k != "method", k))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else
                            (repr(r[k]) if isinstance(r[k], float) else r[k])) for k in cols})


class Row(dict):
    """One run of a table: numbers by dotted name (NaN when absent or empty)."""

    def num(self, key):
        v = self.get(key, "")
        try:
            return float(v) if v not in ("", None) else math.nan
        except ValueError:
            return math.nan

    @property
    def method(self):
        return (self.get("method") or "md").lower()

    @property
    def e(self):
        return self.num("restitution")

    @property
    def nu(self):
        return self.num("volume_fraction")

    @property
    def n(self):
        return self.num("n_particles")

    def sets(self):
        m = self.num("samples")
        return m if math.isfinite(m) else self.num("data_sets")

    def mean_se(self, key):
        """(mean, standard error) of a summary entry: its blocking se, else std/sqrt(M)."""
        mean, se = self.num(f"{key}.mean"), self.num(f"{key}.se")
        if not math.isfinite(se):
            se = self.num(f"{key}.std") / math.sqrt(max(self.sets(), 1.0))
        return mean, se


def read_table(path):
    """The ok rows of a CSV table (collect's or a sweep.csv)."""
    with open(path, newline="") as f:
        rows = [Row(r) for r in csv.DictReader(f)]
    return [r for r in rows if (r.get("status") or "ok") == "ok"]
