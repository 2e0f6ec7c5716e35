"""grangas.run / resume / analyze / load and the Run object: one run directory from Python.

``run(config, out=...)`` calls the run driver of ``grangas run`` (same summary.json and
results.h5 bit for bit for the same config and seed, apart from wall-clock fields). Ctrl-C (or
"interrupt kernel" in Jupyter) stops it at the next data-set boundary with a checkpoint and
raises KeyboardInterrupt; ``resume(dir)`` continues it. ``analyze(dir, ...)`` re-measures a
run from its trajectories with ``grangas analyze``'s code (run/analyze.hpp) and returns the Run
of the analysis directory (results.h5 and summary.json, no config.toml of its own).
"""
import json
import math
import os
import signal
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ._core import core
from .config import Config, _overrides
from .estimate import _with_estimates
from .progress import make_reporter
from . import results, tables

if TYPE_CHECKING:  # the types of the annotations only; imported when a method needs them
    import MDAnalysis
    import pandas
    import xarray

__all__ = ["Run", "analyze", "load", "run", "resume"]


class Run:
    """A run directory (or the output of :func:`analyze`) as Python objects.

    What ``grangas run`` wrote there: summary.json (:attr:`summary`), config.toml
    (:attr:`config`), the curves of results.h5 (:meth:`curve`, :meth:`to_xarray`,
    :meth:`to_dataframe`) and, with ``output.snapshots = true``, the trajectory
    (:meth:`trajectory`, :meth:`universe`, :meth:`to_gsd`). Files are read when asked for.

    ``len(run)`` is the number of data sets; iterating gives each data set's quantities as an
    ``xarray.Dataset`` (``run.to_xarray().isel(data_set=j)``); two Runs are equal when they
    are the same directory.

    Parameters
    ----------
    path : str or Path
        The directory.
    exit_code : int, optional
        The run's exit code: 0, or 3 (an inelastic collapse: what was measured is kept).

    Raises
    ------
    grangas.InputError
        If `path` holds neither a run (config.toml) nor an analysis (summary.json of
        ``grangas analyze``).
    """

    def __init__(self, path: "str | os.PathLike", exit_code: int = 0) -> None:
        self.path = Path(path)
        self.exit_code = exit_code  # EXIT_OK, or EXIT_COLLAPSE (3): partial results
        if not (self.path / "config.toml").is_file() and self.source is None:
            raise core.InputError(f"'{self.path}' holds no run (no config.toml) and no analysis "
                                  f"(no summary.json written by grangas analyze)")

    def __repr__(self) -> str:
        try:
            s = self.summary
            what = (f"N={s['n_particles']}, nu={s['volume_fraction']:.4g}, "
                    f"e={s['restitution']}, data_sets={self.data_sets}, "
                    f"status={s.get('status', 'ok')!r}")
        except (OSError, KeyError, TypeError, ValueError):  # not finished, or no summary
            what = "no summary.json"
        return f"grangas.Run('{self.path}', {what})"

    def __len__(self) -> int:
        """The number of data sets measured (summary.json's ``data_sets``)."""
        return self.data_sets

    def __bool__(self) -> bool:
        """Always True: a Run is a directory that exists, even with no data set yet (without
        this, ``len`` would make ``if run:`` false for a run that measured none)."""
        return True

    def __iter__(self):
        """Each data set's quantities, ``to_xarray().isel(data_set=j)`` for j = 0, 1, ..."""
        ds = self.to_xarray()
        return (ds.isel(data_set=j) for j in range(ds.sizes["data_set"]))

    def __eq__(self, other) -> bool:
        return isinstance(other, Run) and self.path.resolve() == other.path.resolve()

    def __hash__(self) -> int:
        return hash(self.path.resolve())

    @property
    def source(self) -> "Path | None":
        """The run directory an ``analyze`` output measured (a Path); None for a run."""
        try:
            return Path(json.loads((self.path / "summary.json").read_text())["analysis"]["source"])
        except (OSError, ValueError, KeyError, TypeError):
            return None

    @property
    def config(self) -> Config:
        """The run's Config; for an analysis, the run's with the measure overrides applied."""
        if (self.path / "config.toml").is_file():
            return Config(self.path / "config.toml")
        return Config.from_toml(results.read_config_text(self.results_file))

    def _trajectory(self, replica=None):
        """trajectory.h5 of this run (of the run an analysis measured); with run.replicas = R > 1
        that of replica `replica` (default 0), DIR/replica-k/trajectory.h5."""
        base = self.path if (self.path / "config.toml").is_file() else self.source
        replicas = self.config["run.replicas"]
        k = 0 if replica is None else int(replica)
        if not 0 <= k < replicas:
            raise core.InputError(f"replica = {k}: the run in '{base}' has replicas 0 to "
                                  f"{replicas - 1}")
        path = base / (f"replica-{k}" if replicas > 1 else "") / "trajectory.h5"
        if not path.is_file():
            raise core.InputError(f"'{base}' holds no {path.relative_to(base)} (run with "
                                  f"output.snapshots = true)")
        return path

    @property
    def summary(self) -> dict:
        """summary.json as a dict (read again when the file changes); every entry with a mean
        and an error (``summary["sonine"]["a2"]``) is an :class:`Estimate`: that dict, and a
        number that prints as ``0.0383 ± 0.0021``."""
        return self._cached("summary.json", lambda p: _with_estimates(_read_json(p)))

    def _cached(self, name, read):
        """read(path) of a file of the run, kept until the file's size or time changes."""
        f = self.path / name
        st = f.stat()
        key = (name, st.st_mtime_ns, st.st_size)
        cache = self.__dict__.setdefault("_cache", {})
        if key not in cache:
            for k in [k for k in cache if k[0] == name]:
                del cache[k]
            cache[key] = read(f)
        return cache[key]

    def value(self, dotted: str, default=None) -> object:
        """A summary.json entry by its dotted key ("sonine.a2.mean"); `default` where it is
        absent or null."""
        node = self.summary
        for key in dotted.split("."):
            if not isinstance(node, dict) or key not in node:
                return default
            node = node[key]
        return default if node is None else node

    def number(self, dotted: str) -> float:
        """A summary.json number by its dotted key, NaN where it is absent or not a number."""
        try:
            return float(self.value(dotted))
        except (TypeError, ValueError):
            return math.nan

    @property
    def method(self) -> str:
        """What made the run: "md" (grangas run) or "dsmc" (grangas dsmc)."""
        return str(self.summary.get("method", "md")).lower()

    @property
    def restitution(self) -> float:
        """e of the run."""
        return float(self.summary["restitution"])

    @property
    def volume_fraction(self) -> float:
        """nu of the run."""
        return float(self.summary["volume_fraction"])

    @property
    def n_particles(self) -> int:
        """N of the run."""
        return int(self.summary["n_particles"])

    @property
    def box_length(self) -> float:
        """L of the run (sigma); NaN where summary.json has none."""
        return self.number("box_length")

    @property
    def data_sets(self) -> int:
        """Data sets measured (summary.json's samples)."""
        return int(self.summary.get("data_sets", self.summary.get("samples", 0)))

    def has(self, dataset: str) -> bool:
        """True if results.h5 holds the numeric dataset `dataset` ("distribution/c")."""
        return dataset in self._numeric()

    def array(self, dataset: str) -> np.ndarray:
        """A numeric dataset of results.h5 by its path ("correlation/parallel/mean"), float64."""
        arrays = self._numeric()
        if dataset not in arrays:
            raise KeyError(f"{self.results_file} has no dataset '{dataset}'")
        return arrays[dataset]

    def _numeric(self):
        return self._cached("results.h5", results.numeric_datasets)

    @property
    def results_file(self) -> Path:
        """The path of the run's results.h5."""
        return self.path / "results.h5"

    def curves(self) -> list:
        """Names ("group/name") of the curves in results.h5."""
        return results.curve_names(self.results_file)

    def curve(self, name: str) -> results.Curve:
        """One curve of results.h5.

        Parameters
        ----------
        name : str
            "group/name" ("distribution/f") or, when unique, "f".

        Returns
        -------
        Curve
            ``Curve(name, axis_name, axis, mean, std, per_set, count, attrs)``: numpy arrays,
            ``per_set`` [data sets x axis], ``std`` the sample std over data sets (the
            paper's error bars), ``attrs`` with ``quantity``, ``units``, ``equation``.

        Raises
        ------
        KeyError
            For a name results.h5 does not hold (the message lists the curves).
        grangas.InputError
            For a missing, truncated or damaged results.h5, naming it.
        """
        return results.read_curve(self.results_file, name)

    def scalars(self) -> dict:
        """The scalars of results.h5 as {"group/name": value}."""
        return results.read_scalars(self.results_file)

    def to_xarray(self) -> "xarray.Dataset":
        """Every quantity of results.h5 as one xarray.Dataset on a shared ``data_set``
        dimension (grangas.tables)."""
        return tables.to_xarray(self.results_file)

    def to_dataframe(self) -> "pandas.DataFrame":
        """One row per data set: every per-data-set quantity of results.h5 (grangas.tables)."""
        return tables.to_dataframe(self.results_file)

    def universe(self, replica: "int | None" = None, **kwargs) -> "MDAnalysis.Universe":
        """trajectory.h5 as an MDAnalysis Universe (reduced units kept); `replica` picks one of
        a run with run.replicas > 1 (default 0)."""
        from .trajectory import universe
        return universe(self._trajectory(replica), **kwargs)

    def trajectory(self, engine_order: bool = False, replica: "int | None" = None) -> list:
        """[Snapshot] of trajectory.h5 (h5py), in id order; engine_order=True gives the
        particles in the order the run measured them (grangas.measure then repeats its sums)."""
        from .trajectory import read_frames
        return read_frames(self._trajectory(replica), engine_order)

    def to_gsd(self, path: "str | os.PathLike", replica: "int | None" = None) -> "str | os.PathLike":
        """Writes trajectory.h5 as a GSD file (HOOMD-blue, OVITO) and returns its path."""
        from .trajectory import write_gsd
        return write_gsd(self._trajectory(replica), path)


