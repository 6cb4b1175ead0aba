"""The nervous system: gait generation, foot paths, leg and body control, force distribution.

The public names below are what :mod:`stickinsect.sim` and users import; the modules
behind them may move.
"""

from __future__ import annotations

from stickinsect.control.config import ControllerConfig
from stickinsect.control.controller import ControlOutput, WalkingController
from stickinsect.control.cpg import PatternGenerator, coupling_matrix, lemma_factors, loop_matrix
from stickinsect.control.forces import (
    Distribution,
    QPForceDistributor,
    QPSettings,
    SVDForceDistributor,
    distribute_qp,
    distribute_svd,
    distribute_svd_detailed,
)
from stickinsect.control.gait import legs_in_stance_range
from stickinsect.control.stability import stability_margin, stability_margins, support_polygon

__all__ = [
    "ControlOutput",
    "ControllerConfig",
    "Distribution",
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
    "stability_margin",
    "stability_margins",
    "support_polygon",
]
