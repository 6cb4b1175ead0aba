"""The wrench side of the force distribution: the matrix of (4.7), the wrench of ground forces
(4.5-4.7), how far forces miss a wrench, and the joint torques that realise them (4.11).

Feet are in body coordinates relative to the body's centre of mass; the wrench is
(force, torque) on the body in body coordinates. The wrench error is measured as
``||[df; dtau / l]||`` with a length scale ``l`` (``DEFAULT_LENGTH_SCALE`` = 20 mm, about the
feet's distance from the centre of mass): a torque error of ``tau`` counts as much as a force
error of ``tau / l``.

C++ twin: ``sim/core/src/control/forces/wrench.hpp``.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError, NonFiniteError

__all__ = [
    "DEFAULT_LENGTH_SCALE",
    "check_ground_frame",
    "check_inputs",
    "check_length_scale",
    "fill_grasp",
    "grasp_matrix",
    "torques_from_forces",
    "wrench_of_forces",
    "wrench_residual",
]

#: Lever arm (m) that converts torque errors into force errors: about the feet's
#: root-mean-square distance from the centre of mass in the nominal stance (19.7 mm).
DEFAULT_LENGTH_SCALE = 0.02

_MINUS_LEVI_CIVITA = np.zeros((3, 3, 3))
for _a, _b, _j in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _MINUS_LEVI_CIVITA[_a, _b, _j] = -1.0
    _MINUS_LEVI_CIVITA[_b, _a, _j] = 1.0
_IDENTITY_ROWS = np.eye(3)[:, None, :]
_IDENTITY_FRAME = np.eye(3)  # the default ground frame (level body); read-only
_IDENTITY_FRAME.flags.writeable = False


def check_inputs(
    feet: npt.ArrayLike, in_contact: npt.ArrayLike, wrench: npt.ArrayLike
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``feet`` (N, 3), ``in_contact`` (N,) bool and ``wrench`` (6,) as arrays, checked for shape and finiteness."""
    feet = np.asarray(feet, dtype=float)
    in_contact = np.asarray(in_contact, dtype=bool)
    wrench = np.asarray(wrench, dtype=float)
    if feet.ndim != 2 or feet.shape[1] != 3:
        raise InvalidInputError(f"feet must have shape (N, 3), got {feet.shape}")
    if in_contact.shape != (feet.shape[0],):
        raise InvalidInputError(f"in_contact must have shape ({feet.shape[0]},) to match feet, got {in_contact.shape}")
    if wrench.shape != (6,):
        raise InvalidInputError(f"wrench must have shape (6,), got {wrench.shape}")
    # One finite sum is finite exactly when no entry is NaN or inf (barring overflow,
    # which the exact check then clears): cheap on the hot path.
    if not math.isfinite(float(feet.sum()) + float(wrench.sum())) and not (
        np.isfinite(feet).all() and np.isfinite(wrench).all()
    ):
        raise NonFiniteError(f"feet or wrench hold non-finite values: feet {feet.tolist()}, wrench {wrench.tolist()}")
    return feet, in_contact, wrench


def check_ground_frame(ground_frame: npt.ArrayLike | None) -> np.ndarray:
    """``ground_frame`` (``^B R_I``) as a checked rotation; None: the identity (a level body)."""
    if ground_frame is None:
        return _IDENTITY_FRAME
    frame = np.asarray(ground_frame, dtype=float)
    if frame.shape != (3, 3):
        raise InvalidInputError(f"ground_frame must be a finite 3x3 rotation, got {frame!r}")
    # np.allclose(R^T R, I, atol=1e-8) in plain floats (the controller checks every step);
    # a NaN or inf entry makes a product non-finite, and every comparison with it false.
    (a, b, c), (d, e, f), (g, h, i) = frame.tolist()
    diagonal = (a * a + d * d + g * g - 1.0, b * b + e * e + h * h - 1.0, c * c + f * f + i * i - 1.0)
    off_diagonal = (a * b + d * e + g * h, a * c + d * f + g * i, b * c + e * f + h * i)
    if not (all(abs(x) <= 1e-8 + 1e-5 for x in diagonal) and all(abs(x) <= 1e-8 for x in off_diagonal)):
        raise InvalidInputError(f"ground_frame must be a finite rotation matrix (orthonormal), got {frame.tolist()}")
    return frame


