"""A floating-base robot with N point feet, loaded into Pinocchio.

:class:`LeggedRobot` gives, for a configuration ``q`` (free-flyer position, unit
quaternion (x, y, z, w), then the leg joints) and a velocity ``v`` (body twist in the
body frame, then the joint rates), the terms of the thesis's equations of motion (3.1):
the mass matrix ``M``, the nonlinear effects ``V + G`` and the generalized gravity ``G``;
the feet's positions, Jacobians and velocity-dependent accelerations (``Jdot v``); and
the cartesian coordinates ``x`` of 3.2.1 with their Jacobian ``J``.

Nothing here is specific to the stick insect: any URDF whose feet each hang off a chain
of exactly three joints works, so the same code runs the example-robot-data quadrupeds.

Cartesian coordinates (SPEC, 3.2.1): ``x = (body pose, 6; foot positions in I, 3N)``.
Velocities in ``x`` use the body twist for the body block (Pinocchio's free-flyer
velocity), so ``J = dx/dq`` is block lower triangular,

    J = [[ I_6,  0 ],
         [ J_b,  D ]],   D = blockdiag(J_11, ..., J_NN),

with ``J_b`` the feet's dependence on the body twist and ``J_ii`` the 3x3 Jacobian of
foot i with respect to its own leg's joints. ``J`` is invertible while every ``J_ii`` is,
and ``J^-1 = [[I, 0], [-D^-1 J_b, D^-1]]`` is applied through the 3x3 blocks.

C++ twin: ``sim/core/src/insect/robot.hpp``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from stickinsect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
)

#: Largest deviation of the quaternion's norm from 1 accepted in a configuration.
QUATERNION_TOLERANCE = 1e-6
_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass
class ModelTerms:
    """Everything one simulation step needs from the model, at one state (q, v).

    Attributes
    ----------
    q, v : ndarray
        The state the terms were computed at.
    M : ndarray, shape (nv, nv)
        Mass matrix (3.1), symmetric.
    nonlinear_effects : ndarray, shape (nv,)
        ``V(q, v) + G(q)`` of (3.1): Coriolis, centrifugal and gravity terms.
    gravity : ndarray, shape (nv,)
        ``G(q)``, the generalized gravity (3.31).
    body_rotation : ndarray, shape (3, 3)
        ``^I R_B``.
    body_position : ndarray, shape (3,)
        ``^I p_B``, the body frame's origin.
    foot_positions : ndarray, shape (N, 3)
        Feet in the inertial frame.
    foot_jacobians : ndarray, shape (N, 3, nv)
        Linear Jacobians of the feet, inertial-frame axes.
    foot_drift : ndarray, shape (N, 3)
        ``Jdot v`` of each foot (3.6): its classical acceleration at zero ``vdot``.
    leg_jacobians : ndarray, shape (N, 3, 3)
        ``J_ii``: each foot's Jacobian with respect to its own leg's three joints,
        inertial-frame axes (the diagonal blocks of ``J``).
    centre_of_mass : ndarray, shape (3,), optional
        The whole robot's centre of mass in the inertial frame.
    """

    q: np.ndarray
    v: np.ndarray
    M: np.ndarray
    nonlinear_effects: np.ndarray
    gravity: np.ndarray
    body_rotation: np.ndarray
    body_position: np.ndarray
    foot_positions: np.ndarray
    foot_jacobians: np.ndarray
    foot_drift: np.ndarray
    leg_jacobians: np.ndarray
    centre_of_mass: np.ndarray | None = None

    @property
    def foot_velocities(self) -> np.ndarray:
        """Feet velocities in the inertial frame, shape (N, 3)."""
        return self.foot_jacobians @ self.v

    @property
    def foot_positions_body(self) -> np.ndarray:
        """Feet in body coordinates, relative to the body frame's origin, shape (N, 3)."""
        return (self.foot_positions - self.body_position) @ self.body_rotation

    @property
    def leg_jacobians_body(self) -> np.ndarray:
        """``J_l`` of (4.3): leg joint rates to foot velocity in body coordinates, (N, 3, 3)."""
        return self.body_rotation.T @ self.leg_jacobians


