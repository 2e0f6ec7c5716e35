"""trajectory.h5 (H5MD 1.1, docs/formats.md) as Snapshots, as an MDAnalysis Universe, and as
a GSD file for HOOMD-blue and OVITO.

Reduced units throughout (sigma = m = 1, time sigma sqrt(m/T0)); MDAnalysis is told not to
convert them. A GSD frame centres the box on the origin, as HOOMD does: x_gsd = x - L/2.
"""
import os
from typing import TYPE_CHECKING

import h5py
import numpy as np

if TYPE_CHECKING:  # annotations only: MDAnalysis and gsd are imported when asked for
    import gsd.hoomd
    import MDAnalysis

from .engine import Snapshot

__all__ = ["read_frames", "species", "universe", "write_gsd"]


def _frames(f, engine_order=False):
    part = f["particles/all"]
    pos, vel = part["position/value"], part["velocity/value"]
    ids = part["id"][()] if "id" in part else np.arange(pos.shape[1])
    order = np.argsort(ids, kind="stable")
    times = part["position/time"][()] if "time" in part["position"] else np.zeros(pos.shape[0])
    steps = part["position/step"][()] if "step" in part["position"] else np.arange(pos.shape[0])
    edges = part["box/edges/value"][()]
    for k in range(pos.shape[0]):
        L = float(np.ravel(edges[k])[0]) if edges.ndim > 1 else float(edges[0])
        rows = order
        if engine_order and "engine_order" in part:
            rows = order[part["engine_order/value"][k]]  # row of each id, in the run's order
        yield int(steps[k]), Snapshot(pos[k][rows], vel[k][rows], ids[rows], float(times[k]), L)


def species(path_or_file) -> tuple:
    """(types, typeid, diameter, mass) of trajectory.h5's particles in id order: a mixture's
    species names and per-particle species index, diameter and mass (its H5MD ``species``
    enumeration, ``diameter`` and ``mass``), or one type "A" of diameter 1 and mass 1 for the
    one-species gas, whose file has none of them."""
    if not isinstance(path_or_file, h5py.File):
        with h5py.File(path_or_file, "r") as f:
            return species(f)
    part = path_or_file["particles/all"]
    n = int(part["position/value"].shape[1])
    ids = part["id"][()] if "id" in part else np.arange(n)
    order = np.argsort(ids, kind="stable")
    if "species" not in part:
        return ["A"], np.zeros(n, dtype=np.uint32), np.ones(n), np.ones(n)
    sp = part["species"]
    members = h5py.check_enum_dtype(sp.dtype) or {}
    values = sorted(set(members.values()) | set(np.unique(sp[()]).tolist()))
    by_value = {v: k for k, v in members.items()}
    letters = [chr(ord("A") + k) if k < 26 else f"T{k}" for k in range(len(values))]
    types = [by_value.get(v, letters[k]) for k, v in enumerate(values)]
    typeid = np.searchsorted(values, sp[()][order]).astype(np.uint32)
    diameter = part["diameter"][()][order] if "diameter" in part else np.ones(n)
    mass = part["mass"][()][order] if "mass" in part else np.ones(n)
    return types, typeid, diameter, mass


def read_frames(path, engine_order: bool = False) -> list:
    """[Snapshot] of every frame, in id order; with engine_order, in the order the run's
    samplers summed the particles (the same sums bit for bit)."""
    with h5py.File(path, "r") as f:
        return [s for _, s in _frames(f, engine_order)]


def universe(path, **kwargs) -> "MDAnalysis.Universe":
    """MDAnalysis.Universe of trajectory.h5 with the particles' masses, radii (diameter / 2)
    and species names as atom types (unit masses, radius 1/2 and type "A" without species);
    keywords go to Universe. (H5MD holds no topology: MDAnalysis needs MINIMAL and n_atoms.)"""
    import MDAnalysis as mda
    with h5py.File(path, "r") as f:
        n = int(f["particles/all/position/value"].shape[1])
        types, typeid, diameter, mass = species(f)
    args = dict(format="H5MD", topology_format="MINIMAL", n_atoms=n, convert_units=False)
    args.update(kwargs)
    u = mda.Universe(str(path), **args)
    u.add_TopologyAttr("masses", np.asarray(mass, dtype=float))
    u.add_TopologyAttr("radii", 0.5 * np.asarray(diameter, dtype=float))
    if types != ["A"]:
        u.add_TopologyAttr("types", np.array(types, dtype=object)[typeid])
    return u


def gsd_frame(step: int, s: Snapshot, particles: "tuple | None" = None) -> "gsd.hoomd.Frame":
    """One GSD frame of Snapshot `s` in HOOMD's schema: the box centred on the origin, float32
    positions and velocities, the time as log "grangas/time", and `particles` = (types, typeid,
    diameter, mass) in id order (:func:`species`; default one type "A", diameter and mass 1)."""
    import gsd.hoomd
    n = len(s.positions)
    types, typeid, diameter, mass = particles or (["A"], np.zeros(n, dtype=np.uint32),
                                                  np.ones(n), np.ones(n))
    fr = (getattr(gsd.hoomd, "Frame", None) or gsd.hoomd.Snapshot)()
    fr.configuration.step = step
    fr.configuration.box = [s.box_length] * 3 + [0, 0, 0]
    fr.particles.N = n
    fr.particles.types = list(types)
    fr.particles.typeid = np.asarray(typeid, dtype=np.uint32)
    fr.particles.position = (s.positions - 0.5 * s.box_length).astype(np.float32)
    fr.particles.velocity = s.velocities.astype(np.float32)
    fr.particles.diameter = np.asarray(diameter, dtype=np.float32)
    fr.particles.mass = np.asarray(mass, dtype=np.float32)
    fr.log["grangas/time"] = np.array([s.time])
    return fr


def gsd_open(path: "str | os.PathLike", append: bool = False) -> "gsd.hoomd.HOOMDTrajectory":
    """A GSD trajectory open for writing (gsd 2 and 3 spell the modes differently)."""
    import gsd.hoomd
    new = hasattr(gsd.hoomd, "Frame")
    # gsd 2's HOOMDTrajectory refuses "ab": append through read-write on an existing file.
    mode = ("r+" if new else "rb+") if append else ("w" if new else "wb")
    return gsd.hoomd.open(str(path), mode)


def write_gsd(h5_path, gsd_path) -> "str | os.PathLike":
    """Every frame of trajectory.h5 into a GSD file in HOOMD's schema: particles/types (the
    species names; "A" for the one-species gas), typeid, diameter and mass (1 and 1 without
    species); the simulation time of a frame is its log entry "grangas/time"."""
    with h5py.File(h5_path, "r") as f:
        frames = list(_frames(f))
        particles = species(f)
    with gsd_open(gsd_path) as out:
        for step, s in frames:
            out.append(gsd_frame(step, s, particles))
    return gsd_path


def __dir__():
    return __all__
