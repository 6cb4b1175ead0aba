"""The core's compliant (spring-damper) contact model against the Python reference
(sim/physics/compliant.py's CompliantIntegrator): step by step on flat ground, a slope and bumps,
without and with Coulomb friction, under PD torques that make the insect stand, lift its legs
and hop; the parameter, config and step errors with the reference's classes and messages."""

from __future__ import annotations

import numpy as np
import pytest

from core_parity import Worst, pd_torque, same_error, standing_start
from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.sim.core import _core
from stickinsect.sim.core.walk import core_contact_state
from stickinsect.sim.physics.compliant import CompliantContact, CompliantIntegrator
from stickinsect.sim.physics.ground import FlatGround
from stickinsect.sim.physics.state import ContactState
from stickinsect.sim.physics.terrain_spec import terrain_from_spec

DT = 1e-4


@pytest.fixture(scope="module")
def core_robot(stick_insect):
    return _core.Robot(
        str(stick_insect.urdf_path), list(stick_insect.foot_frame_names), stick_insect.singular_tolerance
    )


def _core_integrator(core_robot, reference):
    """The core model of a reference CompliantIntegrator: the constructor mapping of its fields."""
    c = reference.contact
    return _core.CompliantIntegrator(
        core_robot,
        c.stiffness,
        c.damping,
        c.tangential_stiffness,
        c.tangential_damping,
        c.friction,
        _core.terrain_from_reference(reference.ground),
    )


def _compare(core, expected, worst, rtol, weight):
    worst.check("q", core["q"], expected.q, rtol, 1e-2)  # metres / radians: the insect is ~2 cm long
    worst.check("v", core["v"], expected.v, rtol, 1.0)
    worst.check("forces", core["forces"], expected.forces, rtol, weight)
    np.testing.assert_array_equal(core["impulses"], expected.impulses)
    # NaN where the foot is free, in both.
    np.testing.assert_array_equal(np.isnan(core["state"].anchors), np.isnan(expected.state.anchors))
    worst.check("anchors", np.nan_to_num(core["state"].anchors), np.nan_to_num(expected.state.anchors), rtol, 1e-2)
    worst.check("slip_directions", core["state"].slip_directions, expected.state.slip_directions, rtol, 1.0)
    for name in ("touchdowns", "liftoffs", "slips"):
        np.testing.assert_array_equal(core[name], getattr(expected, name), err_msg=name)
    np.testing.assert_array_equal(core["state"].in_contact, expected.state.in_contact)
    np.testing.assert_array_equal(core["state"].sliding, expected.state.sliding)
    assert core["substeps"] == expected.substeps == 1


def _run(robot, core_robot, reference, duration, x=0.0, rtol=1e-12, motion=(0.4, 0.2), drop=2e-4):
    """Step the reference and the core side by side under the PD torques, each step from the
    reference's state (so every step is compared on its own). Returns the worst deviations and
    the event counts."""
    core = _core_integrator(core_robot, reference)
    q0 = robot.initial_configuration()
    q, v = standing_start(robot, reference.ground, x, drop)
    state = ContactState.airborne(robot.n_feet)
    weight = robot.total_mass * 9.81
    worst = Worst()
    events = {"touchdowns": 0, "liftoffs": 0, "slips": 0, "sliding_steps": 0, "airborne_steps": 0}
    for k in range(int(round(duration / DT))):
        tau = pd_torque(robot, q0, q, v, k * DT, *motion)
        expected = reference.step(q, v, tau, state, DT)
        got = core.step(q, v, tau, core_contact_state(state), DT)
        _compare(got, expected, worst, rtol, weight)
        q, v, state = expected.q, expected.v, expected.state
        for name in ("touchdowns", "liftoffs", "slips"):
            events[name] += int(np.count_nonzero(getattr(expected, name)))
        events["sliding_steps"] += bool(state.sliding.any())
        events["airborne_steps"] += not state.in_contact.any()
    return worst.values, events


#: (terrain spec, body x): flat, slope, bumps.
SCENES = {
    "flat": ("flat", 0.0),
    "slope": ("slope:angle=0.1,angle_y=-0.05", 0.0),
    "bumps": ("bumps:amplitude=0.001", 0.0),
}


