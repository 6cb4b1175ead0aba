"""Rigid-foot contact dynamics in the cartesian coordinates (thesis 3.2.1, Eqs. 3.4-3.7).

A foot on the ground is a constant coordinate (3.4): its rows of ``x``
(:mod:`.cartesian`) are the constrained rows ``c``, the others the free rows ``f``.
Two dynamics share these terms (:data:`DYNAMICS_MODES`, the config's ``dynamics``):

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
    demand, and the thesis dynamics uses ``J^-1`` literally).

``forward_dynamics`` is the fixed entry point used by other tools; ``contact_dynamics``
is the fast one for the simulation loop, taking precomputed :class:`stickinsect.insect.robot.ModelTerms`.
Impacts (3.8) are in :mod:`.impacts`, friction in :mod:`.friction`.

C++ twin: ``sim/core/src/sim/physics/rigid.hpp``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError
from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics.cartesian import CartesianSystem, cartesian_acceleration, layout_of, scatter_feet
from stickinsect.sim.physics.friction import check_friction, friction_state, frictional_active_set, sliding_solve
from stickinsect.sim.physics.inputs import ContactMaskLike, check_normals, check_torque, contact_mask
from stickinsect.sim.physics.unilateral import ACCELERATION_TOLERANCE, FORCE_TOLERANCE, active_set

#: The rigid-contact dynamics (the config's ``dynamics``): see the module docstring.
DYNAMICS_MODES = ("exact", "thesis")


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
        rows): identically zero in exact dynamics, the thesis scheme's inconsistency in
        thesis dynamics.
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
    system: CartesianSystem = field(repr=False)
    sliding: np.ndarray | None = None
    slip_directions: np.ndarray | None = None
    slipped: np.ndarray | None = None


def check_dynamics(dynamics: str) -> None:
    """Raise :class:`InvalidInputError` unless ``dynamics`` is one of :data:`DYNAMICS_MODES`."""
    if dynamics not in DYNAMICS_MODES:
        raise InvalidInputError(f"dynamics must be one of {DYNAMICS_MODES}, got {dynamics!r}")


def check_friction_dynamics(mu: float | None, dynamics: str) -> float | None:
    """``mu`` (checked by the caller), after checking that ``dynamics`` can carry friction."""
    if mu is not None and dynamics != "exact":
        raise InvalidInputError(
            f"finite friction (mu = {mu}) needs dynamics 'exact'; the thesis's scheme has no contact forces"
        )
    return mu


# ---------------------------------------------------------------------------- exact
def exact_solve(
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
    return a, cartesian_acceleration(system, a, drift, rows), forces


def exact_dynamics(
    robot: LeggedRobot,
    terms: ModelTerms,
    tau: np.ndarray,
    mask: np.ndarray,
    unilateral: bool,
    normals: np.ndarray,
    mu: float | None = None,
    sliding: np.ndarray | None = None,
    directions: np.ndarray | None = None,
    held: np.ndarray | None = None,
) -> ContactDynamicsResult:
    """The exact dynamics (module docstring) on checked inputs: unilateral but for the
    ``held`` feet (bilateral and sticking), with friction if ``mu``."""
    system = CartesianSystem(robot, terms, with_inertia=True)
    layout = system.layout
    drift = terms.foot_drift.reshape(-1)
    a0 = system.solve_mass(tau - terms.nonlinear_effects)  # M^-1 (tau - V - G)

    force_tolerance = FORCE_TOLERANCE * layout.weight
    motion_tolerance = ACCELERATION_TOLERANCE * layout.gravity
    if mu is not None:
        sliding, directions = friction_state(mask, sliding, directions)

        def solve_sliding(
            active: np.ndarray, slide: np.ndarray, slide_directions: np.ndarray
        ) -> tuple[np.ndarray, np.ndarray, Any]:
            if not slide.any():
                a, xddot, forces = exact_solve(system, a0, drift, active)
            else:
                a, xddot, forces = sliding_solve(
                    system, a0, drift, active & ~slide, slide, normals, slide_directions, mu
                )
            return forces, xddot[6:].reshape(-1, 3), (a, xddot, forces)

        final, (a, xddot, forces), slide, directions = frictional_active_set(
            mask,
            sliding,
            directions,
            normals,
            mu,
            solve_sliding,
            force_tolerance,
            motion_tolerance,
            unilateral,
            kept=held,
        )
        friction = {"sliding": slide, "slip_directions": directions, "slipped": slide & ~sliding}
    else:

        def solve(active: np.ndarray) -> tuple[np.ndarray, np.ndarray, Any]:
            a, xddot, forces = exact_solve(system, a0, drift, active)
            return forces, xddot[6:].reshape(-1, 3), (a, xddot, forces)

        if unilateral and layout.contact_rows(mask).size:
            final, (a, xddot, forces) = active_set(mask, solve, normals, force_tolerance, motion_tolerance, held)
        else:
            final = mask
            a, xddot, forces = exact_solve(system, a0, drift, final)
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


# ---------------------------------------------------------------------------- thesis
def thesis_dynamics(
    robot: LeggedRobot,
    terms: ModelTerms,
    tau: np.ndarray,
    mask: np.ndarray,
    normals: np.ndarray,
    held: np.ndarray | None = None,
) -> ContactDynamicsResult:
    """Eq. 3.7 with step 3 of the scheme in 3.2.1; ``held`` feet never lift."""
    system = CartesianSystem(robot, terms, with_inertia=False)
    P = system.J_inverse
    drift = np.zeros(robot.nv)
    drift[6:] = terms.foot_drift.ravel()
    a_unconstrained = system.solve_mass(tau - terms.nonlinear_effects)
    xddot = system.cartesian_velocity(a_unconstrained) + drift  # J M^-1 (tau - V - G) + Jdot v
    foot_accelerations = xddot[6:].reshape(-1, 3)
    lifting = mask & (np.einsum("ki,ki->k", foot_accelerations, normals) > 0.0)
    if held is not None:
        lifting &= ~held
    final = mask & ~lifting
    free, constrained = system.layout.partition(final)
    xddot[constrained] = 0.0
    a = P @ (xddot - drift)
    residual = P.T @ (terms.M @ a + terms.nonlinear_effects - tau)  # J^-T (M a + V + G - tau)
    forces = scatter_feet(final, residual[constrained])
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
    tau: npt.ArrayLike,
    in_contact: ContactMaskLike,
    dynamics: str = "exact",
    *,
    unilateral: bool = True,
    normals: npt.ArrayLike | None = None,
    friction: float | None = None,
    sliding: np.ndarray | None = None,
    slip_directions: np.ndarray | None = None,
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
    dynamics : {"exact", "thesis"}
        See the module docstring (:data:`DYNAMICS_MODES`).
    unilateral : bool
        Exact dynamics: release feet whose normal force would pull (active-set loop). With
        False every listed foot is a bilateral 3D point contact (the KKT problem of
        ``pinocchio.constraintDynamics``). Thesis dynamics always applies its own rule.
    normals : array_like, shape (N, 3), optional
        Ground normals at the feet for the unilateral tests (default +z).
    friction : float, optional
        Coulomb coefficient ``mu`` (exact dynamics only). None (default): feet in contact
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
        Bad ``tau``, contact set or dynamics.
    SingularJacobianError
        A leg Jacobian is singular, so ``J^-1`` does not exist.
    SolverError
        A factorisation failed (``M`` or the Delassus matrix not positive definite).
    """
    check_dynamics(dynamics)
    tau = check_torque(robot, tau)
    mask = contact_mask(robot, in_contact)
    normals = check_normals(robot, normals)
    friction = check_friction_dynamics(check_friction(friction), dynamics)
    if sliding is not None:
        sliding = contact_mask(robot, sliding)
    return solve_contact_dynamics(
        robot, terms, tau, mask, dynamics, unilateral, normals, friction, sliding, slip_directions
    )


