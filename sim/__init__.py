"""The world: contact models, the run loop, recordings, the server, experiments, benchmarks
and the command line.

Layers, each importing only those before it:
``physics`` (contact models, terrain) <- ``simulation`` (config, run loop, results) <-
{``viz``, ``service``, ``experiments``} <- {``bench``, ``cli``}.
"""

from stickinsect.sim.batch import Batch, simulate_many
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.physics import forward_dynamics
from stickinsect.sim.simulation import Simulation, SimulationResult, simulate

if not __name__.startswith("stickinsect."):  # Python started in the checkout's root
    from stickinsect.insect.checkout import bare_import_error

    raise bare_import_error(__name__)

__all__ = [
    "Batch",
    "Simulation",
    "SimulationConfig",
    "SimulationResult",
    "forward_dynamics",
    "simulate",
    "simulate_many",
]