@pytest.mark.parametrize("scene", sorted(SCENES))
@pytest.mark.parametrize("friction", [None, 0.5])
def test_walking_steps_equal_the_reference(scene, friction, stick_insect, core_robot):
    spec, x = SCENES[scene]
    reference = CompliantIntegrator(stick_insect, CompliantContact(friction=friction), terrain_from_spec(spec))
    worst, events = _run(stick_insect, core_robot, reference, 0.1, x=x)
    print(scene, friction, worst, events)
    assert events["touchdowns"] > 5 and events["liftoffs"] > 5
    if friction is not None:
        assert events["slips"] > 5 and events["sliding_steps"] > 10


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_standing_steps_equal_the_reference(scene, stick_insect, core_robot):
    """Held standing pose: the feet land, sink and come to rest on the springs."""
    spec, x = SCENES[scene]
    reference = CompliantIntegrator(stick_insect, CompliantContact(friction=0.5), terrain_from_spec(spec))
    worst, events = _run(stick_insect, core_robot, reference, 0.05, x=x, motion=(0.0, 0.0))
    print(scene, worst, events)
    assert events["touchdowns"] >= 6


#: Other parameters: separate tangential spring and damper, no tangential spring (the anchor of a
#: sliding foot is then the foot itself), stiff and soft feet, frictionless (mu = 0: every
#: pressing foot slides with zero friction force).
PARAMETERS = {
    "tangential": dict(stiffness=800.0, damping=0.3, tangential_stiffness=200.0, tangential_damping=0.1, friction=0.5),
    "no_tangential_spring": dict(tangential_stiffness=0.0, tangential_damping=0.05, friction=0.3),
    "stiff": dict(stiffness=5e3, damping=2.0, friction=0.8),
    "soft_undamped": dict(stiffness=100.0, damping=0.0, tangential_damping=0.0, friction=None),
    "frictionless": dict(friction=0.0),
}


@pytest.mark.parametrize("name", sorted(PARAMETERS))
def test_parameters_equal_the_reference(name, stick_insect, core_robot):
    reference = CompliantIntegrator(
        stick_insect, CompliantContact(**PARAMETERS[name]), terrain_from_spec("slope:angle=0.1,angle_y=-0.05")
    )
    core = _core_integrator(core_robot, reference)
    assert core.k_t == reference.contact.k_t and core.c_t == reference.contact.c_t
    assert core.friction == reference.contact.friction
    worst, events = _run(stick_insect, core_robot, reference, 0.06)
    print(name, worst, events)
    assert events["touchdowns"] >= 4 and events["liftoffs"] >= 3


def test_pushed_steps_equal_the_reference(stick_insect, core_robot):
    """An external force (a push on the body) held over the steps."""
    from stickinsect.sim.physics.inputs import body_wrench_force

    robot = stick_insect
    reference = CompliantIntegrator(robot, CompliantContact(friction=0.5), terrain_from_spec("bumps:amplitude=0.001"))
    core = _core_integrator(core_robot, reference)
    q0 = robot.initial_configuration()
    q, v = standing_start(robot, reference.ground)
    state = ContactState.airborne(robot.n_feet)
    weight = robot.total_mass * 9.81
    worst = Worst()
    for k in range(500):
        tau = pd_torque(robot, q0, q, v, k * DT)
        external = body_wrench_force(robot, q, np.array([0.3, -0.2, 0.1]) * weight, np.array([0.0, 0.0, 1e-5]))
        expected = reference.step(q, v, tau, state, DT, external_force=external)
        got = core.step(q, v, tau, core_contact_state(state), DT, external)
        _compare(got, expected, worst, 1e-12, weight)
        q, v, state = expected.q, expected.v, expected.state
    print(worst.values)