def _check_finite(values: np.ndarray, name: str) -> None:
    """Raise :class:`NonFiniteError` naming the entries of ``values`` that are NaN or inf."""
    # The dot product is finite exactly when no entry is NaN or inf (barring overflow,
    # which the exact check below then clears): one fast call on the hot path.
    if math.isfinite(float(values @ values)):
        return
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise NonFiniteError(f"{name} holds non-finite values at indices {bad.tolist()}: {values[bad].tolist()}")


def zyx_euler_angles(rotation: np.ndarray) -> np.ndarray:
    """ZYX Euler angles (yaw q4, pitch q5, roll q6) of ``^I R_B = Rz Ry Rx`` (A.1)."""
    yaw = math.atan2(rotation[1, 0], rotation[0, 0])
    pitch = -math.asin(max(-1.0, min(1.0, rotation[2, 0])))
    roll = math.atan2(rotation[2, 1], rotation[2, 2])
    return np.array([yaw, pitch, roll])


def zyx_euler_rates(angles: np.ndarray, angular_velocity_body: np.ndarray) -> np.ndarray:
    """Rates (yaw', pitch', roll') of the ZYX angles from the body-frame angular velocity.

    Inverts ``omega_B = (roll' - s(pitch) yaw', c(roll) pitch' + s(roll) c(pitch) yaw',
    -s(roll) pitch' + c(roll) c(pitch) yaw')``, which follows from (A.1).

    Raises
    ------
    InvalidInputError
        At pitch = +-90 deg, where the ZYX angles are singular.
    """
    _, pitch, roll = angles
    wx, wy, wz = angular_velocity_body
    cos_pitch = math.cos(pitch)
    if abs(cos_pitch) < 1e-9:
        raise InvalidInputError(f"ZYX Euler rates are singular at pitch {pitch} rad (+-pi/2)")
    sin_roll, cos_roll = math.sin(roll), math.cos(roll)
    yaw_rate = (sin_roll * wy + cos_roll * wz) / cos_pitch
    pitch_rate = cos_roll * wy - sin_roll * wz
    roll_rate = wx + math.sin(pitch) * yaw_rate
    return np.array([yaw_rate, pitch_rate, roll_rate])


