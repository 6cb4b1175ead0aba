"""The old import path of :mod:`stickinsect.sim.physics.rigid_integrator`, kept for a release.

The module was renamed because it holds only the rigid contact model's integrator (the compliant
one is :mod:`.compliant`'s); new code imports :mod:`.rigid_integrator`.
"""

from stickinsect.sim.physics.rigid_integrator import SCHEMES, RigidIntegrator

__all__ = ["SCHEMES", "RigidIntegrator"]
