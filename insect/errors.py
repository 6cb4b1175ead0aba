"""The project's exception hierarchy.

Every error raised on bad input by ``insect``, ``control`` or ``sim`` derives from
:class:`StickInsectError`, so a caller can catch the whole family at once, and each
message names the offending value and the limit it broke.
"""

from __future__ import annotations


class StickInsectError(Exception):
    """Base class of every error raised by this toolkit."""


class InvalidInputError(StickInsectError, ValueError):
    """An argument is out of its range, of the wrong shape, or not finite."""


class NonFiniteError(InvalidInputError):
    """A state, torque or parameter holds NaN or infinity."""


class ModelFileError(StickInsectError, FileNotFoundError):
    """A robot description file is missing or cannot be parsed."""


class SingularJacobianError(StickInsectError):
    """A leg Jacobian is singular (leg stretched straight or folded flat).

    Attributes
    ----------
    leg : str
        Name of the leg, e.g. ``"L2"``.
    sigma_min : float
        Smallest singular value of the leg's 3x3 Jacobian, in metres (per radian).
    limit : float
        The tolerance it fell below (m), ``LeggedRobot.singular_tolerance``.
    """

    def __init__(self, leg: str, sigma_min: float, limit: float) -> None:
        self.leg = leg
        self.sigma_min = float(sigma_min)
        self.limit = float(limit)
        super().__init__(
            f"leg {leg}: Jacobian is singular (smallest singular value {sigma_min:.3e} m below the limit {limit:.3e} m)"
        )


class UnreachableTargetError(StickInsectError):
    """A foot target lies outside its leg's workspace or joint limits.

    Attributes
    ----------
    leg : str
        Name of the leg, e.g. ``"L2"``.
    target : array_like, shape (3,)
        The foot position asked for (m), body coordinates.
    reason : str
        Which limit it breaks, with the numbers: the reach l2 + l3 or ``|l2 - l3|`` (m), a
        joint's range (deg), or a point on the coxa axis.
    """

    def __init__(self, leg: str, target: object, reason: str) -> None:  # target: the point (m), shown
        self.leg = leg
        self.target = target
        self.reason = reason
        super().__init__(f"leg {leg}: foot target {target} is unreachable: {reason}")


class SolverError(StickInsectError):
    """A numerical solver (QP, active-set loop) failed to return a usable answer."""


class TheoremWarning(UserWarning):
    """Parameters break an assumption of a theorem the code relies on."""
