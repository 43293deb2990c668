"""parsph: MPI-parallel smoothed particle hydrodynamics for free-surface water waves.

Serial use from Python (no MPI needed)::

    import parsph
    case = parsph.load_case("cases/dam_break_2d.yaml", ["time.end=0.1"])
    summary = parsph.Simulation(case, output="runs/db").run()
"""
__version__ = "0.1.0"

from .config import CaseError, load_case  # noqa: E402
from .simulation import RunError, Simulation  # noqa: E402

__all__ = ["CaseError", "RunError", "Simulation", "load_case", "__version__"]
