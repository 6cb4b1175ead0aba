"""Constrained-coordinate contact dynamics and impacts (thesis 3.2.1, Eqs. 3.4-3.8).

The cartesian coordinates of 3.2.1 are ``x = (body pose, 6; the N feet in I, 3N)``, with
``xdot = J v`` (3.5) and ``xddot = J vdot + Jdot v`` (3.6). The body block of ``J`` is the
identity on Pinocchio's free-flyer velocity (the body twist), so

    J = [[I, 0], [J_b, D]],   J^-1 = [[I, 0], [-D^-1 J_b, D^-1]],

applied through the 3x3 leg blocks (``insect.robot``). A foot on the ground is a constant
coordinate (3.4); its rows of ``x`` are the *constrained* rows ``c``, every other row
(body, feet in the air) is *free*, ``f``.

Two modes share these terms:

``"thesis"``
    Eq. 3.7 and the three-step scheme of 3.2.1 literally:
    ``xddot0 = J M^-1 (tau - V - G) + Jdot v`` for all coordinates; the rows of grounded
    feet are set to zero unless their vertical component is upward (then the foot lifts);
    ``vdot = J^-1 (xddot - Jdot v)``. Impact (3.8) zeroes the touching feet's ``xdot``.
    The thesis computes no contact force; :func:`contact_dynamics` returns the force the
    zeroed rows imply, ``(J^-T (M vdot + V + G - tau))_c``, and the same expression on the
    free rows, which a consistent model makes zero, as ``unbalanced_force``: the force the
    thesis's scheme injects into the free coordinates by dropping their coupling to the
    constrained ones.

``"exact"``
    The same coordinates done right. Multiplying ``M vdot + V + G = tau + J_c^T f`` by
    ``J^-T`` and using ``J_c = S_c J`` gives the dynamics in ``x``,

        Lambda xddot = g + S_c^T f,   Lambda = J^-T M J^-1,
        g = J^-T (tau - V - G + M J^-1 Jdot v)   (= J^-T tau - mu),

    in which the ground's force acts on the constrained rows only. With ``xddot_c = 0``:
    ``Lambda_ff xddot_f = g_f`` (free rows) and ``f = Lambda_cf xddot_f - g_c``
    (constrained rows). This is Pinocchio's KKT contact dynamics for 3D point contacts at
    the feet, written in ``x``. Contact is unilateral: an active-set loop releases the
    foot whose normal force would pull and re-admits a released foot that would
    penetrate, until neither happens. The impact is the matching inelastic impulse,
    ``Lambda (xdot+ - xdot-) = S_c^T p`` with ``xdot+_c = 0``.

    The partition is solved through its equivalent in ``v`` (the same constrained
    problem, so the same solution up to round-off): ``M vdot = tau - V - G + J_c^T f``,
    ``J_c vdot = -Jdot_c v``, i.e. ``f = -G_c^-1 (J_c a0 + Jdot_c v)`` and
    ``vdot = a0 + M^-1 J_c^T f`` with ``a0 = M^-1 (tau - V - G)`` and the Delassus
    matrix ``G_c = J_c M^-1 J_c^T = (Lambda^-1)_cc``, the inverse of the Schur complement
    ``Lambda_cc - Lambda_cf Lambda_ff^-1 Lambda_fc``. One Cholesky factorisation
    of ``M`` per state and one of ``G_c`` per contact set serve the dynamics, the
    active-set iterations, the impact and the integrator's velocity projection; neither
    the dense ``J^-1`` nor ``Lambda`` is formed (:class:`CartesianSystem` builds them on
    demand, and the thesis mode uses ``J^-1`` literally).

``forward_dynamics`` is the fixed entry point used by other tools; ``contact_dynamics``
is the fast one for the simulation loop, taking precomputed :class:`insect.ModelTerms`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Sequence

import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dpotrf, dpotrs

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, SolverError
from stickinsect.insect.robot import LeggedRobot, ModelTerms

MODES = ("exact", "thesis")

#: Normal forces below ``-FORCE_TOLERANCE * m g`` count as pulling (exact mode).
FORCE_TOLERANCE = 1e-9
#: Normal accelerations below ``-ACCELERATION_TOLERANCE * g`` count as penetrating.
ACCELERATION_TOLERANCE = 1e-9
#: Post-impact normal velocities below this (m/s) count as penetrating.
VELOCITY_TOLERANCE = 1e-9
#: Fixed-point iterations for the slip direction of a foot that starts to slide.
_DIRECTION_ITERATIONS = 8

_UP = np.array([0.0, 0.0, 1.0])
_layout_up: dict[int, np.ndarray] = {}  # the default (+z) normals array per foot count


# ---------------------------------------------------------------------------- results
@dataclass
class ContactDynamicsResult:
    """The outcome of one contact-dynamics evaluation.

    Attributes
    ----------
    a : ndarray, shape (nv,)
        Generalized acceleration ``vdot`` (body twist rate, then joint accelerations).
    forces : ndarray, shape (N, 3)
        The ground's force on each foot, inertial frame; zero for feet not in contact.
    in_contact : ndarray of bool, shape (N,)
        The contact set actually used (the input minus released feet).
    released : ndarray of bool, shape (N,)
        Feet that were given as in contact and were released (exact: the force would
        pull; thesis: the vertical acceleration pointed up).
    cartesian_acceleration : ndarray, shape (nv,)
        ``xddot`` of (3.6): body twist rate, then the feet's accelerations in I.
    unbalanced_force : ndarray, shape (nv,)
        ``J^-T (M a + V + G - tau)`` on the free rows of ``x`` (zero on constrained
        rows): identically zero in exact mode, the thesis scheme's inconsistency in
        thesis mode.
    system : CartesianSystem
        The factorisations at this state (Cholesky of ``M``, the contact set's Delassus
        factor; ``J^-1`` and ``Lambda`` on request), reusable by :func:`project_velocity`.
    sliding : ndarray of bool, shape (N,)
        Feet of ``in_contact`` that slide (finite friction): only their normal motion is
        constrained and the ground's force on them lies on the edge of the friction
        cone, ``f = f_n (n + mu d)``. All False without friction.
    slip_directions : ndarray, shape (N, 3)
        ``d``: unit tangential direction of the friction force on each sliding foot
        (opposite to its slip); zero rows for the others.
    slipped : ndarray of bool, shape (N,)
        Feet that were sticking on entry and started to slide here: their required
        tangential force left the cone ``|f_t| <= mu f_n``.
    """

    a: np.ndarray
    forces: np.ndarray
    in_contact: np.ndarray
    released: np.ndarray
    cartesian_acceleration: np.ndarray
    unbalanced_force: np.ndarray
    system: "CartesianSystem" = field(repr=False)
    sliding: np.ndarray | None = None
    slip_directions: np.ndarray | None = None
    slipped: np.ndarray | None = None


@dataclass
class ImpactResult:
    """The outcome of an impact (3.8).

    Attributes
    ----------
    v : ndarray, shape (nv,)
        Post-impact generalized velocity.
    impulses : ndarray, shape (N, 3)
        The ground's impulse on each foot (N s, inertial frame); zero for free feet.
        In thesis mode, the impulse the velocity jump implies, ``(J^-T M (v+ - v-))_c``.
    in_contact : ndarray of bool, shape (N,)
        Feet held after the impact.
    released : ndarray of bool, shape (N,)
        Feet of the requested set that were let go (exact, unilateral: the impulse would
        pull and the foot leaves the ground without penetrating).
    sliding, slip_directions, slipped
        As in :class:`ContactDynamicsResult`, for the impulse (finite friction only).
    """

    v: np.ndarray
    impulses: np.ndarray
    in_contact: np.ndarray
    released: np.ndarray
    sliding: np.ndarray | None = None
    slip_directions: np.ndarray | None = None
    slipped: np.ndarray | None = None


# ---------------------------------------------------------------------------- index layout
class _Layout:
    """Index arrays and constants of one robot (computed once per robot).

    The mass and gravity of the model are read here once: they only scale the
    unilateral tolerances.
    """

    def __init__(self, robot: LeggedRobot) -> None:
        n, nv = robot.n_feet, robot.nv
        self.n_feet, self.nv = n, nv
        x_columns = (6 + 3 * np.arange(n)[:, None] + np.arange(3)[None, :])  # (N, 3)
        self.foot_rows = x_columns  # rows of x holding foot k
        self.up = _layout_up.setdefault(n, np.broadcast_to(_UP, (n, 3)))
        self.gravity = robot.gravity_magnitude
        self.weight = robot.total_mass * self.gravity
        self.singular_tolerance = robot.singular_tolerance
        self._partitions: dict[bytes, tuple] = {}
        self._contact_rows: dict[bytes, np.ndarray] = {}

    def partition(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(free rows, constrained rows) of ``x`` for a contact mask."""
        return self.blocks(mask)[:2]

    def blocks(self, mask: np.ndarray) -> tuple[np.ndarray, ...]:
        """(free, constrained, and broadcast index pairs of the ff, cf, fc, cc blocks)."""
        key = mask.tobytes()
        found = self._partitions.get(key)
        if found is None:
            constrained = self.foot_rows[mask].ravel()
            free = np.setdiff1d(np.arange(self.nv), constrained)
            found = (
                free,
                constrained,
                (free[:, None], free[None, :]),
                (constrained[:, None], free[None, :]),
                (free[:, None], constrained[None, :]),
                (constrained[:, None], constrained[None, :]),
            )
            self._partitions[key] = found
        return found

    def contact_rows(self, mask: np.ndarray) -> np.ndarray:
        """Rows of the stacked foot Jacobian ``(3N, nv)`` (and of ``xdot[6:]``) held by ``mask``."""
        key = mask.tobytes()
        rows = self._contact_rows.get(key)
        if rows is None:
            rows = self._contact_rows[key] = self.foot_rows[mask].ravel() - 6
        return rows


