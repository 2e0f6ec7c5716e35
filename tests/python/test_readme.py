"""The Python snippets of README.md and docs/python.md run as written and show what they say.

Each ```python block is executed statement by statement in a temporary directory, as a notebook
would (an expression statement's value is kept, as Jupyter displays it). Only the size of the
runs is changed, so that they take a second: grangas.Config is wrapped to put a tiny system
(conftest.TINY: N = 256, 3 data sets) on top of what the snippet asks for.
"""
import ast
import re
from pathlib import Path
from types import SimpleNamespace

import pytest

import grangas
from conftest import TINY

ROOT = Path(__file__).resolve().parents[2]


def blocks(page, heading=None):
    """The ```python blocks of `page` (under `heading` only, when given)."""
    text = (ROOT / page).read_text()
    if heading:
        text = text.split(heading, 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def small_config(*args, **tables):
    """grangas.Config(...) with the snippet's values, then a tiny system on top."""
    cfg = grangas.Config(*args, **tables)
    keep = {"restitution": cfg["system.restitution"]}
    return cfg.replace(system=TINY["system"] | keep, run=TINY["run"], measure=TINY["measure"])


def run_snippet(code):
    """[(source line, value)] of every expression statement, as a notebook shows them."""
    small = SimpleNamespace(**{n: getattr(grangas, n) for n in grangas.__all__})
    small.Config = small_config
    scope = {"grangas": small}
    shown = []
    for stmt in ast.parse(code).body:
        src = ast.get_source_segment(code, stmt)
        if isinstance(stmt, ast.Import) and [a.name for a in stmt.names] == ["grangas"]:
            continue  # the snippet's `import grangas`: the wrapped one is in scope
        if isinstance(stmt, ast.Expr):
            shown.append((src, eval(compile(ast.Expression(stmt.value), "<snippet>", "eval"),
                                    scope)))
        else:
            exec(compile(ast.Module([stmt], []), "<snippet>", "exec"), scope)
    return shown


def check_a2_line(shown):
    """`run.summary["sonine"]["a2"], grangas.theory.a2_hs(e)`: a2 shows as mean ± error beside
    the theory's float, and is the summary's mean as a number."""
    line = [v for s, v in shown if s.startswith('run.summary["sonine"]["a2"]')]
    assert len(line) == 1
    a2, theory = line[0][:2]
    assert re.fullmatch(r"-?\d+\.\d+ ± \d+\.\d+", repr(a2)), repr(a2)
    assert float(a2) == a2["mean"] and isinstance(theory, float)


@pytest.mark.parametrize("page,heading", [("README.md", "## From Python and Jupyter"),
                                          ("docs/python.md", None)])
def test_snippet_runs(page, heading, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = blocks(page, heading)[0]
    shown = run_snippet(code)
    check_a2_line(shown)
    values = [v for s, v in shown if s.startswith("run.to_")]
    values = [x for v in values for x in (v if isinstance(v, tuple) else (v,))]
    ds, df = values[:2]  # run.to_xarray(), run.to_dataframe() on one line or two
    assert ds.sel(data_set=0).distribution_f.dims == ("c",) and len(df) == 3
