"""stickinsect: D. J. Marvin's 1992 walking stick insect, on Pinocchio, OSQP and Rerun.

The front door. The three rooms are subpackages:

* :mod:`stickinsect.insect` - the body: parameters (Table 3.1), the URDF, the Pinocchio
  model, kinematics and dynamics terms;
* :mod:`stickinsect.control` - the nervous system: gait generators (the coupled
  oscillators of chapter 2), foot paths (4.1), leg and body control (4.2-4.12), force
  distribution (4.7);
* :mod:`stickinsect.sim` - the world: contact models, the run loop, recordings, the
  server, experiments, benchmarks and the command line.

Imports flow one way, sim -> control -> insect.

>>> import stickinsect
>>> robot = stickinsect.load()
>>> result = stickinsect.simulate(stickinsect.SimulationConfig(duration=1.0))
"""

from stickinsect.insect import load, load_quadruped
from stickinsect.insect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
    SolverError,
    StickInsectError,
    UnreachableTargetError,
)
from stickinsect.sim import Simulation, SimulationConfig, SimulationResult, simulate, simulate_many

#: The package's version (PEP 440), the same as ``pyproject.toml``'s.
__version__ = "0.2.0"

__all__ = [
    "InvalidInputError",
    "ModelFileError",
    "NonFiniteError",
    "Simulation",
    "SimulationConfig",
    "SimulationResult",
    "SingularJacobianError",
    "SolverError",
    "StickInsectError",
    "UnreachableTargetError",
    "__version__",
    "load",
    "load_quadruped",
    "simulate",
    "simulate_many",
]