@lru_cache(maxsize=16)
def _layout(robot: LeggedRobot) -> _Layout:
    return _Layout(robot)


# ---------------------------------------------------------------------------- J^-1 and Lambda
def _check_legs_regular(robot: LeggedRobot, layout: _Layout, terms: ModelTerms) -> None:
    """Raise :class:`SingularJacobianError` if a leg block ``D`` is singular (``J^-1`` undefined).

    Cheap sufficient test first: ``sigma_min >= |det| / (sigma_1 sigma_2)`` and
    ``sigma_1 sigma_2 <= |D|_F^2 / 2``; only a leg that fails it gets the SVD test of
    :meth:`LeggedRobot.check_legs_regular` (the same criterion as ``J^-1``'s).
    """
    blocks = terms.leg_jacobians
    ratio = np.abs(np.linalg.det(blocks)) / np.einsum("kij,kij->k", blocks, blocks)
    if not 2.0 * min(ratio.tolist()) >= layout.singular_tolerance:  # also catches NaN
        robot.check_legs_regular(blocks)


class CartesianSystem:
    """The factorisations of one state, shared by dynamics, impacts and projection.

    Holds the Cholesky factor of ``M`` and, per contact set, the Delassus matrix
    ``G_c = J_c M^-1 J_c^T`` with its factor and ``M^-1 J_c^T``: everything the exact
    mode needs (see the module docstring). ``J^-1`` and ``Lambda = J^-T M J^-1`` of the
    cartesian form are built on first use (the thesis mode uses ``J^-1``).

    Parameters
    ----------
    robot, terms
        The model and its terms at (q, v).
    with_inertia : bool
        Exact mode (``Lambda`` available); the thesis mode builds ``J^-1`` at once.

    Raises
    ------
    SingularJacobianError
        A leg Jacobian is singular (``x`` is not a coordinate system there).
    """

    def __init__(self, robot: LeggedRobot, terms: ModelTerms, with_inertia: bool = True) -> None:
        self.robot = robot
        self.layout = layout = _layout(robot)
        self.terms = terms
        self.with_inertia = with_inertia
        #: Stacked foot Jacobians ``(3N, nv)``: the rows of ``J`` below the body block.
        self.foot_jacobian = terms.foot_jacobians.reshape(3 * layout.n_feet, layout.nv)
        self._mass_factor: np.ndarray | None = None
        self._J_inverse: np.ndarray | None = None
        self._Lambda: np.ndarray | None = None
        self._contacts: dict[bytes, tuple] = {}
        self._factors: dict[bytes, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        if with_inertia:
            _check_legs_regular(robot, layout, terms)
        else:
            self._J_inverse = robot.jacobian_inverse(terms)

    # -- v-space factorisations
    def solve_mass(self, rhs: np.ndarray) -> np.ndarray:
        """``M^-1 rhs`` by Cholesky (factor computed once per state)."""
        factor = self._mass_factor
        if factor is None:
            factor, info = dpotrf(self.terms.M, lower=1, clean=0)
            if info != 0:
                raise SolverError(f"mass matrix is not positive definite (LAPACK dpotrf info {info})")
            self._mass_factor = factor
        return dpotrs(factor, rhs, lower=1)[0]

    def contact_factor(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(rows, ``J_c``, ``M^-1 J_c^T``, Cholesky factor of ``G_c = J_c M^-1 J_c^T``).

        ``rows`` index the stacked foot Jacobian (and ``xdot[6:]``) held by ``mask``.
        """
        key = mask.tobytes()
        found = self._contacts.get(key)
        if found is None:
            rows = self.layout.contact_rows(mask)
            J_c = self.foot_jacobian[rows]
            M_inverse_J_cT = self.solve_mass(J_c.T)
            factor, info = dpotrf(J_c @ M_inverse_J_cT, lower=1, clean=0)
            if info != 0:
                raise SolverError(f"Delassus matrix is not positive definite (LAPACK dpotrf info {info})")
            found = self._contacts[key] = (rows, J_c, M_inverse_J_cT, factor)
        return found

    def solve_delassus(self, factor: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """``G_c^-1 rhs`` from the factor of :meth:`contact_factor`."""
        return dpotrs(factor, rhs, lower=1)[0]

    # -- cartesian form
    @property
    def J_inverse(self) -> np.ndarray:
        """``J^-1`` of (3.5) (built on first use)."""
        if self._J_inverse is None:
            self._J_inverse = self.robot.jacobian_inverse(self.terms)
        return self._J_inverse

    @property
    def Lambda(self) -> np.ndarray | None:
        """``Lambda = J^-T M J^-1`` (exact mode, built on first use; None in thesis mode)."""
        if self._Lambda is None and self.with_inertia:
            P = self.J_inverse
            self._Lambda = P.T @ self.terms.M @ P
        return self._Lambda

    def free_factor(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(free rows, constrained rows, Cholesky factor of ``Lambda_ff``) for a mask."""
        key = mask.tobytes()
        found = self._factors.get(key)
        if found is None:
            free, constrained, ff, *_ = self.layout.blocks(mask)
            factor, info = dpotrf(self.Lambda[ff], lower=1, clean=0)
            if info != 0:
                raise SolverError(f"Lambda_ff is not positive definite (LAPACK dpotrf info {info})")
            found = (free, constrained, factor)
            self._factors[key] = found
        return found

    def solve_free(self, factor: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """``Lambda_ff^-1 rhs`` from the factor of :meth:`free_factor`."""
        solution, _ = dpotrs(factor, rhs, lower=1)
        return solution

    def cartesian_velocity(self, v: np.ndarray) -> np.ndarray:
        """``xdot = J v`` (3.5)."""
        xdot = np.empty(self.layout.nv)
        xdot[:6] = v[:6]
        np.matmul(self.foot_jacobian, v, out=xdot[6:])
        return xdot


# ---------------------------------------------------------------------------- input checks
def contact_mask(robot: LeggedRobot, in_contact) -> np.ndarray:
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


def check_torque(robot: LeggedRobot, tau) -> np.ndarray:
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


def _check_mode(mode: str) -> None:
    if mode not in MODES:
        raise InvalidInputError(f"mode must be one of {MODES}, got {mode!r}")


def _normals(robot: LeggedRobot, normals) -> np.ndarray:
    if normals is None:
        return _layout(robot).up
    normals = np.asarray(normals, dtype=float)
    if normals.shape != (robot.n_feet, 3):
        raise InvalidInputError(f"normals must have shape ({robot.n_feet}, 3), got {normals.shape}")
    return normals


# ---------------------------------------------------------------------------- exact mode
def _exact_solve(
    system: CartesianSystem, a0: np.ndarray, drift: np.ndarray, mask: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(vdot, xddot, forces (N, 3))`` for one contact set.

    ``f = -G_c^-1 (J_c a0 + Jdot_c v)`` and ``vdot = a0 + M^-1 J_c^T f``: the solution of
    the free/constrained partition ``Lambda_ff xddot_f = g_f``, ``f = Lambda_cf xddot_f - g_c``
    (module docstring). ``xddot`` (3.6) has the body twist rate, then ``J vdot + Jdot v``
    on the free feet and exactly zero on the constrained ones.
    """
    layout = system.layout
    forces = np.zeros((layout.n_feet, 3))
    rows = layout.contact_rows(mask)
    if rows.size:
        _, J_c, M_inverse_J_cT, factor = system.contact_factor(mask)
        constrained_forces = system.solve_delassus(factor, -(J_c @ a0) - drift[rows])
        a = a0 + M_inverse_J_cT @ constrained_forces
        forces.reshape(-1)[rows] = constrained_forces
    else:
        a = a0
    return a, _cartesian_acceleration(system, a, drift, rows), forces


def _cartesian_acceleration(system: CartesianSystem, a: np.ndarray, drift: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``xddot`` (3.6) for ``vdot = a``: the body twist rate, then ``J a + Jdot v`` on the
    feet, exactly zero on the rows held by the (sticking) contacts."""
    xddot = np.empty(system.layout.nv)
    xddot[:6] = a[:6]
    feet = xddot[6:]
    np.matmul(system.foot_jacobian, a, out=feet)
    feet += drift
    feet[rows] = 0.0
    return xddot


def _scatter_feet(mask: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """An (N, 3) array holding ``rows`` (3 per foot in ``mask``) and zeros elsewhere."""
    out = np.zeros((mask.size, 3))
    out[mask] = rows.reshape(-1, 3)
    return out


def _active_set(candidates, solve, normals, force_tolerance, motion_tolerance):
    """Unilateral contact set: no held foot pulls, no released foot penetrates.

    ``solve(mask) -> (per_foot_force (N,3), per_foot_motion (N,3), payload)``. The loop
    drops the held foot with the most negative normal force, else re-admits the released
    candidate with the most negative normal motion (acceleration or velocity), until
    neither exists.

    Held feet keep their full 3D (no-slip) constraint, so this is not a P-matrix LCP: a
    foot can pull when held yet accelerate into the ground when released (its tangential
    constraint force is what pulls it up). Then the loop revisits a set; it stops and
    returns, of the sets it has solved, the one with the least pulling, then the least
    penetration: the ground never pulls, and a foot that starts to sink from rest is
    caught by the next touchdown test of the integrator.
    """
    feet = range(candidates.size)
    up = _layout_up.get(candidates.size)
    is_candidate = candidates.tolist()
    active = candidates.copy()
    seen: dict[bytes, tuple] = {}
    while (key := active.tobytes()) not in seen:
        per_foot_force, per_foot_motion, payload = solve(active)
        if normals is up:
            normal_force, normal_motion = per_foot_force[:, 2].tolist(), per_foot_motion[:, 2].tolist()
        else:
            normal_force = np.einsum("ki,ki->k", per_foot_force, normals).tolist()
            normal_motion = np.einsum("ki,ki->k", per_foot_motion, normals).tolist()
        held = active.tolist()
        pulling = [k for k in feet if held[k] and normal_force[k] < -force_tolerance]
        penetrating = [
            k for k in feet if is_candidate[k] and not held[k] and normal_motion[k] < -motion_tolerance
        ]
        if not (pulling or penetrating):
            return active, payload
        merit = (-sum(normal_force[k] for k in pulling), -sum(normal_motion[k] for k in penetrating))
        seen[key] = (merit, active, payload)
        active = active.copy()
        if pulling:
            active[min(pulling, key=normal_force.__getitem__)] = False
        else:
            active[min(penetrating, key=normal_motion.__getitem__)] = True
    _, active, payload = min(seen.values(), key=lambda entry: entry[0])
    return active, payload


# ---------------------------------------------------------------------------- friction
def check_friction(mu) -> float | None:
    """The Coulomb coefficient ``mu`` as a float (None: no-slip feet, the thesis's).

    Raises
    ------
    InvalidInputError
        ``mu`` is negative, not finite or not a number.
    """
    if mu is None:
        return None
    try:
        mu = float(mu)
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"friction coefficient mu must be a number or None, got {mu!r}") from error
    if not (math.isfinite(mu) and mu >= 0.0):
        raise InvalidInputError(f"friction coefficient mu must be finite and >= 0, got {mu}")
    return mu


def tangential_parts(vectors: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Per-foot components (N, 3) of ``vectors`` in the ground's tangent planes."""
    return vectors - np.einsum("ki,ki->k", vectors, normals)[:, None] * normals


def _outside_cone(forces: np.ndarray, normals: np.ndarray, mu: float, held: np.ndarray) -> np.ndarray:
    """Held feet whose force (or impulse) leaves the cone ``|f_t| <= mu f_n``."""
    normal = np.einsum("ki,ki->k", forces, normals)
    tangential = np.linalg.norm(tangential_parts(forces, normals), axis=1)
    bound = mu * np.maximum(normal, 0.0)
    return held & (tangential > bound * (1.0 + 1e-9) + 1e-12 * (1.0 + np.abs(normal)))


def _unit_tangential(forces: np.ndarray, normals: np.ndarray) -> np.ndarray:
    tangential = tangential_parts(forces, normals)
    norms = np.linalg.norm(tangential, axis=1)
    return np.divide(tangential, norms[:, None], out=np.zeros_like(tangential), where=norms[:, None] > 0.0)


def _mixed_system(system: CartesianSystem, stick, slide, normals, directions, mu):
    """The constraint rows of sticking and sliding feet and their force directions.

    A sticking foot contributes its three rows of ``J`` to both ``C`` (the constrained
    motion) and ``B`` (the directions the ground pushes along); a sliding foot only its
    normal row ``n^T J_k`` to ``C`` and ``(n + mu d)^T J_k`` to ``B``: the ground's force
    on it is ``f_n (n + mu d)``, on the edge of the friction cone. The unknowns ``lam``
    (3 per sticking foot, ``f_n`` per sliding one) then solve ``C M^-1 B^T lam = rhs``,
    a square system that is not symmetric when ``mu d != 0``.

    Returns (rows of the sticking feet, sliding foot indices, C, W (n + mu d per slider),
    M^-1 B^T, A = C M^-1 B^T).
    """
    rows = system.layout.contact_rows(stick)
    sliders = np.flatnonzero(slide)
    jacobians = system.terms.foot_jacobians[sliders]
    slider_normals = normals[sliders]
    W = slider_normals + mu * directions[sliders]
    C = np.vstack([system.foot_jacobian[rows], np.einsum("ki,kij->kj", slider_normals, jacobians)])
    B = np.vstack([system.foot_jacobian[rows], np.einsum("ki,kij->kj", W, jacobians)])
    M_inverse_BT = system.solve_mass(B.T)
    return rows, sliders, C, W, M_inverse_BT, C @ M_inverse_BT


def _solve_mixed(A: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.solve(A, rhs)
    except np.linalg.LinAlgError as error:
        raise SolverError(f"contact system with sliding feet is singular: {error}") from error


def _mixed_forces(n_feet, rows, sliders, W, lam) -> np.ndarray:
    """Per-foot forces (N, 3) from the unknowns of :func:`_mixed_system`."""
    forces = np.zeros((n_feet, 3))
    forces.reshape(-1)[rows] = lam[: rows.size]
    forces[sliders] = lam[rows.size :, None] * W
    return forces


def _sliding_solve(system, a0, drift, stick, slide, normals, directions, mu):
    """``(vdot, xddot, forces)`` as :func:`_exact_solve`, with some feet sliding."""
    layout = system.layout
    rows, sliders, C, W, M_inverse_BT, A = _mixed_system(system, stick, slide, normals, directions, mu)
    drift_feet = drift.reshape(-1, 3)
    drift_C = np.concatenate([drift[rows], np.einsum("ki,ki->k", normals[sliders], drift_feet[sliders])])
    lam = _solve_mixed(A, -(C @ a0) - drift_C)
    a = a0 + M_inverse_BT @ lam
    return a, _cartesian_acceleration(system, a, drift, rows), _mixed_forces(layout.n_feet, rows, sliders, W, lam)


def _frictional_active_set(
    mask, sliding, directions, normals, mu, solve, force_tolerance, motion_tolerance, unilateral, may_slip=None
):
    """Unilateral contact with Coulomb friction: the outer loop of slip.

    ``solve(active, slide, directions) -> (per_foot_force, per_foot_motion, payload)``.
    The unilateral loop (:func:`_active_set`) runs with the current sliding set; a held
    sticking foot whose force leaves the cone then starts to slide, with ``d`` the
    direction of its required tangential force (the cone's nearest edge), and the loop
    repeats until every sticking foot is inside its cone. At most N rounds: a foot never
    returns from sliding to sticking here (re-sticking is the integrator's decision,
    when the slip velocity reverses). ``may_slip`` (default all) limits which held
    feet the cone is applied to; the others stick whatever their force.
    """
    may_slip = mask if may_slip is None else may_slip & mask
    initially_sliding = sliding & mask
    slide = initially_sliding.copy()
    directions = directions.copy()

    def solve_set(slide):
        def solve_active(active):
            return solve(active, slide & active, directions)

        if unilateral and mask.any():
            final, payload = _active_set(mask, solve_active, normals, force_tolerance, motion_tolerance)
            return final, payload, solve_active(final)[1]
        forces, motion, payload = solve_active(mask)
        return mask, payload, motion

    for _ in range(mask.size + 1):
        final, payload, motion = solve_set(slide)
        starting = slide & ~initially_sliding & final
        # A foot that starts to slide slides against its friction force: iterate d to
        # minus the direction of its tangential acceleration (maximum dissipation),
        # which the coupling of the legs turns away from the sticking force's direction.
        for _ in range(_DIRECTION_ITERATIONS if starting.any() else 0):
            slip = -_unit_tangential(motion, normals)
            turned = starting & (np.einsum("ki,ki->k", slip, directions) < 1.0 - 1e-6)
            turned &= np.linalg.norm(slip, axis=1) > 0.0
            if not turned.any():
                break
            directions[turned] = slip[turned]
            final, payload, motion = solve_set(slide)
            starting &= final
        forces = payload[-1]
        leaving = _outside_cone(forces, normals, mu, final & may_slip & ~slide)
        if not leaving.any():
            break
        directions[leaving] = _unit_tangential(forces, normals)[leaving]
        slide = slide | leaving
    slide = slide & final
    directions[~slide] = 0.0
    return final, payload, slide, directions


def _friction_state(mask, sliding, directions):
    n = mask.size
    sliding = np.zeros(n, dtype=bool) if sliding is None else np.asarray(sliding, dtype=bool) & mask
    directions = np.zeros((n, 3)) if directions is None else np.nan_to_num(np.asarray(directions, dtype=float))
    return sliding, directions


def _exact_dynamics(robot, terms, tau, mask, unilateral, normals, mu=None, sliding=None, directions=None) -> ContactDynamicsResult:
    system = CartesianSystem(robot, terms, with_inertia=True)
    layout = system.layout
    drift = terms.foot_drift.reshape(-1)
    a0 = system.solve_mass(tau - terms.nonlinear_effects)  # M^-1 (tau - V - G)

    force_tolerance = FORCE_TOLERANCE * layout.weight
    motion_tolerance = ACCELERATION_TOLERANCE * layout.gravity
    if mu is not None:
        sliding, directions = _friction_state(mask, sliding, directions)

        def solve_sliding(active, slide, slide_directions):
            if not slide.any():
                a, xddot, forces = _exact_solve(system, a0, drift, active)
            else:
                a, xddot, forces = _sliding_solve(system, a0, drift, active & ~slide, slide, normals, slide_directions, mu)
            return forces, xddot[6:].reshape(-1, 3), (a, xddot, forces)

        final, (a, xddot, forces), slide, directions = _frictional_active_set(
            mask, sliding, directions, normals, mu, solve_sliding, force_tolerance, motion_tolerance, unilateral
        )
        friction = {"sliding": slide, "slip_directions": directions, "slipped": slide & ~sliding}
    else:
        def solve(active):
            a, xddot, forces = _exact_solve(system, a0, drift, active)
            return forces, xddot[6:].reshape(-1, 3), (a, xddot, forces)

        if unilateral and layout.contact_rows(mask).size:
            final, (a, xddot, forces) = _active_set(mask, solve, normals, force_tolerance, motion_tolerance)
        else:
            final = mask
            a, xddot, forces = _exact_solve(system, a0, drift, final)
        friction = {}
    return ContactDynamicsResult(
        a=a,
        forces=forces,
        in_contact=final,
        released=mask & ~final,
        cartesian_acceleration=xddot,
        unbalanced_force=np.zeros(layout.nv),
        system=system,
        **friction,
    )


# ---------------------------------------------------------------------------- thesis mode
def _thesis_dynamics(robot, terms, tau, mask, normals) -> ContactDynamicsResult:
    """Eq. 3.7 with step 3 of the scheme in 3.2.1."""
    system = CartesianSystem(robot, terms, with_inertia=False)
    P = system.J_inverse
    drift = np.zeros(robot.nv)
    drift[6:] = terms.foot_drift.ravel()
    a_unconstrained = system.solve_mass(tau - terms.nonlinear_effects)
    xddot = system.cartesian_velocity(a_unconstrained) + drift  # J M^-1 (tau - V - G) + Jdot v
    foot_accelerations = xddot[6:].reshape(-1, 3)
    lifting = mask & (np.einsum("ki,ki->k", foot_accelerations, normals) > 0.0)
    final = mask & ~lifting
    free, constrained = system.layout.partition(final)
    xddot[constrained] = 0.0
    a = P @ (xddot - drift)
    residual = P.T @ (terms.M @ a + terms.nonlinear_effects - tau)  # J^-T (M a + V + G - tau)
    forces = _scatter_feet(final, residual[constrained])
    unbalanced = np.zeros(robot.nv)
    unbalanced[free] = residual[free]
    return ContactDynamicsResult(
        a=a,
        forces=forces,
        in_contact=final,
        released=lifting,
        cartesian_acceleration=xddot,
        unbalanced_force=unbalanced,
        system=system,
    )


# ---------------------------------------------------------------------------- public API
def contact_dynamics(
    robot: LeggedRobot,
    terms: ModelTerms,
    tau,
    in_contact,
    mode: str = "exact",
    *,
    unilateral: bool = True,
    normals=None,
    friction: float | None = None,
    sliding=None,
    slip_directions=None,
) -> ContactDynamicsResult:
    """Generalized acceleration and contact forces from precomputed model terms.

    Parameters
    ----------
    robot : LeggedRobot
        The model (``insect.load()`` or ``insect.load_quadruped()``).
    terms : ModelTerms
        ``robot.compute_terms(q, v)``: M, V + G, the feet's J and Jdot v (3.5, 3.6).
    tau : array_like, shape (nv,)
        Generalized force; the first six entries (body) must be zero.
    in_contact : array_like of bool, shape (N,), or iterable of leg indices / names
        Feet held on the ground (3.4), taken as given.
    mode : {"exact", "thesis"}
        See the module docstring.
    unilateral : bool
        Exact mode: release feet whose normal force would pull (active-set loop). With
        False every listed foot is a bilateral 3D point contact (the KKT problem of
        ``pinocchio.constraintDynamics``). Thesis mode always applies its own rule.
    normals : array_like, shape (N, 3), optional
        Ground normals at the feet for the unilateral tests (default +z).
    friction : float, optional
        Coulomb coefficient ``mu`` (exact mode only). None (default): feet in contact
        do not slip, whatever the tangential force (the thesis's assumption). With a
        value, a sticking foot whose force would leave the cone ``|f_t| <= mu f_n``
        slides instead, with the friction force on the cone's edge.
    sliding : array_like of bool, shape (N,), optional
        Feet already sliding, whose friction acts along ``slip_directions`` (N, 3): the
        unit direction of the friction force, opposite to the slip velocity.

    Returns
    -------
    ContactDynamicsResult

    Raises
    ------
    InvalidInputError, NonFiniteError
        Bad ``tau``, contact set or mode.
    SingularJacobianError
        A leg Jacobian is singular, so ``J^-1`` does not exist.
    SolverError
        A factorisation failed (``M`` or the Delassus matrix not positive definite).
    """
    _check_mode(mode)
    tau = check_torque(robot, tau)
    mask = contact_mask(robot, in_contact)
    normals = _normals(robot, normals)
    friction = _check_friction_mode(check_friction(friction), mode)
    if sliding is not None:
        sliding = contact_mask(robot, sliding)
    return _contact_dynamics(robot, terms, tau, mask, mode, unilateral, normals, friction, sliding, slip_directions)


def _check_friction_mode(mu: float | None, mode: str) -> float | None:
    if mu is not None and mode != "exact":
        raise InvalidInputError(f"finite friction (mu = {mu}) needs mode 'exact'; the thesis's scheme has no contact forces")
    return mu


def _contact_dynamics(
    robot, terms, tau, mask, mode, unilateral=True, normals=None, friction=None, sliding=None, slip_directions=None
) -> ContactDynamicsResult:
    """:func:`contact_dynamics` on checked inputs (``normals`` None: +z)."""
    if normals is None:
        normals = _layout(robot).up
    if mode == "exact":
        return _exact_dynamics(robot, terms, tau, mask, unilateral, normals, friction, sliding, slip_directions)
    return _thesis_dynamics(robot, terms, tau, mask, normals)


def forward_dynamics(
    robot: LeggedRobot,
    q,
    v,
    tau,
    in_contact,
    mode: str = "exact",
    *,
    terms: ModelTerms | None = None,
    unilateral: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """``(a, forces)``: generalized acceleration (nv) and the ground's force on each foot
    (N x 3, inertial frame, zero for feet not in contact), in ``mode`` "exact" or "thesis".

    ``q``, ``v`` are checked (size, finiteness, unit quaternion) by
    ``robot.compute_terms``; pass ``terms`` to reuse terms already computed at (q, v).
    See :func:`contact_dynamics` for the other arguments and the errors raised.
    """
    if terms is None:
        terms = robot.compute_terms(q, v)
    result = contact_dynamics(robot, terms, tau, in_contact, mode, unilateral=unilateral)
    return result.a, result.forces


# ---------------------------------------------------------------------------- impacts
def _velocity_jump(
    system: CartesianSystem, v: np.ndarray, mask: np.ndarray, target: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """``(v+, p)`` of the jump ``Lambda (xdot+ - xdot-) = S_c^T p`` with ``xdot+_c = target``.

    In ``v`` this is ``M (v+ - v-) = J_c^T p``, ``J_c v+ = target`` (zero for an
    inelastic impact, ``target=None``): ``p = G_c^-1 (target - J_c v-)`` and
    ``v+ = v- + M^-1 J_c^T p``, the same solution as the partition
    ``Delta_f = -Lambda_ff^-1 Lambda_fc Delta_c``, ``p = Lambda_cf Delta_f + Lambda_cc Delta_c``.
    """
    if not system.layout.contact_rows(mask).size:
        return v.copy(), np.zeros(0)
    _, J_c, M_inverse_J_cT, factor = system.contact_factor(mask)
    change = -(J_c @ v) if target is None else target - J_c @ v
    impulses = system.solve_delassus(factor, change)
    return v + M_inverse_J_cT @ impulses, impulses


def impact(
    robot: LeggedRobot,
    q,
    v,
    in_contact,
    mode: str = "exact",
    *,
    terms: ModelTerms | None = None,
    unilateral: bool = True,
    normals=None,
    friction: float | None = None,
    sliding=None,
    slip_directions=None,
    may_slip=None,
) -> ImpactResult:
    """Post-impact velocity when the feet ``in_contact`` are held on the ground (3.8).

    Parameters
    ----------
    in_contact
        Every foot held after the impact: the feet touching down now *and* those already
        on the ground (boolean array in leg order, or leg indices / names).
    mode : {"exact", "thesis"}
        ``"thesis"``: (3.8) literally, ``v+ = J^-1 xdot`` with the held feet's rows of
        ``xdot = J v`` zeroed. ``"exact"``: the inelastic impulse
        ``M (v+ - v-) = J_c^T p``, ``J_c v+ = 0`` (``pinocchio.impulseDynamics`` with
        zero restitution), in ``x``.
    unilateral : bool
        Exact mode: release held feet whose impulse would pull, provided they then move
        off the ground rather than into it (active-set loop).
    terms : ModelTerms, optional
        Terms at (q, v) (only M and the feet's Jacobians are used).
    friction, sliding, slip_directions
        Coulomb friction as in :func:`contact_dynamics`, for the impulse (exact mode):
        a foot whose impulse would leave the cone slides through the impact, keeping
        a tangential velocity, with its impulse on the cone's edge.
    may_slip : array_like of bool, shape (N,), optional
        The feet whose impulse the cone limits (default: all held feet). The integrator
        passes the touching feet: a foot already standing has no normal impulse to
        carry friction through the instant of another foot's impact, so the cone would
        make every standing foot skid at every touchdown, while its finite weight
        bearing force, which holds it in the ground's grip, is only absent because the
        impact is idealised as instantaneous.

    Raises
    ------
    InvalidInputError, NonFiniteError, SingularJacobianError, SolverError
    """
    _check_mode(mode)
    friction = _check_friction_mode(check_friction(friction), mode)
    if terms is None:
        terms = robot.compute_terms(q, v)
    mask = contact_mask(robot, in_contact)
    normals = _normals(robot, normals)
    v = terms.v
    system = CartesianSystem(robot, terms, with_inertia=(mode == "exact"))
    if mode == "thesis":
        free, constrained = system.layout.partition(mask)
        xdot_after = system.cartesian_velocity(v)
        xdot_after[constrained] = 0.0
        v_after = system.J_inverse @ xdot_after
        implied = system.J_inverse.T @ (terms.M @ (v_after - v))
        return ImpactResult(v_after, _scatter_feet(mask, implied[constrained]), mask, np.zeros_like(mask))

    def solve(active):
        v_after, constrained_impulses = _velocity_jump(system, v, active, None)
        rows = system.layout.contact_rows(active)
        impulses = np.zeros((mask.size, 3))
        impulses.reshape(-1)[rows] = constrained_impulses
        foot_velocities = system.foot_jacobian @ v_after
        foot_velocities[rows] = 0.0
        return impulses, foot_velocities.reshape(-1, 3), (v_after, impulses)

    # Impulse tolerance: FORCE_TOLERANCE of the body weight acting for one second.
    impulse_tolerance = FORCE_TOLERANCE * system.layout.weight
    if friction is not None:
        sliding, slip_directions = _friction_state(mask, sliding, slip_directions)

        def solve_sliding(active, slide, directions):
            if not slide.any():
                return solve(active)
            rows, sliders, C, W, M_inverse_BT, A = _mixed_system(system, active & ~slide, slide, normals, directions, friction)
            lam = _solve_mixed(A, -(C @ v))
            v_after = v + M_inverse_BT @ lam
            impulses = _mixed_forces(mask.size, rows, sliders, W, lam)
            foot_velocities = system.foot_jacobian @ v_after
            foot_velocities[rows] = 0.0
            return impulses, foot_velocities.reshape(-1, 3), (v_after, impulses)

        final, (v_after, impulses), slide, directions = _frictional_active_set(
            mask, sliding, slip_directions, normals, friction, solve_sliding, impulse_tolerance, VELOCITY_TOLERANCE,
            unilateral, None if may_slip is None else contact_mask(robot, may_slip),
        )
        return ImpactResult(v_after, impulses, final, mask & ~final, slide, directions, slide & ~sliding)
    if unilateral and mask.any():
        final, (v_after, impulses) = _active_set(mask, solve, normals, impulse_tolerance, VELOCITY_TOLERANCE)
    else:
        final = mask
        _, _, (v_after, impulses) = solve(final)
    return ImpactResult(v_after, impulses, final, mask & ~final)


def project_velocity(
    system: CartesianSystem,
    v: np.ndarray,
    in_contact: np.ndarray,
    target_foot_velocities: np.ndarray,
    mode: str = "exact",
    sliding: np.ndarray | None = None,
    normals: np.ndarray | None = None,
) -> np.ndarray:
    """``v`` with the grounded feet's velocities set to targets, at the state of ``system``.

    The velocity-level projection of the semi-implicit integrator: exact mode by the
    inertia-weighted jump ``Lambda (xdot+ - xdot) = S_c^T p`` (an impact whose target
    is not zero; solved as ``M (v+ - v) = J_c^T p``, ``J_c v+ = target``, reusing the
    Delassus factor of the dynamics), thesis mode by overwriting the rows of ``xdot`` (3.8).

    Parameters
    ----------
    system : CartesianSystem
        From :func:`contact_dynamics` at the current state (its factorisations are reused).
    target_foot_velocities : ndarray, shape (N, 3)
        Wanted velocities; only the rows of grounded feet are used (others may be NaN).
    sliding : ndarray of bool, shape (N,), optional
        Grounded feet that slide (exact mode): only their normal velocity is set, to the
        target's normal component, by a normal (frictionless) impulse; their tangential
        velocity is the slip's.
    normals : ndarray, shape (N, 3), optional
        Ground normals at the feet (default +z).
    """
    rows = system.layout.contact_rows(in_contact)
    if not rows.size:
        return v
    if sliding is not None and system.with_inertia and mode == "exact" and np.count_nonzero(sliding & in_contact):
        normals = _layout(system.robot).up if normals is None else normals
        slide = sliding & in_contact
        zero = np.zeros((slide.size, 3))
        rows, sliders, C, _, M_inverse_CT, A = _mixed_system(system, in_contact & ~slide, slide, normals, zero, 0.0)
        targets = np.reshape(target_foot_velocities, (-1, 3))
        target = np.concatenate(
            [targets.reshape(-1)[rows], np.einsum("ki,ki->k", normals[sliders], targets[sliders])]
        )
        return v + M_inverse_CT @ _solve_mixed(A, target - C @ v)
    target = np.reshape(target_foot_velocities, -1)[rows]
    if mode == "thesis" or not system.with_inertia:
        xdot = system.cartesian_velocity(v)
        xdot[6 + rows] = target
        return system.J_inverse @ xdot
    return _velocity_jump(system, v, in_contact, target)[0]


__all__: Sequence[str] = (
    "MODES",
    "CartesianSystem",
    "ContactDynamicsResult",
    "ImpactResult",
    "check_friction",
    "check_torque",
    "contact_dynamics",
    "contact_mask",
    "forward_dynamics",
    "impact",
    "project_velocity",
)


def pinocchio_contacts(robot, mask: np.ndarray):
    """(models, datas) of Pinocchio 3D point contacts at the feet in ``mask``, world-aligned,
    with zero Baumgarte gains: the reference that ``exact`` mode is checked and timed against
    (``pinocchio.constraintDynamics``, ``pinocchio.impulseDynamics``)."""
    model = robot.model
    models = pin.StdVec_RigidConstraintModel()
    for k in np.flatnonzero(mask):
        frame = model.frames[robot.foot_frame_ids[k]]
        models.append(
            pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, model, frame.parentJoint, frame.placement, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            )
        )
    datas = pin.StdVec_RigidConstraintData()
    for contact_model in models:
        datas.append(contact_model.createData())
    return models, datas
