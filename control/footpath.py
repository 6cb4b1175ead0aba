"""The desired foot path (4.1): foot position and velocity in body coordinates from the phase.

(4.1) gives the foot relative to the leg's attachment point, in body axes. Its vector
reads (forward, vertical, lateral) (SPEC):

    stance (0 <= theta < 1):  x = L (1/2 - theta),            z = -H_B,
    swing  (1 <= theta < 2):  x = -L/2 cos(pi (theta - 1)),   z = H sin(pi (theta - 1)) - H_B,
    lateral, both:            y = +W for a left leg (L1..L3), -W for a right leg (R1..R3).

The path is continuous in position at both changes: at theta = 1 stance ends at
x = -L/2 and swing starts at -L/2 cos 0 = -L/2; at theta = 2 swing ends at L/2, where
stance starts; z = -H_B at both ends of the swing. Its velocity jumps there (the stance
moves the foot back at constant speed, the swing starts and ends at rest along x). Because
it depends on theta alone, changing r (which the pattern generator does without moving
theta) never moves the desired foot.

The velocity is ``dx/dtheta * dtheta/dt`` with ``dtheta/dt`` from the pattern generator
(its rate (2.12) plus coupling), or the nominal rate (2.12) if none is given.

A feedback gait generator may move each leg's path (:class:`PathOffsets`, all zero: the
thesis's path): its stance start (the anterior extreme position, AEP) forward by ``a``, its
stance end (the posterior extreme position, PEP) forward by ``p``, its lift by ``h`` and its
reach below the stance line by ``e``. With ``u = theta - 1`` the path (4.1) becomes::

    stance:  x = L (1/2 - theta) + a (1 - theta) + p theta,        z = -(d + e)(1 - theta),
    swing:   x = -L/2 cos(pi u) + m u (2u - 1)(u - 1) + p (1 + cos(pi u))/2 + a (1 - cos(pi u))/2,
             z = (H + h) sin(pi u) - (d + e) u,

still continuous at both changes for any offsets held across them: the stance ends and the
swing starts at ``-L/2 + p``, the swing ends and the stance starts at ``L/2 + a`` and
``-(d + e)``. ``a`` and ``e`` do not enter at theta = 1, nor ``p`` and ``h`` at theta = 0
(= 2), so a generator may change them there without moving the foot.

C++ twin: ``sim/core/src/control/footpath.hpp``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError, NonFiniteError

if TYPE_CHECKING:  # annotations only
    from stickinsect.insect.robot import LeggedRobot

#: Default stride L (m): neighbouring coxae are 14 mm apart, so 12 mm strides keep the
#: feet of neighbouring legs 2 mm apart at the closest, and keep the legs' joints inside
#: their limits (joint 1 about +-23 deg).
DEFAULT_STRIDE_LENGTH = 12.0e-3
#: Default lift H (m): half the body height H_B = 8 mm clears small obstacles while the
#: swing stays well inside the leg's workspace (the knee does not straighten).
DEFAULT_LIFT_HEIGHT = 4.0e-3


def stance_plane_path(
    theta: npt.ArrayLike,
    stride_length: float,
    lift_height: float,
    touchdown_slope: float = 0.0,
    touchdown_depth: float = 0.0,
    offsets: PathOffsets | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The forward and vertical parts of (4.1) and their derivatives in theta, any shape.

    Parameters
    ----------
    theta : array_like
        Period-2 phases in [0, 2) (not wrapped here).
    stride_length, lift_height : float
        L and H (m).
    touchdown_slope, touchdown_depth : float
        ``m`` and ``d`` of :class:`FootPath` (0, 0: the thesis's path).
    offsets : PathOffsets, optional
        Per-leg moves of the path (the module's docstring); ``theta``'s last axis is the
        legs'. None: none.

    Returns
    -------
    forward, vertical, d_forward, d_vertical : ndarray, shape of ``theta``
        ``x`` relative to the attachment point (m) and ``z`` relative to the stance line
        (m; add ``-H_B`` for the attachment point), and their derivatives in theta (m).
    """
    theta = np.asarray(theta, dtype=float)
    # H, d and the offsets are scalars without offsets, per-leg arrays (theta's last axis) with them.
    H: float | np.ndarray
    d: float | np.ndarray
    a: float | np.ndarray
    p: float | np.ndarray
    h: float | np.ndarray
    e: float | np.ndarray
    L, H, m, d = stride_length, lift_height, touchdown_slope, touchdown_depth
    swing = theta >= 1.0
    angle = math.pi * (theta - 1.0)
    cos_a, sin_a = np.cos(angle), np.sin(angle)
    s = theta - 1.0
    a = p = h = e = 0.0
    if offsets is not None:
        a, p, h, e = (np.asarray(v, dtype=float) for v in (offsets.aep, offsets.pep, offsets.lift, offsets.depth))
    H, d = H + h, d + e
    forward = np.where(
        swing,
        -0.5 * L * cos_a + m * s * (2.0 * s - 1.0) * (s - 1.0) + 0.5 * p * (1.0 + cos_a) + 0.5 * a * (1.0 - cos_a),
        L * (0.5 - theta) + a * (1.0 - theta) + p * theta,
    )
    vertical = np.where(swing, H * sin_a - d * s, -d * (1.0 - theta))
    d_forward = np.where(swing, 0.5 * math.pi * (L + a - p) * sin_a + m * (6.0 * s * s - 6.0 * s + 1.0), -L - a + p)
    d_vertical = np.where(swing, math.pi * H * cos_a - d, d)
    return forward, vertical, d_forward, d_vertical


