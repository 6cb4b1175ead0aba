"""The unilateral contact set: the ground pushes and never pulls (exact dynamics, 3.7-3.8).

A held foot whose normal force (or impulse) would pull is released; a released foot whose
normal motion would go into the ground is held again, until neither happens. The
tolerances below decide "pulls" and "penetrates", scaled by the robot's weight and g.

C++ twin: ``sim/core/src/sim/physics/unilateral.hpp``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from stickinsect.sim.physics.cartesian import up_normals

#: Normal forces below ``-FORCE_TOLERANCE * m g`` count as pulling (exact dynamics).
FORCE_TOLERANCE = 1e-9
#: Normal accelerations below ``-ACCELERATION_TOLERANCE * g`` count as penetrating.
ACCELERATION_TOLERANCE = 1e-9
#: Post-impact normal velocities below this (m/s) count as penetrating.
VELOCITY_TOLERANCE = 1e-9


def active_set(
    candidates: np.ndarray,
    solve: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, Any]],
    normals: np.ndarray,
    force_tolerance: float,
    motion_tolerance: float,
    kept: np.ndarray | None = None,
) -> tuple[np.ndarray, Any]:  # (held feet, the payload of their solve)
    """Unilateral contact set: no held foot pulls, no released foot penetrates.

    ``solve(mask) -> (per_foot_force (N,3), per_foot_motion (N,3), payload)``. The loop
    drops the held foot with the most negative normal force, else re-admits the released
    candidate with the most negative normal motion (acceleration or velocity), until
    neither exists. Candidates in ``kept`` (a mask; default none) are never dropped: a
    perturbation holds them bilaterally (``ContactState.held``).

    Held feet keep their full 3D (no-slip) constraint, so this is not a P-matrix LCP: a
    foot can pull when held yet accelerate into the ground when released (its tangential
    constraint force is what pulls it up). Then the loop revisits a set; it stops and
    returns, of the sets it has solved, the one with the least pulling, then the least
    penetration: the ground never pulls, and a foot that starts to sink from rest is
    caught by the next touchdown test of the integrator.
    """
    feet = range(candidates.size)
    up = up_normals(candidates.size)
    is_candidate = candidates.tolist()
    releasable = (candidates if kept is None else candidates & ~kept).tolist()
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
        pulling = [k for k in feet if held[k] and releasable[k] and normal_force[k] < -force_tolerance]
        penetrating = [k for k in feet if is_candidate[k] and not held[k] and normal_motion[k] < -motion_tolerance]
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
