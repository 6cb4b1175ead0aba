"""Coulomb friction at the feet: the cone ``|f_t| <= mu f_n``, sliding feet and the slip loop.

The thesis's feet never slip (3.4). With a finite ``mu`` (exact dynamics only), a sticking
foot whose required tangential force leaves the cone slides instead: only its normal motion
is constrained and the ground's force on it lies on the cone's edge, ``f = f_n (n + mu d)``,
with ``d`` the unit direction of the friction force (opposite to the slip). The same
construction serves the contact forces (3.7) and the impact impulses (3.8).

C++ twin: ``sim/core/src/sim/physics/friction.hpp``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from stickinsect.errors import InvalidInputError, SolverError
from stickinsect.sim.physics.cartesian import CartesianSystem, cartesian_acceleration
from stickinsect.sim.physics.unilateral import active_set

#: Fixed-point iterations for the slip direction of a foot that starts to slide.
_DIRECTION_ITERATIONS = 8


def check_friction(mu: float | None) -> float | None:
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


def outside_cone(forces: np.ndarray, normals: np.ndarray, mu: float, held: np.ndarray) -> np.ndarray:
    """Held feet whose force (or impulse) leaves the cone ``|f_t| <= mu f_n``."""
    normal = np.einsum("ki,ki->k", forces, normals)
    tangential = np.linalg.norm(tangential_parts(forces, normals), axis=1)
    bound = mu * np.maximum(normal, 0.0)
    return held & (tangential > bound * (1.0 + 1e-9) + 1e-12 * (1.0 + np.abs(normal)))


def unit_tangential(forces: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Unit tangential directions (N, 3) of per-foot vectors; zero rows where the tangential part is zero."""
    tangential = tangential_parts(forces, normals)
    norms = np.linalg.norm(tangential, axis=1)
    return np.divide(tangential, norms[:, None], out=np.zeros_like(tangential), where=norms[:, None] > 0.0)


def mixed_system(
    system: CartesianSystem,
    stick: np.ndarray,
    slide: np.ndarray,
    normals: np.ndarray,
    directions: np.ndarray,
    mu: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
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


def solve_mixed(A: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """``A^-1 rhs`` for the square system of :func:`mixed_system`; :class:`SolverError` if singular."""
    try:
        return np.linalg.solve(A, rhs)
    except np.linalg.LinAlgError as error:
        raise SolverError(f"contact system with sliding feet is singular: {error}") from error


def mixed_forces(n_feet: int, rows: np.ndarray, sliders: np.ndarray, W: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """Per-foot forces (N, 3) from the unknowns of :func:`mixed_system`."""
    forces = np.zeros((n_feet, 3))
    forces.reshape(-1)[rows] = lam[: rows.size]
    forces[sliders] = lam[rows.size :, None] * W
    return forces


def sliding_solve(
    system: CartesianSystem,
    a0: np.ndarray,
    drift: np.ndarray,
    stick: np.ndarray,
    slide: np.ndarray,
    normals: np.ndarray,
    directions: np.ndarray,
    mu: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(vdot, xddot, forces)`` as :func:`stickinsect.sim.physics.rigid.exact_solve`, with some feet sliding."""
    layout = system.layout
    rows, sliders, C, W, M_inverse_BT, A = mixed_system(system, stick, slide, normals, directions, mu)
    drift_feet = drift.reshape(-1, 3)
    drift_C = np.concatenate([drift[rows], np.einsum("ki,ki->k", normals[sliders], drift_feet[sliders])])
    lam = solve_mixed(A, -(C @ a0) - drift_C)
    a = a0 + M_inverse_BT @ lam
    return a, cartesian_acceleration(system, a, drift, rows), mixed_forces(layout.n_feet, rows, sliders, W, lam)


def frictional_active_set(
    mask: np.ndarray,
    sliding: np.ndarray,
    directions: np.ndarray,
    normals: np.ndarray,
    mu: float,
    solve: Callable[[np.ndarray, np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray, Any]],
    force_tolerance: float,
    motion_tolerance: float,
    unilateral: bool,
    may_slip: np.ndarray | None = None,
    kept: np.ndarray | None = None,
) -> tuple[np.ndarray, Any, np.ndarray, np.ndarray]:
    """Unilateral contact with Coulomb friction: the outer loop of slip.

    ``solve(active, slide, directions) -> (per_foot_force, per_foot_motion, payload)``.
    The unilateral loop (:func:`~stickinsect.sim.physics.unilateral.active_set`) runs with
    the current sliding set; a held sticking foot whose force leaves the cone then starts to
    slide, with ``d`` the direction of its required tangential force (the cone's nearest
    edge), and the loop repeats until every sticking foot is inside its cone. At most N
    rounds: a foot never returns from sliding to sticking here (re-sticking is the
    integrator's decision, when the slip velocity reverses). ``may_slip`` (default all)
    limits which held feet the cone is applied to; the others stick whatever their force. Feet in
    ``kept`` (default none) are held bilaterally and stick (``ContactState.held``).
    """
    may_slip = mask if may_slip is None else may_slip & mask
    if kept is not None:
        may_slip = may_slip & ~kept
    initially_sliding = sliding & mask
    slide = initially_sliding.copy()
    directions = directions.copy()

    def solve_set(slide: np.ndarray) -> tuple[np.ndarray, Any, np.ndarray]:
        def solve_active(active: np.ndarray) -> tuple[np.ndarray, np.ndarray, Any]:
            return solve(active, slide & active, directions)

        if unilateral and mask.any():
            final, payload = active_set(mask, solve_active, normals, force_tolerance, motion_tolerance, kept)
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
            slip = -unit_tangential(motion, normals)
            turned = starting & (np.einsum("ki,ki->k", slip, directions) < 1.0 - 1e-6)
            turned &= np.linalg.norm(slip, axis=1) > 0.0
            if not turned.any():
                break
            directions[turned] = slip[turned]
            final, payload, motion = solve_set(slide)
            starting &= final
        forces = payload[-1]
        leaving = outside_cone(forces, normals, mu, final & may_slip & ~slide)
        if not leaving.any():
            break
        directions[leaving] = unit_tangential(forces, normals)[leaving]
        slide = slide | leaving
    slide = slide & final
    directions[~slide] = 0.0
    return final, payload, slide, directions


def friction_state(
    mask: np.ndarray, sliding: np.ndarray | None, directions: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """(sliding feet within ``mask``, slip directions (N, 3) with NaN read as zero); defaults: none sliding."""
    n = mask.size
    sliding = np.zeros(n, dtype=bool) if sliding is None else np.asarray(sliding, dtype=bool) & mask
    directions = np.zeros((n, 3)) if directions is None else np.nan_to_num(np.asarray(directions, dtype=float))
    return sliding, directions