@dataclass(frozen=True)
class PathOffsets:
    """Per-leg moves of the foot path (4.1) a feedback gait generator asks for (m; zeros:
    the thesis's path; the module's docstring gives the path with them).

    Attributes
    ----------
    aep, pep : tuple of float
        Forward moves of the anterior extreme position (where the swing ends and the stance
        starts, ``L/2`` relative to the attachment point) and of the posterior extreme
        position (where the stance ends and the swing starts, ``-L/2``), body x.
    lift : tuple of float
        Added to the swing's lift height H.
    depth : tuple of float
        Added to the touchdown depth d: the swing ends this much lower (a foot reaching
        down for ground it did not find), the stance rises back to the stance line.
    """

    aep: tuple[float, ...]
    pep: tuple[float, ...]
    lift: tuple[float, ...]
    depth: tuple[float, ...]

    def __post_init__(self) -> None:
        n_legs = len(self.aep)
        for name in ("aep", "pep", "lift", "depth"):
            values = tuple(float(v) for v in getattr(self, name))
            if len(values) != n_legs or not all(math.isfinite(v) for v in values):
                raise InvalidInputError(f"PathOffsets.{name} must be {n_legs} finite lengths (m), got {values}")
            object.__setattr__(self, name, values)

    @classmethod
    def zeros(cls, n_legs: int) -> PathOffsets:
        """No move: the thesis's path for ``n_legs`` legs."""
        zero = (0.0,) * n_legs
        return cls(zero, zero, zero, zero)


def nominal_phase_rates(theta: np.ndarray, r: float, t_swing: float) -> np.ndarray:
    """``dtheta/dt`` of the uncoupled oscillators (2.12): r/t_swing in stance, 1/t_swing in swing."""
    theta = np.mod(np.asarray(theta, dtype=float), 2.0)
    return np.where(theta < 1.0, r / t_swing, 1.0 / t_swing)


