"""The force-distribution interface: :class:`Distribution`, :class:`ForceDistributor` and the
registry ``DISTRIBUTORS`` (re-exported by :mod:`stickinsect.control.forces`).

A module of its own so that the distributors (``svd``, ``qp``, ``fallback``) import it
without importing each other through the package.

C++ twin: ``sim/core/src/control/forces/interface.hpp``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError

__all__ = ["DISTRIBUTORS", "Distribution", "DistributorFactory", "ForceDistributor", "register_distributor"]


@dataclass
class Distribution:
    """A force distribution with its diagnostics.

    Attributes
    ----------
    forces : ndarray, shape (N, 3)
        Ground forces on the feet, body coordinates; zero rows for feet not used.
    legs_dropped : int
        Legs the SVD method dropped for a negative normal force (0 for the QP).
    dropped_mask : ndarray of bool, shape (N,)
        Which legs were dropped.
    residual : float
        Wrench error ``||[df; dtau / l]||`` in N (see :func:`.wrench.wrench_residual`).
    method : str
        The distributor's name, e.g. ``"svd"`` or ``"qp"``.
    status : str
        ``"solved"`` or the solver's status.
    iterations : int
        Solver iterations (drop-and-resolve rounds for the SVD, ADMM iterations for OSQP).
    fallback_used : bool
        True when the primary distributor failed and a fallback's answer was returned.
    """

    forces: np.ndarray
    legs_dropped: int
    dropped_mask: np.ndarray
    residual: float
    method: str
    status: str = "solved"
    iterations: int = 0
    fallback_used: bool = False


class ForceDistributor(ABC):
    """What the body controller needs from a force distribution (4.7).

    :meth:`distribute` is called once per controller step with

    ``feet`` (N, 3)
        Foot positions in body coordinates (m), relative to the body's centre of mass.
    ``in_contact`` (N,) bool
        The feet that may carry load (the others get zero force).
    ``wrench`` (6,)
        Desired (force N, torque N m) on the body, body coordinates (4.9, 4.10).
    ``ground_frame`` (3, 3) or None
        ``^B R_I``: its columns are the inertial x, y, z axes in body coordinates, so its
        last column is the ground normal in body axes (flat ground, normal = inertial z);
        None is the identity, a level body.

    and returns a :class:`Distribution` whose ``forces`` (N, 3) are the ground's forces on
    the feet in body coordinates. A distributor may keep state between calls (warm starts).

    Raises
    ------
    SolverError
        When its solver fails (see :class:`FallbackDistributor`).
    """

    @abstractmethod
    def distribute(
        self,
        feet: npt.ArrayLike,
        in_contact: npt.ArrayLike,
        wrench: npt.ArrayLike,
        ground_frame: npt.ArrayLike | None = None,
    ) -> Distribution:
        """Ground forces on the feet in contact that best produce ``wrench`` (see the class)."""


#: ``factory(config: ControllerConfig, n_feet: int, weight: float) -> ForceDistributor``.
DistributorFactory = Callable[[Any, int, float], ForceDistributor]

#: The force distributions ``ControllerConfig.method`` can name: name -> factory.
DISTRIBUTORS: dict[str, DistributorFactory] = {}


def register_distributor(name: str, factory: DistributorFactory) -> None:
    """Make ``factory`` available as ``ControllerConfig(method=name)``.

    Raises
    ------
    InvalidInputError
        If ``name`` is not a non-empty string or ``factory`` is not callable.
    """
    if not isinstance(name, str) or not name:
        raise InvalidInputError(f"a force distributor's name must be a non-empty string, got {name!r}")
    if not callable(factory):
        raise InvalidInputError(f"the factory of force distributor {name!r} must be callable, got {factory!r}")
    DISTRIBUTORS[name] = factory