def solve_contact_dynamics(
    robot: LeggedRobot,
    terms: ModelTerms,
    tau: np.ndarray,
    mask: np.ndarray,
    dynamics: str,
    unilateral: bool = True,
    normals: np.ndarray | None = None,
    friction: float | None = None,
    sliding: np.ndarray | None = None,
    slip_directions: np.ndarray | None = None,
    held: np.ndarray | None = None,
) -> ContactDynamicsResult:
    """:func:`contact_dynamics` on checked inputs (``normals`` None: +z); the feet of the
    mask ``held`` (default none) are never released and never slide (a block,
    ``ContactState.held``)."""
    if normals is None:
        normals = layout_of(robot).up
    if dynamics == "exact":
        return exact_dynamics(robot, terms, tau, mask, unilateral, normals, friction, sliding, slip_directions, held)
    return thesis_dynamics(robot, terms, tau, mask, normals, held)


def forward_dynamics(
    robot: LeggedRobot,
    q: np.ndarray,
    v: np.ndarray,
    tau: npt.ArrayLike,
    in_contact: ContactMaskLike,
    mode: str = "exact",
    *,
    terms: ModelTerms | None = None,
    unilateral: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """``(a, forces)``: generalized acceleration (nv) and the ground's force on each foot
    (N x 3, inertial frame, zero for feet not in contact), in ``mode`` "exact" or "thesis".

    ``mode`` is :func:`contact_dynamics`'s ``dynamics``; this fixed entry point keeps the
    name that tools outside the package call it with.

    ``q``, ``v`` are checked (size, finiteness, unit quaternion) by
    ``robot.compute_terms``; pass ``terms`` to reuse terms already computed at (q, v).
    See :func:`contact_dynamics` for the errors raised.

    Parameters
    ----------
    robot : LeggedRobot
        The model (``stickinsect.load()``).
    q : array_like, shape (nq,)
        Configuration: body position (m, inertial frame), unit quaternion, joint angles (rad).
    v : array_like, shape (nv,)
        Velocity: body linear and angular velocity (m/s, rad/s, body frame), joint rates (rad/s).
    tau : array_like, shape (nv,)
        Generalized force (N m at the joints); the first six entries (body) must be zero.
    in_contact : array_like of bool, shape (N,), or iterable of leg indices / names
        Feet held on the ground (3.4).
    mode : {"exact", "thesis"}
        The exact constrained dynamics or the thesis's (3.7) literally.
    terms : ModelTerms, optional
        ``robot.compute_terms(q, v)`` if already computed.
    unilateral : bool
        Exact dynamics: release feet whose normal force would pull; False keeps every listed
        foot as a bilateral point contact (``pinocchio.constraintDynamics``'s problem).
    """
    if terms is None:
        terms = robot.compute_terms(q, v)
    result = contact_dynamics(robot, terms, tau, in_contact, mode, unilateral=unilateral)
    return result.a, result.forces
