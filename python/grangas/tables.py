"""results.h5 as one xarray.Dataset and one pandas.DataFrame (docs/python.md).

Every quantity measured per data set shares one dimension ``data_set`` (0 ... M-1, with the
data sets' times as the coordinate ``time`` on it), so ``ds.sel(data_set=0)`` is everything
data set 0 measured; the curves' axes are the coordinates ``c``, ``k``, ``r``, ``r_exact``, ...
Names are those of results.h5 with "/" as "_" (``distribution/f`` -> ``distribution_f``), so
they work as attributes (``ds.distribution_f``); the data sets' own records (data_sets/...)
drop the prefix (``temperature``, ``n_particles``, ``time``).
"""
import re
from typing import TYPE_CHECKING

import h5py
import numpy as np

from . import results

if TYPE_CHECKING:  # annotations only: xarray and pandas are imported when asked for
    import pandas
    import xarray

__all__ = ["to_xarray", "to_dataframe"]

# HDF5's own bookkeeping attributes (dimension scales), not metadata of the quantity.
_H5_ATTRS = {"CLASS", "NAME", "REFERENCE_LIST", "DIMENSION_LIST", "DIMENSION_LABELS"}
_KEEP = ("quantity", "units", "equation", "std_is")


def _stem(name):
    """"distribution/f" -> "distribution_f"; data_sets/X -> X; a valid Python identifier."""
    group, _, leaf = name.rpartition("/")
    stem = leaf if group == "data_sets" else name.replace("/", "_")
    stem = re.sub(r"\W", "_", stem)
    return stem if stem.isidentifier() else "v_" + stem


def _attrs(h5attrs, keep=_KEEP):
    """The descriptive attributes as text; ``long_name`` is the quantity (xarray's plot label)."""
    out = {k: results._text(h5attrs[k]) for k in keep if k in h5attrs}
    if out.get("quantity"):
        out["long_name"] = out["quantity"]
    return out


def _run_attrs(f):
    """The file's format and the run's /run attributes (restitution, seed, theory.a2_hs, ...)."""
    out = {k: results._text(v) if isinstance(v, (bytes, str)) else v
           for k, v in f.attrs.items() if k != "summary_json"}
    if "run" in f:
        out.update({k: results._text(v) if isinstance(v, (bytes, str)) else
                    (v.item() if hasattr(v, "item") else v) for k, v in f["run"].attrs.items()})
    return out


def _rows_are_data_sets(g, m):
    """True when per_set has one row per data set (format 3: its row scale is named data_set;
    format 2 or no scale: M rows)."""
    per = g["per_set"]
    if len(per.dims) and len(per.dims[0]):
        return per.dims[0][0].name.rsplit("/", 1)[-1] == "data_set"
    return per.shape[0] == m


class _Builder:
    """Collects variables and coordinates; an axis name seen with other values gets the group
    as prefix (``collapse_c`` beside ``c``)."""

    def __init__(self, xr):
        self.xr, self.data, self.coords = xr, {}, {}

    def axis(self, f, group, axis, values):
        name = axis
        if name in self.coords and not np.array_equal(self.coords[name].values, values):
            name = f"{group.replace('/', '_')}_{axis}"
        if name not in self.coords:
            src = f.get(f"{group}/{axis}") if group else None
            attrs = _attrs(src.attrs) if isinstance(src, h5py.Dataset) else {}
            self.coords[name] = self.xr.Variable((name,), values, attrs=attrs)
        return name

    def add(self, name, dims, values, attrs):
        self.data[name] = self.xr.Variable(dims, values, attrs=attrs)


