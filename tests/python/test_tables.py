"""Run.to_xarray() and Run.to_dataframe() in the shapes analysts use (grangas.tables).

One tiny run (conftest.TINY: the default [measure] settings, so every curve of a run is there)
and its analysis. Every per-data-set quantity shares one `data_set` dimension, the axes are
the coordinates c, k, r, ..., names work as attributes, and each value is the one h5py reads
from results.h5 (per_set rows, mean, std), so `ds.sel(data_set=j)` is data set j.
"""
import h5py
import numpy as np
import pytest

import grangas
from conftest import TINY


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("tables")
    run = grangas.run(grangas.Config(TINY, output={"snapshots": True}), out=base / "r",
                      progress=False)
    return [run, grangas.analyze(run.path, out=base / "a", speed_bin=0.2)]


def file_curves(path):
    """{curve name: (per_set, mean, std, attrs of mean)} as h5py reads them."""
    out = {}
    with h5py.File(path, "r") as f:
        for name in grangas.results.curve_names(path):
            g = f[name]
            attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in
                     g["mean"].attrs.items()}
            out[name] = (g["per_set"][()], g["mean"][()], g["std"][()], attrs)
    return out


@pytest.mark.parametrize("which", [0, 1], ids=["run", "analysis"])
def test_one_data_set_dimension_and_every_value_from_the_file(runs, which):
    run = runs[which]
    ds = run.to_xarray()
    m = 3
    assert list(ds["data_set"].values) == list(range(m))
    assert all("/" not in d for d in ds.dims)  # no per-curve dimensions such as "x/data_set"
    seen = 0
    for name, (per, mean, std, attrs) in file_curves(run.results_file).items():
        stem = name.split("/", 1)[1] if name.startswith("data_sets/") else name.replace("/", "_")
        assert stem.isidentifier() and getattr(ds, stem, None) is not None or stem == "time"
        v = ds.coords["time"] if stem == "time" else ds[stem]
        if per.shape[0] != m:  # pooled_counts: one row over all data sets
            assert "data_set" not in v.dims
            continue
        assert v.dims[0] == "data_set" and v.sizes["data_set"] == m, name
        assert np.array_equal(v.values, per if per.shape[1] > 1 else per[:, 0], equal_nan=True)
        row0 = ds.sel(data_set=0)[stem] if stem != "time" else ds.sel(data_set=0).coords["time"]
        assert np.array_equal(row0.values, per[0] if per.shape[1] > 1 else per[0, 0],
                              equal_nan=True), name
        if stem != "time":
            got_mean, got_std = ds[stem + "_mean"].values, ds[stem + "_std"].values
            assert np.array_equal(np.ravel(got_mean), mean, equal_nan=True), name
            assert np.array_equal(np.ravel(got_std), std, equal_nan=True), name
            # units and the paper's equation number travel with the values
            assert v.attrs["units"] == attrs["units"] and v.attrs.get("equation", "") == \
                attrs.get("equation", ""), name
        seen += 1
    assert seen >= (10 if which else 20)


def test_coordinates_and_attributes(runs):
    run = runs[0]
    ds = run.to_xarray()
    f = run.curve("distribution/f")
    assert ds.distribution_f.dims == ("data_set", "c")
    assert np.array_equal(ds.c.values, f.axis)
    assert np.array_equal(ds.k.values, run.curve("sonine/orthogonality").axis)
    assert np.array_equal(ds.r.values, run.curve("correlation/parallel").axis)
    assert ds.c.attrs["units"] == "1" and "c = |v - <v>|" in ds.c.attrs["quantity"]
    assert ds.distribution_f.attrs["equation"] == "Eq. 22"
    assert ds.temperature.attrs["equation"] == "Eq. 6"
    assert ds.sonine_orthogonality.attrs["equation"] == "Eq. 20"
    assert ds.thermo_pressure.dims == ("data_set",)
    # the 0-d results (fits) with their units, and the run's parameters as attributes
    assert float(ds.correlation_alpha) == run.scalars()["correlation/alpha"]
    assert ds.attrs["restitution"] == 0.6 and ds.attrs["format_version"] == 3
    # a2 of every data set, selected by label, is the Eq. 20 row behind summary.json
    a2 = ds.sonine_orthogonality.sel(k=2)
    assert float(a2.mean("data_set")) == pytest.approx(run.summary["sonine"]["a2"]["mean"],
                                                        rel=1e-12, abs=1e-15)
    assert ds.coords["time"].dims == ("data_set",)
    assert np.array_equal(ds.swap_dims(data_set="time").time.values, ds.time.values)


def test_writes_to_netcdf(runs, tmp_path):
    """Attribute values and names are all netCDF-4 writable; the file reads back equal."""
    import xarray as xr
    ds = runs[0].to_xarray()
    path = tmp_path / "r.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    with xr.open_dataset(path, engine="h5netcdf") as back:
        assert back.equals(ds)


def test_dataframe_has_every_per_set_quantity(runs):
    run = runs[0]
    df = run.to_dataframe()
    assert df.index.name == "data_set" and list(df.index) == [0, 1, 2]
    curves = file_curves(run.results_file)
    scalars = [n for n, (per, *_rest) in curves.items() if per.shape == (3, 1)]
    # results.h5's per-data-set scalars: time, T, N, pressure, collision frequency, injected
    # and dissipated energy, momentum, guarded and TC fractions, interval-averaged T
    assert len(scalars) == 12
    for name in scalars:
        col = name.split("/", 1)[1] if name.startswith("data_sets/") else name.replace("/", "_")
        assert np.array_equal(df[col].values, curves[name][0][:, 0]), name
    for col in ("thermo_pressure", "thermo_collision_frequency", "thermo_injected_rate",
                "thermo_dissipated_rate", "thermo_momentum", "temperature", "time"):
        assert col in df
    # the Sonine coefficients of each data set: a_k by Eq. 20 and by Eq. 21, and the contact
    # values per data set
    ortho, recursion = curves["sonine/orthogonality"][0], curves["sonine/recursion"][0]
    for k in range(1, 6):
        assert np.array_equal(df[f"a{k}"].values, ortho[:, k - 1])
        assert np.array_equal(df[f"a{k}_recursion"].values, recursion[:, k - 1])
    assert df["a2"].mean() == pytest.approx(run.summary["sonine"]["a2"]["mean"], rel=1e-12)
    contact = curves["correlation/contact_per_set"][0]
    assert np.array_equal(df["contact_pre"].values, contact[:, 0])
    assert np.array_equal(df["contact_post"].values, contact[:, 1])
