"""Force distributions (4.5-4.7): the interface every distributor meets, and the registry the controller picks from.

A force distributor finds ground forces ``f_i`` on the feet in contact that produce the
body controller's desired wrench (4.9, 4.10),

    [f^B; tau^B] = sum_i [f_i; p_i x f_i]                                  (4.5)-(4.7)

The thesis's is the SVD (:mod:`.svd`, ``"svd"``, the reference); :mod:`.qp` (``"qp"``)
solves a QP that never pulls and can respect friction; :mod:`.fallback` wraps one with
another for solver failures; :mod:`.wrench` has the matrix of (4.7), residuals and the
torques (4.11). A new one is a module with a :class:`ForceDistributor` and one call::

    register_distributor("mine", lambda config, n_feet, weight: MyDistributor(n_feet))

then ``ControllerConfig(method="mine")``. The factory is
``factory(config: ControllerConfig, n_feet: int, weight: float) -> ForceDistributor``
with ``weight`` the robot's weight (N), a natural force scale.
"""

from stickinsect.control.forces.interface import (
    DISTRIBUTORS,
    Distribution,
    DistributorFactory,
    ForceDistributor,
    register_distributor,
)

# Importing the distributors registers them, the reference first: choices list "svd", "qp"
# (so this order, not the alphabet's).
# isort: off
from stickinsect.control.forces.svd import SVDForceDistributor, distribute_svd, distribute_svd_detailed
from stickinsect.control.forces.qp import QPForceDistributor, QPSettings, distribute_qp, distribute_qp_detailed
from stickinsect.control.forces.fallback import FallbackDistributor, distributor_from_config

# isort: on
from stickinsect.control.forces.wrench import grasp_matrix, torques_from_forces, wrench_of_forces, wrench_residual

__all__ = [
    "DISTRIBUTORS",
    "Distribution",
    "DistributorFactory",
    "FallbackDistributor",
    "ForceDistributor",
    "QPForceDistributor",
    "QPSettings",
    "SVDForceDistributor",
    "distribute_qp",
    "distribute_qp_detailed",
    "distribute_svd",
    "distribute_svd_detailed",
    "distributor_from_config",
    "grasp_matrix",
    "register_distributor",
    "torques_from_forces",
    "wrench_of_forces",
    "wrench_residual",
]
