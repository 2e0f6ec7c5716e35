"""trajectory.h5 (H5MD 1.1, docs/formats.md) as Snapshots, as an MDAnalysis Universe, and as
a GSD file for HOOMD-blue and OVITO.

Reduced units throughout (sigma = m = 1, time sigma sqrt(m/T0)); MDAnalysis is told not to
convert them. A GSD frame centres the box on the origin, as HOOMD does: x_gsd = x - L/2.
"""
import h5py
import numpy as np

from .engine import Snapshot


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


def read_frames(path, engine_order=False):
    """[Snapshot] of every frame, in id order; with engine_order, in the order the run's
    samplers summed the particles (the same sums bit for bit)."""
    with h5py.File(path, "r") as f:
        return [s for _, s in _frames(f, engine_order)]


def universe(path, **kwargs):
    """MDAnalysis.Universe of trajectory.h5 with unit masses and radius 1/2; keywords go to
    Universe. (H5MD holds no topology: MDAnalysis needs MINIMAL and n_atoms for it.)"""
    import MDAnalysis as mda
    with h5py.File(path, "r") as f:
        n = int(f["particles/all/position/value"].shape[1])
    args = dict(format="H5MD", topology_format="MINIMAL", n_atoms=n, convert_units=False)
    args.update(kwargs)
    u = mda.Universe(str(path), **args)
    u.add_TopologyAttr("masses", np.ones(n))
    u.add_TopologyAttr("radii", np.full(n, 0.5))
    return u


def write_gsd(h5_path, gsd_path):
    """Every frame of trajectory.h5 into a GSD file (one particle type "A", diameter 1,
    mass 1); the simulation time of a frame is its log entry "grangas/time"."""
    import gsd.hoomd
    frame_type = getattr(gsd.hoomd, "Frame", None) or gsd.hoomd.Snapshot
    with h5py.File(h5_path, "r") as f:
        frames = list(_frames(f))
    mode = "w" if hasattr(gsd.hoomd, "Frame") else "wb"
    with gsd.hoomd.open(str(gsd_path), mode) as out:
        for step, s in frames:
            fr = frame_type()
            fr.configuration.step = step
            fr.configuration.box = [s.box_length] * 3 + [0, 0, 0]
            n = len(s.positions)
            fr.particles.N = n
            fr.particles.types = ["A"]
            fr.particles.typeid = np.zeros(n, dtype=np.uint32)
            fr.particles.position = (s.positions - 0.5 * s.box_length).astype(np.float32)
            fr.particles.velocity = s.velocities.astype(np.float32)
            fr.particles.diameter = np.ones(n, dtype=np.float32)
            fr.particles.mass = np.ones(n, dtype=np.float32)
            fr.log["grangas/time"] = np.array([s.time])
            out.append(fr)
    return gsd_path
