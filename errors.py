"""The project's exception hierarchy.

Every error raised on bad input by ``insect``, ``control`` or ``sim`` derives from
:class:`StickInsectError`, so a caller can catch the whole family at once, and each
message names the offending value and the limit it broke.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class StickInsectError(Exception):
    """Base class of every error raised by this toolkit."""


class InvalidInputError(StickInsectError, ValueError):
    """An argument is out of its range, of the wrong shape, or not finite."""


class NonFiniteError(InvalidInputError):
    """A state, torque or parameter holds NaN or infinity."""


class UnknownFieldError(InvalidInputError, TypeError):
    """A keyword names no field of a configuration (a TypeError too, as Python's own
    unexpected keyword is); the message offers the closest names.

    Attributes
    ----------
    name : str
        The name given.
    suggestions : list of str
        The known names closest to it (:func:`difflib.get_close_matches`), best first.
    """

    def __init__(self, owner: str, name: str, known: Iterable[str], renamed: dict[str, str] | None = None) -> None:
        self.name = name
        self.suggestions = difflib.get_close_matches(name, sorted(known), n=3)
        if renamed and name in renamed:
            # A former name is read from old files only; a caller is told its new name.
            self.suggestions = [renamed[name]]
            hint = f"; it was renamed {renamed[name]!r}"
        elif self.suggestions:
            names = [repr(suggestion) for suggestion in self.suggestions]
            hint = (
                "; did you mean "
                + (" or ".join(names) if len(names) < 3 else f"{names[0]}, {names[1]} or {names[2]}")
                + "?"
            )
        else:
            hint = ""
        super().__init__(f"{owner} has no field {name!r}{hint}")


class MissingExtraError(StickInsectError, ModuleNotFoundError):
    """A feature needs an optional dependency that is not installed; the message names the
    ``pyproject.toml`` extra that brings it (:mod:`stickinsect.insect.extras`)."""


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
