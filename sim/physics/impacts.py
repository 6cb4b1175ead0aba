"""Impacts and velocity jumps of rigid feet (thesis 3.8 and the integrator's projection).

A foot that touches down is stopped instantly. ``"thesis"``: (3.8) literally, the held
feet's rows of ``xdot = J v`` zeroed and ``v+ = J^-1 xdot``. ``"exact"``: the inelastic
impulse ``Lambda (xdot+ - xdot-) = S_c^T p`` with ``xdot+_c = 0``, solved in ``v`` as
``M (v+ - v-) = J_c^T p``, ``J_c v+ = 0`` (``pinocchio.impulseDynamics`` with zero
restitution), unilateral and with Coulomb friction as the contact forces of :mod:`.rigid`.
The same jump with a nonzero target velocity is the semi-implicit integrator's projection
of the grounded feet (:func:`project_velocity`).

C++ twin: ``sim/core/src/sim/physics/impacts.hpp``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics.cartesian import CartesianSystem, layout_of, scatter_feet
from stickinsect.sim.physics.friction import (
    check_friction,
    friction_state,
    frictional_active_set,
    mixed_forces,
    mixed_system,
    solve_mixed,
)
from stickinsect.sim.physics.inputs import ContactMaskLike, check_normals, contact_mask
from stickinsect.sim.physics.rigid import check_dynamics, check_friction_dynamics
from stickinsect.sim.physics.unilateral import FORCE_TOLERANCE, VELOCITY_TOLERANCE, active_set


@dataclass
class ImpactResult:
    """The outcome of an impact (3.8).

    Attributes
    ----------
    v : ndarray, shape (nv,)
        Post-impact generalized velocity.
    impulses : ndarray, shape (N, 3)
        The ground's impulse on each foot (N s, inertial frame); zero for free feet.
        In thesis dynamics, the impulse the velocity jump implies, ``(J^-T M (v+ - v-))_c``.
    in_contact : ndarray of bool, shape (N,)
        Feet held after the impact.
    released : ndarray of bool, shape (N,)
        Feet of the requested set that were let go (exact, unilateral: the impulse would
        pull and the foot leaves the ground without penetrating).
    sliding, slip_directions, slipped
        As in :class:`~stickinsect.sim.physics.rigid.ContactDynamicsResult`, for the impulse (finite friction only).
    """

    v: np.ndarray
    impulses: np.ndarray
    in_contact: np.ndarray
    released: np.ndarray
    sliding: np.ndarray | None = None
    slip_directions: np.ndarray | None = None
    slipped: np.ndarray | None = None


def velocity_jump(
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
    q: np.ndarray,
    v: np.ndarray,
    in_contact: ContactMaskLike,
    dynamics: str = "exact",
    *,
    terms: ModelTerms | None = None,
    unilateral: bool = True,
    normals: npt.ArrayLike | None = None,
    friction: float | None = None,
    sliding: np.ndarray | None = None,
    slip_directions: np.ndarray | None = None,
    may_slip: np.ndarray | None = None,
) -> ImpactResult:
    """Post-impact velocity when the feet ``in_contact`` are held on the ground (3.8).

    Parameters
    ----------
    in_contact
        Every foot held after the impact: the feet touching down now *and* those already
        on the ground (boolean array in leg order, or leg indices / names).
    dynamics : {"exact", "thesis"}
        ``"thesis"``: (3.8) literally, ``v+ = J^-1 xdot`` with the held feet's rows of
        ``xdot = J v`` zeroed. ``"exact"``: the inelastic impulse
        ``M (v+ - v-) = J_c^T p``, ``J_c v+ = 0`` (``pinocchio.impulseDynamics`` with
        zero restitution), in ``x``.
    unilateral : bool
        Exact dynamics: release held feet whose impulse would pull, provided they then move
        off the ground rather than into it (active-set loop).
    terms : ModelTerms, optional
        Terms at (q, v) (only M and the feet's Jacobians are used).
    friction, sliding, slip_directions
        Coulomb friction as in :func:`~stickinsect.sim.physics.rigid.contact_dynamics`, for
        the impulse (exact dynamics): a foot whose impulse would leave the cone slides
        through the impact, keeping a tangential velocity, with its impulse on the cone's
        edge.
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
    check_dynamics(dynamics)
    friction = check_friction_dynamics(check_friction(friction), dynamics)
    if terms is None:
        terms = robot.compute_terms(q, v)
    mask = contact_mask(robot, in_contact)
    normals = check_normals(robot, normals)
    v = terms.v
    system = CartesianSystem(robot, terms, with_inertia=(dynamics == "exact"))
    if dynamics == "thesis":
        free, constrained = system.layout.partition(mask)
        xdot_after = system.cartesian_velocity(v)
        xdot_after[constrained] = 0.0
        v_after = system.J_inverse @ xdot_after
        implied = system.J_inverse.T @ (terms.M @ (v_after - v))
        return ImpactResult(v_after, scatter_feet(mask, implied[constrained]), mask, np.zeros_like(mask))

    def solve(active: np.ndarray) -> tuple[np.ndarray, np.ndarray, Any]:
        v_after, constrained_impulses = velocity_jump(system, v, active, None)
        rows = system.layout.contact_rows(active)
        impulses = np.zeros((mask.size, 3))
        impulses.reshape(-1)[rows] = constrained_impulses
        foot_velocities = system.foot_jacobian @ v_after
        foot_velocities[rows] = 0.0
        return impulses, foot_velocities.reshape(-1, 3), (v_after, impulses)

    # Impulse tolerance: FORCE_TOLERANCE of the body weight acting for one second.
    impulse_tolerance = FORCE_TOLERANCE * system.layout.weight
    if friction is not None:
        sliding, slip_directions = friction_state(mask, sliding, slip_directions)

        def solve_sliding(
            active: np.ndarray, slide: np.ndarray, directions: np.ndarray
        ) -> tuple[np.ndarray, np.ndarray, Any]:
            if not slide.any():
                return solve(active)
            rows, sliders, C, W, M_inverse_BT, A = mixed_system(
                system, active & ~slide, slide, normals, directions, friction
            )
            lam = solve_mixed(A, -(C @ v))
            v_after = v + M_inverse_BT @ lam
            impulses = mixed_forces(mask.size, rows, sliders, W, lam)
            foot_velocities = system.foot_jacobian @ v_after
            foot_velocities[rows] = 0.0
            return impulses, foot_velocities.reshape(-1, 3), (v_after, impulses)

        final, (v_after, impulses), slide, directions = frictional_active_set(
            mask,
            sliding,
            slip_directions,
            normals,
            friction,
            solve_sliding,
            impulse_tolerance,
            VELOCITY_TOLERANCE,
            unilateral,
            None if may_slip is None else contact_mask(robot, may_slip),
        )
        return ImpactResult(v_after, impulses, final, mask & ~final, slide, directions, slide & ~sliding)
    if unilateral and mask.any():
        final, (v_after, impulses) = active_set(mask, solve, normals, impulse_tolerance, VELOCITY_TOLERANCE)
    else:
        final = mask
        _, _, (v_after, impulses) = solve(final)
    return ImpactResult(v_after, impulses, final, mask & ~final)


def project_velocity(
    system: CartesianSystem,
    v: np.ndarray,
    in_contact: np.ndarray,
    target_foot_velocities: np.ndarray,
    dynamics: str = "exact",
    sliding: np.ndarray | None = None,
    normals: np.ndarray | None = None,
) -> np.ndarray:
    """``v`` with the grounded feet's velocities set to targets, at the state of ``system``.

    The velocity-level projection of the semi-implicit integrator: exact dynamics by the
    inertia-weighted jump ``Lambda (xdot+ - xdot) = S_c^T p`` (an impact whose target
    is not zero; solved as ``M (v+ - v) = J_c^T p``, ``J_c v+ = target``, reusing the
    Delassus factor of the dynamics), thesis dynamics by overwriting the rows of ``xdot`` (3.8).

    Parameters
    ----------
    system : CartesianSystem
        From :func:`~stickinsect.sim.physics.rigid.contact_dynamics` at the current state
        (its factorisations are reused).
    target_foot_velocities : ndarray, shape (N, 3)
        Wanted velocities; only the rows of grounded feet are used (others may be NaN).
    sliding : ndarray of bool, shape (N,), optional
        Grounded feet that slide (exact dynamics): only their normal velocity is set, to the
        target's normal component, by a normal (frictionless) impulse; their tangential
        velocity is the slip's.
    normals : ndarray, shape (N, 3), optional
        Ground normals at the feet (default +z).
    """
    rows = system.layout.contact_rows(in_contact)
    if not rows.size:
        return v
    if sliding is not None and system.with_inertia and dynamics == "exact" and np.count_nonzero(sliding & in_contact):
        normals = layout_of(system.robot).up if normals is None else normals
        slide = sliding & in_contact
        zero = np.zeros((slide.size, 3))
        rows, sliders, C, _, M_inverse_CT, A = mixed_system(system, in_contact & ~slide, slide, normals, zero, 0.0)
        targets = np.reshape(target_foot_velocities, (-1, 3))
        target = np.concatenate([targets.reshape(-1)[rows], np.einsum("ki,ki->k", normals[sliders], targets[sliders])])
        return v + M_inverse_CT @ solve_mixed(A, target - C @ v)
    target = np.reshape(target_foot_velocities, -1)[rows]
    if dynamics == "thesis" or not system.with_inertia:
        xdot = system.cartesian_velocity(v)
        xdot[6 + rows] = target
        return system.J_inverse @ xdot
    return velocity_jump(system, v, in_contact, target)[0]
