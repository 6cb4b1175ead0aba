"""The desired body wrench (4.9, 4.10)."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.control.body import BodyController, BodyGains
from stickinsect.insect.stick_insect import configuration_from_pose


def _controller(stick_insect, **kwargs):
    return BodyController(
        stick_insect.parameters.body_height,
        stick_insect.body_mass,
        stick_insect.total_mass,
        stick_insect.model.inertias[1].inertia,
        stick_insect.gravity_magnitude,
        **kwargs,
    )


def test_at_rest_the_model_feedforward_is_the_gravity_wrench(stick_insect):
    terms = stick_insect.compute_terms(stick_insect.initial_configuration(), np.zeros(stick_insect.nv))
    assert np.allclose(_controller(stick_insect).wrench(terms), terms.gravity[:6], atol=1e-15)
    thesis = _controller(stick_insect, feedforward="thesis", mass="body").wrench(terms)
    assert np.allclose(thesis, [0, 0, stick_insect.body_mass * stick_insect.gravity_magnitude, 0, 0, 0], atol=1e-15)


def test_pid_signs_and_integral(stick_insect):
    q = stick_insect.initial_configuration()
    q_low = q.copy()
    q_low[2] -= 1e-3
    terms = stick_insect.compute_terms(q_low, np.zeros(stick_insect.nv))
    controller = _controller(stick_insect, gains=BodyGains(ki_height=100.0, integral_limit=1.0))
    first = controller.wrench(terms, dt=0.01)
    g = terms.gravity[:6]
    assert first[2] - g[2] == pytest.approx(stick_insect.total_mass * 400.0 * 1e-3)
    second = controller.wrench(terms, dt=0.01)
    # the integral of the height error has the proportional term's sign (SPEC).
    assert second[2] - first[2] == pytest.approx(stick_insect.total_mass * 100.0 * 1e-3 * 0.01)
    v = np.zeros(stick_insect.nv)
    v[2] = 0.01  # body moving up: damping pulls down
    assert _controller(stick_insect).wrench(stick_insect.compute_terms(q, v))[2] < g[2]


def test_attitude_pd_opposes_roll_pitch_yaw(stick_insect):
    joints = stick_insect.initial_configuration()[7:]
    for axis, (yaw, pitch, roll) in ((2, (0.05, 0, 0)), (1, (0, 0.05, 0)), (0, (0, 0, 0.05))):
        q = configuration_from_pose([0, 0, stick_insect.parameters.body_height], yaw, pitch, roll, joints)
        terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
        torque = _controller(stick_insect).wrench(terms)[3:] - terms.gravity[3:6]
        assert torque[axis] < 0.0
        assert np.abs(np.delete(torque, axis)).max() < 0.2 * abs(torque[axis])