def check_length_scale(length_scale: float) -> float:
    """``length_scale`` (m) as a float, checked to be finite and > 0."""
    if not (math.isfinite(length_scale) and length_scale > 0.0):
        raise InvalidInputError(f"length_scale must be a positive length in m, got {length_scale!r}")
    return float(length_scale)


def grasp_matrix(feet: np.ndarray, length_scale: float = 1.0) -> np.ndarray:
    """The matrix of (4.7) for the given feet, torque rows divided by ``length_scale``.

    Parameters
    ----------
    feet : ndarray, shape (k, 3)
        Positions ``p_i`` of the feet used, body coordinates, relative to the centre of mass.
    length_scale : float
        ``l``; 1 gives (4.7) itself.

    Returns
    -------
    ndarray, shape (6, 3k)
        ``[[I_3 ... I_3], [p_1^ ... p_k^] / l]`` with ``p^`` the cross-product matrix.
    """
    k = feet.shape[0]
    matrix = np.zeros((6, 3 * k))
    fill_grasp(matrix, feet / length_scale)
    return matrix


def fill_grasp(matrix: np.ndarray, scaled_feet: np.ndarray) -> None:
    """Write (4.7) for ``scaled_feet`` (k, 3) into ``matrix`` (6, 3k), in place."""
    k = scaled_feet.shape[0]
    blocks = matrix.reshape(6, k, 3)
    blocks[:3] = _IDENTITY_ROWS
    # p^[a, b] = -eps_abj p_j = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
    blocks[3:] = np.einsum("abj,kj->akb", _MINUS_LEVI_CIVITA, scaled_feet)


def wrench_of_forces(feet: npt.ArrayLike, forces: npt.ArrayLike) -> np.ndarray:
    """The wrench ``[sum f_i; sum p_i x f_i]`` that ground forces put on the body (4.5-4.7)."""
    feet = np.asarray(feet, dtype=float)
    forces = np.asarray(forces, dtype=float)
    # sum_i p_i x f_i written out: np.cross costs ~20 us on these tiny arrays.
    x, y, z = feet.T
    fx, fy, fz = forces.T
    wrench = np.empty(6)
    wrench[:3] = forces.sum(axis=0)
    wrench[3] = y @ fz - z @ fy
    wrench[4] = z @ fx - x @ fz
    wrench[5] = x @ fy - y @ fx
    return wrench


def wrench_residual(
    feet: npt.ArrayLike, forces: npt.ArrayLike, wrench: npt.ArrayLike, length_scale: float = DEFAULT_LENGTH_SCALE
) -> float:
    """``||[sum f - f^B; (sum p x f - tau^B) / l]||`` in N: how far the forces miss the wrench."""
    error = wrench_of_forces(feet, forces) - np.asarray(wrench, dtype=float)
    error[3:] /= length_scale
    return float(np.linalg.norm(error))


def torques_from_forces(leg_jacobians_body: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """``tau_B_i = -J_l_i^T f_i`` (4.11): leg joint torques that press foot i on the ground
    with ``-f_i``, so that the ground pushes back with ``f_i``.

    Parameters
    ----------
    leg_jacobians_body : ndarray, shape (N, 3, 3)
        ``J_l_i`` (leg joint rates to foot velocity in body coordinates).
    forces : ndarray, shape (N, 3)
        Ground forces on the feet, body coordinates.

    Returns
    -------
    ndarray, shape (N, 3)
        Joint torques per leg, in the order of ``robot.leg_velocity_indices``.
    """
    return -np.einsum("kij,ki->kj", leg_jacobians_body, forces)
