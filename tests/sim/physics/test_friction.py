"""Coulomb friction on rigid feet (sim.dynamics with ``friction``, sim.physics.rigid_integrator)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.insect.stick_insect import configuration_from_pose
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import (
    CompliantContact,
    CompliantIntegrator,
    RigidIntegrator,
    Slope,
    contact_dynamics,
    impact,
)


def _pushing_torque(robot, q, rng):
    """Leg torques that press the feet into the ground and shove them sideways."""
    tau = np.zeros(robot.nv)
    tau[6:] = rng.normal(scale=2e-4, size=robot.nv - 6)
    return tau


def _residual(robot, terms, tau, result):
    """M a + V + G - tau - J^T f: zero for a consistent solution."""
    J = terms.foot_jacobians.reshape(-1, robot.nv)
    return terms.M @ result.a + terms.nonlinear_effects - tau - J.T @ result.forces.reshape(-1)


def test_no_friction_limit_equals_no_slip(stick_insect):
    """A huge mu never binds: the same accelerations and forces as no-slip feet."""
    robot, q = stick_insect, stick_insect.initial_configuration()
    terms = robot.compute_terms(q, np.zeros(robot.nv))
    tau = _pushing_torque(robot, q, np.random.default_rng(0))
    no_slip = contact_dynamics(robot, terms, tau, np.ones(6, dtype=bool))
    sticky = contact_dynamics(robot, terms, tau, np.ones(6, dtype=bool), friction=1e9)
    np.testing.assert_allclose(sticky.a, no_slip.a, rtol=0, atol=1e-12 * np.abs(no_slip.a).max())
    np.testing.assert_allclose(sticky.forces, no_slip.forces, atol=1e-15)
    assert not sticky.sliding.any()


@pytest.mark.parametrize("mu", [0.0, 0.05, 0.2])
def test_sliding_solution_is_consistent_and_on_the_cone(stick_insect, mu):
    """Forces inside the cone for sticking feet, on its edge for sliding ones, and the
    equations of motion and the normal constraints hold exactly."""
    robot, q = stick_insect, stick_insect.initial_configuration()
    rng = np.random.default_rng(1)
    v = np.zeros(robot.nv)
    terms = robot.compute_terms(q, v)
    tau = _pushing_torque(robot, q, rng)
    result = contact_dynamics(robot, terms, tau, np.ones(6, dtype=bool), friction=mu)
    assert result.sliding.any(), "the test torques should make some foot slide"
    f = result.forces[result.in_contact]
    normal = f[:, 2]
    tangential = np.linalg.norm(f[:, :2], axis=1)
    assert (normal >= -1e-12).all()
    sliding = result.sliding[result.in_contact]
    np.testing.assert_allclose(tangential[sliding], mu * normal[sliding], rtol=1e-9, atol=1e-15)
    assert (tangential[~sliding] <= mu * normal[~sliding] * (1 + 1e-8) + 1e-15).all()
    scale = np.abs(terms.M @ result.a).max()
    assert np.abs(_residual(robot, terms, tau, result)).max() < 1e-9 * scale
    foot_accelerations = terms.foot_jacobians @ result.a + terms.foot_drift
    held = result.in_contact
    assert np.abs(foot_accelerations[held & ~result.sliding]).max(initial=0) < 1e-9
    assert np.abs(foot_accelerations[held & result.sliding, 2]).max(initial=0) < 1e-9
    # Maximum dissipation: each sliding foot's friction opposes its tangential acceleration.
    for k in np.flatnonzero(result.sliding):
        slip = foot_accelerations[k, :2]
        if mu > 0 and np.linalg.norm(slip) > 0:
            assert slip @ result.slip_directions[k, :2] < 0


def test_frictionless_impact_keeps_tangential_velocity(stick_insect):
    """With mu = 0 a touchdown stops the foot's normal motion only (impulse along n)."""
    robot, q = stick_insect, stick_insect.initial_configuration()
    v = np.zeros(robot.nv)
    terms = robot.compute_terms(q, v)
    v = robot.jacobian_inverse(terms) @ np.concatenate([np.zeros(6), np.tile([0.02, 0.0, -0.05], 6)])
    touching = np.zeros(6, dtype=bool)
    touching[0] = True
    result = impact(robot, q, v, touching, friction=0.0, may_slip=touching)
    velocity = robot.compute_terms(q, result.v).foot_velocities[0]
    assert abs(velocity[2]) < 1e-12
    assert abs(velocity[0]) > 1e-3
    np.testing.assert_allclose(result.impulses[0, :2], 0.0, atol=1e-15)


