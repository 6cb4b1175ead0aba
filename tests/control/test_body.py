"""The desired body wrench (4.9, 4.10)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from stickinsect.control.body import BodyController, BodyGains
from stickinsect.insect.stick_insect import configuration_from_pose


@pytest.fixture(scope="module")
def robot():
    return insect.load()


def _controller(robot, **kwargs):
    return BodyController(
        robot.parameters.body_height, robot.body_mass, robot.total_mass,
        robot.model.inertias[1].inertia, robot.gravity_magnitude, **kwargs,
    )


def test_at_rest_the_model_feedforward_is_the_gravity_wrench(robot):
    terms = robot.compute_terms(robot.initial_configuration(), np.zeros(robot.nv))
    assert np.allclose(_controller(robot).wrench(terms), terms.gravity[:6], atol=1e-15)
    thesis = _controller(robot, feedforward="thesis", mass="body").wrench(terms)
    assert np.allclose(thesis, [0, 0, robot.body_mass * robot.gravity_magnitude, 0, 0, 0], atol=1e-15)


def test_pid_signs_and_integral(robot):
    q = robot.initial_configuration()
    q_low = q.copy()
    q_low[2] -= 1e-3
    terms = robot.compute_terms(q_low, np.zeros(robot.nv))
    controller = _controller(robot, gains=BodyGains(ki_height=100.0, integral_limit=1.0))
    first = controller.wrench(terms, dt=0.01)
    g = terms.gravity[:6]
    assert first[2] - g[2] == pytest.approx(robot.total_mass * 400.0 * 1e-3)
    second = controller.wrench(terms, dt=0.01)
    # the integral of the height error has the proportional term's sign (SPEC).
    assert second[2] - first[2] == pytest.approx(robot.total_mass * 100.0 * 1e-3 * 0.01)
    v = np.zeros(robot.nv)
    v[2] = 0.01  # body moving up: damping pulls down
    assert _controller(robot).wrench(robot.compute_terms(q, v))[2] < g[2]


def test_attitude_pd_opposes_roll_pitch_yaw(robot):
    angles = robot.body_euler_angles(robot.initial_configuration())
    joints = robot.initial_configuration()[7:]
    for axis, (yaw, pitch, roll) in ((2, (0.05, 0, 0)), (1, (0, 0.05, 0)), (0, (0, 0, 0.05))):
        q = configuration_from_pose([0, 0, robot.parameters.body_height], yaw, pitch, roll, joints)
        terms = robot.compute_terms(q, np.zeros(robot.nv))
        torque = _controller(robot).wrench(terms)[3:] - terms.gravity[3:6]
        assert torque[axis] < 0.0
        assert np.abs(np.delete(torque, axis)).max() < 0.2 * abs(torque[axis])
