"""Operations of a :class:`grangas.Simulation`: triggers, writers, the logger and analyzers.

An operation acts at the times its trigger names: :class:`Periodic` (every `period` mean
collision times tau) or :class:`DataSets` (the run's data-set times, as ``grangas run`` takes
them). The Simulation advances the engine exactly to each such time, so an operation sees the
state at that time and, with a :class:`DataSets` trigger after ``Simulation.equilibrate()``, the
state ``grangas run`` measured at its data set.

Writers use the run's own C++ writers (``io/h5md.hpp``, ``io/xyz_dump.hpp``) through
``grangas._grangas``; GSD is written with the ``gsd`` package as ``Run.to_gsd`` writes it. Every
file is written as ``<path>.part`` and published (fsync, rename) at the end of every
``Simulation.run()``, so it is complete between runs and grows over many.
"""
import math
import os

import numpy as np

from ._core import InputError, core

__all__ = ["Periodic", "DataSets", "Operation", "Logger", "Analyzer", "Sampler", "H5MD", "GSD",
           "XYZ", "LAMMPS"]


class Periodic:
    """Fires at the absolute times ``(phase + j period) tau``, j an integer.

    Parameters
    ----------
    period : float
        The interval in mean collision times tau (the Enskog tau of the plan, the unit of
        ``run.data_set_interval``); > 0.
    phase : float, optional
        The offset in tau (default 0).
    """

    def __init__(self, period: float, phase: float = 0.0) -> None:
        self.period, self.phase = float(period), float(phase)
        if not (math.isfinite(self.period) and self.period > 0 and math.isfinite(self.phase)):
            raise InputError(f"Periodic(period = {period!r}, phase = {phase!r}): the period "
                             f"must be a finite number of collision times > 0")

    def next_time(self, sim: "Simulation", after: float) -> float:
        """The first time of this trigger strictly after `after` (engine time units)."""
        tau = sim.tau
        j = math.floor((after / tau - self.phase) / self.period)
        while (self.phase + j * self.period) * tau > after:  # floor's rounding, either way
            j -= 1
        while (self.phase + j * self.period) * tau <= after:
            j += 1
        return (self.phase + j * self.period) * tau

    def __repr__(self) -> str:
        return f"grangas.Periodic(period={self.period!r}, phase={self.phase!r})"


class DataSets:
    """Fires at the run's data-set times: data set k (k = 0, 1, ...) at ``t_start + (k + 1)
    dt`` plus a shift of up to one kick interval drawn from the seed (``run/replica.hpp``,
    ``data_set_time``; docs/measurements.md), where ``t_start`` is the end of
    ``Simulation.equilibrate()`` (or the Simulation's start) and dt is
    ``run.data_set_interval``: the times at which ``grangas run`` measures."""

    def next_time(self, sim: "Simulation", after: float) -> float:
        """The first data-set time strictly after `after` (engine time units)."""
        return sim._data_set_after(after)

    def __repr__(self) -> str:
        return "grangas.DataSets()"


def as_trigger(trigger: "Periodic | DataSets | float") -> "Periodic | DataSets":
    """A trigger as given, or Periodic(trigger) for a number of collision times."""
    if hasattr(trigger, "next_time"):
        return trigger
    return Periodic(trigger)


class Operation:
    """The base of every operation: a trigger and the hooks a Simulation calls.

    Subclasses implement ``act(sim)``; ``begin(sim)`` runs when the operation is attached and
    when ``Simulation.equilibrate()`` ends (the measurement starts), ``end_run(sim)`` at the end
    of every ``Simulation.run()``.
    """

    def __init__(self, trigger: "Periodic | DataSets | float") -> None:
        self.trigger = as_trigger(trigger)

    def begin(self, sim: "Simulation") -> None:
        """The measurement (re)starts now."""

    def act(self, sim: "Simulation") -> None:  # pragma: no cover - abstract
        """Acts on the Simulation's state at one of the trigger's times."""
        raise NotImplementedError

    def end_run(self, sim: "Simulation") -> None:
        """A ``Simulation.run()`` ends (or is interrupted)."""