class LeggedRobot:
    """A URDF robot on a free-flyer root whose N feet are points on 3-joint legs.

    Parameters
    ----------
    urdf_path : str or Path
        The robot description.
    foot_frames : sequence of str
        Names of the foot frames, in the order every per-foot array uses.
    leg_names : sequence of str, optional
        Short names of the legs (default: the foot frame names).
    singular_tolerance : float
        A leg whose 3x3 Jacobian has a smallest singular value below this (m/rad) is
        singular: ``J`` cannot be inverted there.

    Raises
    ------
    ModelFileError
        If the file is missing or Pinocchio cannot parse it, or a foot frame is absent.
    InvalidInputError
        If a foot does not hang off exactly three joints of its own.
    """

    def __init__(
        self,
        urdf_path: str | Path,
        foot_frames: Sequence[str],
        leg_names: Sequence[str] | None = None,
        singular_tolerance: float = 1e-5,
    ) -> None:
        path = Path(urdf_path)
        if not path.is_file():
            raise ModelFileError(f"URDF file {str(path)!r} does not exist")
        try:
            self.model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
        except (RuntimeError, ValueError) as error:
            raise ModelFileError(f"Pinocchio cannot parse URDF {str(path)!r}: {error}") from error
        self.data = self.model.createData()
        self.urdf_path = path
        self.foot_frame_names = tuple(foot_frames)
        self.leg_names = tuple(leg_names) if leg_names is not None else self.foot_frame_names
        if len(self.leg_names) != len(self.foot_frame_names):
            raise InvalidInputError("leg_names and foot_frames must have the same length")
        if not singular_tolerance > 0.0:
            raise InvalidInputError(f"singular_tolerance must be positive, got {singular_tolerance}")
        self.singular_tolerance = float(singular_tolerance)
        self.foot_frame_ids = tuple(self._frame_id(name) for name in self.foot_frame_names)
        self.leg_velocity_indices = np.array([self._leg_chain(frame_id) for frame_id in self.foot_frame_ids], dtype=int)
        used = self.leg_velocity_indices.ravel()
        if len(set(used.tolist())) != used.size or 6 + used.size != self.model.nv:
            raise InvalidInputError(
                f"the legs' joints must be disjoint and, with the 6 body coordinates, "
                f"make up all nv = {self.model.nv} velocities; got legs {self.leg_velocity_indices.tolist()}"
            )
        # Configuration indices of the leg joints (revolute: one per velocity).
        self.leg_configuration_indices = self.leg_velocity_indices + 1
        # -m g (a row vector): G(q) = -m g^T J_com(q).
        self._minus_weight = -pin.computeTotalMass(self.model) * np.array(self.model.gravity.linear)
        # Fancy index that cuts the (N, 3, 3) diagonal blocks J_ii out of (N, 3, nv).
        feet = np.arange(self.n_feet)[:, None, None]
        rows = np.arange(3)[None, :, None]
        self._leg_block_index = (feet, rows, self.leg_velocity_indices[:, None, :])
        # J^-1's fixed part and the flat (row-major) positions of its blocks D^-1.
        nv = self.model.nv
        self._leg_rows = self.leg_velocity_indices.ravel()
        x_columns = 6 + 3 * np.arange(self.n_feet)[:, None] + np.arange(3)[None, :]
        self._inverse_block_flat = (self.leg_velocity_indices[:, :, None] * nv + x_columns[:, None, :]).ravel()
        self._jacobian_inverse_template = np.zeros((nv, nv))
        self._jacobian_inverse_template[:6, :6] = np.eye(6)

    # ------------------------------------------------------------------ set-up
    def _frame_id(self, name: str) -> int:
        if not self.model.existFrame(name):
            raise ModelFileError(f"frame {name!r} not found in {str(self.urdf_path)!r}")
        return self.model.getFrameId(name)

    def _leg_chain(self, frame_id: int) -> list[int]:
        """Velocity indices of the joints between the root and a foot frame."""
        indices: list[int] = []
        joint_id = self.model.frames[frame_id].parentJoint
        while joint_id > 1:  # 0 is the universe, 1 the free-flyer root
            joint = self.model.joints[joint_id]
            indices.extend(range(joint.idx_v, joint.idx_v + joint.nv))
            joint_id = self.model.parents[joint_id]
        if len(indices) != 3:
            name = self.model.frames[frame_id].name
            raise InvalidInputError(f"foot {name!r} hangs off {len(indices)} joint velocities; point-foot legs need 3")
        return sorted(indices)

    # ------------------------------------------------------------------ sizes
    @property
    def nq(self) -> int:
        """Size of the configuration vector q (Pinocchio's ``model.nq``; 25 for the insect: a quaternion base)."""
        return self.model.nq

    @property
    def nv(self) -> int:
        """Size of the velocity vector v (Pinocchio's ``model.nv``; 24 for the insect)."""
        return self.model.nv

    @property
    def n_feet(self) -> int:
        """Number of feet (contact points), N: 6 for the insect."""
        return len(self.foot_frame_ids)

    @property
    def total_mass(self) -> float:
        """Mass of the whole robot (kg), body and legs."""
        return float(pin.computeTotalMass(self.model))

    @property
    def body_mass(self) -> float:
        """Mass of the root link alone."""
        return float(self.model.inertias[1].mass)

    @property
    def gravity_magnitude(self) -> float:
        """Magnitude g of the model's gravity (m/s^2)."""
        return float(np.linalg.norm(self.model.gravity.linear))

    @property
    def attachment_points(self) -> np.ndarray:
        """Where each leg joins the body, ``^B p_0`` (N, 3): the origin of the leg's first
        joint in the root (body) frame, from the model's joint placements."""
        points = []
        for frame_id in self.foot_frame_ids:
            joint_id = self.model.frames[frame_id].parentJoint
            while self.model.parents[joint_id] > 1:  # up to the joint hanging off the root
                joint_id = self.model.parents[joint_id]
            points.append(np.array(self.model.jointPlacements[joint_id].translation))
        return np.array(points)

    @property
    def side_signs(self) -> np.ndarray:
        """+1 for a leg on the left (attachment y >= 0), -1 on the right, shape (N,)."""
        return np.where(self.attachment_points[:, 1] >= 0.0, 1.0, -1.0)

    # ------------------------------------------------------------------ checks
    def check_configuration(self, q: npt.ArrayLike) -> np.ndarray:
        """``q`` as a float array, after checking its size, finiteness and quaternion.

        Raises
        ------
        InvalidInputError
            Wrong size, or a quaternion whose norm is off 1 by more than 1e-6.
        NonFiniteError
            NaN or infinity anywhere in ``q``.
        """
        q = np.asarray(q, dtype=float)
        if q.shape != (self.nq,):
            raise InvalidInputError(f"configuration must have shape ({self.nq},), got {q.shape}")
        _check_finite(q, "configuration")
        norm = math.sqrt(float(q[3:7] @ q[3:7]))
        if abs(norm - 1.0) > QUATERNION_TOLERANCE:
            raise InvalidInputError(
                f"body quaternion q[3:7] has norm {norm:.9g}; it must be 1 within {QUATERNION_TOLERANCE}"
            )
        return q

    def check_velocity(self, v: npt.ArrayLike, name: str = "velocity") -> np.ndarray:
        """``v`` as a float array, after checking its size and finiteness."""
        v = np.asarray(v, dtype=float)
        if v.shape != (self.nv,):
            raise InvalidInputError(f"{name} must have shape ({self.nv},), got {v.shape}")
        _check_finite(v, name)
        return v

    def check_legs_regular(self, leg_jacobians: np.ndarray) -> None:
        """Raise :class:`SingularJacobianError` naming the first singular leg, if any.

        A leg is singular when the smallest singular value of its 3x3 Jacobian ``J_ii``
        is below ``singular_tolerance`` (leg stretched straight, or folded flat).
        """
        sigma_min = np.linalg.svd(leg_jacobians, compute_uv=False)[:, -1]
        singular = np.flatnonzero(sigma_min < self.singular_tolerance)
        if singular.size:
            leg = int(singular[0])
            raise SingularJacobianError(self.leg_names[leg], sigma_min[leg], self.singular_tolerance)

    # ------------------------------------------------------------------ terms
    def compute_terms(self, q: npt.ArrayLike, v: npt.ArrayLike) -> ModelTerms:
        """All the model terms at (q, v) from one pass of Pinocchio's algorithms.

        ``computeAllTerms`` gives M, the nonlinear effects, the joint Jacobians, the
        centre-of-mass Jacobian and the spatial accelerations at zero ``vdot``, from which
        each foot's classical acceleration is ``Jdot v`` (3.6) and the generalized
        gravity is ``G = -m J_com^T g`` (3.31 summed over the links), with no second pass.
        """
        q = self.check_configuration(q)
        v = self.check_velocity(v)
        model, data = self.model, self.data
        pin.computeAllTerms(model, data, q, v)
        pin.updateFramePlacements(model, data)
        gravity = self._minus_weight @ data.Jcom
        jacobians = np.empty((self.n_feet, 3, self.nv))
        positions = np.empty((self.n_feet, 3))
        drift = np.empty((self.n_feet, 3))
        for k, frame_id in enumerate(self.foot_frame_ids):
            positions[k] = data.oMf[frame_id].translation
            jacobians[k] = pin.getFrameJacobian(model, data, frame_id, _LWA)[:3]
            drift[k] = pin.getFrameClassicalAcceleration(model, data, frame_id, _LWA).linear
        leg_jacobians = jacobians[self._leg_block_index]
        root = data.oMi[1]
        return ModelTerms(
            q=q,
            v=v,
            M=data.M.copy(),
            nonlinear_effects=data.nle.copy(),
            gravity=gravity,
            body_rotation=root.rotation.copy(),
            body_position=root.translation.copy(),
            foot_positions=positions,
            foot_jacobians=jacobians,
            foot_drift=drift,
            leg_jacobians=leg_jacobians,
            centre_of_mass=data.com[0].copy(),  # computeAllTerms computes it with Jcom
        )

    def mass_matrix(self, q: npt.ArrayLike) -> np.ndarray:
        """``M(q)`` (nv x nv), symmetric, by the composite rigid body algorithm."""
        q = self.check_configuration(q)
        M = pin.crba(self.model, self.data, q)
        return np.triu(M) + np.triu(M, 1).T

    def nonlinear_effects(self, q: npt.ArrayLike, v: npt.ArrayLike) -> np.ndarray:
        """``V(q, v) + G(q)`` of (3.1), by RNEA at zero acceleration."""
        q = self.check_configuration(q)
        v = self.check_velocity(v)
        return pin.nonLinearEffects(self.model, self.data, q, v).copy()

    def gravity(self, q: npt.ArrayLike) -> np.ndarray:
        """``G(q)`` of (3.31)."""
        q = self.check_configuration(q)
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def foot_positions(self, q: npt.ArrayLike) -> np.ndarray:
        """Feet in the inertial frame, shape (N, 3), in leg order."""
        q = self.check_configuration(q)
        pin.framesForwardKinematics(self.model, self.data, q)
        return np.array([self.data.oMf[frame_id].translation for frame_id in self.foot_frame_ids])

    def foot_positions_body(self, q: npt.ArrayLike) -> np.ndarray:
        """Feet in body coordinates relative to the body frame's origin, shape (N, 3)."""
        feet = self.foot_positions(q)
        root = self.data.oMi[1]
        return (feet - root.translation) @ root.rotation

    def foot_jacobians(self, q: npt.ArrayLike) -> np.ndarray:
        """Linear foot Jacobians, inertial-frame axes, shape (N, 3, nv)."""
        q = self.check_configuration(q)
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        return np.array([pin.getFrameJacobian(self.model, self.data, f, _LWA)[:3] for f in self.foot_frame_ids])

    def foot_drift_accelerations(self, q: npt.ArrayLike, v: npt.ArrayLike) -> np.ndarray:
        """``Jdot v`` of every foot (3.6), shape (N, 3): classical acceleration at zero vdot."""
        q = self.check_configuration(q)
        v = self.check_velocity(v)
        pin.forwardKinematics(self.model, self.data, q, v, np.zeros(self.nv))
        return np.array(
            [pin.getFrameClassicalAcceleration(self.model, self.data, f, _LWA).linear for f in self.foot_frame_ids]
        )

    # ------------------------------------------------------------------ body attitude
    def body_euler_angles(self, q: npt.ArrayLike) -> np.ndarray:
        """(yaw q4, pitch q5, roll q6) of the body (A.1)."""
        q = self.check_configuration(q)
        return zyx_euler_angles(pin.Quaternion(q[3:7]).toRotationMatrix())

    def body_euler_rates(self, q: npt.ArrayLike, v: npt.ArrayLike) -> np.ndarray:
        """(yaw', pitch', roll') of the body from the twist ``v[3:6]``."""
        v = self.check_velocity(v)
        return zyx_euler_rates(self.body_euler_angles(q), v[3:6])

    # ------------------------------------------------------------------ cartesian coordinates
    def cartesian_coordinates(self, q: npt.ArrayLike) -> np.ndarray:
        """``x`` of (3.10): body position, ZYX angles (q4, q5, q6), then feet in I."""
        q = self.check_configuration(q)
        feet = self.foot_positions(q)
        return np.concatenate([q[:3], self.body_euler_angles(q), feet.ravel()])

    def cartesian_jacobian(self, terms: ModelTerms) -> np.ndarray:
        """``J`` (nv x nv) of (3.11): ``xdot = J v`` with the body twist as body block."""
        J = np.zeros((self.nv, self.nv))
        J[:6, :6] = np.eye(6)
        J[6:] = terms.foot_jacobians.reshape(3 * self.n_feet, self.nv)
        return J

    def cartesian_velocity(self, terms: ModelTerms, v: np.ndarray | None = None) -> np.ndarray:
        """``xdot = J v`` (3.5)."""
        v = terms.v if v is None else v
        return np.concatenate([v[:6], (terms.foot_jacobians @ v).ravel()])

    def cartesian_drift(self, terms: ModelTerms) -> np.ndarray:
        """``Jdot v`` of (3.6) in x: zero on the body block, the feet's drift below."""
        return np.concatenate([np.zeros(6), terms.foot_drift.ravel()])

    def leg_jacobian_inverses(self, terms: ModelTerms) -> np.ndarray:
        """``J_ii^-1`` for every leg, shape (N, 3, 3).

        Raises
        ------
        SingularJacobianError
            If a leg is singular (see :meth:`check_legs_regular`).
        """
        try:
            inverses = np.linalg.inv(terms.leg_jacobians)
        except np.linalg.LinAlgError:
            self.check_legs_regular(terms.leg_jacobians)
            raise
        # sigma_min(J_ii) = 1 / |J_ii^-1|_2 >= 1 / |J_ii^-1|_F: a cheap sufficient test;
        # only when it fails are the exact singular values needed.
        inverse_norms_sq = np.einsum("kij,kij->k", inverses, inverses)
        if inverse_norms_sq.max() * self.singular_tolerance**2 > 1.0:
            self.check_legs_regular(terms.leg_jacobians)
        return inverses

    def apply_jacobian_inverse(
        self, terms: ModelTerms, xdot: npt.ArrayLike, leg_inverses: np.ndarray | None = None
    ) -> np.ndarray:
        """``J^-1 xdot`` through the 3x3 leg blocks: body twist, then joint rates.

        With ``xdot = (b, f)``, ``v_body = b`` and each leg's rates are
        ``J_ii^-1 (f_i - J_b,i b)``.
        """
        inverses = self.leg_jacobian_inverses(terms) if leg_inverses is None else leg_inverses
        xdot = np.asarray(xdot, dtype=float)
        body = xdot[:6]
        feet = xdot[6:].reshape(self.n_feet, 3)
        body_part = terms.foot_jacobians[:, :, :6] @ body
        v = np.empty(self.nv)
        v[:6] = body
        v[self.leg_velocity_indices] = np.einsum("kij,kj->ki", inverses, feet - body_part)
        return v

    def jacobian_inverse(self, terms: ModelTerms, leg_inverses: np.ndarray | None = None) -> np.ndarray:
        """``J^-1`` (nv x nv) assembled from the blocks: ``[[I, 0], [-D^-1 J_b, D^-1]]``.

        Rows are generalized velocities (body twist, then Pinocchio's joint order),
        columns are x's velocity entries (body twist, then feet in leg order).

        Raises
        ------
        SingularJacobianError
            If a leg's 3x3 Jacobian is singular.
        """
        inverses = self.leg_jacobian_inverses(terms) if leg_inverses is None else leg_inverses
        J_inverse = self._jacobian_inverse_template.copy()
        np.put(J_inverse, self._inverse_block_flat, inverses)
        J_inverse[self._leg_rows, :6] = -(inverses @ terms.foot_jacobians[:, :, :6]).reshape(-1, 6)
        return J_inverse
