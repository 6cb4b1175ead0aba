"""The walking controller: CPG -> foot paths -> leg and body control -> torques (4.1-4.12)."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from stickinsect.control import ControllerConfig, WalkingController
from stickinsect.control.forces import FallbackDistributor, QPForceDistributor, QPSettings
from stickinsect.errors import InvalidInputError, SolverError
from stickinsect.sim.physics.reference import pinocchio_contacts

ROBOT = insect.load()
ALL = np.ones(6, bool)


def _constraint_models(contact):
    models, datas = pinocchio_contacts(ROBOT, contact)
    data = ROBOT.model.createData()
    pin.initConstraintDynamics(ROBOT.model, data, models, datas)
    return data, models, datas


def test_config_is_serialisable_and_validated():
    config = ControllerConfig()
    assert json.loads(json.dumps(dataclasses.asdict(config)))["leg_kp"] == config.leg_kp
    assert ControllerConfig.thesis().leg_gravity_compensation == "swing"
    with pytest.raises(InvalidInputError):
        ControllerConfig(method="lp")
    with pytest.raises(InvalidInputError):
        ControllerConfig(qp_friction=-1.0)
    with pytest.raises(InvalidInputError):
        config.with_changes(nonsense=1)


@pytest.mark.parametrize("method", ["svd", "qp"])
def test_standing_controller_holds_the_insect_still(method):
    """With a zero stride (standing) on the thesis's foot path (the nominal stance is then
    the initial pose), the default controller's torques give zero acceleration under
    Pinocchio's contact dynamics."""
    thesis_path = {"stroke_shift": (0.0, 0.0, 0.0), "touchdown_depth": 0.0}
    config = ControllerConfig(method=method, stride_length=0.0, lift_height=0.0, **thesis_path)
    controller = WalkingController(ROBOT, config)
    q = ROBOT.initial_configuration()
    terms = ROBOT.compute_terms(q, np.zeros(ROBOT.nv))
    out = controller.step(terms, ALL, 1e-4)
    assert not out.tau[:6].any()
    data, models, datas = _constraint_models(ALL)
    a = pin.constraintDynamics(ROBOT.model, data, q, np.zeros(ROBOT.nv), out.tau, models, datas)
    assert np.abs(a).max() < (1e-8 if method == "svd" else 0.2)
    assert np.abs(data.lambda_c.reshape(6, 3) - out.forces).max() < 1e-6 * ROBOT.total_mass * 9.81


def test_standing_from_a_low_body_recovers_height():
    """0.1 s of contact dynamics (semi-implicit Euler, dt = 1e-4) from 1 mm too low."""
    config = ControllerConfig(stride_length=0.0, lift_height=0.0)
    controller = WalkingController(ROBOT, config)
    q = ROBOT.configuration_for_feet(
        [ROBOT.parameters.nominal_foot_position(k) + [0, 0, 1e-3] for k in range(6)],
        ROBOT.parameters.body_height - 1e-3,
    )
    v = np.zeros(ROBOT.nv)
    data, models, datas = _constraint_models(ALL)
    dt = 1e-4
    for _ in range(1000):
        terms = ROBOT.compute_terms(q, v)
        out = controller.step(terms, ALL, dt)
        a = pin.constraintDynamics(ROBOT.model, data, q, v, out.tau, models, datas)
        v = v + dt * a
        q = pin.integrate(ROBOT.model, q, dt * v)
    assert np.isfinite(q).all()
    assert abs(q[2] - ROBOT.parameters.body_height) < 0.1e-3
    assert np.abs(ROBOT.body_euler_angles(q)).max() < 0.02


def test_step_output_and_phase_advance():
    controller = WalkingController(ROBOT)
    terms = ROBOT.compute_terms(ROBOT.initial_configuration(), np.zeros(ROBOT.nv))
    theta0 = controller.gait_generator.phases
    out = controller.step(terms, ALL, 1e-3)
    assert out.tau.shape == (ROBOT.nv,) and not out.tau[:6].any()
    assert out.desired_feet_body.shape == out.desired_feet_velocity_body.shape == out.forces.shape == (6, 3)
    assert out.wrench.shape == (6,)
    assert np.allclose(out.phases, theta0)
    assert (controller.gait_generator.phases != theta0).any()
    assert controller.steps == 1 and out.legs_dropped == 0 and not out.fallback_used
    assert np.allclose(out.tau[ROBOT.leg_velocity_indices], out.leg_torques + out.body_torques)


def test_set_r_keeps_the_desired_feet_continuous():
    controller = WalkingController(ROBOT, ControllerConfig(r=0.5))
    terms = ROBOT.compute_terms(ROBOT.initial_configuration(), np.zeros(ROBOT.nv))
    for _ in range(300):
        controller.step(terms, ALL, 1e-3)
    theta = controller.gait_generator.phases
    before = controller.foot_path.desired(theta, np.zeros(6))[0]
    controller.set_r(0.1)
    after = controller.step(terms, ALL, 1e-3).desired_feet_body
    assert np.abs(after - before).max() < 1e-12
    controller.set_gains(leg_kp=5e3, r=0.2)
    assert controller.config.leg_kp == 5e3 and controller.gait_generator.r == 0.2


