"""grangas.sweep_table: the table of a `grangas sweep` directory (docs/sweep.md) as a DataFrame."""
from pathlib import Path


def sweep_table(path):
    """DIR/sweep.csv as a pandas DataFrame, one row per grid point in grid order."""
    import pandas as pd
    table = Path(path) / "sweep.csv"
    if not table.is_file():
        from ._core import core
        raise core.InputError(f"'{path}' holds no sweep table (no sweep.csv)")
    return pd.read_csv(table)
