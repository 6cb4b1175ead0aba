"""The leg controller (4.2-4.4)."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.control.legs import LegController, effective_masses, foot_velocities_body
from stickinsect.errors import InvalidInputError


def test_effective_mass_4_4():
    masses = effective_masses(np.array([True, False]), 14.6e-6, 872.4e-6)
    assert masses.tolist() == [pytest.approx(218.1e-6), pytest.approx(14.6e-6)]


def test_foot_velocity_in_body_coordinates_is_J_l_qdot(stick_insect):
    """xdot in body coordinates = d/dt R^T (p_foot - p_body) = J_l qdot_leg, whatever the body does."""
    rng = np.random.default_rng(1)
    q = stick_insect.initial_configuration()
    v = rng.normal(scale=0.2, size=stick_insect.nv)
    terms = stick_insect.compute_terms(q, v)
    h = 1e-7
    import pinocchio as pin

    q1 = pin.integrate(stick_insect.model, q, h * v)
    numeric = (stick_insect.compute_terms(q1, v).foot_positions_body - terms.foot_positions_body) / h
    analytic = foot_velocities_body(terms.leg_jacobians_body, v, stick_insect.leg_velocity_indices)
    assert np.allclose(numeric, analytic, atol=1e-8)


def test_pd_torques_and_gravity_modes(stick_insect):
    terms = stick_insect.compute_terms(stick_insect.initial_configuration(), np.zeros(stick_insect.nv))
    J = terms.leg_jacobians_body
    G = terms.gravity[stick_insect.leg_velocity_indices]
    actual = terms.foot_positions_body
    desired = actual + np.array([1e-3, 0, 0])
    zero = np.zeros((6, 3))
    contact = np.array([True, True, True, False, False, False])
    stance = np.array([True, False, True, False, True, False])
    for mode, expected in (("always", np.ones(6, bool)), ("air", ~contact), ("swing", ~stance)):
        controller = LegController(1e4, 200.0, 14.6e-6, 872.4e-6, mode)
        tau = controller.torques(desired, zero, actual, zero, J, G, contact, stance)
        m = np.where(contact, 872.4e-6 / 4, 14.6e-6)
        F = m[:, None] * 1e4 * np.array([1e-3, 0, 0])
        reference = np.einsum("kij,ki->kj", J, F) + np.where(expected[:, None], G, 0.0)
        assert np.allclose(tau, reference, rtol=1e-12, atol=1e-18)
    with pytest.raises(InvalidInputError):
        LegController(1e4, 200.0, 1.0, 1.0, "sometimes")
