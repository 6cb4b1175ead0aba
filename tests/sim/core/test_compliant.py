"""The core's compliant (spring-damper) contact model against the Python reference
(sim/physics/compliant.py's CompliantIntegrator): step by step on flat ground, a slope and bumps,
without and with Coulomb friction, under PD torques that make the insect stand, lift its legs
and hop; the parameter, config and step errors with the reference's classes and messages."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.insect.errors import InvalidInputError, SolverError, StickInsectError
from stickinsect.sim.core import _core
from stickinsect.sim.physics.compliant import CompliantContact, CompliantIntegrator
from stickinsect.sim.physics.ground import FlatGround
from stickinsect.sim.physics.state import ContactState
from stickinsect.sim.physics.terrain_spec import terrain_from_spec

DT = 1e-4
#: PD gains of the test torques (N m / rad, N m s / rad), as tests/sim/core/test_integrator.py.
KP, KD = 0.01, 1e-6


@pytest.fixture(scope="module")
def core_robot(stick_insect):
    return _core.Robot(str(stick_insect.urdf_path), list(stick_insect.foot_frame_names), stick_insect.singular_tolerance)


def _core_integrator(core_robot, reference):
    """The core model of a reference CompliantIntegrator: the constructor mapping of its fields."""
    c = reference.contact
    return _core.CompliantIntegrator(
        core_robot, c.stiffness, c.damping, c.tangential_stiffness, c.tangential_damping, c.friction,
        _core.terrain_from_reference(reference.ground),
    )


def _core_state(state):
    return _core.ContactState(state.in_contact, state.anchors, state.sliding, state.slip_directions)


def _pd_torque(robot, q0, q, v, t, lift=0.4, swing=0.2):
    """PD torques towards a tripod-like pattern: each leg lifts (joint 1) and swings (joint 0) at
    4 Hz, the tripods in antiphase, so that feet lift off, touch down and slide; lift = swing = 0
    holds the standing pose."""
    target = q0[7:].reshape(-1, 3).copy()
    phase = np.array([0, 1, 0, 1, 0, 1]) * np.pi
    target[:, 1] += lift * np.maximum(0.0, np.sin(2 * np.pi * 4 * t + phase))
    target[:, 0] += swing * np.cos(2 * np.pi * 4 * t + phase)
    tau = np.zeros(robot.nv)
    tau[6:] = KP * (target.ravel() - q[7:]) - KD * v[6:]
    return tau


def _start(robot, terrain, x=0.0, drop=2e-4):
    """The standing pose at body x, its lowest foot ``drop`` above the terrain, at rest."""
    q = robot.initial_configuration()
    q[0] = x
    feet = robot.compute_terms(q, np.zeros(robot.nv)).foot_positions
    q[2] -= terrain.clearances(feet).min() - drop
    return q, np.zeros(robot.nv)


class Worst:
    """The largest relative deviations seen, by quantity (printed with -s)."""

    def __init__(self):
        self.values = {}

    def check(self, name, got, expected, rtol, scale):
        """|got - expected| <= rtol max(scale, |expected|_inf): relative to the vector's size."""
        scale = max(scale, float(np.max(np.abs(expected), initial=0.0)))
        error = float(np.max(np.abs(np.asarray(got) - np.asarray(expected)), initial=0.0)) / scale
        self.values[name] = max(self.values.get(name, 0.0), error)
        np.testing.assert_allclose(got, expected, rtol=0, atol=rtol * scale, err_msg=name)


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
    q, v = _start(robot, reference.ground, x, drop)
    state = ContactState.airborne(robot.n_feet)
    weight = robot.total_mass * 9.81
    worst = Worst()
    events = {"touchdowns": 0, "liftoffs": 0, "slips": 0, "sliding_steps": 0, "airborne_steps": 0}
    for k in range(int(round(duration / DT))):
        tau = _pd_torque(robot, q0, q, v, k * DT, *motion)
        expected = reference.step(q, v, tau, state, DT)
        got = core.step(q, v, tau, _core_state(state), DT)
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


