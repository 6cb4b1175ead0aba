"""Closed-form leg kinematics of the stick insect: the Appendix A chain and its inverse.

The chain is (3.9) with the link transformations (A.2)-(A.5), with SPEC's correction of
the offsets: frame 1 shares the origin of frame 0, and the offsets are l1 from frame 1
to 2, l2 from 2 to 3 and l3 from 3 to the foot E. For a left leg, in body coordinates,

    ^B p_E = ^B p_0 + ^B R_0 ^0 R_1(th1) [ (l1,0,0) + ^1 R_2(th2) [ (l2,0,0) + ^2 R_3(th3) (l3,0,0) ] ]

A right leg is the mirror image of the left one in the body's x-z plane, with the same
joint angles (so a positive th1 protracts every leg). Pinocchio computes the same
kinematics from the URDF; this module gives the closed-form inverse used for the initial
condition and for checking reachability.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError, UnreachableTargetError
from stickinsect.insect.parameters import LEG_NAMES, InsectParameters

MIRROR = np.diag([1.0, -1.0, 1.0])


def rotation_0_1(theta1: float) -> np.ndarray:
    """``^0 R_1`` of (A.3): a rotation by -theta1 about z_0, as printed."""
    c, s = math.cos(theta1), math.sin(theta1)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_1_2(theta2: float) -> np.ndarray:
    """``^1 R_2`` of (A.4): z_2 = y_1, x_2 = cos(theta2) x_1 + sin(theta2) z_1."""
    c, s = math.cos(theta2), math.sin(theta2)
    return np.array([[c, s, 0.0], [0.0, 0.0, 1.0], [s, -c, 0.0]])


def rotation_2_3(theta3: float) -> np.ndarray:
    """``^2 R_3`` of (A.5): a rotation by theta3 about z_2."""
    c, s = math.cos(theta3), math.sin(theta3)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_zyx(yaw: float, pitch: float, roll: float) -> np.ndarray:
    """``^I R_B`` of (A.1): Rz(q4) Ry(q5) Rx(q6), q4 yaw, q5 pitch, q6 roll."""
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _leg_index(leg: int | str) -> int:
    if isinstance(leg, str):
        if leg not in LEG_NAMES:
            raise InvalidInputError(f"unknown leg {leg!r}; legs are {LEG_NAMES}")
        return LEG_NAMES.index(leg)
    if not 0 <= int(leg) < len(LEG_NAMES):
        raise InvalidInputError(f"leg index {leg} outside 0..{len(LEG_NAMES) - 1}")
    return int(leg)


def foot_position_body(
    parameters: InsectParameters, leg: int | str, joint_angles: Sequence[float] | np.ndarray
) -> np.ndarray:
    """Foot position ``^B p_E`` (m) of one leg in body coordinates, by the chain (3.9)."""
    index = _leg_index(leg)
    theta1, theta2, theta3 = (float(angle) for angle in joint_angles)
    left_base = parameters.leg_base_rotation(0)
    l1, l2, l3 = (segment.length for segment in parameters.segments)
    p_E_in_2 = np.array([l2, 0.0, 0.0]) + rotation_2_3(theta3) @ np.array([l3, 0.0, 0.0])
    p_E_in_1 = np.array([l1, 0.0, 0.0]) + rotation_1_2(theta2) @ p_E_in_2
    left_offset = left_base @ rotation_0_1(theta1) @ p_E_in_1
    offset = left_offset if index < 3 else MIRROR @ left_offset
    return parameters.attachment_point(index) + offset


def leg_inverse_kinematics(
    parameters: InsectParameters,
    leg: int | str,
    foot_position: npt.ArrayLike,
    check_limits: bool = True,
) -> np.ndarray:
    """Joint angles (theta1, theta2, theta3) that put a foot at a point in body coordinates.

    The closed-form inverse of :func:`foot_position_body`, on the branch with the knee
    above the line from the femur joint to the foot (0 < theta3 < pi), the stick
    insect's posture.

    Parameters
    ----------
    parameters : InsectParameters
        The model.
    leg : int or str
        Leg index 0..5 or name ``"L1"`` ... ``"R3"``.
    foot_position : array_like, shape (3,)
        Desired foot position in body coordinates (m), relative to the body's centre of mass.
    check_limits : bool
        Also reject solutions outside the joint limits.

    Raises
    ------
    UnreachableTargetError
        If the point is farther than the stretched leg reaches, closer than the folded leg
        reaches, on the coxa axis, or (with ``check_limits``) needs angles outside the limits.
    """
    index = _leg_index(leg)
    name = LEG_NAMES[index]
    target = np.asarray(foot_position, dtype=float)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise InvalidInputError(f"leg {name}: foot position must be 3 finite numbers, got {target}")
    offset = target - parameters.attachment_point(index)
    if index >= 3:
        offset = MIRROR @ offset
    # Components of the offset in frame 0: (c th1 rho, -s th1 rho, h) by (A.3).
    a, b, h = parameters.leg_base_rotation(0).T @ offset
    l1, l2, l3 = (segment.length for segment in parameters.segments)
    radial = math.hypot(a, b)
    if radial < 1e-12:
        raise UnreachableTargetError(name, target, "the point lies on the coxa axis")
    theta1 = math.atan2(-b, a)
    rho = radial - l1
    distance_sq = rho * rho + h * h
    cos_theta3 = (distance_sq - l2 * l2 - l3 * l3) / (2.0 * l2 * l3)
    if cos_theta3 > 1.0:
        raise UnreachableTargetError(
            name,
            target,
            f"femur joint to foot distance {math.sqrt(distance_sq):.4g} m exceeds the "
            f"stretched leg's reach l2 + l3 = {l2 + l3:.4g} m",
        )
    if cos_theta3 < -1.0:
        raise UnreachableTargetError(
            name,
            target,
            f"femur joint to foot distance {math.sqrt(distance_sq):.4g} m is below the "
            f"folded leg's reach |l2 - l3| = {abs(l2 - l3):.4g} m",
        )
    theta3 = math.acos(cos_theta3)
    theta2 = math.atan2(h, rho) + math.atan2(l3 * math.sin(theta3), l2 + l3 * math.cos(theta3))
    angles = np.array([theta1, theta2, theta3])
    if check_limits:
        for k, (angle, lower, upper) in enumerate(
            zip(angles, parameters.joint_lower, parameters.joint_upper, strict=True)
        ):
            if not lower <= angle <= upper:
                raise UnreachableTargetError(
                    name,
                    target,
                    f"joint {k + 1} angle {math.degrees(angle):.2f} deg outside its limits "
                    f"[{math.degrees(lower):.1f}, {math.degrees(upper):.1f}] deg",
                )
    return angles