class Logger(Operation):
    """A table of the thermodynamic scalars of every interval between two of its times.

    Each row is what ``grangas run`` stores per data set (``run/thermo.hpp``): ``time``,
    ``temperature`` (Eq. 6 at that time, mean velocity removed), ``mean_temperature`` (the time
    average over the interval, from the kinetic-energy integral), ``collision_frequency`` and
    ``collision_frequency_fast`` (collisions per particle per unit time), ``pressure`` (Z = p /
    (n T) from the collisional virial), ``injected_rate`` and ``dissipated_rate`` (energy per
    particle per unit time), ``momentum`` (the magnitude of the total momentum),
    ``guarded_fraction`` and ``tc_fraction``; plus ``collisions`` (cumulative) and
    ``noise_strength`` (F of Eq. 3). The first interval starts when the logger is attached or
    when ``Simulation.equilibrate()`` ends.

    Parameters
    ----------
    trigger : Periodic, DataSets or float
        When to log; a number is ``Periodic(number)`` (mean collision times).
    """

    def __init__(self, trigger: "Periodic | DataSets | float" = 1.0) -> None:
        super().__init__(trigger)
        self.rows = []
        self._mark = None

    def begin(self, sim: "Simulation") -> None:
        self._mark = (sim._engine._e.counters(), sim.time)

    def act(self, sim: "Simulation") -> None:
        counters, t0 = self._mark
        row = core.thermo_since(counters, t0, sim._engine._e)
        row["collisions"] = sim._engine.stats["collisions"]
        row["noise_strength"] = sim._engine.noise_strength
        self.rows.append(row)
        self._mark = (sim._engine._e.counters(), sim.time)

    def __len__(self) -> int:
        """The number of rows logged."""
        return len(self.rows)

    def __getitem__(self, name: str) -> np.ndarray:
        """One column as a numpy array: ``logger["temperature"]``."""
        return np.array([r[name] for r in self.rows])

    def to_dataframe(self) -> "pandas.DataFrame":
        """The table as a pandas DataFrame, one row per logged interval."""
        import pandas as pd
        return pd.DataFrame(self.rows)

    def __repr__(self) -> str:
        return f"grangas.Logger({self.trigger!r}, rows={len(self.rows)})"


class Analyzer(Operation):
    """Calls ``function(state)`` with the Simulation's :class:`grangas.State` at every time of
    the trigger and keeps what it returns in ``results`` (and the times in ``times``).

    Parameters
    ----------
    function : callable
        Receives the State; its return value is appended to ``results``.
    trigger : Periodic, DataSets or float
        When to call it.
    """

    def __init__(self, function: "Callable[[State], Any]",
                 trigger: "Periodic | DataSets | float" = 1.0) -> None:
        super().__init__(trigger)
        self.function = function
        self.results, self.times = [], []

    def act(self, sim: "Simulation") -> None:
        self.results.append(self.function(sim.state))
        self.times.append(sim.time)

    def __repr__(self) -> str:
        return f"grangas.Analyzer({self.function!r}, {self.trigger!r})"


class Sampler(Operation):
    """The run's samplers (``measure/sampler.hpp``: f(c), g(c) of Eq. 18, a_k of Eqs. 20-21,
    tails, velocity correlations of Eq. 25) fed with the state at every time of the trigger.

    With a :class:`DataSets` trigger after ``Simulation.equilibrate()`` the data sets are those
    of ``grangas run``, in the engine's order, so the numbers are the run's.

    Parameters
    ----------
    trigger : Periodic, DataSets or float
        When to take a data set (default: the run's data-set times).
    measure : dict, optional
        [measure] settings over the Simulation's (``{"speed_bin": 0.05}``).
    """

    def __init__(self, trigger: "Periodic | DataSets | float | None" = None,
                 measure: "dict | None" = None) -> None:
        super().__init__(DataSets() if trigger is None else trigger)
        self.measure = dict(measure or {})
        self._sampler, self._toml = None, None

    def begin(self, sim: "Simulation") -> None:
        if self._sampler is None:
            cfg = sim.config.replace(measure=self.measure)
            self._toml = cfg.to_toml()
            self._sampler = core.Sampler(self._toml, sim.box_length)

    def act(self, sim: "Simulation") -> None:
        self._sampler.add(sim._engine._e)

    @property
    def data_sets(self) -> int:
        """The number of data sets taken."""
        return 0 if self._sampler is None else self._sampler.data_sets

    def summary(self) -> dict:
        """The measurement part of summary.json (means and standard deviations over the data
        sets: temperature, sonine, tail, correlation, ...) as a dict."""
        import json
        if self._sampler is None:
            raise InputError("Sampler.summary(): the sampler is not attached to a Simulation")
        return json.loads(self._sampler.summary_json())

    def save(self, path: "str | os.PathLike") -> "str | os.PathLike":
        """Writes the curves and per-set values as ``results.h5`` (format of docs/measurements
        .md) to `path`, atomically."""
        if self._sampler is None:
            raise InputError("Sampler.save(): the sampler is not attached to a Simulation")
        self._sampler.write_results(os.fspath(path), self._toml)
        return path

    def __repr__(self) -> str:
        return f"grangas.Sampler({self.trigger!r}, data_sets={self.data_sets})"