def _read_json(path):
    """The JSON file `path` as a dict; InputError naming it if it cannot be read or parsed."""
    try:
        value = json.loads(Path(path).read_text())
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise core.InputError(f"'{path}' cannot be read as JSON (damaged or truncated?): "
                              f"{_one_line(e)}") from None
    if not isinstance(value, dict):
        raise core.InputError(f"'{path}' holds no JSON object")
    return value


def _one_line(e):
    return " ".join(str(e).split()) or type(e).__name__


def load(path: "str | os.PathLike") -> Run:
    """The run (or analysis) in directory `path`.

    Its config.toml and summary.json are read now, so that a damaged file raises
    ``grangas.InputError`` naming it here rather than later.

    Parameters
    ----------
    path : str or Path
        A directory written by ``grangas run``, ``grangas dsmc``, ``grangas analyze`` or
        :func:`run`.

    Returns
    -------
    Run
    """
    r = Run(path)
    if (r.path / "config.toml").is_file():
        r.config  # noqa: B018 -- parses it: InputError with the CLI's message
    if (r.path / "summary.json").exists():
        r.summary  # noqa: B018
    return r


def _threads(threads):
    """threads as the CLI's --threads takes it (1 to 256), or 0 for engine.threads."""
    if isinstance(threads, bool) or not isinstance(threads, int) or not 0 <= threads <= 256:
        raise core.InputError(f"threads = {threads!r}: must be an integer from 1 to 256, or 0 for "
                              f"the config's engine.threads (as the CLI's --threads)")
    return threads


