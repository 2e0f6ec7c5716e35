"""grangas.Simulation: a run you drive step by step, with operations attached (docs/python.md).

    sim = grangas.Simulation("run.toml")            # replica 0 of the run, at t = 0
    sim.operations += [grangas.GSD("traj.gsd"), log := grangas.Logger(grangas.DataSets())]
    sim.equilibrate()                                # the paper's protocol, as `grangas run`
    sim.run(data_sets=10); sim.run(time=50.0)        # again and again; time in tau
    log.to_dataframe(); sim.save("sim.ckpt")

It calls the run driver's own pieces (python/grangas/_grangas: the engine built as
``run_replica`` builds it, ``equilibrate_stage``, ``data_set_time``, ``thermo_between``, the
samplers and writers), so with the same config and seed the equilibration, the data-set states,
the per-set thermodynamics and the samplers' numbers are those of ``grangas run`` bit for bit.
"""
import json
import math
import os

import numpy as np

from ._core import InputError, core
from .config import Config
from .engine import Engine, Snapshot
from .operations import DataSets, Operation

__all__ = ["Simulation", "State", "Operations"]

_PROTOCOL = "grangas.Simulation/1"  # the checkpoint's protocol state, a JSON object


class State:
    """The state of a :class:`Simulation`: particles, time and counters (``sim.state``).

    Positions and velocities are (N, 3) float64 arrays in id order, in units of sigma and
    sigma / (sigma sqrt(m/T0)); times in sigma sqrt(m/T0).
    """

    def __init__(self, sim: "Simulation") -> None:
        self._sim = sim

    def get_snapshot(self) -> Snapshot:
        """The particles now: ``Snapshot(positions, velocities, ids, time, box_length)`` in id
        order, positions wrapped into [0, L). After an interrupted ``run()`` the particles are
        those of the interrupted moment, each brought to ``time``."""
        return self._sim._engine.snapshot()

    def set_snapshot(self, snapshot: "Snapshot | tuple") -> None:
        """Replaces positions and velocities; the clock, the kick step, F and the counters go on.

        Parameters
        ----------
        snapshot : Snapshot or (positions, velocities)
            (N, 3) arrays in id order for the Simulation's N; a Snapshot's ``box_length`` must
            be the Simulation's L. Positions outside [0, L) are wrapped into the box.

        Raises
        ------
        InputError
            A state ``system.initial`` would refuse (``io/particle_check.hpp``: NaN or infinite
            values, two spheres closer than sigma = 1, also across the periodic boundary), a
            wrong N or another box; the message names the particle and the value. The
            Simulation is unchanged then.
        """
        self._sim._set_snapshot(snapshot)

    @property
    def time(self) -> float:
        """The engine's time in sigma sqrt(m/T0)."""
        return self._sim.time

    @property
    def n_particles(self) -> int:
        """N."""
        return self._sim.n_particles

    @property
    def box_length(self) -> float:
        """L in sigma."""
        return self._sim.box_length

    @property
    def stats(self) -> dict:
        """The engine's cumulative counters (collisions, kicks, energies, virial, ...)."""
        return self._sim._engine.stats

    def kinetic_energy(self) -> float:
        """The total kinetic energy sum m v^2 / 2 now."""
        return self._sim._engine.kinetic_energy()

    def momentum(self) -> np.ndarray:
        """The total momentum sum m v now (a 3-vector)."""
        return self._sim._engine.momentum()

    def temperature(self) -> float:
        """T of Eq. 6 now (variance per component about the mean velocity)."""
        return self._sim._engine.temperature()

    def __repr__(self) -> str:
        return f"grangas.State(N={self.n_particles}, t={self.time:.6g})"


class Operations:
    """The operations attached to a Simulation, in the order they act at a common time."""

    def __init__(self, sim: "Simulation") -> None:
        self._sim, self._ops = sim, []

    def append(self, op: Operation) -> None:
        """Attaches `op` (a Logger, Analyzer, Sampler or writer); it starts acting now."""
        if not isinstance(op, Operation):
            raise TypeError(f"an operation of grangas (Logger, GSD, ...), not "
                            f"{type(op).__name__}")
        self._ops.append(op)
        op.begin(self._sim)

    def extend(self, ops: "Iterable[Operation]") -> None:
        """Attaches each of `ops`."""
        for op in ops:
            self.append(op)

    def __iadd__(self, ops: "Operation | Iterable[Operation]") -> "Operations":
        self.extend([ops] if isinstance(ops, Operation) else ops)
        return self

    def remove(self, op: Operation) -> None:
        """Detaches `op` (its file is published first)."""
        self._ops.remove(op)
        op.end_run(self._sim)

    def __iter__(self) -> "Iterator[Operation]":
        """The operations in the order they act."""
        return iter(list(self._ops))

    def __len__(self) -> int:
        """The number of operations attached."""
        return len(self._ops)

    def __getitem__(self, k: int) -> Operation:
        return self._ops[k]

    def __repr__(self) -> str:
        return f"grangas.Operations({self._ops!r})"


