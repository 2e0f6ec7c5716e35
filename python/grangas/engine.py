"""grangas.Engine: the event-driven engine of ``grangas run`` on numpy arrays.

The engine's parameters come from a Config through run/plan exactly as the run driver builds
them (restitution, collapse guard, white-noise kicks with F, interval and N_k), so an Engine
started from the CLI's initial state and advanced to the same times follows the CLI's
trajectory bit for bit. Times are in sigma sqrt(m/T0); ``plan["collision_time"]`` is tau.
"""
from collections import namedtuple

import numpy as np

from ._core import core
from .config import Config

__all__ = ["Engine", "Snapshot", "initial_state"]

# Positions, velocities ((N, 3), in id order), ids, time and box of one moment.
Snapshot = namedtuple("Snapshot", "positions velocities ids time box_length")


def initial_state(config=None):
    """The CLI's start for `config`: fcc lattice positions and Maxwellian velocities (seed of
    run.seed, T of the plan, zero momentum) as two (N, 3) arrays."""
    cfg = config if isinstance(config, Config) else Config(config)
    plan = cfg.plan()
    return (core.lattice_positions(plan["n_particles"], plan["box_length"]),
            core.maxwellian_velocities(plan["n_particles"], plan["temperature"],
                                       cfg["run.seed"]))


class Engine:
    """Engine(positions, velocities, box_length=..., restitution=..., noise_strength=...).

    Keyword form: forcing is on when `noise_strength` (F of Eq. 3) or `temperature` (F from
    the Enskog balance at that T) is given; `kick_interval` is dtbar in mean collision times
    and `kicked` N_k, as in the config. Or pass ``config=`` (a Config or dict) for every key;
    keywords then override it. ``start_time``/``kick_step`` continue an earlier state.
    """

    def __init__(self, positions, velocities, box_length=None, restitution=None, *,
                 noise_strength=None, temperature=None, kick_interval=None, kicked=None,
                 seed=None, collapse_guard=None, config=None, start_time=0.0, kick_step=0):
        positions = np.ascontiguousarray(positions, dtype=float)
        velocities = np.ascontiguousarray(velocities, dtype=float)
        system = {"n_particles": len(positions), "box_length": box_length,
                  "restitution": restitution}
        forcing = {"strength": noise_strength, "temperature": temperature,
                   "kick_interval": kick_interval, "kicked": kicked}
        if config is None and noise_strength is None and temperature is None:
            forcing["kind"] = "none"
        base = config if isinstance(config, Config) else Config(config)
        self.config = base.replace(system=system, forcing=forcing,
                                   run={"seed": seed}, engine={"collapse_guard": collapse_guard})
        self.plan = self.config.plan()
        self._e = core.Engine(self.config.to_toml(), positions, velocities, float(start_time),
                              int(kick_step))

    @classmethod
    def from_config(cls, config=None, positions=None, velocities=None):
        """An Engine of `config` started, unless given, from the CLI's initial state."""
        cfg = config if isinstance(config, Config) else Config(config)
        if positions is None or velocities is None:
            p0, v0 = initial_state(cfg)
            positions = p0 if positions is None else positions
            velocities = v0 if velocities is None else velocities
        return cls(positions, velocities, config=cfg)

    def advance_to(self, t):
        """Processes every event before t, then brings all particles to time t.

        InputError unless t is finite, not before ``time`` and within the end the engine's
        double-precision clock resolves (2^52 1e-4 / N mean collision times)."""
        t = float(t)
        core.check_advance_to(self.time, t, self.plan["collision_time"], len(self))
        self._e.advance_to(t)
        return self

    @property
    def time(self):
        return self._e.time

    @property
    def box_length(self):
        return self._e.box_length

    @property
    def kick_step(self):
        return self._e.kick_step

    @property
    def noise_strength(self):
        return self._e.noise_strength

    @noise_strength.setter
    def noise_strength(self, f):
        self._e.noise_strength = float(f)

    @property
    def stats(self):
        """Cumulative counters: collisions, kicks, injected / dissipated energy, virial, ..."""
        return self._e.stats

    def __len__(self):
        return self._e.size

    def kinetic_energy(self):
        return self._e.kinetic_energy()

    def momentum(self):
        return self._e.momentum()

    def temperature(self):
        """T of Eq. 6 now (variance per component about the mean velocity)."""
        return core.measure.thermal_state(self.snapshot().velocities)[1]

    def min_pair_distance(self):
        """Smallest pair distance, O(N^2): an overlap check."""
        return self._e.min_pair_distance()

    def snapshot(self):
        """Snapshot(positions, velocities, ids, time, box_length), arrays in id order."""
        pos, vel, ids, t = self._e.snapshot()
        return Snapshot(pos, vel, ids, t, self.box_length)
