"""grangas.Engine: the event-driven engine of ``grangas run`` on numpy arrays.

The engine's parameters come from a Config through run/plan exactly as the run driver builds
them (restitution, collapse guard, white-noise kicks with F, interval and N_k), so an Engine
started from the CLI's initial state and advanced to the same times follows the CLI's
trajectory bit for bit. Times are in sigma sqrt(m/T0); ``plan["collision_time"]`` is tau.
"""
from collections import namedtuple

import numpy as np

from ._core import InputError, core
from .config import Config

__all__ = ["Engine", "Snapshot", "initial_state"]

Snapshot = namedtuple("Snapshot", "positions velocities ids time box_length")
Snapshot.__doc__ = """One moment of a gas: Snapshot(positions, velocities, ids, time, box_length).

Attributes
----------
positions : (N, 3) float array
    Centres in [0, L), sigma; rows in id order unless said otherwise.
velocities : (N, 3) float array
    sigma / time.
ids : (N,) int array
    The particles' ids.
time : float
    sigma sqrt(m/T0).
box_length : float
    L, the side of the periodic cube (sigma).
"""


def initial_state(config: "Config | dict | None" = None) -> tuple:
    """The CLI's initial state for `config`.

    Parameters
    ----------
    config : Config or dict, optional
        The configuration (None: the defaults).

    Returns
    -------
    tuple of two (N, 3) arrays
        fcc lattice positions in the config's box (sigma) and Maxwellian velocities of the
        seed ``run.seed`` at the plan's temperature with zero total momentum (sigma/time).
    """
    cfg = config if isinstance(config, Config) else Config(config)
    plan = cfg.plan()
    return (core.lattice_positions(plan["n_particles"], plan["box_length"]),
            core.maxwellian_velocities(plan["n_particles"], plan["temperature"],
                                       cfg["run.seed"]))


def _restore(config_toml: str, state: bytes, pending: "float | None" = None) -> "Engine":
    """Engine.__reduce__'s constructor (pickle, copy.deepcopy)."""
    return Engine.from_state(Config.from_toml(config_toml), state, pending)