class Simulation:
    """Replica 0 of the run of `config`, advanced by calls of :meth:`run`.

    Parameters
    ----------
    config : Config, dict, str or os.PathLike, optional
        The run's configuration (a Config, a dict of tables, or a TOML file); keyword tables go
        on top, as for :class:`grangas.Config`.

    Notes
    -----
    The engine starts from the run's initial state (fcc lattice and Maxwellian velocities of
    the seed, or ``system.initial``) with the run's parameters (``engine_params`` of the plan:
    restitution, collapse guard, white-noise kicks of F, Eq. 3). Replica 0's seed is
    ``run.seed`` when ``run.replicas`` = 1. Times: ``sim.time`` is in sigma sqrt(m/T0), the
    durations of :meth:`run` and the periods of triggers in mean collision times tau
    (``sim.tau``, the Enskog tau of the plan: the unit of the config's intervals).

    Every run ends synchronised at its end (all particles at that time, as
    ``Engine.advance_to`` leaves them) and stops the engine at every time an operation acts.
    ``run(time=a); run(time=b)`` therefore equals ``run(time=a + b)`` bit for bit when the
    split time is one at which the engine stops anyway: a time of an attached operation, a
    kick time with global kicks (every particle is brought to each kick), or a multiple of the
    engine's re-sort interval 2 tau with forcing. At any other split, the
    extra synchronisation rounds the positions differently (r + v (t2 - t1) + v (t3 - t2)
    against r + v (t3 - t1), ~1e-16), and since hard-sphere dynamics is chaotic the later
    numbers are statistically, not bitwise, the same.
    """

    def __init__(self, config: "Config | dict | str | os.PathLike | None" = None, /,
                 **tables: dict) -> None:
        cfg = config if isinstance(config, Config) and not tables else Config(config, **tables)
        seed = core.replica_seed(cfg["run.seed"], 0, cfg["run.replicas"])
        self._setup(cfg, seed, core.run_engine(cfg.to_toml()), core.Equilibration(cfg.to_toml()))
        self._start = self._engine._e.counters()

    def _setup(self, cfg, seed, core_engine, equilibration, pending=None):
        self.config = cfg
        self.seed = seed  # replica 0's seed (replica_seed of run.seed)
        self._engine = Engine._wrap(cfg.replace(run={"seed": seed}), core_engine, pending)
        self._eq = equilibration
        self.plan = cfg.plan()
        self.tau = self.plan["collision_time"]
        self._measuring = False  # equilibrate() has finished
        self._t_start = self._engine.time
        self._sets = 0  # data-set times reached since t_start
        self._fired = self._engine.time  # operations have acted at every time up to this
        self.state = State(self)
        self.operations = Operations(self)

    # --- the clock --------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """The engine's time in sigma sqrt(m/T0)."""
        return self._engine.time

    @property
    def n_particles(self) -> int:
        """N."""
        return len(self._engine)

    @property
    def box_length(self) -> float:
        """L in sigma."""
        return self._engine.box_length

    @property
    def noise_strength(self) -> float:
        """F of Eq. 3 in use (refined by :meth:`equilibrate` unless ``forcing.refine`` is
        false)."""
        return self._engine.noise_strength

    @property
    def engine(self) -> Engine:
        """The :class:`grangas.Engine` this Simulation advances."""
        return self._engine

    @property
    def equilibration(self) -> dict:
        """The equilibration's outcome: strength F, temperature and drift of its last stage,
        drift allowed, steady, stages done (run/equilibrate.hpp)."""
        return self._eq.result

    @property
    def t_start(self) -> float:
        """Where the measurement starts: the end of :meth:`equilibrate`, else the start."""
        return self._t_start

    @property
    def data_sets(self) -> int:
        """The data-set times reached since :attr:`t_start`."""
        return self._sets

    def data_set_time(self, k: int) -> float:
        """The time of data set k (0-based) from :attr:`t_start`: ``grangas run``'s
        ``data_set_time`` (k + 1 intervals on, shifted off the kick phase)."""
        return core.data_set_time(self.config.to_toml(), self.seed, self._t_start, int(k))

    def _data_set_after(self, after):
        k = self._sets
        while self.data_set_time(k) <= after:
            k += 1
        while k > 0 and self.data_set_time(k - 1) > after:
            k -= 1
        return self.data_set_time(k)

    # --- running ----------------------------------------------------------------------------
    def equilibrate(self) -> dict:
        """Runs the paper's equilibration as ``grangas run`` does (run/equilibrate.hpp): stages
        of ``run.equilibration`` / 5 collision times, refining F toward ``forcing.temperature``
        (steady T scales as F^(2/3), Eq. 4) unless ``forcing.refine`` is false, then extra
        stages while T still drifts. The measurement starts at its end: :attr:`t_start`, the
        data-set times and the operations' intervals count from there.

        Operations do not act during the equilibration. Returns :attr:`equilibration`. Ctrl-C
        raises KeyboardInterrupt inside a stage; calling again continues it.
        """
        while not self._eq.done:
            self._eq.stage(self._engine._e)
        self._begin_measuring()
        return self.equilibration

    def _begin_measuring(self):
        self._measuring = True
        self._t_start = self._fired = self.time
        self._sets = 0
        self._start = self._engine._e.counters()
        for op in self.operations:
            op.begin(self)

    def run(self, time: "float | None" = None, collisions: "int | None" = None,
            data_sets: "int | None" = None) -> "Simulation":
        """Advances the simulation; the operations act at their times on the way.

        Give exactly one of:

        Parameters
        ----------
        time : float, optional
            A duration in mean collision times tau. An end within 1e-9 tau of an operation's
            time is that time (so ``run(time=P)`` lands on a period P).
        collisions : int, optional
            At least this many more pair collisions: the run stops at the first time at which
            they are done, advancing in steps sized by the collision rate measured so far
            (each step is one more synchronisation, deterministic for the same calls).
        data_sets : int, optional
            Up to and including the next `data_sets` data-set times (:meth:`data_set_time`).

        Raises
        ------
        KeyboardInterrupt
            Ctrl-C stops the engine within about 10 ms plus 2^14 events, between events, the
            state consistent (``state.get_snapshot()`` gives it; :meth:`save` saves it). The
            next ``run`` first completes the step it stopped in, then runs what it is asked.
        """
        given = [x is not None for x in (time, collisions, data_sets)]
        if sum(given) != 1:
            raise InputError("Simulation.run: give exactly one of time=, collisions=, "
                             "data_sets=")
        try:
            self._complete_step()
            if time is not None:
                d = float(time)
                if not (math.isfinite(d) and d >= 0):
                    raise InputError(f"Simulation.run(time = {time!r}): must be a finite "
                                     f"number of collision times >= 0")
                self._run_to(self._snap(self.time + d * self.tau))
            elif data_sets is not None:
                m = int(data_sets)
                if m < 0 or m != data_sets:
                    raise InputError(f"Simulation.run(data_sets = {data_sets!r}): must be an "
                                     f"integer >= 0")
                if m:
                    self._run_to(self.data_set_time(self._sets + m - 1))
            else:
                self._run_collisions(collisions)
        finally:
            for op in self.operations:
                op.end_run(self)
        return self

    def _complete_step(self):
        """After an interrupted run: the engine finishes the advance it was stopped in."""
        pending = self._engine._pending
        if pending is not None:
            self._engine.advance_to(pending)
            self._run_to(pending)  # the operations due at its end

    def _snap(self, end):
        eps = max(1e-9 * self.tau, 1e-13 * abs(end))
        for op in self.operations:
            t = op.trigger.next_time(self, end - eps)
            if abs(t - end) <= eps:
                return t
        return end

    def _run_to(self, end):
        while True:
            due = [(op.trigger.next_time(self, self._fired), op) for op in self.operations]
            nxt = min((t for t, _ in due), default=math.inf)
            target = min(nxt, end)
            if target > self.time or self._engine._pending is not None:
                self._engine.advance_to(target)
            while self.data_set_time(self._sets) <= self.time:
                self._sets += 1
            if nxt <= end:
                for t, op in due:
                    if t == nxt:
                        op.act(self)
                self._fired = nxt
            if target >= end:
                self._fired = max(self._fired, end)
                return

    def _run_collisions(self, collisions):
        n = int(collisions)
        if n < 0 or n != collisions:
            raise InputError(f"Simulation.run(collisions = {collisions!r}): must be an integer "
                             f">= 0")
        target = self._engine.stats["collisions"] + n
        rate = self.n_particles / (2.0 * self.tau)  # Enskog: N/2 collisions per tau
        done = self._engine.stats["collisions"]
        while done < target:
            t0, c0 = self.time, done
            self._run_to(self._snap(self.time + (target - done) / rate))
            done = self._engine.stats["collisions"]
            # The rate of this step sizes the next; none at all (a frozen gas) doubles the step.
            rate = (done - c0) / (self.time - t0) if done > c0 else 0.5 * rate

    # --- state ------------------------------------------------------------------------------
    def _set_snapshot(self, snapshot):
        if isinstance(snapshot, Snapshot) or hasattr(snapshot, "positions"):
            pos, vel = snapshot.positions, snapshot.velocities
            box = getattr(snapshot, "box_length", None)
        else:
            pos, vel = snapshot
            box = None
        if box is not None and float(box) != self.box_length:
            raise InputError(f"set_snapshot: box_length = {box!r} is not the Simulation's "
                             f"L = {self.box_length!r}")
        pos = np.ascontiguousarray(pos, dtype=float)
        vel = np.ascontiguousarray(vel, dtype=float)
        if pos.ndim == 2 and len(pos) != self.n_particles:
            raise InputError(f"set_snapshot: {len(pos)} positions for the Simulation's "
                             f"N = {self.n_particles}")
        old = self._engine
        e = core.Engine(old.config.to_toml(), pos, vel, old.time, old.kick_step)  # checked
        e.noise_strength = old.noise_strength
        e.restore_counters(old._e.counters())
        self._engine = Engine._wrap(old.config, e)

    # --- checkpoints ------------------------------------------------------------------------
    def save(self, path: "str | os.PathLike") -> "str | os.PathLike":
        """Writes the Simulation to `path` as a replica checkpoint (run/checkpoint.hpp: header,
        checksum, the engine's whole state, the equilibration's progress, t_start, with its
        own bookkeeping as the protocol state), atomically.

        ``Simulation.load(path)`` continues bit for bit; operations are not saved: attach
        them again after loading (a Logger's first interval then starts at the load).
        """
        pstate = json.dumps({"protocol": _PROTOCOL, "measuring": self._measuring,
                             "sets": self._sets, "fired": self._fired.hex(),
                             "pending": None if self._engine._pending is None
                             else self._engine._pending.hex()})
        core.save_simulation(os.fspath(path), self.config.to_toml(), self.seed, self._engine._e,
                             self._eq.state, 1 if self._measuring else 0, self._t_start,
                             self._start, pstate.encode())
        return path

    @classmethod
    def load(cls, path: "str | os.PathLike") -> "Simulation":
        """The Simulation that :meth:`save` wrote to `path`, without operations.

        Raises
        ------
        InputError
            `path` cannot be read, is truncated or damaged (checksum), or is not a
            Simulation's checkpoint.
        """
        toml, seed, e, eq, phase, t_start, start, pstate = core.load_simulation(os.fspath(path))
        try:
            p = json.loads(pstate.decode())
            if p.get("protocol") != _PROTOCOL:
                raise ValueError
        except ValueError:
            raise InputError(f"Simulation.load: '{os.fspath(path)}' is a checkpoint of a run, "
                             f"not of a Simulation") from None
        sim = cls.__new__(cls)
        cfg = Config.from_toml(toml)
        pending = None if p["pending"] is None else float.fromhex(p["pending"])
        sim._setup(cfg, seed, e, core.Equilibration(toml, eq), pending)
        sim._measuring = bool(p["measuring"])
        sim._t_start, sim._start = t_start, start
        sim._sets, sim._fired = int(p["sets"]), float.fromhex(p["fired"])
        return sim

    def __repr__(self) -> str:
        return (f"grangas.Simulation(N={self.n_particles}, t={self.time:.6g} "
                f"({self.time / self.tau:.6g} tau), F={self.noise_strength:.6g}, "
                f"operations={len(self.operations)})")


def __dir__():
    return __all__