def analyze(path: "str | os.PathLike", out: "str | os.PathLike | None" = None,
            measure: "dict | None" = None, **keys) -> Run:
    """Re-measures a run from its stored snapshots, as ``grangas analyze`` does.

    Parameters
    ----------
    path : str or Path
        A run written with ``output.snapshots = true``.
    out : str or Path, optional
        Where the analysis goes (default ``<path>/analysis``).
    measure : dict, optional
        [measure] keys to change (docs/config.md).
    **keys
        More [measure] keys, e.g. ``analyze(d, speed_bin=0.05)``.

    Returns
    -------
    Run
        The Run of `out` (results.h5 and summary.json; ``.source`` is `path`).

    Raises
    ------
    grangas.InputError
        For the same bad input as the CLI, with its message.
    """
    sets = _overrides({"measure": dict(measure or {}) | keys})
    return Run(core.analyze_run(str(path), "" if out is None else str(out), sets))


def _interrupted(out):
    return KeyboardInterrupt(f"interrupted: checkpoint written in '{out}'; continue with "
                             f"grangas.resume('{out}')")


def _drive(out, call, progress):
    """Runs call(report) -> (exit code, interrupted); a KeyboardInterrupt raised inside the
    progress callback arrives here after the run has written its checkpoint."""
    report, close = make_reporter(progress)
    try:
        rc, interrupted = call(report)
    except KeyboardInterrupt:
        raise _interrupted(out) from None
    finally:
        close()
    if interrupted or rc == core.EXIT_SIGNAL_BASE + signal.SIGINT:
        raise _interrupted(out)
    return rc


