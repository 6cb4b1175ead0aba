"""Rigid-foot contact dynamics and impacts (thesis 3.2.1, Eqs. 3.4-3.8; rigid.py, impacts.py,
cartesian.py) against Pinocchio's own algorithms (reference.py)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from reference import standing_configuration
from stickinsect.errors import InvalidInputError, NonFiniteError, SingularJacobianError, StickInsectError
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import contact_dynamics, forward_dynamics, impact
from stickinsect.sim.physics.cartesian import CartesianSystem
from stickinsect.sim.physics.impacts import project_velocity
from stickinsect.sim.physics.reference import pinocchio_contacts

SETTINGS = pin.ProximalSettings(1e-14, 0.0, 1)  # mu = 0: the exact KKT solution


@pytest.fixture(params=["stick_insect", "solo12"])
def robot_and_q0(request):
    robot = request.getfixturevalue(request.param)
    return robot, standing_configuration(robot)


def random_state(robot, q0, rng, spread=0.1):
    q = pin.integrate(robot.model, q0, rng.normal(scale=spread, size=robot.nv))
    v = rng.normal(scale=0.3, size=robot.nv)
    tau = np.zeros(robot.nv)
    tau[6:] = rng.normal(scale=robot.total_mass * robot.gravity_magnitude * 0.01, size=robot.nv - 6)
    return q, v, tau


def pinocchio_constraint_dynamics(robot, q, v, tau, mask):
    data = robot.model.createData()
    models, datas = pinocchio_contacts(robot, mask)
    for contact_model in models:  # no Baumgarte correction in the comparison
        assert np.all(contact_model.m_baumgarte_parameters.Kp == 0.0)
        assert np.all(contact_model.m_baumgarte_parameters.Kd == 0.0)
    pin.initConstraintDynamics(robot.model, data, models, datas)
    a = pin.constraintDynamics(robot.model, data, q, v, tau, models, datas, SETTINGS).copy()
    return a, data.lambda_c.copy().reshape(-1, 3)


def relative_error(x, reference):
    return np.linalg.norm(x - reference) / max(np.linalg.norm(reference), 1e-300)


def test_exact_equals_constraint_dynamics(robot_and_q0):
    robot, q0 = robot_and_q0
    rng = np.random.default_rng(7)
    for _ in range(12):
        q, v, tau = random_state(robot, q0, rng)
        mask = rng.random(robot.n_feet) < 0.6
        a, forces = forward_dynamics(robot, q, v, tau, mask, unilateral=False)
        a_pin, forces_pin = pinocchio_constraint_dynamics(robot, q, v, tau, mask)
        assert relative_error(a, a_pin) < 1e-8
        if mask.any():
            assert relative_error(forces[mask], forces_pin) < 1e-8
        assert np.all(forces[~mask] == 0.0)


def test_exact_impact_equals_impulse_dynamics(robot_and_q0):
    robot, q0 = robot_and_q0
    rng = np.random.default_rng(8)
    for _ in range(8):
        q, v, _ = random_state(robot, q0, rng)
        mask = rng.random(robot.n_feet) < 0.6
        mask[rng.integers(robot.n_feet)] = True
        data = robot.model.createData()
        models, datas = pinocchio_contacts(robot, mask)
        pin.initConstraintDynamics(robot.model, data, models, datas)
        v_pin = pin.impulseDynamics(robot.model, data, q, v, models, datas, 0.0, SETTINGS).copy()
        result = impact(robot, q, v, mask, unilateral=False)
        assert relative_error(result.v, v_pin) < 1e-8
        assert relative_error(result.impulses[mask], data.impulse_c.reshape(-1, 3)) < 1e-8
        # Inelastic: held feet stop, and kinetic energy never grows.
        terms = robot.compute_terms(q, result.v)
        assert np.abs(terms.foot_velocities[mask]).max() < 1e-10 * max(np.abs(v).max(), 1.0)
        M = terms.M
        assert result.v @ M @ result.v <= v @ M @ v * (1 + 1e-12)


@pytest.mark.parametrize("dynamics", ["exact", "thesis"])
def test_no_contact_equals_aba(robot_and_q0, dynamics):
    robot, q0 = robot_and_q0
    rng = np.random.default_rng(9)
    data = robot.model.createData()
    for _ in range(5):
        q, v, tau = random_state(robot, q0, rng)
        a, forces = forward_dynamics(robot, q, v, tau, np.zeros(robot.n_feet, dtype=bool), mode=dynamics)
        assert relative_error(a, pin.aba(robot.model, data, q, v, tau)) < 1e-10
        assert np.all(forces == 0.0)


def test_exact_satisfies_equations_of_motion(robot_and_q0):
    """M a + V + G = tau + J_c^T f and J_c a + Jdot v = 0 (3.1, 3.4, 3.6)."""
    robot, q0 = robot_and_q0
    rng = np.random.default_rng(10)
    q, v, tau = random_state(robot, q0, rng)
    mask = np.ones(robot.n_feet, dtype=bool)
    terms = robot.compute_terms(q, v)
    result = contact_dynamics(robot, terms, tau, mask, unilateral=False)
    J = terms.foot_jacobians
    residual = terms.M @ result.a + terms.nonlinear_effects - tau - np.einsum("kij,ki->j", J, result.forces)
    assert np.abs(residual).max() < 1e-9 * np.abs(tau).max()
    foot_acceleration = J @ result.a + terms.foot_drift
    assert np.abs(foot_acceleration).max() < 1e-9 * np.abs(result.a).max()
    assert np.all(result.unbalanced_force == 0.0)


def standing_state(robot, q0, mask, rng, spread=0.02):
    """A state near standing, torque = static hold, so every normal force is positive."""
    q = pin.integrate(robot.model, q0, rng.normal(scale=spread, size=robot.nv))
    v = rng.normal(scale=0.01, size=robot.nv)
    terms = robot.compute_terms(q, v)
    tau = holding_torque(robot, terms, q0[robot.leg_configuration_indices.ravel()], mask, 0.0, 0.0)
    return terms, tau


def test_unilateral_release(stick_insect):
    """A torque lifting one leg releases it; the rest equals constraintDynamics without it."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    rng = np.random.default_rng(11)
    mask = np.ones(6, dtype=bool)
    terms, tau = standing_state(robot, q0, mask, rng)
    tau = tau.copy()
    lift_joint = robot.leg_velocity_indices[1, 1]  # L2 levation
    base = contact_dynamics(robot, terms, tau, mask)
    assert not base.released.any() and np.all(base.forces[:, 2] > 0)
    for sign in (1.0, -1.0):
        pushed = tau.copy()
        pushed[lift_joint] += sign * 50 * abs(tau[lift_joint])
        result = contact_dynamics(robot, terms, pushed, mask)
        if result.released[1]:
            break
    assert result.released[1] and not result.in_contact[1]
    assert np.all(result.forces[1] == 0.0)
    assert np.all(result.forces[result.in_contact, 2] >= -1e-12)
    assert result.cartesian_acceleration[6 + 3 * 1 + 2] >= 0.0  # the released foot rises
    a_pin, f_pin = pinocchio_constraint_dynamics(robot, terms.q, terms.v, pushed, result.in_contact)
    assert relative_error(result.a, a_pin) < 1e-8
    assert relative_error(result.forces[result.in_contact], f_pin) < 1e-8


