"""The run table of docs/reproduction/README.md: one line per full-scale run, from the committed
table (``reproduction runs TABLE.csv --out F.md``), so that the numbers quoted beside the
statement table cannot drift from the data either.

MD runs: a2, a4 (Eq. 20), the long-range exponent alpha with its chi2/dof, the time-averaged T
and the contact values of <v_par v_par>/T (pre / post); DSMC runs: a2, a4 and T. Each ± is the
blocking standard error of the summary (std/sqrt(M) where a table has no se), alpha's is the
fit's. Points are named e<e>_<k>nu0 (examples/paper/generate.py).
"""
import math
import re

NU0 = 0.0429  # the paper's lowest volume fraction, nu_0 (Sec. III)


def _k(row):
    """k of the point's k nu_0, from its name (e0.5_3nu0 -> 3), else from its volume fraction."""
    m = re.search(r"_(\d+)nu0$", row.get("point", ""))
    return int(m.group(1)) if m else round(row.nu / NU0)


def _pm(row, key, digits=4):
    mean, se = row.mean_se(key)
    return f"{mean:.{digits}f} ± {se:.{digits}f}" if math.isfinite(mean) else "—"


def _alpha(row):
    a, err, chi = (row.num(f"correlation.{k}") for k in ("alpha", "alpha_err", "alpha_chi2_dof"))
    if not math.isfinite(a):
        return "—"
    return f"{a:.3f} ± {err:.3f}" + (f" ({chi:.2g})" if math.isfinite(chi) else "")


def _contact(row):
    pre, post = row.num("correlation.contact_pre"), row.num("correlation.contact_post")
    return f"{pre:.3f} / {post:.3f}" if math.isfinite(pre) else "—"


def table(rows, old_start=()):
    """Markdown: the MD runs sorted by (k, e), then the DSMC runs by e. old_start: points run
    from the lattice start before 841265e (a "start" column then says which)."""
    old = set(old_start)
    md = sorted((r for r in rows if r.method == "md"), key=lambda r: (_k(r), r.e))
    dsmc = sorted((r for r in rows if r.method == "dsmc"), key=lambda r: (_k(r), r.e))
    head = ["e", "ν", "N", "a2", "a4", "α (χ²/dof)", "T (target 1)",
            "⟨v∥v∥⟩/T at contact, pre / post"] + (["start"] if old else [])
    out = ["| " + " | ".join(head) + " |\n", "|" + "---|" * len(head) + "\n"]
    for r in md:
        cells = [f"{r.e:g}", f"{_k(r)}ν₀", f"{int(r.n):,}", _pm(r, "sonine.a2"),
                 _pm(r, "sonine.a4"), _alpha(r), _pm(r, "temperature"), _contact(r)]
        if old:
            cells.append("old" if r.get("point") in old else "new")
        out.append("| " + " | ".join(cells) + " |\n")
    if dsmc:
        out += ["\n| DSMC: e | ν | N | a2 | a4 | T (target 1) |\n",
                "|---|---|---|---|---|---|\n"]
        for r in dsmc:
            out.append(f"| {r.e:g} | {_k(r)}ν₀ | {int(r.n):,} | {_pm(r, 'sonine.a2')} | "
                       f"{_pm(r, 'sonine.a4')} | {_pm(r, 'temperature')} |\n")
    return "".join(out)
