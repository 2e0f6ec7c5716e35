"""grangas.sweep: `grangas sweep` from Python; sweep_table: the table of a sweep directory
(docs/sweep.md) as a DataFrame; summary_numbers: one summary.json flattened as the table
flattens it."""
import json
import os
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # annotations only: pandas is imported when asked for
    import pandas

__all__ = ["sweep", "sweep_table", "summary_numbers"]


def _sweep_toml(spec: dict, prefix: str = "") -> str:
    """A sweep given as nested dicts ({"base": {"system": {...}}, "grid": {"system.e": [...]}})
    as the TOML text of a sweep file: one [table] per dict of scalars, dotted keys quoted."""
    from .config import _toml_value
    scalars = {k: v for k, v in spec.items() if not isinstance(v, Mapping)}
    lines = [f"[{prefix}]"] if prefix and scalars else []
    lines += [f"{json.dumps(str(k))} = {_toml_value(v)}" for k, v in scalars.items()]
    for k, v in spec.items():
        if isinstance(v, Mapping):
            name = f"{prefix}.{json.dumps(str(k))}" if prefix else json.dumps(str(k))
            lines.append(_sweep_toml(v, name))
    return "\n".join(lines)


def sweep(spec: "str | os.PathLike | dict", out: "str | os.PathLike", jobs: int = 1,
          quiet: bool = True) -> "pandas.DataFrame":
    """Runs a sweep with the C++ sweep engine of ``grangas sweep`` (``sweep/sweep.hpp``).

    Parameters
    ----------
    spec : str, os.PathLike or dict
        A sweep file's path, its TOML text, or the same as nested dicts:
        ``{"base": {"system": {"n_particles": 256}}, "grid": {"system.restitution": [0.9,
        0.5]}}`` (or ``"points"`` instead of ``"grid"``; docs/sweep.md).
    out : str or os.PathLike
        The sweep directory, as ``--out``; one that holds the same sweep is continued.
    jobs : int, optional
        Points run at once in this process, sharing the cores (``-j``, default 1).
    quiet : bool, optional
        No line per finished point on stderr (default True).

    Returns
    -------
    pandas.DataFrame
        The sweep table (:func:`sweep_table`): one row per point, status, exit code, error
        and every number of its summary.json.

    Raises
    ------
    InputError
        A bad sweep file or point, or an `out` that holds something else: the CLI's line, and
        nothing is written.
    KeyboardInterrupt
        Ctrl-C stops the points at their next boundary after their checkpoints; calling
        again with the same `out` continues them.

    Warns
    -----
    RuntimeWarning
        When some points failed (exit code 1; the table says which and why).
    """
    from ._core import core
    if isinstance(spec, Mapping):
        text, is_path = _sweep_toml(spec), False
    elif isinstance(spec, os.PathLike) or (isinstance(spec, str) and "\n" not in spec
                                            and "=" not in spec):
        text, is_path = os.fspath(spec), True
    else:
        text, is_path = str(spec), False
    if not (isinstance(jobs, int) and 1 <= jobs <= 256):
        raise core.InputError(f"sweep: jobs = {jobs!r} must be an integer in [1, 256]")
    rc, interrupted = core.run_sweep(text, is_path, os.fspath(out), jobs, bool(quiet))
    if interrupted or rc >= core.EXIT_SIGNAL_BASE:
        raise KeyboardInterrupt(f"grangas.sweep interrupted; continue with grangas.sweep(spec, "
                                f"out={os.fspath(out)!r})")
    if rc == core.EXIT_INPUT_ERROR:
        raise core.InputError(f"sweep: bad input (see {os.fspath(out)}/sweep.csv)")
    if rc != core.EXIT_OK:
        warnings.warn(f"grangas.sweep: some points failed (exit code {rc}); see the table's "
                      f"status and error columns", RuntimeWarning, stacklevel=2)
    return sweep_table(out)



def sweep_table(path) -> "pandas.DataFrame":
    """DIR/sweep.csv as a pandas DataFrame, one row per grid point in grid order: the point's
    name, its grid values, status, exit_code, error and every number of its summary.json
    (dotted names). Numbers are read back exactly (the table writes shortest round-trip text)."""
    import pandas as pd
    table = Path(path) / "sweep.csv"
    if not table.is_file():
        from ._core import core
        raise core.InputError(f"'{path}' holds no sweep table (no sweep.csv)")
    # point, status and error stay text (an empty error is "", not NaN).
    text = {c: str for c in ("point", "status", "error")}
    return pd.read_csv(table, float_precision="round_trip", converters=text)


def summary_numbers(summary: "dict | str") -> dict:
    """{dotted name: float} of a summary (a dict or summary.json's text), as sweep.csv has its
    columns: every number and boolean (0/1) by its dotted name ("sonine.a2.mean"), wall-clock
    fields left out (the sweep table's own code, src/sweep/sweep_table.cpp)."""
    from ._core import core
    text = summary if isinstance(summary, str) else json.dumps(summary)
    return core.summary_numbers(text)


def __dir__():
    return __all__


# `grangas.sweep` is the function; the module's other names stay reachable through it as they
# were through the module (grangas.sweep.summary_numbers, grangas.sweep.sweep_table).
sweep.summary_numbers = summary_numbers
sweep.sweep_table = sweep_table
