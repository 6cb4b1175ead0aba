"""Checked inputs of the physics: contact sets, torques, ground normals, time steps and the
generalized forces a step holds.

Every check raises :class:`~stickinsect.errors.InvalidInputError` (or
:class:`~stickinsect.errors.NonFiniteError`) with a message that names the value and
what it must be.

C++ twins: ``sim/core/src/sim/physics/applied_force.hpp``, ``sim/core/src/sim/physics/inputs.hpp``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.insect.robot import LeggedRobot
from stickinsect.schema import finite_float
from stickinsect.sim.physics.cartesian import layout_of

#: What a contact set may be given as: a boolean mask (N,) in leg order, or the names or
#: indices of the feet down.
ContactMaskLike = np.ndarray | Iterable[bool] | Iterable[str] | Iterable[int]


def contact_mask(robot: LeggedRobot, in_contact: ContactMaskLike) -> np.ndarray:
    """The contact set as a boolean array in leg order.

    Accepts a boolean array of length N, or an iterable of leg indices and/or leg names.

    Raises
    ------
    InvalidInputError
        A boolean array of the wrong length, or a foot index or name that does not exist.
    """
    n = robot.n_feet
    if isinstance(in_contact, np.ndarray) and in_contact.dtype == bool:
        if in_contact.shape != (n,):
            raise InvalidInputError(
                f"in_contact must be a boolean array of shape ({n},) in leg order, got shape {in_contact.shape}"
            )
        return in_contact
    items = list(in_contact)
    if items and all(isinstance(item, (bool, np.bool_)) for item in items):
        return contact_mask(robot, np.array(items, dtype=bool))
    mask = np.zeros(n, dtype=bool)
    for item in items:
        if isinstance(item, str):
            if item not in robot.leg_names:
                raise InvalidInputError(f"contact set names foot {item!r}; the feet are {list(robot.leg_names)}")
            mask[robot.leg_names.index(item)] = True
        elif isinstance(item, (int, np.integer)) and not isinstance(item, (bool, np.bool_)):
            if not 0 <= int(item) < n:
                raise InvalidInputError(f"contact set names foot index {int(item)}; valid indices are 0..{n - 1}")
            mask[int(item)] = True
        else:
            raise InvalidInputError(f"contact set entry {item!r} is neither a leg index nor a leg name")
    return mask


def check_torque(robot: LeggedRobot, tau: npt.ArrayLike) -> np.ndarray:
    """``tau`` as a float array of length nv, finite, with zero body entries.

    Raises
    ------
    InvalidInputError
        Wrong length, or a nonzero entry among the first six (the body has no actuator).
    NonFiniteError
        NaN or infinity in ``tau``.
    """
    tau = np.asarray(tau, dtype=float)
    if tau.shape != (robot.nv,):
        raise InvalidInputError(f"tau must have shape ({robot.nv},), got {tau.shape}")
    if not math.isfinite(float(tau @ tau)):
        bad = np.flatnonzero(~np.isfinite(tau))
        if bad.size:
            raise NonFiniteError(f"tau holds non-finite values at indices {bad.tolist()}")
    if np.count_nonzero(tau[:6]):
        raise InvalidInputError(f"tau[:6] must be zero (the body has no actuator), got {tau[:6].tolist()}")
    return tau


def check_normals(robot: LeggedRobot, normals: npt.ArrayLike | None) -> np.ndarray:
    """Ground normals at the feet as an (N, 3) array; None: +z at every foot (shared array)."""
    if normals is None:
        return layout_of(robot).up
    normals = np.asarray(normals, dtype=float)
    if normals.shape != (robot.n_feet, 3):
        raise InvalidInputError(f"normals must have shape ({robot.n_feet}, 3), got {normals.shape}")
    return normals


def check_time_step(dt: float) -> float:
    """``dt`` as a float, after checking it is finite and positive.

    Raises
    ------
    InvalidInputError
        ``dt <= 0``.
    NonFiniteError
        ``dt`` is NaN or infinite.
    """
    dt = finite_float(dt, "time step")
    if dt <= 0.0:
        raise InvalidInputError(f"time step must be positive, got {dt}")
    return dt


def body_wrench_force(
    robot: LeggedRobot, q: np.ndarray, force: npt.ArrayLike, torque: npt.ArrayLike | None = None
) -> np.ndarray:
    """The generalized force (nv) of a wrench on the body at its origin, inertial frame.

    Pinocchio's free-flyer velocity is the body twist in body axes, so the power
    ``F . v_origin + T . omega`` of a force ``F`` and torque ``T`` (both in I) is that of
    ``(R^T F, R^T T)`` on ``v[:6]``, with ``R = ^I R_B``.
    """
    rotation = pin.Quaternion(np.asarray(q[3:7], dtype=float)).toRotationMatrix()
    generalized = np.zeros(robot.nv)
    generalized[:3] = rotation.T @ np.asarray(force, dtype=float)
    if torque is not None:
        generalized[3:6] = rotation.T @ np.asarray(torque, dtype=float)
    return generalized


def applied_force(robot: LeggedRobot, tau: npt.ArrayLike, external_force: npt.ArrayLike | None = None) -> np.ndarray:
    """The generalized force a step holds: ``tau`` (checked: finite, zero on the body)
    plus an optional ``external_force`` (nv, may act on the body, e.g. a push).

    Raises
    ------
    InvalidInputError, NonFiniteError
        Bad ``tau``, or an ``external_force`` of the wrong shape or not finite.
    """
    tau = check_torque(robot, tau)
    if external_force is None:
        return tau
    external_force = np.asarray(external_force, dtype=float)
    if external_force.shape != (robot.nv,):
        raise InvalidInputError(f"external_force must have shape ({robot.nv},), got {external_force.shape}")
    if not np.all(np.isfinite(external_force)):
        raise NonFiniteError(f"external_force holds non-finite values: {external_force.tolist()}")
    return tau + external_force
