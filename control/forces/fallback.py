"""A distributor that falls back to a second one when the first one's solver fails, and the
controller's choice of distributor from its configuration (``method``, ``fallback_to_svd``).

C++ twin: ``sim/core/src/control/forces/fallback.hpp``.
"""

from __future__ import annotations

from typing import Any

import numpy.typing as npt

from stickinsect.control.forces.interface import DISTRIBUTORS, Distribution, ForceDistributor
from stickinsect.errors import InvalidInputError, SolverError

__all__ = ["FallbackDistributor", "distributor_from_config"]


class FallbackDistributor(ForceDistributor):
    """Try ``primary``; if it raises :class:`SolverError`, return ``secondary``'s answer
    with ``fallback_used = True``.

    Parameters
    ----------
    primary, secondary : ForceDistributor
        E.g. the QP, and the SVD (which does not fail on finite input).
    """

    def __init__(self, primary: ForceDistributor, secondary: ForceDistributor) -> None:
        self.primary = primary
        self.secondary = secondary

    def distribute(
        self,
        feet: npt.ArrayLike,
        in_contact: npt.ArrayLike,
        wrench: npt.ArrayLike,
        ground_frame: npt.ArrayLike | None = None,
    ) -> Distribution:
        """``primary.distribute(...)``, or on a :class:`SolverError` ``secondary``'s, flagged."""
        try:
            return self.primary.distribute(feet, in_contact, wrench, ground_frame)
        except SolverError:
            distribution = self.secondary.distribute(feet, in_contact, wrench, ground_frame)
            distribution.fallback_used = True
            return distribution


def distributor_from_config(config: Any, n_feet: int, weight: float) -> ForceDistributor:
    """``DISTRIBUTORS[config.method]``, wrapped with the SVD as fallback when
    ``config.fallback_to_svd`` (and the method is not the SVD itself).

    Raises
    ------
    InvalidInputError
        If ``config.method`` names no registered distributor.
    """
    factory = DISTRIBUTORS.get(config.method)
    if factory is None:
        raise InvalidInputError(f"unknown force distribution method {config.method!r}; choices: {tuple(DISTRIBUTORS)}")
    distributor = factory(config, n_feet, weight)
    if config.fallback_to_svd and config.method != "svd":
        distributor = FallbackDistributor(distributor, DISTRIBUTORS["svd"](config, n_feet, weight))
    return distributor
