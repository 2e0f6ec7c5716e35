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

Curve = namedtuple("Curve", "name axis_name axis mean std per_set count attrs")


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


@contextmanager
def _open(path):
    """results.h5 open for reading; a missing, truncated or damaged file (h5py's OSError, also
    from a damaged dataset read inside the block) is an InputError naming it, as `grangas
    figures` refuses it."""
    try:
        with h5py.File(path, "r") as f:
            yield f
    except (OSError, RuntimeError) as e:
        why = " ".join(str(e).split()) or type(e).__name__
        raise InputError(f"'{path}' cannot be read as results.h5 (truncated or damaged?): "
                         f"{why}") from None


def curve_names(path):
    with _open(path) as f:
        return _walk(f)[0]


def _resolve(names, name):
    if name in names:
        return name
    hits = [n for n in names if n.rsplit("/", 1)[-1] == name]
    if len(hits) == 1:
        return hits[0]
    raise KeyError(f"no curve '{name}' in results.h5" + (f" (ambiguous: {hits})" if hits else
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
    return Curve(name, axis_name, axis, g["mean"][()], g["std"][()], g["per_set"][()],
                 g["count"][()], attrs)


def read_curve(path, name):
    with _open(path) as f:
        return _curve(f, _resolve(_walk(f)[0], name))


def read_config_text(path):
    """The resolved configuration (TOML text) that results.h5 stores as /config_toml."""
    with _open(path) as f:
        return _text(f["config_toml"][()])


def numeric_datasets(path):
    """Every numeric dataset of results.h5 as {"group/name": float64 array}."""
    out = {}
    with _open(path) as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu":
                out[name] = np.asarray(obj[()], dtype=float)
        f.visititems(visit)
    return out


def read_scalars(path):
    with _open(path) as f:
        return {n: f[n][()].item() for n in _walk(f)[1] if f[n].dtype.kind in "iufb"}


def to_xarray(path):
    import xarray as xr
    data, coords = {}, {}
    with _open(path) as f:
        names, scalars = _walk(f)
        for name in names:
            c = _curve(f, name)
            group = name.rsplit("/", 1)[0]
            dim = f"{group}/{c.axis_name}" if c.axis_name else f"{name}/index"
            coords.setdefault(dim, c.axis)
            if len(coords[dim]) != len(c.mean):  # same name, other length: own index
                dim = f"{name}/index"
                coords[dim] = np.arange(len(c.mean))
            sets = f"{name}/data_set"
            keep = {k: v for k, v in c.attrs.items() if k in ("quantity", "units", "equation")}
            data[name] = xr.Variable((dim,), c.mean, attrs=keep)
            data[name + "_std"] = xr.Variable((dim,), c.std, attrs=keep)
            data[name + "_per_set"] = xr.Variable((sets, dim), c.per_set, attrs=keep)
        attrs = {n: f[n][()].item() for n in scalars if f[n].dtype.kind in "iufb"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def per_set_frame(path):
    import pandas as pd
    cols = {}
    with _open(path) as f:
        for name in _walk(f)[0]:
            if not name.startswith("data_sets/"):
                continue
            per = f[name]["per_set"][()]
            if per.ndim == 2 and per.shape[1] == 1:
                cols[name.split("/", 1)[1]] = per[:, 0]
    frame = pd.DataFrame(cols)
    frame.index.name = "data_set"
    return frame