def _number(x, name):
    """x as a float that is finite and >= 0, else InputError naming `name`."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise InputError(f"{name} = {x!r}: must be a finite number >= 0") from None
    if not (np.isfinite(v) and v >= 0):
        raise InputError(f"{name} = {v}: must be a finite number >= 0")
    return v


def _inside_implied_box(positions, plan):
    """Without box_length the box is that of the config (N at its volume fraction): positions
    beyond it are refused rather than silently wrapped into a box nobody chose."""
    pos = np.asarray(positions, dtype=float)
    if pos.ndim != 2 or pos.shape[1] != 3 or not len(pos):
        return  # the core names the shape
    length = plan["box_length"]
    outside = ~np.all((pos >= 0) & (pos < length), axis=1) & np.all(np.isfinite(pos), axis=1)
    if outside.any():
        i = int(np.argmax(outside))
        raise InputError(
            f"Engine: particle {i} at ({pos[i, 0]:.17g}, {pos[i, 1]:.17g}, {pos[i, 2]:.17g}) is "
            f"outside the box [0, {length:.17g}) of N = {len(pos)} at volume fraction "
            f"{plan['volume_fraction']:.6g} (positions span [{pos.min():.6g}, {pos.max():.6g}]); "
            f"pass box_length= (positions outside it are then wrapped into it)")


class Engine:
    """The event-driven engine of ``grangas run`` on numpy arrays.

    Parameters
    ----------
    positions, velocities : (N, 3) arrays
        The state: centres (sigma) and velocities (sigma/time), N >= 2.
    box_length : float, optional
        L of the periodic cube (sigma); positions outside [0, L) are wrapped into it. Without
        it, the box of the config (N at its volume fraction), and positions outside it are
        refused.
    restitution : float, optional
        e of every collision (``system.restitution``).
    noise_strength : float, optional
        F of Eq. 3 (``forcing.strength``); turns the white-noise kicks of Eq. 4 on.
    temperature : float, optional
        Kicks with the F of the Enskog balance at this T (``forcing.temperature``).
    kick_interval : float, optional
        dtbar in mean collision times (``forcing.kick_interval``).
    kicked : int, optional
        N_k, particles kicked per kick (``forcing.kicked``).
    seed : int, optional
        ``run.seed`` of the kicks' random numbers.
    collapse_guard : float, optional
        ``engine.collapse_guard``.
    config : Config or dict, optional
        Every other key; the keywords above override it.
    start_time : float, optional
        The time of the state (continuing an earlier one), finite and >= 0.
    kick_step : int, optional
        Kicks already done (continuing an earlier state).

    Raises
    ------
    grangas.InputError
        For a state the engine cannot run, naming the particle and the value.

    Notes
    -----
    Keyword form: forcing is on when `noise_strength` (F of Eq. 3) or `temperature` (F from
    the Enskog balance at that T) is given; `kick_interval` is dtbar in mean collision times
    and `kicked` N_k, as in the config. Or pass ``config=`` (a Config or dict) for every key;
    keywords then override it. ``start_time``/``kick_step`` continue an earlier state.

    The state is checked as ``system.initial`` is: finite positions and velocities, no two
    spheres closer than sigma = 1 (also across the periodic boundary; O(N)), N spheres that fit
    the box. With ``box_length`` given, positions outside [0, L) are wrapped into the box;
    without it the box is the config's (N at its volume fraction) and a position outside it is
    refused. Each refusal is a ``grangas.InputError`` naming the particle and the value.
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
        if box_length is None:
            _inside_implied_box(positions, self.plan)
        # Every state is checked as system.initial is (finite, no overlaps, O(N)) in the core.
        self._e = core.Engine(self.config.to_toml(), positions, velocities, _number(
            start_time, "start_time"), int(kick_step))
        self._pending = None  # the target of an advance_to that Ctrl-C interrupted

    @classmethod
    def _wrap(cls, config: Config, core_engine: "core.Engine",
              pending: "float | None" = None) -> "Engine":
        """An Engine around a core engine whose parameters are those of `config`."""
        e = cls.__new__(cls)
        e.config, e.plan, e._e, e._pending = config, config.plan(), core_engine, pending
        return e

    def save_state(self) -> bytes:
        """The engine's whole state as bytes (``engine/engine_state.cpp``: particles with their
        own times, pending events, calendar, kick step, counters), synchronised or not.

        ``Engine.from_state(engine.config, state)`` continues from it bit for bit; ``pickle``
        and ``copy.deepcopy`` go through it."""
        return self._e.save_state()

    @classmethod
    def from_state(cls, config: "Config | dict", state: bytes,
                   pending: "float | None" = None) -> "Engine":
        """The Engine that :meth:`save_state` wrote, with the parameters of `config` (F comes
        from the state). Raises InputError if `state` is not such a state."""
        cfg = config if isinstance(config, Config) else Config(config)
        return cls._wrap(cfg, core.Engine(cfg.to_toml(), bytes(state)), pending)

    def __reduce__(self) -> tuple:
        # pickle and copy.deepcopy through the saved state: the copy continues bit for bit.
        return (_restore, (self.config.to_toml(), self.save_state(), self._pending))

    @classmethod
    def from_config(cls, config: "Config | dict | None" = None, positions: "np.ndarray | None" = None,
                    velocities: "np.ndarray | None" = None) -> "Engine":
        """An Engine of `config` (every key), started from `positions` and `velocities` or,
        where not given, from the CLI's initial state (:func:`initial_state`)."""
        cfg = config if isinstance(config, Config) else Config(config)
        if positions is None or velocities is None:
            p0, v0 = initial_state(cfg)
            positions = p0 if positions is None else positions
            velocities = v0 if velocities is None else velocities
        return cls(positions, velocities, config=cfg)

    def advance_to(self, t: float) -> "Engine":
        """Processes every event before t, then brings all particles to time t.

        Parameters
        ----------
        t : float
            The time to reach, in sigma sqrt(m/T0) (``plan["collision_time"]`` is tau).

        Returns
        -------
        Engine
            self.

        Raises
        ------
        grangas.InputError
            Unless t is finite, not before ``time`` and within what the engine's
            double-precision clock resolves (2^52 1e-4 / N mean collision times); or t is
            before the target of an interrupted call.
        grangas.CollapseError
            For an inelastic collapse the guard could not stop.
        KeyboardInterrupt
            Ctrl-C (SIGINT) stops the call within about 10 ms plus 2^14 events: the event loop
            asks for signals at a cadence counted in events, so the state is exactly the one an
            uninterrupted call passes through (not synchronised: ``time`` is that of the last
            event). The next ``advance_to(t2)`` first completes the interrupted call (t2 must
            not be before its target) and is then bit for bit what an uninterrupted call gives.
        """
        t = float(t)
        if self._pending is not None:
            if not t >= self._pending:
                raise InputError(f"Engine.advance_to(t = {t!r}): an interrupted "
                                 f"advance_to({self._pending!r}) must reach its target first")
            self._e.advance_to(self._pending)
            self._pending, done = None, t == self._pending
            if done:
                return self  # a second call to the same t would re-sort for nothing
        core.check_advance_to(self.time, t, self.plan["collision_time"], len(self))
        try:
            self._e.advance_to(t)
        except KeyboardInterrupt:
            self._pending = t
            raise
        return self

    @property
    def time(self) -> float:
        """The engine's time, sigma sqrt(m/T0)."""
        return self._e.time

    @property
    def box_length(self) -> float:
        """L, the side of the periodic cube (sigma)."""
        return self._e.box_length

    @property
    def kick_step(self) -> int:
        """Kicks done so far (the counter of the kicks' random numbers)."""
        return self._e.kick_step

    @property
    def noise_strength(self) -> float:
        """F of Eq. 3 (settable: a finite F >= 0; 0 turns the kicks off)."""
        return self._e.noise_strength

    @noise_strength.setter
    def noise_strength(self, f):
        self._e.noise_strength = _number(f, "noise_strength")

    @property
    def stats(self) -> dict:
        """Cumulative counters since the start: ``collisions``, ``guarded_collisions``,
        ``kicks``, ``kick_events``, ``cell_crossings``, ``stale_events``, ``rebuilds``,
        ``injected_energy`` and ``dissipated_energy`` (m sigma^2/time^2), the collisional
        ``virial`` and ``ke_integral`` (the time integral of the kinetic energy)."""
        return self._e.stats

    def __len__(self) -> int:
        """N, the number of particles."""
        return self._e.size

    def __repr__(self) -> str:
        return (f"grangas.Engine(N={len(self)}, L={self.box_length:.6g}, "
                f"e={self.config['system.restitution']}, F={self.noise_strength:.6g}, "
                f"time={self.time:.6g}, collisions={self.stats['collisions']})")

    def kinetic_energy(self) -> float:
        """Total kinetic energy sum m v^2 / 2 now (m sigma^2/time^2)."""
        return self._e.kinetic_energy()

    def momentum(self) -> np.ndarray:
        """Total momentum (3 components, m sigma/time); conserved by collisions and the
        pairwise kicks."""
        return self._e.momentum()

    def temperature(self) -> float:
        """T of Eq. 6 now (variance per component about the mean velocity), m (sigma/time)^2."""
        return core.measure.thermal_state(self.snapshot().velocities)[1]

    def min_pair_distance(self) -> float:
        """The smallest centre distance over all pairs now (minimum image, in sigma; O(N^2)):
        >= 1 up to the contact round-off (~1e-9) while the spheres do not overlap."""
        return self._e.min_pair_distance()

    def snapshot(self) -> Snapshot:
        """The state now as a :class:`Snapshot`, arrays in id order."""
        pos, vel, ids, t = self._e.snapshot()
        return Snapshot(pos, vel, ids, t, self.box_length)


def __dir__():
    return __all__
