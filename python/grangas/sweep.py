"""grangas.sweep_table: the table of a `grangas sweep` directory (docs/sweep.md) as a DataFrame;
summary_numbers: one summary.json flattened as the table flattens it."""
import json
from pathlib import Path

__all__ = ["summary_numbers", "sweep_table"]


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
