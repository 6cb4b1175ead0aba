"""Quantities derived from a run's recorded ones, for its figures and recordings.

Vectorised over a leading time axis T: rotation matrices of the body quaternions, the
ZYX angles (A.1), feet in body axes, forward foot positions relative to the attachment
points (the ordinate of Figs 4.8-4.17), the support polygon of the grounded feet, and the
centre of mass projected on the ground.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stickinsect.control.stability import support_polygon as planar_hull
from stickinsect.insect.robot import zyx_euler_angles

if TYPE_CHECKING:  # annotations only
    from stickinsect.insect.robot import LeggedRobot


def quaternion_matrices(quaternions_xyzw: np.ndarray) -> np.ndarray:
    """Rotation matrices ^I R_B (T, 3, 3) of unit quaternions (T, 4) in (x, y, z, w) order."""
    x, y, z, w = np.moveaxis(np.asarray(quaternions_xyzw, dtype=float), -1, 0)
    R = np.empty(x.shape + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def euler_zyx(rotations: np.ndarray) -> np.ndarray:
    """Yaw, pitch, roll (T, 3) (rad) of rotation matrices (T, 3, 3), (A.1)."""
    return np.array([zyx_euler_angles(rotation) for rotation in rotations]).reshape(-1, 3)


def world_to_body(points: np.ndarray, positions: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """Points (T, N, 3) in the world as body coordinates about the body frame's origin:
    ``R^T (p - r)`` with body positions ``r`` (T, 3) and rotations ``R`` (T, 3, 3)."""
    return np.einsum("tji,tkj->tki", rotations, points - positions[:, None, :])


def body_to_world(points_body: np.ndarray, positions: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """Body-frame points (T, N, 3) in the world: ``r + R p_B``."""
    return positions[:, None, :] + np.einsum("tij,tkj->tki", rotations, points_body)


def forward_positions(feet_body: np.ndarray, attachment_x: np.ndarray) -> np.ndarray:
    """Forward foot positions (T, N) (m) relative to the attachment points: body-frame x
    of each foot minus its attachment's (Figs 4.8-4.17)."""
    return feet_body[..., 0] - attachment_x


def support_polygon(foot_positions: np.ndarray, in_contact: np.ndarray) -> np.ndarray:
    """The grounded feet's support polygon (k, 3): the corners of their convex hull in the
    x-y plane (:func:`stickinsect.control.stability.support_polygon`, counter-clockwise),
    each at its foot's height.

    Collinear and repeated points are dropped; one or two grounded feet give a point or a
    segment, none an empty (0, 3) array.
    """
    points = np.asarray(foot_positions, dtype=float)[np.asarray(in_contact, dtype=bool)]
    if len(points) == 0:
        return np.empty((0, 3))
    first = {xy: k for k, xy in reversed(list(enumerate(map(tuple, points[:, :2].tolist()))))}
    return points[[first[xy] for xy in map(tuple, planar_hull(points[:, :2]).tolist())]]


def com_projection(robot: LeggedRobot, q: np.ndarray) -> np.ndarray:
    """The centre of mass (T, 3) projected on the ground plane z = 0, of configurations (T, nq)."""
    import pinocchio as pin

    data = robot.model.createData()
    com = np.array([pin.centerOfMass(robot.model, data, qi, False) for qi in q]).reshape(-1, 3)
    com[:, 2] = 0.0
    return com


__all__ = [
    "body_to_world",
    "com_projection",
    "euler_zyx",
    "forward_positions",
    "quaternion_matrices",
    "support_polygon",
    "world_to_body",
]