def test_thesis_mode_rules(stick_insect):
    """Grounded feet get zero xddot unless it points up (3.2.1 step 3); impact zeroes xdot (3.8)."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    rng = np.random.default_rng(12)
    q, v, tau = random_state(robot, q0, rng, spread=0.05)
    mask = np.ones(6, dtype=bool)
    terms = robot.compute_terms(q, v)
    result = contact_dynamics(robot, terms, tau, mask, dynamics="thesis")
    unconstrained = np.linalg.solve(terms.M, tau - terms.nonlinear_effects)
    xddot0 = terms.foot_jacobians @ unconstrained + terms.foot_drift
    np.testing.assert_array_equal(result.released, xddot0[:, 2] > 0)
    feet = terms.foot_jacobians @ result.a + terms.foot_drift
    held = result.in_contact
    assert np.abs(feet[held]).max() < 1e-9 * np.abs(xddot0).max()
    np.testing.assert_allclose(feet[~held], xddot0[~held], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(result.a[:6], unconstrained[:6], rtol=1e-9)  # body keeps (3.7)
    after = impact(robot, q, v, mask, dynamics="thesis")
    assert np.abs(robot.compute_terms(q, after.v).foot_velocities).max() < 1e-12
    np.testing.assert_allclose(after.v[:6], v[:6])


def test_thesis_differs_from_exact(stick_insect):
    """The thesis's body acceleration differs from the exact one whenever feet are down."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    rng = np.random.default_rng(13)
    differences = []
    for _ in range(10):
        mask = rng.random(6) < 0.7
        mask[:3] = True
        terms, tau = standing_state(robot, q0, mask, rng)
        exact = contact_dynamics(robot, terms, tau, mask)
        thesis = contact_dynamics(robot, terms, tau, mask, dynamics="thesis")
        differences.append(relative_error(thesis.a[:6], exact.a[:6]))
        assert np.abs(thesis.unbalanced_force).max() > 0.0
    assert min(differences) > 1e-2


