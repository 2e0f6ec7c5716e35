"""Reading results.h5 (layout in docs/measurements.md) into numpy, xarray and pandas.

A curve is a group <group>/<name> holding per_set [M x n], mean, std and count; its axis is
the HDF5 dimension scale attached to ``mean`` (format 3: a copy of the axis in the curve group
itself, or ``index`` for a curve without one; format 2: <group>/<axis>), else the dataset its
``axis`` attribute names in <group>. Scalars are 0-d datasets.
"""
from collections import namedtuple
from contextlib import contextmanager

import h5py
import numpy as np

from ._core import InputError

__all__ = ["Curve", "curve_names", "numeric_datasets", "read_config_text", "read_curve",
           "read_scalars"]

Curve = namedtuple("Curve", "name axis_name axis mean std per_set count attrs")
Curve.__doc__ = """One curve of results.h5 (``Run.curve``).

Attributes
----------
name : str
    "group/name", e.g. "distribution/f".
axis_name : str or None
    The axis, e.g. "c", "k", "r"; "index" for a per-data-set scalar.
axis : (n,) array
    Its values.
mean, std : (n,) arrays
    Mean and sample standard deviation over data sets (the paper's error bars, Sec. II).
per_set : (M, n) array
    One row per data set (one row in all for ``pooled_counts``).
count : (n,) int array
    Data sets contributing to each entry.
attrs : dict
    ``quantity``, ``units``, ``equation`` (the paper's), ``axis``, ``std_is``, ...
"""


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _walk(f):
    curves, scalars = [], []

    def visit(name, obj):
        if isinstance(obj, h5py.Group) and "mean" in obj and "per_set" in obj:
            curves.append(name)
        elif isinstance(obj, h5py.Dataset) and obj.shape == () and "/" in name \
                and not any(name.startswith(c + "/") for c in curves):
            scalars.append(name)
    f.visititems(visit)
    return curves, scalars


class _NoSuchCurve(KeyError):
    """A name that a readable results.h5 does not hold (not damage)."""


@contextmanager
def _open(path):
    """results.h5 open for reading; a missing, truncated or damaged file is an InputError
    naming it, as `grangas figures` refuses it. Damage shows up in h5py as OSError, but a
    flipped byte in an object header also gives KeyError, ValueError, AttributeError or
    MemoryError from inside the block, so all of them are the file's fault here."""
    try:
        with h5py.File(path, "r") as f:
            yield f
    except (InputError, _NoSuchCurve):
        raise
    except Exception as e:  # noqa: BLE001 -- see above; the type and message are kept
        why = " ".join(str(e).split()) or type(e).__name__
        raise InputError(f"'{path}' cannot be read as results.h5 (truncated or damaged?): "
                         f"{type(e).__name__}: {why}") from None


def curve_names(path) -> list:
    """The names ("group/name") of the curves in results.h5 at `path`."""
    with _open(path) as f:
        return _walk(f)[0]


def _resolve(names, name):
    if name in names:
        return name
    hits = [n for n in names if n.rsplit("/", 1)[-1] == name]
    if len(hits) == 1:
        return hits[0]
    raise _NoSuchCurve(f"no curve '{name}' in results.h5" + (f" (ambiguous: {hits})" if hits else
                                                          f"; curves: {', '.join(names)}"))


def _axis(f, group, g):
    mean = g["mean"]
    scales = [s for s in mean.dims[0].values()] if len(mean.dims) else []
    if scales:
        return scales[0].name.rsplit("/", 1)[-1], np.asarray(scales[0][()])
    axis = _text(g.attrs.get("axis", ""))
    if axis and axis in f[group]:
        return axis, np.asarray(f[group][axis][()])
    return None, np.arange(mean.shape[0])


def _curve(f, name):
    g = f[name]
    group = name.rsplit("/", 1)[0] if "/" in name else ""
    axis_name, axis = _axis(f, group or "/", g)
    attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in g.attrs.items()}
    c = Curve(name, axis_name, axis, g["mean"][()], g["std"][()], g["per_set"][()],
              g["count"][()], attrs)
    n = len(c.axis)
    shapes = {"mean": c.mean.shape, "std": c.std.shape, "count": c.count.shape}
    if c.per_set.ndim != 2 or c.per_set.shape[1] != n or any(v != (n,) for v in shapes.values()):
        # a damaged header can change one shape and leave the others readable
        raise ValueError(f"curve '{name}': axis of {n} values but per_set {c.per_set.shape}, "
                         + ", ".join(f"{k} {v}" for k, v in shapes.items()))
    return c


def read_curve(path, name: str) -> Curve:
    """The :class:`Curve` `name` ("distribution/f", or "f" when unique) of results.h5."""
    with _open(path) as f:
        return _curve(f, _resolve(_walk(f)[0], name))


def read_config_text(path) -> str:
    """The resolved configuration (TOML text) that results.h5 stores as /config_toml."""
    with _open(path) as f:
        return _text(f["config_toml"][()])


def numeric_datasets(path) -> dict:
    """Every numeric dataset of results.h5 as {"group/name": float64 array}."""
    out = {}
    with _open(path) as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu":
                out[name] = np.asarray(obj[()], dtype=float)
        f.visititems(visit)
    return out


def read_scalars(path) -> dict:
    """The 0-d numbers of results.h5 (fits such as "correlation/alpha") as {name: value}."""
    with _open(path) as f:
        return {n: f[n][()].item() for n in _walk(f)[1] if f[n].dtype.kind in "iufb"}


def __dir__():
    return __all__
