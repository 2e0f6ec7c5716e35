"""grangas from Python: configure, run and analyse heated granular gases (docs/python.md).

    import grangas
    cfg = grangas.Config(system={"n_particles": 1000, "restitution": 0.3})
    run = grangas.run(cfg, out="e03")          # the run driver of `grangas run`
    run.summary["sonine"]["a2"]                # 0.0383 ± 0.0021: a grangas.Estimate
    run.curve("distribution/f").mean, run.to_xarray(), run.to_dataframe()
    grangas.analyze("e03", speed_bin=0.05)     # `grangas analyze`, needs output.snapshots
    grangas.theory.a2_hs(0.3)
    sim = grangas.Simulation(cfg); sim.operations += [log := grangas.Logger(grangas.DataSets())]
    sim.equilibrate(); sim.run(data_sets=10); log.to_dataframe()   # step by step

The compiled core is grangas._grangas (pybind11, src/python); this package is the layer over it.
"""
import pkgutil

# Build tree: the compiled module sits in <build>/python/grangas, the sources in python/grangas;
# with both on PYTHONPATH this joins them into one package (a no-op once installed).
__path__ = pkgutil.extend_path(__path__, __name__)
del pkgutil

from ._core import CollapseError, InputError, __version__, build_info  # noqa: E402
from .config import Config  # noqa: E402
from .estimate import Estimate  # noqa: E402
from .engine import Engine, initial_state  # noqa: E402
from .runs import Run, analyze, load, resume, run  # noqa: E402
from .sweep import sweep, sweep_table  # noqa: E402
from .operations import (GSD, H5MD, LAMMPS, XYZ, Analyzer, DataSets, Logger,  # noqa: E402
                         Operation, Periodic, Sampler)
from .simulation import Simulation, State  # noqa: E402
from . import measure, theory  # noqa: E402

__all__ = ["Config", "Engine", "Estimate", "Run", "InputError", "CollapseError", "analyze",
           "initial_state", "load", "measure", "resume", "run", "sweep", "sweep_table", "theory",
           "__version__", "build_info", "Simulation", "State", "Operation", "Periodic",
           "DataSets", "Logger", "Analyzer", "Sampler", "H5MD", "GSD", "XYZ", "LAMMPS"]


def __dir__():
    """The public API only (tab completion): not the submodules and imports behind it."""
    return sorted(__all__)