def _add_curve(b, f, name, m):
    c = results._curve(f, name)
    g = f[name]
    group = name.rsplit("/", 1)[0] if "/" in name else ""
    stem = _stem(name)
    attrs = _attrs(g["mean"].attrs) or _attrs(g.attrs)
    per = np.asarray(c.per_set)
    if c.axis_name in (None, "index") and per.shape[1] == 1:
        cols = ()  # a per-data-set scalar (data_sets/..., thermo/...)
    elif c.axis_name in (None, "index"):
        cols = (f"{stem}_index",)
        b.coords.setdefault(cols[0], b.xr.Variable(cols, np.arange(per.shape[1])))
    else:
        cols = (b.axis(f, group, c.axis_name, c.axis),)
    mean, std = (np.asarray(x)[0] if not cols else np.asarray(x) for x in (c.mean, c.std))
    if not _rows_are_data_sets(g, m):  # pooled over all data sets (pooled_counts): one row
        b.add(stem, cols, per[0] if cols else per[0, 0], attrs)
        return
    b.add(stem, ("data_set",) + cols, per if cols else per[:, 0], attrs)
    b.add(stem + "_mean", cols, mean, attrs | {"mean_is": "mean over data sets"})
    b.add(stem + "_std", cols, std, attrs | _attrs(g["std"].attrs, ("std_is",)))


def to_xarray(path) -> "xarray.Dataset":
    """results.h5 at `path` as one xarray.Dataset (see the module's docstring); InputError
    naming the file if it cannot be read."""
    import xarray as xr
    b = _Builder(xr)
    with results._open(path) as f:
        names, scalars = results._walk(f)
        m = len(f["data_sets/data_set"]) if "data_sets/data_set" in f else None
        if m is None:  # format 2 without the scale: the rows of data_sets/time
            m = f["data_sets/time/per_set"].shape[0] if "data_sets/time" in f else 0
        b.coords["data_set"] = xr.Variable(("data_set",), np.arange(m, dtype=np.int64),
                                           attrs={"long_name": "data set (index in run order)"})
        for name in names:
            _add_curve(b, f, name, m)
        for name in scalars:
            d = f[name]
            if d.dtype.kind in "iufb" and name != "config_toml":
                b.add(_stem(name), (), d[()], _attrs(d.attrs))
        data = b.data
        if "time" in data and data["time"].dims == ("data_set",):  # the data sets' times
            b.coords["time"] = data.pop("time")
            for k in ("time_mean", "time_std"):
                data.pop(k, None)
        # built inside the block: sizes that disagree (a damaged header) name the file too
        return xr.Dataset(data, coords=b.coords, attrs=_run_attrs(f))


def to_dataframe(path) -> "pandas.DataFrame":
    """One row per data set (index ``data_set``): every per-data-set scalar of results.h5
    under its to_xarray name (time, temperature, n_particles, thermo_pressure, ...), and the
    Sonine coefficients of every data set as a1 ... aK (Eq. 20, summary.json's sonine) and
    a1_recursion ... (Eq. 21), a1_histogram ...; InputError naming the file if it cannot be
    read."""
    import pandas as pd
    ds = to_xarray(path)
    cols = {"time": ds["time"].values} if "time" in ds.coords else {}
    for name, v in ds.data_vars.items():
        if v.dims == ("data_set",):
            cols[name] = v.values
    for method, suffix in (("orthogonality", ""), ("recursion", "_recursion"),
                           ("histogram", "_histogram")):
        v = ds.get(f"sonine_{method}")
        if v is not None and v.dims == ("data_set", "k"):
            for j, k in enumerate(ds["k"].values):
                cols[f"a{int(k)}{suffix}"] = v.values[:, j]
    v = ds.get("correlation_contact_per_set")
    if v is not None and v.dims == ("data_set", "contact_kind"):
        for j, kind in enumerate(ds["contact_kind"].values):
            cols["contact_" + ("pre", "post")[int(kind)] if int(kind) in (0, 1) else
                 f"contact_{int(kind)}"] = v.values[:, j]
    frame = pd.DataFrame(cols, index=pd.Index(ds["data_set"].values, name="data_set"))
    return frame


def __dir__():
    return __all__