def test_free_running_steps_stay_with_the_reference(stick_insect, core_robot):
    """Each model follows its own trajectory (closed-loop torques) for 0.1 s of hopping with
    friction: the per-step differences (~1e-13) may grow but stay far below 1e-9."""
    robot = stick_insect
    reference = CompliantIntegrator(robot, CompliantContact(friction=0.5), terrain_from_spec("flat"))
    core = _core_integrator(core_robot, reference)
    q0 = robot.initial_configuration()
    q, v = standing_start(robot, reference.ground)
    core_q, core_v = q, v
    state = ContactState.airborne(robot.n_feet)
    core_state = core_contact_state(state)
    weight = robot.total_mass * 9.81
    worst = Worst()
    for k in range(1000):
        expected = reference.step(q, v, pd_torque(robot, q0, q, v, k * DT), state, DT)
        got = core.step(core_q, core_v, pd_torque(robot, q0, core_q, core_v, k * DT), core_state, DT)
        _compare(got, expected, worst, 1e-9, weight)
        q, v, state = expected.q, expected.v, expected.state
        core_q, core_v, core_state = got["q"], got["v"], got["state"]
    print(worst.values)


def test_the_comparison_can_fail(stick_insect, core_robot):
    """A core model with 1 % stiffer feet leaves the reference's tolerance within a few steps."""
    robot = stick_insect
    reference = CompliantIntegrator(robot, CompliantContact(friction=0.5))
    core = _core.CompliantIntegrator(core_robot, 505.0, 0.5, None, None, 0.5, _core.FlatGround())
    q, v = standing_start(robot, reference.ground, drop=-5e-6)  # the lowest foot 5 um deep
    state = reference.initial_state(q)
    tau = pd_torque(robot, robot.initial_configuration(), q, v, 0.0)
    expected = reference.step(q, v, tau, state, DT)
    got = core.step(q, v, tau, core_contact_state(state), DT)
    with pytest.raises(AssertionError):
        _compare(got, expected, Worst(), 1e-12, robot.total_mass * 9.81)


def test_initial_state_equals_the_reference(stick_insect, core_robot):
    for spec, x in SCENES.values():
        reference = CompliantIntegrator(stick_insect, ground=terrain_from_spec(spec))
        core = _core_integrator(core_robot, reference)
        q, _ = standing_start(stick_insect, reference.ground, x, drop=0.0)
        got, expected = core.initial_state(q), reference.initial_state(q)
        assert expected.in_contact.any()
        np.testing.assert_array_equal(got.in_contact, expected.in_contact)
        np.testing.assert_allclose(got.anchors, expected.anchors, rtol=1e-15, atol=1e-17)  # Slope: a BLAS dot
        np.testing.assert_array_equal(got.sliding, expected.sliding)


@pytest.mark.parametrize(
    "changes",
    [
        dict(stiffness=-1.0),
        dict(stiffness=0.0),
        dict(stiffness=float("inf")),
        dict(damping=-0.5),
        dict(damping=float("nan")),
        dict(tangential_stiffness=-2.0),
        dict(tangential_stiffness=float("inf")),
        dict(tangential_damping=-1e-3),
        dict(friction=-0.5),
        dict(friction=float("inf")),
        dict(stiffness=0.0, damping=-1.0),
    ],
)
def test_constructor_errors_equal_the_reference(changes, stick_insect, core_robot):
    args = (
        dict(stiffness=500.0, damping=0.5, tangential_stiffness=None, tangential_damping=None, friction=None) | changes
    )
    same_error(
        lambda: CompliantIntegrator(stick_insect, CompliantContact(**args)),
        lambda: _core.CompliantIntegrator(
            core_robot,
            args["stiffness"],
            args["damping"],
            args["tangential_stiffness"],
            args["tangential_damping"],
            args["friction"],
            _core.FlatGround(),
        ),
        StickInsectError,
    )


def test_defaults_and_nan_as_none(stick_insect, core_robot):
    reference = CompliantIntegrator(stick_insect)
    core = _core.CompliantIntegrator(core_robot)
    assert (core.stiffness, core.damping, core.k_t, core.c_t, core.friction) == (
        reference.contact.stiffness,
        reference.contact.damping,
        reference.contact.k_t,
        reference.contact.c_t,
        None,
    )
    # NaN is "none" (the config's None as a double), as the rigid integrator's friction.
    nan = float("nan")
    core = _core.CompliantIntegrator(core_robot, 300.0, 0.2, nan, nan, nan)
    assert (core.k_t, core.c_t, core.friction) == (300.0, 0.2, None)
    assert core.max_iterations == 2 * stick_insect.n_feet + 2


