"""The nervous system: gait generators, foot paths, leg and body control, force distributors.

The public names below are what :mod:`stickinsect.sim` and users import; the modules
behind them may move.
"""

from stickinsect.control.config import ControllerConfig
from stickinsect.control.controller import ControlOutput, WalkingController
from stickinsect.control.forces import (
    DISTRIBUTORS,
    Distribution,
    ForceDistributor,
    QPForceDistributor,
    QPSettings,
    SVDForceDistributor,
    distribute_qp,
    distribute_svd,
    distribute_svd_detailed,
    register_distributor,
)
from stickinsect.control.gait import GAIT_GENERATORS, GaitGenerator, register_gait_generator
from stickinsect.control.gait.analysis import legs_in_stance_range
from stickinsect.control.gait.cpg import PatternGenerator
from stickinsect.control.gait.theory import coupling_matrix, lemma_factors, loop_matrix
from stickinsect.control.stability import stability_margin, stability_margins, support_polygon

if not __name__.startswith("stickinsect."):  # Python started in the checkout's root
    from stickinsect.insect.checkout import bare_import_error

    raise bare_import_error(__name__)

__all__ = [
    "DISTRIBUTORS",
    "GAIT_GENERATORS",
    "ControlOutput",
    "ControllerConfig",
    "Distribution",
    "ForceDistributor",
    "GaitGenerator",
    "PatternGenerator",
    "QPForceDistributor",
    "QPSettings",
    "SVDForceDistributor",
    "WalkingController",
    "coupling_matrix",
    "distribute_qp",
    "distribute_svd",
    "distribute_svd_detailed",
    "legs_in_stance_range",
    "lemma_factors",
    "loop_matrix",
    "register_distributor",
    "register_gait_generator",
    "stability_margin",
    "stability_margins",
    "support_polygon",
]