def test_friction_needs_exact_mode(stick_insect):
    robot, q = stick_insect, stick_insect.initial_configuration()
    terms = robot.compute_terms(q, np.zeros(robot.nv))
    with pytest.raises(InvalidInputError, match="exact"):
        contact_dynamics(robot, terms, np.zeros(robot.nv), [0], dynamics="thesis", friction=0.5)
    with pytest.raises(InvalidInputError, match="mu"):
        RigidIntegrator(robot, friction=-0.1)
    with pytest.raises(InvalidInputError, match="mu"):
        RigidIntegrator(robot, friction=float("nan"))


def standing_on_slope(robot, angle):
    """The insect standing on a slope rising ``angle`` rad along +x, feet on the slope."""
    parameters = robot.parameters
    feet = [parameters.nominal_foot_position(leg) for leg in range(6)]
    angles = [robot.inverse_kinematics(leg, feet[leg]) for leg in range(6)]
    # Nose up by the slope angle (negative pitch in ZYX): the feet's plane is the slope's.
    q = configuration_from_pose([0.0, 0.0, 0.0], 0.0, -angle, 0.0, angles)
    ground = Slope(angle)
    q[2] -= ground.clearances(robot.foot_positions(q)).min()
    return q, ground


def stand(robot, q, integrator, duration):
    """Hold the standing posture with ``integrator``; return the body's displacement,
    the slip events and the final contact state."""
    state = integrator.initial_state(q)
    v = np.zeros(robot.nv)
    terms = robot.compute_terms(q, v)
    joint_reference = q[robot.leg_configuration_indices.ravel()]
    weight = robot.total_mass * robot.gravity_magnitude
    kp, slips = 0.5 * weight * 0.02, 0
    start = q[:3].copy()
    for _ in range(int(round(duration / 1e-4))):
        tau = holding_torque(robot, terms, joint_reference, state.in_contact, kp, 0.02 * kp)
        result = integrator.step(q, v, tau, state, 1e-4, terms=terms)
        q, v, state, terms = result.q, result.v, result.state, result.terms
        slips += int(result.slips.sum())
    return q[:3] - start, slips, state


@pytest.mark.parametrize("model", ["rigid", "compliant"])
@pytest.mark.parametrize("angle, mu, slides", [(math.atan(0.4), 0.2, True), (math.atan(0.1), 0.6, False)])
def test_insect_on_a_slope_slides_only_beyond_the_friction_angle(stick_insect, model, angle, mu, slides):
    """The block-on-an-incline law for the whole insect: with tan(angle) > mu no force
    distribution can hold it and it slides downhill; well inside the cone it stands
    (the compliant feet creep by their spring's give only)."""
    robot, _ = stick_insect, stick_insect.initial_configuration()
    q, ground = standing_on_slope(robot, angle)
    if model == "rigid":
        integrator = RigidIntegrator(robot, ground=ground, friction=mu)
    else:
        integrator = CompliantIntegrator(robot, CompliantContact(stiffness=2000.0, damping=1.0, friction=mu), ground)
    displacement, slips, _ = stand(robot, q, integrator, duration=0.05)
    downhill = -displacement[0]
    if slides:
        assert slips > 0
        assert downhill > 1e-4  # 0.1 mm in 50 ms: sliding, not creeping
    else:
        assert slips == 0
        assert abs(downhill) < (1e-6 if model == "rigid" else 2e-5)
