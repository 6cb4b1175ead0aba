"""The world: contact models, the run loop, recordings, the server, experiments, benchmarks
and the command line.

Layers, each importing only those before it:
``physics`` (contact models, terrain) <- ``simulation`` (config, run loop, results) <-
{``viz``, ``service``, ``experiments``} <- {``bench``, ``cli``}. The names below are imported
on first use, so the command line starts (and installs its signal handlers) before the
simulation's modules load.
"""

from typing import TYPE_CHECKING

from stickinsect._modules import lazy_exports

if TYPE_CHECKING:  # what readers and type checkers see; at run time each comes on first use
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

__getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "Batch": "stickinsect.sim.batch",
        "simulate_many": "stickinsect.sim.batch",
        "SimulationConfig": "stickinsect.sim.config",
        "forward_dynamics": "stickinsect.sim.physics",
        "Simulation": "stickinsect.sim.simulation",
        "SimulationResult": "stickinsect.sim.simulation",
        "simulate": "stickinsect.sim.simulation",
    },
)
