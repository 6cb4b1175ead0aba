"""Touchdown location: when, within a step, a free foot reaches the ground (thesis 3.2.1).

The thesis notices a touchdown only at the start of the next step (3.2.1, step 1), so a
foot lands up to one step's travel inside the ground. The rigid integrator instead
predicts each free foot's clearance over the step by the scheme's own quadratic in time
and splits the step at the first root, so that feet land on the ground.

C++ twin: ``sim/core/src/sim/physics/touchdown.hpp``.
"""

from __future__ import annotations

import math

import numpy as np

from stickinsect.insect.robot import ModelTerms
from stickinsect.sim.physics.ground import Terrain


def ground_normals(ground: Terrain, feet: np.ndarray) -> np.ndarray | None:
    """Ground normals (N, 3) below ``feet`` (N, 3); None on flat ground (+z everywhere)."""
    return None if ground.is_flat else ground.normals(feet)


def along_normals(vectors: np.ndarray, normals: np.ndarray | None) -> np.ndarray:
    """Components (N,) of per-foot vectors (N, 3) along the ground normals (None: +z)."""
    return vectors[:, 2] if normals is None else np.einsum("ki,ki->k", vectors, normals)


def first_root(c0: float, c1: float, c2: float, horizon: float) -> float:
    """Smallest s in (0, horizon] with ``c0 + c1 s + c2 s^2 = 0`` (c0 > 0), else inf."""
    if c0 + horizon * (c1 + horizon * c2) > 0.0:
        # No sign change at the end; a double crossing inside needs a minimum below zero.
        if c2 <= 0.0:
            return math.inf
        vertex = -c1 / (2.0 * c2)
        if not (0.0 < vertex < horizon) or c0 + vertex * (c1 + vertex * c2) > 0.0:
            return math.inf
        horizon = vertex
    if abs(c2) < 1e-300:
        return -c0 / c1 if c1 < 0.0 else math.inf
    discriminant = max(c1 * c1 - 4.0 * c2 * c0, 0.0)
    root_disc = math.sqrt(discriminant)
    # Numerically stable roots: q = -(c1 + sign(c1) sqrt(D)) / 2.
    qq = -0.5 * (c1 + math.copysign(root_disc, c1))
    roots = [r for r in ((qq / c2) if c2 != 0.0 else math.inf, (c0 / qq) if qq != 0.0 else math.inf) if r > 0.0]
    inside = [r for r in roots if r <= horizon * (1.0 + 1e-12)]
    return min(inside) if inside else horizon


def locate_touchdown(
    terms: ModelTerms,
    cartesian_acceleration: np.ndarray,
    free: np.ndarray,
    horizon: float,
    ground: Terrain,
    scheme: str,
    tolerance: float,
) -> tuple[float, np.ndarray | None]:
    """Earliest time in (0, horizon] at which a free foot reaches the ground, and which.

    The clearance follows the scheme's own discrete motion to second order:
    ``c(s) = c0 + s cdot + s^2 k`` with ``k = 1/2 (Jdot v)_n`` (Euler, positions move
    with the old velocity) or ``k = (J vdot)_n + 1/2 (Jdot v)_n`` (semi-implicit).
    Only feet that the bound ``c(s) >= c0 + h min(cdot, 0) + h^2 min(k, 0)`` on
    ``[0, h]`` does not keep above the ground get the quadratic (:func:`first_root`).

    Parameters
    ----------
    terms : ModelTerms
        At the start of the sub-step.
    cartesian_acceleration : ndarray, shape (nv,)
        ``xddot`` (3.6) of the dynamics at the start of the sub-step.
    free : ndarray of bool, shape (N,)
        The feet in the air.
    horizon : float
        The rest of the step (s).
    ground : Terrain
    scheme : {"euler", "semi_implicit"}
    tolerance : float
        Feet with a clearance at or below this (m) are already touching (not located).

    Returns
    -------
    (time, which)
        ``which`` is the mask of the feet that reach the ground at ``time``; None (and
        ``time == horizon``) if none does within the horizon.
    """
    free_feet = free.tolist()
    if True not in free_feet:
        return horizon, None
    feet = terms.foot_positions
    normals = ground_normals(ground, feet)
    clearance = ground.clearances(feet)
    accelerations = cartesian_acceleration[6:].reshape(-1, 3)
    if normals is None:
        # Flat ground: normal components are the z components (no scaling).
        velocity = terms.foot_jacobians[:, 2, :] @ terms.v
        drift = terms.foot_drift[:, 2]
        total = accelerations[:, 2]
    else:
        scale = normals[:, 2]
        velocity = along_normals(terms.foot_velocities, normals) / scale
        drift = along_normals(terms.foot_drift, normals) / scale
        total = along_normals(accelerations, normals) / scale
    curvature = 0.5 * drift if scheme == "euler" else total - 0.5 * drift
    clearances, velocities, curvatures = clearance.tolist(), velocity.tolist(), curvature.tolist()
    best, which = horizon, None
    for k, is_free in enumerate(free_feet):
        c0, c1, c2 = clearances[k], velocities[k], curvatures[k]
        if not is_free or c0 <= tolerance or c0 + horizon * (min(c1, 0.0) + horizon * min(c2, 0.0)) > 0.0:
            continue
        s = first_root(c0, c1, c2, horizon)
        if s < best or (s == best and which is not None):
            if s < best or which is None:  # (which is None only when s < best)
                which = np.zeros(free.size, dtype=bool)
            best = s
            which[k] = True
    if which is None and best == horizon:
        return horizon, None
    return best, which