@dataclass(frozen=True)
class FootPath:
    """The path (4.1) of every foot.

    Attributes
    ----------
    stride_length : float
        L (m).
    lift_height : float
        H (m).
    stance_width : float
        W (m), lateral distance of the foot out from its attachment point.
    body_height : float
        H_B (m), the foot's depth below its attachment point during stance.
    attachment_points : ndarray, shape (N, 3)
        ``^B p_0`` of each leg (body coordinates, relative to the body's centre of mass).
    sides : ndarray, shape (N,)
        +1 for left legs, -1 for right legs.
    touchdown_slope : float
        ``m`` (m per unit phase): the forward path's slope at both ends of the swing.
        0 is the thesis's swing, ``-L/2 cos(pi s)`` (``s = theta - 1``), which lands the
        foot at the body's speed over the ground. ``m = -L r`` matches the stance
        (ground-speed matching): the swing ``-L/2 cos(pi s) + m s (2 s - 1)(s - 1)``
        then lands the foot at rest relative to the ground (the added cubic is zero
        at both ends and mid-swing, at most ``0.096 |m|``), so touchdown impulses have
        no tangential part for friction to fail on.
    touchdown_depth : float
        ``d`` (m): the swing ends ``d`` below the stance line and the stance rises back
        to it, vertical ``H sin(pi s) - d s`` in swing and ``-d (1 - theta)`` in stance
        (continuous at both switches). 0 is the thesis's path. With ``d > 0`` a foot
        reaches for the ground: it touches down before the swing ends even when the
        body rides high or pitched, or the ground is lower, instead of hovering above
        it while its tripod needs it.
    stroke_shifts : ndarray, shape (N,), optional
        Forward move of each leg's whole path (m, body x; empty: zeros, the thesis's strokes
        centred on the attachment points). With the thesis's strokes a tripod's triangle
        (front and hind foot of one side, middle foot of the other) leaves the centre of
        mass behind its middle-hind edge for the first sixth of its stance at r = 1, where
        no other foot carries, so the body tips back and lifts the front foot; moving the
        middle and hind strokes back keeps it inside (``docs/beyond.md``).
    """

    stride_length: float
    lift_height: float
    stance_width: float
    body_height: float
    attachment_points: np.ndarray
    sides: np.ndarray
    touchdown_slope: float = 0.0
    touchdown_depth: float = 0.0
    stroke_shifts: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        for name in (
            "stride_length",
            "lift_height",
            "stance_width",
            "body_height",
            "touchdown_slope",
            "touchdown_depth",
        ):
            object.__setattr__(self, name, float(getattr(self, name)))
        object.__setattr__(self, "attachment_points", np.array(self.attachment_points, dtype=float))
        object.__setattr__(self, "sides", np.array(self.sides, dtype=float))
        for name in ("stride_length", "lift_height", "stance_width", "body_height", "touchdown_depth"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise InvalidInputError(f"{name} must be a finite length >= 0 m, got {value!r}")
        if self.body_height <= 0.0:
            raise InvalidInputError(f"body_height must be > 0, got {self.body_height!r}")
        n_legs = self.sides.shape[0]
        if self.sides.shape != (n_legs,) or self.attachment_points.shape != (n_legs, 3):
            raise InvalidInputError(
                f"attachment_points must have shape (N, 3) and sides (N,), got "
                f"{self.attachment_points.shape} and {self.sides.shape}"
            )
        shifts = np.array(self.stroke_shifts, dtype=float)
        if shifts.size == 0:  # the default: the thesis's centred strokes
            shifts = np.zeros(n_legs)
        if shifts.shape != (n_legs,) or not np.isfinite(shifts).all():
            raise InvalidInputError(f"stroke_shifts must be {n_legs} finite lengths (m), got {shifts.tolist()}")
        object.__setattr__(self, "stroke_shifts", shifts)

    @classmethod
    def from_robot(
        cls,
        robot: LeggedRobot,
        stride_length: float = DEFAULT_STRIDE_LENGTH,
        lift_height: float = DEFAULT_LIFT_HEIGHT,
        stance_width: float | None = None,
        body_height: float | None = None,
        touchdown_slope: float = 0.0,
        touchdown_depth: float = 0.0,
        stroke_shifts: npt.ArrayLike | None = None,
    ) -> FootPath:
        """The path for any :class:`~stickinsect.insect.LeggedRobot`'s N legs.

        The attachment points and sides are the robot's (``robot.attachment_points``,
        ``robot.side_signs``); W and H_B default to ``robot.parameters`` (the insect's).

        Raises
        ------
        InvalidInputError
            If W or H_B is None and the robot has no ``parameters`` to take it from.
        """
        parameters: Any = getattr(robot, "parameters", None)  # InsectParameters, if the robot has them
        if parameters is None and (stance_width is None or body_height is None):
            raise InvalidInputError(
                f"a robot without insect parameters needs stance_width and body_height, "
                f"got stance_width={stance_width!r}, body_height={body_height!r}"
            )
        width = parameters.stance_width if stance_width is None else stance_width
        height = parameters.body_height if body_height is None else body_height
        return cls(
            stride_length,
            lift_height,
            width,
            height,
            robot.attachment_points,
            robot.side_signs,
            touchdown_slope,
            touchdown_depth,
            np.zeros(0) if stroke_shifts is None else np.asarray(stroke_shifts, dtype=float),
        )

    def relative(self, theta: npt.ArrayLike, offsets: PathOffsets | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(4.1): the foot relative to its attachment point, and its derivative in theta.

        Parameters
        ----------
        theta : array_like, shape (N,)
            Period-2 phases; wrapped into [0, 2).
        offsets : PathOffsets, optional
            A feedback generator's per-leg moves of the path (None: none).

        Returns
        -------
        position : ndarray, shape (N, 3)
            ``x_d(theta)``, body axes (forward x, lateral y, vertical z).
        derivative : ndarray, shape (N, 3)
            ``dx_d/dtheta``.
        """
        theta = np.asarray(theta, dtype=float) % 2.0  # wrapped into [0, 2)
        n_legs = self.sides.shape[0]
        if theta.shape != (n_legs,):
            raise InvalidInputError(f"theta must have shape ({n_legs},), got {theta.shape}")
        if not np.isfinite(theta).all():
            raise NonFiniteError(f"theta holds non-finite values: {theta.tolist()}")
        forward, vertical, d_forward, d_vertical = stance_plane_path(
            theta, self.stride_length, self.lift_height, self.touchdown_slope, self.touchdown_depth, offsets
        )
        position = np.empty((n_legs, 3))
        derivative = np.zeros((n_legs, 3))
        position[:, 0] = self.stroke_shifts + forward
        position[:, 1] = self.sides * self.stance_width
        position[:, 2] = vertical - self.body_height
        derivative[:, 0] = d_forward
        derivative[:, 2] = d_vertical
        return position, derivative

    def desired(
        self, theta: npt.ArrayLike, theta_rate: npt.ArrayLike, offsets: PathOffsets | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Desired feet in body coordinates relative to the centre of mass, and their velocity.

        Parameters
        ----------
        theta : array_like, shape (N,)
            Period-2 phases.
        theta_rate : array_like, shape (N,)
            ``dtheta/dt`` (1/s), e.g. :meth:`stickinsect.control.gait.cpg.PatternGenerator.derivative` or
            :func:`nominal_phase_rates`.
        offsets : PathOffsets, optional
            A feedback generator's per-leg moves of the path (None: none).

        Returns
        -------
        position : ndarray, shape (N, 3)
            ``^B p_0 + x_d(theta)`` (4.1).
        velocity : ndarray, shape (N, 3)
            ``dx_d/dtheta * dtheta/dt``, the rate of change of the body-coordinate position.
        """
        relative, derivative = self.relative(theta, offsets)
        rate = np.asarray(theta_rate, dtype=float)
        if rate.shape != self.sides.shape:
            raise InvalidInputError(f"theta_rate must have shape {self.sides.shape}, got {rate.shape}")
        return self.attachment_points + relative, derivative * rate[:, None]

    def desired_scalar(
        self, theta: list[float], theta_rate: list[float], offsets: PathOffsets | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`desired` in plain floats (about 3x faster on six legs).

        ``theta`` must already lie in [0, 2); no checks: the controller's hot path.
        """
        L, H, HB = self.stride_length, self.lift_height, self.body_height
        attach = self._attachment_list
        if offsets is None:
            offsets = self._no_offsets
        half_L = 0.5 * L
        m, d = self.touchdown_slope, self.touchdown_depth
        cos, sin, pi = math.cos, math.sin, math.pi
        position: list[float] = []
        velocity: list[float] = []
        for (ax, ay, az), th, rate, a, p, h, e in zip(
            attach, theta, theta_rate, offsets.aep, offsets.pep, offsets.lift, offsets.depth, strict=True
        ):
            depth = d + e
            if th < 1.0:
                position += (ax + L * (0.5 - th) + a * (1.0 - th) + p * th, ay, az - depth * (1.0 - th) - HB)
                velocity += ((-L - a + p) * rate, 0.0, depth * rate)
            else:
                u = th - 1.0
                angle = pi * u
                c, s = cos(angle), sin(angle)
                lift = H + h
                position += (
                    ax - half_L * c + m * u * (2.0 * u - 1.0) * (u - 1.0) + 0.5 * p * (1.0 + c) + 0.5 * a * (1.0 - c),
                    ay,
                    az + lift * s - depth * u - HB,
                )
                velocity += (
                    (0.5 * pi * (L + a - p) * s + m * (6.0 * u * u - 6.0 * u + 1.0)) * rate,
                    0.0,
                    (pi * lift * c - depth) * rate,
                )
        return np.array(position).reshape(-1, 3), np.array(velocity).reshape(-1, 3)

    @property
    def stroke_centres(self) -> np.ndarray:
        """Where each leg's stroke is centred (N, 3): its attachment point moved forward by
        its stroke shift, body coordinates (the anchor of ``x_d``'s forward part)."""
        centres = self.attachment_points.copy()
        centres[:, 0] += self.stroke_shifts
        return centres

    @property
    def _no_offsets(self) -> PathOffsets:
        cached = self.__dict__.get("_zero_offsets")
        if cached is None:
            cached = PathOffsets.zeros(self.sides.shape[0])
            object.__setattr__(self, "_zero_offsets", cached)
        return cached

    @property
    def _attachment_list(self) -> list[tuple[float, float, float]]:
        cached = self.__dict__.get("_attachment_cache")
        if cached is None:
            cached = [
                (float(p[0] + shift), float(p[1] + side * self.stance_width), float(p[2]))
                for p, side, shift in zip(
                    self.attachment_points, self.sides, np.asarray(self.stroke_shifts), strict=True
                )
            ]
            object.__setattr__(self, "_attachment_cache", cached)
        return cached