def _finish(out, rc):
    if rc == core.EXIT_COLLAPSE:
        warnings.warn(f"'{out}': inelastic collapse the guard could not stop; what was "
                      f"measured is kept (summary.json)", RuntimeWarning, stacklevel=3)
    elif rc != core.EXIT_OK:
        raise RuntimeError(f"run in '{out}' stopped with exit code {rc}")
    return Run(out, rc)


def run(config: "Config | dict | str | os.PathLike | None" = None,
        out: "str | os.PathLike | None" = None, progress=True, threads: int = 0,
        **tables) -> Run:
    """Runs a simulation with the run driver of ``grangas run`` and returns its Run.

    The same config and seed give the CLI's summary.json and results.h5 bit for bit (apart
    from wall-clock fields). Ctrl-C (or "interrupt kernel") stops it at its next boundary
    with a checkpoint and raises KeyboardInterrupt naming the directory; :func:`resume`
    continues it.

    Parameters
    ----------
    config : Config, dict, path or None, optional
        The configuration (as :class:`Config` takes it); None for the defaults.
    out : str or Path, optional
        The run directory (default ``grangas-out/<time>``, as the CLI); it must not hold a
        run.
    progress : bool or callable, optional
        True: a tqdm bar (a widget in Jupyter); False: nothing; or a callable
        ``progress(done, total, status)``, called from the calling thread at every
        equilibration stage and data set (a cooling run: every sample) and every
        ``output.progress_seconds`` inside an interval. ``total`` is the number of replicas
        (``run.replicas``) and ``done`` the sum of the replicas' finished fractions of their
        work, so 0 <= done <= total, done never decreases and ends equal to total;
        ``status`` is text such as ``"equilibrating"`` or ``"T = 0.9539"``.
    threads : int, optional
        What the CLI's ``--threads`` takes (1 to 256), or 0 for the config's
        ``engine.threads``.
    **tables : dict
        Config tables on top of `config`, e.g. ``system={"restitution": 0.3}``.

    Returns
    -------
    Run
        The finished run (``exit_code`` 3 after an inelastic collapse, with a
        RuntimeWarning: what was measured is kept).

    Raises
    ------
    grangas.InputError
        For bad input, with the CLI's message.
    KeyboardInterrupt
        After Ctrl-C, once the checkpoint is written.
    """
    threads = _threads(threads)
    cfg = Config(config, **tables)
    out = str(out) if out is not None else core.default_out_dir()
    core.check_out_dir(out)
    rc = _drive(out, lambda cb: core.run_simulation(cfg.to_toml(), out, cb, threads), progress)
    return _finish(out, rc)


def resume(path: "str | os.PathLike", progress=True, threads: int = 0) -> Run:
    """Continues the stopped run in `path` from its checkpoints to its end, bit for bit as if
    it had not stopped; `progress` and `threads` as in :func:`run`. Returns its Run."""
    threads = _threads(threads)
    rc = _drive(path, lambda cb: core.resume_simulation(str(path), cb, threads), progress)
    return _finish(str(path), rc)


def __dir__():
    return __all__
