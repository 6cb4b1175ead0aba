"""stickinsect: D. J. Marvin's 1992 walking stick insect, on Pinocchio, OSQP and Rerun.

The front door. The three rooms are subpackages:

* :mod:`stickinsect.insect` - the body: parameters (Table 3.1), the URDF, the Pinocchio
  model, kinematics and dynamics terms;
* :mod:`stickinsect.control` - the nervous system: gait generators (the coupled
  oscillators of chapter 2), foot paths (4.1), leg and body control (4.2-4.12), force
  distribution (4.7);
* :mod:`stickinsect.sim` - the world: contact models, the run loop, recordings, the
  server, experiments, benchmarks and the command line.

Imports flow one way, sim -> control -> insect. This front door imports a room when one of
its names is first used, so ``import stickinsect.insect`` loads neither the compiled core nor
:mod:`stickinsect.control`.

>>> import stickinsect
>>> robot = stickinsect.load()
>>> result = stickinsect.simulate(stickinsect.SimulationConfig(duration=1.0))
"""

from typing import TYPE_CHECKING

from stickinsect._modules import lazy_exports
from stickinsect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
    SolverError,
    StickInsectError,
    UnreachableTargetError,
)

if TYPE_CHECKING:  # what readers and type checkers see; at run time each comes on first use
    from stickinsect.insect import load, load_quadruped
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

__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "load": "stickinsect.insect",
        "load_quadruped": "stickinsect.insect",
        "Simulation": "stickinsect.sim",
        "SimulationConfig": "stickinsect.sim",
        "SimulationResult": "stickinsect.sim",
        "simulate": "stickinsect.sim",
        "simulate_many": "stickinsect.sim",
    },
)