class _TrajectoryWriter(Operation):
    """A trajectory file of the run's own C++ writer (grangas._grangas.TrajectoryWriter)."""

    format = None

    def __init__(self, path: "str | os.PathLike",
                 trigger: "Periodic | DataSets | float | None" = None) -> None:
        super().__init__(DataSets() if trigger is None else trigger)
        self.path = os.fspath(path)
        self._w = None

    def begin(self, sim: "Simulation") -> None:
        if self._w is None:
            self._w = core.TrajectoryWriter(self.path, self.format, sim.box_length,
                                            sim.n_particles, sim.config.to_toml())

    def act(self, sim: "Simulation") -> None:
        self._w.append(sim._engine._e, self._w.frames)

    def end_run(self, sim: "Simulation") -> None:
        if self._w is not None:
            self._w.close()

    @property
    def frames(self) -> int:
        """The number of frames written."""
        return 0 if self._w is None else self._w.frames

    def __repr__(self) -> str:
        return f"grangas.{type(self).__name__}({self.path!r}, {self.trigger!r})"


class H5MD(_TrajectoryWriter):
    """Writes positions and velocities as H5MD 1.1 (``trajectory.h5``'s format: MDAnalysis,
    ``grangas analyze``), particles in id order, with the engine order of every frame.

    Parameters
    ----------
    path : str or os.PathLike
        The file (written as ``path.part``, published at the end of every run).
    trigger : Periodic, DataSets or float
        When to write a frame (default: the run's data-set times).
    """

    format = "h5md"


class XYZ(_TrajectoryWriter):
    """Writes extended XYZ frames (OVITO, ASE): ``Lattice``, positions, masses and momenta
    (docs/formats.md). Parameters as :class:`H5MD`."""

    format = "extxyz"


class LAMMPS(_TrajectoryWriter):
    """Writes a LAMMPS text dump (OVITO, MDAnalysis): id, type, x, y, z, vx, vy, vz, radius and
    the time as column v_time (docs/formats.md). Parameters as :class:`H5MD`."""

    format = "lammps"


class GSD(Operation):
    """Writes GSD frames for HOOMD-blue and OVITO during the run, as ``Run.to_gsd`` converts a
    trajectory: the box centred on the origin, one type "A", diameter and mass 1, positions and
    velocities in float32, the time as the log entry ``grangas/time`` (float64) and the frame
    index as the step.

    Parameters
    ----------
    path : str or os.PathLike
        The file (written as ``path.part``, published at the end of every run).
    trigger : Periodic, DataSets or float
        When to write a frame (default: the run's data-set times).
    """

    def __init__(self, path: "str | os.PathLike",
                 trigger: "Periodic | DataSets | float | None" = None) -> None:
        super().__init__(DataSets() if trigger is None else trigger)
        self.path = os.fspath(path)
        self.frames = 0
        self._f = None

    def act(self, sim: "Simulation") -> None:
        from .trajectory import gsd_frame, gsd_open
        part = self.path + ".part"
        if self._f is None:
            if self.frames and not os.path.exists(part):
                os.replace(self.path, part)  # continue the published file
            self._f = gsd_open(part, append=self.frames > 0)
        self._f.append(gsd_frame(self.frames, sim.state.get_snapshot()))
        self.frames += 1

    def end_run(self, sim: "Simulation") -> None:
        if self._f is not None:
            self._f.close()
            self._f = None
            core.publish_file(self.path + ".part", self.path)

    def __repr__(self) -> str:
        return f"grangas.GSD({self.path!r}, {self.trigger!r})"


def __dir__():
    return __all__