def test_bad_input(stick_insect):
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    v = np.zeros(robot.nv)
    tau = np.zeros(robot.nv)
    mask = np.ones(6, dtype=bool)
    for name, value in (("q", np.nan), ("v", np.inf), ("tau", np.nan)):
        q_bad, v_bad, tau_bad = q0.copy(), v.copy(), tau.copy()
        {"q": q_bad, "v": v_bad, "tau": tau_bad}[name][10] = value
        with pytest.raises(NonFiniteError):
            forward_dynamics(robot, q_bad, v_bad, tau_bad, mask)
    body_wrench = tau.copy()
    body_wrench[2] = 1.0
    with pytest.raises(InvalidInputError):
        forward_dynamics(robot, q0, v, body_wrench, mask)
    for contact_set in (np.ones(7, dtype=bool), [0, 6], ["L1", "L4"], [1.5]):
        with pytest.raises(InvalidInputError):
            forward_dynamics(robot, q0, v, tau, contact_set)
    with pytest.raises(InvalidInputError):
        forward_dynamics(robot, q0, v, tau, mask, mode="euler")
    straight = q0.copy()
    straight[robot.leg_configuration_indices[2]] = 0.0  # L3 stretched straight
    assert np.linalg.svd(robot.compute_terms(straight, v).leg_jacobians[2], compute_uv=False)[-1] < 1e-5
    for mode in ("exact", "thesis"):
        with pytest.raises(SingularJacobianError) as error:
            forward_dynamics(robot, straight, v, tau, mask, mode=mode)
        assert error.value.leg == "L3"
        assert isinstance(error.value, StickInsectError)


def test_contact_set_by_names(stick_insect):
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    rng = np.random.default_rng(14)
    q, v, tau = random_state(robot, q0, rng)
    by_names = forward_dynamics(robot, q, v, tau, ["L1", "R2", "L3"], unilateral=False)
    by_mask = forward_dynamics(robot, q, v, tau, np.array([1, 0, 1, 0, 1, 0], dtype=bool), unilateral=False)
    np.testing.assert_array_equal(by_names[0], by_mask[0])


def test_kkt_solution_equals_cartesian_partition(robot_and_q0):
    """The exact mode's v-space solve (Cholesky of M, Delassus G_c) is the partition of
    Lambda xddot = g + S_c^T f with xddot_c = 0 (module docstring), and the projection /
    impact jump is Lambda (xdot+ - xdot) = S_c^T p with xdot+_c = target."""
    robot, q0 = robot_and_q0
    rng = np.random.default_rng(21)
    for _ in range(6):
        q, v, tau = random_state(robot, q0, rng)
        mask = rng.random(robot.n_feet) < 0.6
        mask[rng.integers(robot.n_feet)] = True
        terms = robot.compute_terms(q, v)
        result = contact_dynamics(robot, terms, tau, mask, unilateral=False)
        # Cartesian partition, literally.
        system = CartesianSystem(robot, terms)
        P, Lambda = system.J_inverse, system.Lambda
        drift = np.concatenate([np.zeros(6), terms.foot_drift.ravel()])
        g = P.T @ (tau - terms.nonlinear_effects + terms.M @ (P @ drift))
        free, constrained, factor = system.free_factor(mask)
        xddot = np.zeros(robot.nv)
        xddot[free] = system.solve_free(factor, g[free])
        forces = Lambda[np.ix_(constrained, free)] @ xddot[free] - g[constrained]
        a = P @ (xddot - drift)
        assert relative_error(result.a, a) < 1e-9
        assert relative_error(result.forces[mask].ravel(), forces) < 1e-9
        assert relative_error(result.cartesian_acceleration, xddot) < 1e-9
        assert np.all(result.cartesian_acceleration[constrained] == 0.0)
        # Velocity projection to a target.
        target = rng.normal(scale=0.1, size=(robot.n_feet, 3))
        projected = project_velocity(result.system, v, mask, target)
        xdot = system.cartesian_velocity(v)
        delta_c = target[mask].ravel() - xdot[constrained]
        delta_f = -system.solve_free(factor, Lambda[np.ix_(free, constrained)] @ delta_c)
        xdot_after = xdot.copy()
        xdot_after[free] += delta_f
        xdot_after[constrained] += delta_c
        assert relative_error(projected, P @ xdot_after) < 1e-9
        np.testing.assert_allclose(
            (terms.foot_jacobians @ projected)[mask], target[mask], rtol=0, atol=1e-9 * np.abs(target).max()
        )


def test_singular_leg_detected_by_the_cheap_test(stick_insect):
    """The exact mode raises on a singular leg without forming J^-1; a regular one passes."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    v, tau = np.zeros(robot.nv), np.zeros(robot.nv)
    terms = robot.compute_terms(q0, v)
    contact_dynamics(robot, terms, tau, np.ones(6, dtype=bool))  # regular: no error
    for leg in range(robot.n_feet):
        straight = q0.copy()
        straight[robot.leg_configuration_indices[leg, 2]] = 0.0
        with pytest.raises(SingularJacobianError) as error:
            contact_dynamics(robot, robot.compute_terms(straight, v), tau, np.zeros(6, dtype=bool))
        assert error.value.leg == robot.leg_names[leg]