def test_check_config_equals_the_reference():
    from types import SimpleNamespace

    same_error(
        lambda: CompliantIntegrator.check_config(SimpleNamespace(dynamics="thesis")),
        lambda: _core.CompliantIntegrator.check_config("thesis"),
        InvalidInputError,
    )
    CompliantIntegrator.check_config(SimpleNamespace(dynamics="exact"))
    _core.CompliantIntegrator.check_config("exact")


def test_step_errors_equal_the_reference(stick_insect, core_robot):
    reference = CompliantIntegrator(stick_insect, CompliantContact(friction=0.5))
    core = _core_integrator(core_robot, reference)
    q, v = standing_start(stick_insect, FlatGround(), drop=0.0)
    state = reference.initial_state(q)
    tau = np.zeros(stick_insect.nv)
    core_state = core_contact_state(state)
    cases = [
        dict(dt=0.0),
        dict(dt=-1e-4),
        dict(dt=float("nan")),
        dict(dt=float("inf")),
        dict(tau=np.ones(stick_insect.nv)),
        dict(tau=np.r_[np.zeros(6), np.full(18, np.nan)]),
        dict(tau=np.zeros(5)),
        dict(external_force=np.zeros(5)),
        dict(external_force=np.r_[np.nan, np.zeros(23)]),
    ]
    for changes in cases:
        args = dict(tau=tau, dt=DT, external_force=None) | changes
        same_error(
            lambda args=args: reference.step(
                q, v, args["tau"], state, args["dt"], external_force=args["external_force"]
            ),
            lambda args=args: core.step(q, v, args["tau"], core_state, args["dt"], args["external_force"]),
            StickInsectError,
        )
    with pytest.raises(InvalidInputError, match="in_contact must be a boolean array of shape"):
        core.step(q, v, tau, _core.ContactState(np.ones(5, bool), np.zeros((5, 3))), DT)
    # The step does not change the state it is given.
    before = core_state.anchors.copy()
    core.step(q, v, tau, core_state, DT)
    np.testing.assert_array_equal(core_state.anchors, before)


def test_chained_steps_equal_the_reference(stick_insect, core_robot):
    """Steps chained in C++ from the integrator's own result terms (the walk's way: the input
    aliases the result buffer) follow the reference's steps under the reference's torques."""
    robot = stick_insect
    reference = CompliantIntegrator(robot, CompliantContact(friction=0.5), terrain_from_spec("bumps:amplitude=0.001"))
    core = _core_integrator(core_robot, reference)
    q0 = robot.initial_configuration()
    q, v = standing_start(robot, reference.ground)
    state = ContactState.airborne(robot.n_feet)
    start_q, start_v, taus, events = q, v, [], 0
    for k in range(600):
        taus.append(pd_torque(robot, q0, q, v, k * DT))
        result = reference.step(q, v, taus[-1], state, DT)
        q, v, state = result.q, result.v, result.state
        events += int(np.count_nonzero(result.touchdowns | result.liftoffs | result.slips))
    got = core.run(start_q, start_v, np.array(taus), core_contact_state(ContactState.airborne(robot.n_feet)), DT)
    assert events > 10 and state.in_contact.any()
    np.testing.assert_array_equal(got["state"].in_contact, state.in_contact)
    np.testing.assert_array_equal(got["state"].sliding, state.sliding)
    # Free running over 600 steps: the per-step differences of ~1e-13 may grow (the free-running
    # test measures ~1e-12 at 0.1 s); 1e-10 is still far below anything physical.
    np.testing.assert_allclose(got["q"], q, rtol=0, atol=1e-10 * 1e-2)
    np.testing.assert_allclose(got["v"], v, rtol=0, atol=1e-10 * max(1.0, np.abs(v).max()))
    np.testing.assert_allclose(got["forces"], result.forces, rtol=0, atol=1e-10 * robot.total_mass * 9.81)
