"""The package explains itself: public names only, docstrings and type hints everywhere, useful
reprs, Run as a container of its data sets, the progress callback as documented, and no lock
file left by a finished run.

Cheap: one tiny run of two replicas (conftest.TINY).
"""
import importlib
import inspect
import pkgutil
from pathlib import Path

import numpy as np
import pytest

import grangas
from conftest import TINY


def public_modules():
    """grangas and every submodule whose name does not start with "_"."""
    names = [m.name for m in pkgutil.iter_modules(grangas.__path__) if not m.name.startswith("_")]
    return [grangas] + [importlib.import_module(f"grangas.{n}") for n in sorted(set(names))]


@pytest.mark.parametrize("module", public_modules(), ids=lambda m: m.__name__)
def test_dir_lists_only_the_public_api(module):
    """dir() (tab completion) is __all__: no numpy as `np`, no pkgutil, no submodule that is
    not part of the API. (A module: define __all__ and `def __dir__(): return __all__`.)"""
    assert hasattr(module, "__all__"), module.__name__
    assert sorted(dir(module)) == sorted(module.__all__)
    for name in module.__all__:
        assert hasattr(module, name), f"{module.__name__}.{name} is in __all__ but missing"


def public_callables():
    """(qualified name, object) of every public function, class, method and property."""
    out = []
    for module in public_modules():
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.ismodule(obj) or not callable(obj):
                continue
            out.append((f"{module.__name__}.{name}", obj))
            if inspect.isclass(obj) and obj.__module__.startswith("grangas"):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") and attr not in ("__len__", "__iter__"):
                        continue
                    if isinstance(member, (property, classmethod)) or inspect.isfunction(member):
                        out.append((f"{module.__name__}.{name}.{attr}", member))
    return out


def test_every_public_callable_has_a_docstring_and_hints():
    missing, unhinted = [], []
    for qual, obj in public_callables():
        func = obj.fget if isinstance(obj, property) else getattr(obj, "__func__", obj)
        doc = inspect.getdoc(func)
        if not doc or doc.startswith(qual.rsplit(".", 1)[-1] + "("):  # pybind's own signature
            missing.append(qual)
        if inspect.isfunction(func) and qual.split(".")[-1] not in ("__iter__", "__dir__"):
            if "return" not in func.__annotations__:
                unhinted.append(qual)
    assert not missing, f"no docstring: {missing}"
    assert not unhinted, f"no return type hint: {unhinted}"


def test_theory_and_measure_cite_the_paper():
    """The closed forms name their equation or their formula and units; help() says more than
    a C++ signature."""
    for name in ("a2_hs", "a2_mm", "sonine", "f_mb", "noise_strength", "sonine_norm"):
        assert "Eq." in inspect.getdoc(getattr(grangas.theory, name)), name
    for name in ("chi", "collision_frequency", "cooling_rate", "compressibility_factor"):
        assert "=" in inspect.getdoc(getattr(grangas.theory, name)), name
    assert "1/time" in inspect.getdoc(grangas.theory.collision_frequency)
    for name in ("thermal_state", "speed_distribution", "sonine", "velocity_correlation"):
        assert "Eq" in inspect.getdoc(getattr(grangas.measure, name)), name
    assert "Parameters" in inspect.getdoc(grangas.load)


def test_py_typed_ships_with_the_package():
    assert (Path(grangas.config.__file__).parent / "py.typed").is_file()


@pytest.fixture(scope="module")
def two_replicas(tmp_path_factory):
    calls = []
    out = tmp_path_factory.mktemp("api") / "r"
    cfg = grangas.Config(TINY, run={"replicas": 2})
    run = grangas.run(cfg, out=out, progress=lambda *a: calls.append(a))
    return run, calls


def test_progress_callback_as_documented(two_replicas):
    """total is run.replicas; done is the replicas' summed fraction: never decreasing, within
    [0, total], ending at total; one call per equilibration stage (5 per replica) and per
    data set ("T = ...")."""
    run, calls = two_replicas
    done = [c[0] for c in calls]
    assert {c[1] for c in calls} == {2.0}
    assert all(0 <= d <= 2.0 for d in done) and done == sorted(done) and done[-1] == 2.0
    statuses = [c[2] for c in calls]
    assert sum(s.startswith("T = ") for s in statuses) == run.data_sets == 3
    assert sum(s == "equilibrating" for s in statuses) >= 2 * 5


def test_a_finished_run_leaves_no_lock(two_replicas):
    run, _ = two_replicas
    assert run.summary["status"] == "ok"
    assert not list(run.path.rglob(".grangas.lock"))


def test_run_is_a_container_of_its_data_sets(two_replicas):
    run, _ = two_replicas
    assert len(run) == 3 and bool(run)
    started = run.path.parent / "started"  # a run directory before its first data set
    started.mkdir()
    (started / "config.toml").write_text((run.path / "config.toml").read_text())
    assert grangas.Run(started)  # truthy, though it has no summary.json for len() yet
    sets = list(run)
    assert len(sets) == 3
    f = run.curve("distribution/f").per_set
    for j, ds in enumerate(sets):
        assert int(ds.data_set) == j and np.array_equal(ds.distribution_f.values, f[j])
    assert run == grangas.load(run.path) == grangas.load(str(run.path) + "/")
    other = grangas.load(grangas.run(TINY, out=run.path.parent / "other", progress=False).path)
    assert run != other and run != str(run.path) and len({run, grangas.load(run.path), other}) == 2
    text = repr(run)
    assert str(run.path) in text and "N=256" in text and "data_sets=3" in text


def test_engine_repr():
    e = grangas.Engine.from_config({"system": {"n_particles": 64, "restitution": 0.7}})
    e.advance_to(0.5)
    text = repr(e)
    assert text.startswith("grangas.Engine(N=64,") and "e=0.7" in text
    assert f"collisions={e.stats['collisions']}" in text and "time=0.5" in text
