"""Standing still: a holding controller and the grounded feet's drift over a long stand
(the integrators' test of 3.4 and 5.2.1: rigid feet must not creep)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics import RigidIntegrator


@dataclass
class StandingDrift:
    """Grounded-foot drift over a standing run.

    Attributes
    ----------
    max_drift : float
        Largest distance (m) of any grounded foot from its anchor over the run.
    final_drift : ndarray, shape (N,)
        Each foot's distance from its anchor at the end (NaN if it lifted off).
    body_height_change : float
        Final minus initial body height (m).
    steps : int
    liftoffs : int
        Lift-off events during the run (zero for a good stand).
    """

    max_drift: float
    final_drift: np.ndarray
    body_height_change: float
    steps: int
    liftoffs: int


def holding_torque(
    robot: LeggedRobot, terms: ModelTerms, joint_reference: np.ndarray, in_contact: np.ndarray, kp: float, kd: float
) -> np.ndarray:
    """A simple standing controller: joint PD to a reference plus static feed-forward.

    The feed-forward is ``G - J_c^T f`` on the legs, with ``f`` the minimum-norm force
    that carries the body (``J_c,body^T f = G_body``), so that at rest with the feet
    down the torque is a static equilibrium. Not the walking controller (``control``).
    """
    legs = robot.leg_velocity_indices.ravel()
    J_c = terms.foot_jacobians[in_contact].reshape(-1, robot.nv)
    f = np.linalg.lstsq(J_c[:, :6].T, terms.gravity[:6], rcond=None)[0]
    tau = np.zeros(robot.nv)
    tau[legs] = (terms.gravity - J_c.T @ f)[legs]
    joint_error = joint_reference - terms.q[robot.leg_configuration_indices.ravel()]
    tau[legs] += kp * joint_error - kd * terms.v[legs]
    return tau


def standing_drift(
    robot: LeggedRobot,
    q0: np.ndarray,
    duration: float = 10.0,
    dt: float = 1e-4,
    scheme: str = "semi_implicit",
    dynamics: str = "exact",
    body_velocity: npt.ArrayLike | None = None,
    kp: float | None = None,
    kd: float | None = None,
) -> StandingDrift:
    """Stand with all feet down for ``duration`` s on rigid feet (``scheme``, ``dynamics``)
    and measure how far the feet drift.

    The run starts at ``q0`` (feet on the ground) with the body pushed by
    ``body_velocity`` (body twist, default a small sway: 2 % of a leg length per
    second sideways and 0.2 rad/s of roll) and the legs moving so that the feet stay
    put (``v = J^-1 xdot`` with zero foot rows). The torque is :func:`holding_torque`
    (recomputed every step, held over it); gains default to ``kp = 0.5 m g L``
    per rad and ``kd = 0.02 kp`` s, with L the mean body-to-foot distance.
    """
    q0 = robot.check_configuration(q0)
    integrator = RigidIntegrator(robot, scheme=scheme, dynamics=dynamics)
    state = integrator.initial_state(q0)
    terms = robot.compute_terms(q0, np.zeros(robot.nv))
    reach = float(np.mean(np.linalg.norm(terms.foot_positions - terms.body_position, axis=1)))
    weight = robot.total_mass * robot.gravity_magnitude
    kp = 0.5 * weight * reach if kp is None else kp
    kd = 0.02 * kp if kd is None else kd
    if body_velocity is None:
        body_velocity = np.array([0.0, 0.02 * reach, 0.0, 0.2, 0.0, 0.0])
    xdot = np.zeros(robot.nv)
    xdot[:6] = body_velocity
    v = robot.jacobian_inverse(terms) @ xdot
    q = q0
    joint_reference = q0[robot.leg_configuration_indices.ravel()]
    steps = int(round(duration / dt))
    max_drift = 0.0
    liftoffs = 0
    anchors = state.anchors.copy()
    terms = robot.compute_terms(q, v)
    for _ in range(steps):
        tau = holding_torque(robot, terms, joint_reference, state.in_contact, kp, kd)
        result = integrator.step(q, v, tau, state, dt, terms=terms)
        q, v, state = result.q, result.v, result.state
        terms = result.terms if result.terms is not None else robot.compute_terms(q, v)  # rigid: given
        liftoffs += int(result.liftoffs.sum())
        grounded = state.in_contact
        if grounded.any():
            drift = np.linalg.norm(terms.foot_positions[grounded] - anchors[grounded], axis=1)
            max_drift = max(max_drift, float(drift.max()))
    final = np.linalg.norm(terms.foot_positions - anchors, axis=1)
    final[~state.in_contact] = np.nan
    return StandingDrift(
        max_drift=max_drift,
        final_drift=final,
        body_height_change=float(q[2] - q0[2]),
        steps=steps,
        liftoffs=liftoffs,
    )
