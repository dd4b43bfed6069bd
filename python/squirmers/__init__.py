"""squirmers: Stokesian dynamics and rheology of squirmer suspensions in shear.

Reproduces and extends Ishikawa & Pedley (2007), J. Fluid Mech. 588, 437-462.
Internal units: sphere radius a = 1, viscosity mu = 1, time 1/shear rate.
"""

from . import _core
from .dynamics import Simulation, State, Trajectory
from .scene import Scene

__version__ = "0.1.0"
SimulationError = _core.SimulationError
#: Two spheres touch or overlap: a SimulationError with the pair (i < j), the surface gap
#: r/a - 2 and the time of the overlapping state (attributes i, j, gap, time).
OverlapError = _core.OverlapError

__all__ = ["OverlapError", "Scene", "Simulation", "SimulationError", "State", "Trajectory",
           "__version__"]
