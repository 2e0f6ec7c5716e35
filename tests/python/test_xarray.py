"""results.h5 opens in xarray with the reader's defaults (docs/formats.md, format_version 3).

`xr.open_dataset(path, group=G)` (engine h5netcdf, netCDF-4's rules) for every group of a real
run's results.h5 and of its analysis: every curve group gives its four datasets on named
dimensions whose coordinates are attached and equal what h5py reads through the dimension
scales; the curve's own axis values equal the group's axis dataset.
"""
import h5py
import numpy as np
import pytest
import xarray as xr

import grangas
from conftest import TINY


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    base = tmp_path_factory.mktemp("xr")
    run = grangas.run(grangas.Config(TINY, output={"snapshots": True}), out=base / "r",
                      progress=False)
    analysis = grangas.analyze(run.path, out=base / "a", speed_bin=0.2)
    return [run.results_file, analysis.results_file]


def groups(path):
    names = ["/"]
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Group) else None)
    return names


def h5py_view(path, group):
    """{dataset: (dimension names, {dimension: coordinate values})} as h5py reads the scales."""
    out = {}
    with h5py.File(path, "r") as f:
        for name, d in f[group].items():
            if not isinstance(d, h5py.Dataset):
                continue
            if d.attrs.get("CLASS") == b"DIMENSION_SCALE":
                out[name] = ((name,), {name: d[()]})
                continue
            assert all(len(dim) == 1 for dim in d.dims), f"{group}/{name}: an axis has no scale"
            scales = [dim[0] for dim in d.dims]
            out[name] = (tuple(s.name.rsplit("/", 1)[-1] for s in scales),
                         {s.name.rsplit("/", 1)[-1]: s[()] for s in scales})
    return out


@pytest.mark.parametrize("which", [0, 1], ids=["run", "analysis"])
def test_every_group_opens_with_coordinates(files, which):
    path = files[which]
    with h5py.File(path, "r") as f:
        assert f.attrs["format_version"] == 3
    curves = 0
    for g in groups(path):
        with xr.open_dataset(path, group=g) as ds:  # no other argument: the reader's defaults
            want = h5py_view(path, g)
            assert set(ds.variables) == set(want), g
            for name, (dims, coords) in want.items():
                assert ds[name].dims == dims, f"{g}/{name}"
                for dim, values in coords.items():
                    assert dim in ds.coords, f"{g}/{name}: {dim} not a coordinate"
                    assert np.array_equal(ds.coords[dim].values, values), f"{g}/{name}: {dim}"
            if "mean" in ds and "per_set" in ds:
                curves += 1
                col = ds["mean"].dims[0]
                assert ds["per_set"].dims[1] == col and ds["std"].dims == ds["count"].dims
                with h5py.File(path, "r") as f:
                    axis = f[g].attrs["axis"]
                    axis = axis.decode() if isinstance(axis, bytes) else str(axis)
                    parent = f[g].parent
                    if col != "index":  # a copy of the group's axis
                        assert col == axis
                        assert np.array_equal(ds[col].values, parent[axis][()])
                    else:  # per-data-set scalars: no axis
                        assert axis == "" or len(parent[axis]) != ds.sizes["index"]
                    rows = ds["per_set"].dims[0]
                    assert rows == ("data_set" if len(ds[rows]) == len(f["data_sets/data_set"])
                                    else "row")
    # every curve grangas's own reader finds (run: 26, analysis: 16 — no thermo or collapse)
    assert curves == len(grangas.results.curve_names(path)) > 10


def test_distribution_f_in_xarray(files):
    with xr.open_dataset(files[0], group="distribution/f") as ds:
        assert ds["per_set"].dims == ("data_set", "c") and ds["mean"].dims == ("c",)
        assert list(ds["data_set"].values) == [0, 1, 2]
        assert ds["mean"].attrs["equation"] and ds["mean"].attrs["units"]
        # mean over data sets is the mean of the rows (Sec. II), read through xarray alone
        assert np.allclose(ds["per_set"].mean("data_set"), ds["mean"])
        c = grangas.load(files[0].parent).curve("distribution/f")
        assert np.array_equal(ds["c"].values, c.axis) and c.axis_name == "c"