def test_qp_failure_raises_or_falls_back_counted():
    """A QP that OSQP cannot solve (binding constraints, 1 iteration) raises SolverError, or
    with fallback_to_svd gives the SVD answer, counted."""
    # The middle left foot 1 mm further out: on the left feet alone, the least-squares
    # answer pulls (the thesis's one-side example), so the QP's constraints bind.
    feet = [ROBOT.parameters.nominal_foot_position(k) for k in range(6)]
    feet[1] = feet[1] + [0.0, 1e-3, 0.0]
    q = ROBOT.configuration_for_feet(feet, ROBOT.parameters.body_height)
    terms = ROBOT.compute_terms(q, np.zeros(ROBOT.nv))
    left_side = np.array([1, 1, 1, 0, 0, 0], bool)
    failing = QPSettings(max_iter=1, polishing=False)
    config = ControllerConfig(method="qp", support_legs="contact")
    controller = WalkingController(ROBOT, config)
    controller.force_distributor = QPForceDistributor(6, failing)
    with pytest.raises(SolverError):
        controller.step(terms, left_side, 1e-4)
    controller = WalkingController(ROBOT, config.with_changes(fallback_to_svd=True))
    assert isinstance(controller.force_distributor, FallbackDistributor)
    controller.force_distributor.primary = QPForceDistributor(6, failing)
    out = controller.step(terms, left_side, 1e-4)
    assert out.fallback_used and controller.total_fallbacks == 1
    assert np.isfinite(out.forces).all() and (out.forces[:, 2] >= 0).all()


def test_svd_drops_are_counted_on_one_side():
    controller = WalkingController(ROBOT)
    q = ROBOT.initial_configuration()
    terms = ROBOT.compute_terms(q, np.zeros(ROBOT.nv))
    terms.foot_positions[1, 1] += 1e-3  # L2 1 mm further out: the left feet not in a line
    out = controller.step(terms, np.array([1, 1, 1, 0, 0, 0], bool), 1e-4)
    assert out.legs_dropped == 1 and controller.total_legs_dropped == 1


def test_support_legs_stance_leaves_a_swinging_foot_on_the_ground_unloaded():
    """support_legs="stance": a foot still down when its swing begins gets no planned force;
    "contact" (4.2.3 literally) loads it like the others."""
    terms = ROBOT.compute_terms(ROBOT.initial_configuration(), np.zeros(ROBOT.nv))
    forces = {}
    for support in ("stance", "contact"):
        controller = WalkingController(ROBOT, ControllerConfig(support_legs=support))
        swinging = ~controller.gait_generator.in_stance
        assert swinging.any()
        forces[support] = controller.step(terms, ALL, 1e-4).forces
    assert not forces["stance"][swinging].any()
    assert (forces["contact"][swinging][:, 2] > 0).all()
    assert forces["stance"][~swinging, 2].sum() == pytest.approx(forces["contact"][:, 2].sum(), rel=1e-9)


@pytest.mark.parametrize("r", [0.1, 1 / 3, 0.5, 1.0])
def test_steady_start_phases_are_on_the_steady_pattern_nearest_the_initial_feet(r):
    """phase_start="steady": the phase differences are the desired ones (2.10, 2.11), and no
    point of the steady cycle puts the desired feet nearer the thesis's initial feet."""
    from stickinsect.control.gait.theory import desired_phase_differences, steady_state_phases

    config = ControllerConfig(r=r)
    controller = WalkingController(ROBOT, config)
    generator = controller.gait_generator
    period = 1.0 + r
    error = (generator.phase_differences - desired_phase_differences(r)) % period
    assert np.minimum(error, period - error).max() < 1e-12

    def distance(theta):
        swing = theta >= 1.0
        forward = np.where(
            swing, -0.5 * config.stride_length * np.cos(np.pi * (theta - 1)), config.stride_length * (0.5 - theta)
        )
        lift = np.where(swing, config.lift_height * np.sin(np.pi * (theta - 1)), 0.0)
        return (forward**2 + lift**2).sum(axis=-1)

    cycle = steady_state_phases(r, np.linspace(0.0, 1.0, 997, endpoint=False))
    assert distance(generator.phases) <= distance(cycle).min() + 1e-3 * config.stride_length**2


def test_stable_support_keeps_a_lifting_foot_only_while_the_stance_feet_cannot_hold():
    """support_legs="stable": with the stance feet around the centre of mass the lifting
    foot is not loaded; with only a line of stance feet it carries the body too."""
    robot = insect.load()
    controller = WalkingController(robot, ControllerConfig(support_legs="stable"))
    terms = robot.compute_terms(robot.initial_configuration(), np.zeros(robot.nv))
    in_contact = np.ones(6, dtype=bool)
    tripod = np.array([True, False, True, False, True, False])  # L1, L3, R2: around the CoM
    np.testing.assert_array_equal(controller._support(terms, in_contact, tripod), tripod)
    one_side = np.array([True, True, True, False, False, False])  # the left legs: a line
    np.testing.assert_array_equal(controller._support(terms, in_contact, one_side), in_contact)
    with pytest.raises(InvalidInputError, match="support_margin"):
        ControllerConfig(support_margin=float("nan"))
