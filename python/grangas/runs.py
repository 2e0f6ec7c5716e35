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
import signal
import warnings
from pathlib import Path

from ._core import core
from .config import Config, _overrides
from .estimate import _with_estimates
from .progress import make_reporter
from . import results, tables

__all__ = ["Run", "analyze", "load", "run", "resume"]


class Run:
    """A run directory: summary, config, curves of results.h5, trajectories (docs/python.md)."""

    def __init__(self, path, exit_code=0):
        self.path = Path(path)
        self.exit_code = exit_code  # EXIT_OK, or EXIT_COLLAPSE (3): partial results
        if not (self.path / "config.toml").is_file() and self.source is None:
            raise core.InputError(f"'{self.path}' holds no run (no config.toml) and no analysis "
                                  f"(no summary.json written by grangas analyze)")

    def __repr__(self):
        return f"grangas.Run('{self.path}')"

    @property
    def source(self):
        """The run directory an ``analyze`` output measured (a Path); None for a run."""
        try:
            return Path(json.loads((self.path / "summary.json").read_text())["analysis"]["source"])
        except (OSError, ValueError, KeyError, TypeError):
            return None

    @property
    def config(self):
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
    def summary(self):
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

    def value(self, dotted, default=None):
        """A summary.json entry by its dotted key ("sonine.a2.mean"); `default` where it is
        absent or null."""
        node = self.summary
        for key in dotted.split("."):
            if not isinstance(node, dict) or key not in node:
                return default
            node = node[key]
        return default if node is None else node

    def number(self, dotted):
        """A summary.json number by its dotted key, NaN where it is absent or not a number."""
        try:
            return float(self.value(dotted))
        except (TypeError, ValueError):
            return math.nan

    @property
    def method(self):
        """What made the run: "md" (grangas run) or "dsmc" (grangas dsmc)."""
        return str(self.summary.get("method", "md")).lower()

    @property
    def restitution(self):
        return float(self.summary["restitution"])

    @property
    def volume_fraction(self):
        return float(self.summary["volume_fraction"])

    @property
    def n_particles(self):
        return int(self.summary["n_particles"])

    @property
    def box_length(self):
        return self.number("box_length")

    @property
    def data_sets(self):
        """Data sets measured (summary.json's samples)."""
        return int(self.summary.get("data_sets", self.summary.get("samples", 0)))

    def has(self, dataset):
        """True if results.h5 holds the numeric dataset `dataset` ("distribution/c")."""
        return dataset in self._numeric()

    def array(self, dataset):
        """A numeric dataset of results.h5 by its path ("correlation/parallel/mean"), float64."""
        arrays = self._numeric()
        if dataset not in arrays:
            raise KeyError(f"{self.results_file} has no dataset '{dataset}'")
        return arrays[dataset]

    def _numeric(self):
        return self._cached("results.h5", results.numeric_datasets)

    @property
    def results_file(self):
        return self.path / "results.h5"

    def curves(self):
        """Names ("group/name") of the curves in results.h5."""
        return results.curve_names(self.results_file)

    def curve(self, name):
        """A Curve(name, axis_name, axis, mean, std, per_set, count, attrs); `name` is
        "distribution/f" or, when unique, "f"."""
        return results.read_curve(self.results_file, name)

    def scalars(self):
        """The scalars of results.h5 as {"group/name": value}."""
        return results.read_scalars(self.results_file)

    def to_xarray(self):
        """Every quantity of results.h5 as one xarray.Dataset on a shared ``data_set``
        dimension (grangas.tables)."""
        return tables.to_xarray(self.results_file)

    def to_dataframe(self):
        """One row per data set: every per-data-set quantity of results.h5 (grangas.tables)."""
        return tables.to_dataframe(self.results_file)

    def universe(self, replica=None, **kwargs):
        """trajectory.h5 as an MDAnalysis Universe (reduced units kept); `replica` picks one of
        a run with run.replicas > 1 (default 0)."""
        from .trajectory import universe
        return universe(self._trajectory(replica), **kwargs)

    def trajectory(self, engine_order=False, replica=None):
        """[Snapshot] of trajectory.h5 (h5py), in id order; engine_order=True gives the
        particles in the order the run measured them (grangas.measure then repeats its sums)."""
        from .trajectory import read_frames
        return read_frames(self._trajectory(replica), engine_order)

    def to_gsd(self, path, replica=None):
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


def load(path):
    """The run in directory `path`; its config.toml and summary.json are read now, so that a
    damaged file raises InputError naming it here rather than later."""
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


def analyze(path, out=None, measure=None, **keys):
    """Re-measures the run in `path` from its stored snapshots (``grangas analyze``): `measure`
    (a dict) and keyword arguments are [measure] keys, e.g. ``analyze(d, speed_bin=0.05)``;
    results go to `out` (default <path>/analysis). Returns the Run of `out`; the same bad input
    as the CLI raises InputError with its message."""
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


def run(config=None, out=None, progress=True, threads=0, **tables):
    """Runs `config` (Config, dict, TOML path or None; keyword tables on top) into directory
    `out` (default grangas-out/<time>, as the CLI) and returns its Run."""
    threads = _threads(threads)
    cfg = Config(config, **tables)
    out = str(out) if out is not None else core.default_out_dir()
    core.check_out_dir(out)
    rc = _drive(out, lambda cb: core.run_simulation(cfg.to_toml(), out, cb, threads), progress)
    return _finish(out, rc)


def resume(path, progress=True, threads=0):
    """Continues the stopped run in `path` from its checkpoints (bit for bit) to its end."""
    threads = _threads(threads)
    rc = _drive(path, lambda cb: core.resume_simulation(str(path), cb, threads), progress)
    return _finish(str(path), rc)
