"""Dynamics and cartesian terms of the stick insect against the thesis's Lagrangian route.

Pinocchio (CRBA, RNEA, frame Jacobians) on the URDF is compared with the numpy model of
``conftest.ThesisInsect``, written from Table 3.1 and (3.9)-(3.31) alone, and with finite
differences along ``pin.integrate``.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from reference import (
    assert_mass_matrix_close,
    assert_vector_close,
    central_difference,
    gradient_on_manifold,
    lagrangian_coriolis,
    random_configuration,
    random_velocity,
    thesis_to_pinocchio,
    velocity_blocks,
    velocity_map,
)
from stickinsect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
    StickInsectError,
)
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES

P = DEFAULT_PARAMETERS


# ----------------------------------------------------------------------------- mass, COM, M, G, V
def test_total_and_body_mass_and_body_com_are_table_3_1(stick_insect):
    """960 mg in all, 872.4 mg in the body, whose centre of mass is the body frame's origin (B)."""
    assert stick_insect.total_mass == pytest.approx(960e-6, rel=1e-12)
    assert stick_insect.body_mass == pytest.approx(872.4e-6, rel=1e-12)
    np.testing.assert_array_equal(stick_insect.model.inertias[1].lever, 0.0)
    np.testing.assert_allclose(stick_insect.model.inertias[1].inertia, P.body.inertia, rtol=1e-12)


def test_whole_insect_centre_of_mass_matches_the_thesis_links(stick_insect, thesis_insect, rng):
    """Pinocchio's centre of mass equals sum m_i ^I p_ci / sum m_i over the 19 links of (3.13)."""
    for _ in range(5):
        q = random_configuration(stick_insect, rng)
        com = pin.centerOfMass(stick_insect.model, stick_insect.data, q)
        np.testing.assert_allclose(com, thesis_insect.center_of_mass(q), rtol=0, atol=1e-15)


def test_mass_matrix_equals_the_thesis_lagrangian_sum_over_links(stick_insect, thesis_insect, rng):
    """M (CRBA) equals (3.29), sum_i m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i with Jacobians from (3.14)-(3.21)."""
    for _ in range(8):
        q = random_configuration(stick_insect, rng)
        expected = thesis_insect.mass_matrix(q)
        assert_mass_matrix_close(stick_insect.mass_matrix(q), expected, rtol=1e-9)
        terms = stick_insect.compute_terms(q, random_velocity(stick_insect, rng))
        assert_mass_matrix_close(terms.M, expected, rtol=1e-9)


def test_mass_matrix_at_the_initial_condition(stick_insect, thesis_insect):
    """At the thesis's start (legs in the nominal stance) M also equals (3.29)."""
    q = stick_insect.initial_configuration()
    assert_mass_matrix_close(stick_insect.mass_matrix(q), thesis_insect.mass_matrix(q), rtol=1e-9)


def test_kinetic_energy_of_a_pure_body_translation(stick_insect, rng):
    """Moving the whole insect rigidly at body velocity u (legs still) has K = m_total |u|^2 / 2."""
    q = random_configuration(stick_insect, rng)
    u = rng.normal(size=3)
    v = np.concatenate([u, np.zeros(21)])
    kinetic = 0.5 * v @ stick_insect.mass_matrix(q) @ v
    assert kinetic == pytest.approx(0.5 * 960e-6 * u @ u, rel=1e-12)


def test_gravity_is_the_gradient_of_the_thesis_potential(stick_insect, thesis_insect, rng):
    """G(q) (3.31) equals d/de P(integrate(q, e e_j)) with P = g sum m_i z_ci of (3.28)."""
    blocks = velocity_blocks(stick_insect)
    for _ in range(5):
        q = random_configuration(stick_insect, rng)
        numeric = gradient_on_manifold(thesis_insect.potential_energy, stick_insect.model, q, 1e-6)
        assert_vector_close(stick_insect.gravity(q), numeric, blocks, rtol=1e-6)


def test_gravity_on_the_body_is_the_weight_in_body_axes(stick_insect, rng):
    """The body-translation rows of G are the total weight m g (0, 0, 1) expressed in B."""
    q = random_configuration(stick_insect, rng)
    R = pin.Quaternion(q[3:7]).toRotationMatrix()
    expected = R.T @ np.array([0.0, 0.0, 960e-6 * 9.81])
    np.testing.assert_allclose(stick_insect.gravity(q)[:3], expected, rtol=1e-12)


def test_nonlinear_effects_equal_the_thesis_lagrangian(stick_insect, thesis_insect, rng):
    """nle(q, v) - G(q) (RNEA) equals (3.25) by finite differences of K in (q1..q6 ZYX, joints), mapped to v."""
    blocks = velocity_blocks(stick_insect)
    for _ in range(3):
        q = random_configuration(stick_insect, rng)
        s = np.concatenate([q[:3], rng.uniform([-math.pi, -1.2, -math.pi], [math.pi, 1.2, math.pi]), q[7:]])
        sdot = random_velocity(stick_insect, rng)
        q_pin, v = thesis_to_pinocchio(s), velocity_map(s) @ sdot
        expected = lagrangian_coriolis(thesis_insect.mass_matrix, s, sdot, step=1e-5)
        coriolis = stick_insect.nonlinear_effects(q_pin, v) - stick_insect.gravity(q_pin)
        assert_vector_close(coriolis, expected, blocks, rtol=1e-6)


def test_nonlinear_effects_at_rest_are_gravity(stick_insect, rng):
    """With v = 0, V + G reduces to G."""
    q = random_configuration(stick_insect, rng)
    np.testing.assert_allclose(
        stick_insect.nonlinear_effects(q, np.zeros(24)), stick_insect.gravity(q), rtol=1e-13, atol=0
    )


def test_coriolis_power_is_half_the_rate_of_the_mass_matrix(stick_insect, rng):
    """v^T (Mdot - 2C) v = 0: v^T (nle - G) = v^T Mdot v / 2 with Mdot from M along pin.integrate."""
    for _ in range(5):
        q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
        M_dot = central_difference(stick_insect.mass_matrix, stick_insect.model, q, v, 1e-6)
        power = v @ (stick_insect.nonlinear_effects(q, v) - stick_insect.gravity(q))
        assert power == pytest.approx(0.5 * v @ M_dot @ v, rel=1e-6)


def test_compute_terms_agrees_with_the_separate_algorithms(stick_insect, rng):
    """One computeAllTerms pass gives the same M, V + G, G, feet, J and Jdot v as the separate calls."""
    q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
    terms = stick_insect.compute_terms(q, v)
    blocks = velocity_blocks(stick_insect)
    assert_mass_matrix_close(terms.M, stick_insect.mass_matrix(q), rtol=1e-12)
    assert_vector_close(terms.nonlinear_effects, stick_insect.nonlinear_effects(q, v), blocks, rtol=1e-12)
    assert_vector_close(terms.gravity, stick_insect.gravity(q), blocks, rtol=1e-12)
    np.testing.assert_allclose(terms.foot_positions, stick_insect.foot_positions(q), rtol=1e-14)
    np.testing.assert_allclose(terms.foot_jacobians, stick_insect.foot_jacobians(q), rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(terms.foot_drift, stick_insect.foot_drift_accelerations(q, v), rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(terms.body_rotation, pin.Quaternion(q[3:7]).toRotationMatrix(), atol=1e-15)
    np.testing.assert_array_equal(terms.body_position, q[:3])


# ----------------------------------------------------------------------------- J, Jdot v
def test_foot_jacobians_are_derivatives_of_foot_positions(stick_insect, rng):
    """J v equals d/de (feet at integrate(q, e v)) for random v, and column j for v = e_j."""
    for _ in range(5):
        q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
        J = stick_insect.foot_jacobians(q)
        numeric = central_difference(stick_insect.foot_positions, stick_insect.model, q, v, 1e-6)
        np.testing.assert_allclose(J @ v, numeric, rtol=0, atol=1e-7 * np.max(np.abs(numeric)))
    columns = gradient_on_manifold(stick_insect.foot_positions, stick_insect.model, q, 1e-6)  # (nv, 6, 3)
    np.testing.assert_allclose(np.moveaxis(J, 2, 0), columns, rtol=0, atol=1e-7 * np.max(np.abs(J)))


def test_foot_drift_is_the_rate_of_jv_along_the_motion(stick_insect, rng):
    """Jdot v (classical acceleration at vdot = 0) equals d/de [J(integrate(q, e v)) v]."""
    for _ in range(5):
        q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
        numeric = central_difference(lambda x, v=v: stick_insect.foot_jacobians(x) @ v, stick_insect.model, q, v, 1e-6)
        drift = stick_insect.foot_drift_accelerations(q, v)
        np.testing.assert_allclose(drift, numeric, rtol=0, atol=1e-6 * np.max(np.abs(numeric)))


def test_foot_drift_is_the_second_derivative_of_the_foot_path(stick_insect, rng):
    """Jdot v equals the second central difference of the feet along q(t) = integrate(q, t v), constant v."""
    q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
    h = 1e-4
    feet = [stick_insect.foot_positions(pin.integrate(stick_insect.model, q, t * v)) for t in (-h, 0.0, h)]
    numeric = (feet[2] - 2 * feet[1] + feet[0]) / h**2
    drift = stick_insect.foot_drift_accelerations(q, v)
    np.testing.assert_allclose(drift, numeric, rtol=0, atol=1e-5 * np.max(np.abs(numeric)))


# ----------------------------------------------------------------------------- cartesian coordinates
def test_cartesian_jacobian_inverse_and_its_block_application(stick_insect, rng):
    """jacobian_inverse(terms) J = I and apply_jacobian_inverse(J v) = v, J v = cartesian_velocity."""
    for _ in range(5):
        q = random_configuration(stick_insect, rng, margin=0.1)
        v = random_velocity(stick_insect, rng)
        terms = stick_insect.compute_terms(q, v)
        J = stick_insect.cartesian_jacobian(terms)
        J_inverse = stick_insect.jacobian_inverse(terms)
        np.testing.assert_allclose(J_inverse @ J, np.eye(24), rtol=0, atol=1e-9)
        np.testing.assert_allclose(J @ J_inverse, np.eye(24), rtol=0, atol=1e-9)
        xdot = J @ v
        np.testing.assert_allclose(stick_insect.cartesian_velocity(terms), xdot, rtol=1e-13, atol=1e-18)
        assert_vector_close(stick_insect.apply_jacobian_inverse(terms, xdot), v, velocity_blocks(stick_insect), 1e-9)


def test_cartesian_feet_rows_are_derivatives_and_drift_is_their_rate(stick_insect, rng):
    """Rows 6.. of J v and of Jdot v are the first and second rates of x's foot entries along the motion."""
    q, v = random_configuration(stick_insect, rng), random_velocity(stick_insect, rng)
    terms = stick_insect.compute_terms(q, v)
    x_rate = central_difference(stick_insect.cartesian_coordinates, stick_insect.model, q, v, 1e-6)
    J = stick_insect.cartesian_jacobian(terms)
    np.testing.assert_allclose((J @ v)[6:], x_rate[6:], rtol=0, atol=1e-7 * np.max(np.abs(x_rate[6:])))
    np.testing.assert_allclose(J[:6], np.eye(24)[:6], atol=0)
    h = 1e-4
    xs = [stick_insect.cartesian_coordinates(pin.integrate(stick_insect.model, q, t * v)) for t in (-h, 0.0, h)]
    second = (xs[2] - 2 * xs[1] + xs[0]) / h**2
    drift = stick_insect.cartesian_drift(terms)
    np.testing.assert_array_equal(drift[:6], 0.0)
    np.testing.assert_allclose(drift[6:], second[6:], rtol=0, atol=1e-5 * np.max(np.abs(second[6:])))


def test_cartesian_coordinates_hold_position_zyx_angles_and_feet(stick_insect, thesis_insect, rng):
    """x = (q1..q3, ZYX yaw pitch roll, six feet in I) as in (3.10)."""
    q = random_configuration(stick_insect, rng)
    x = stick_insect.cartesian_coordinates(q)
    np.testing.assert_array_equal(x[:3], q[:3])
    np.testing.assert_allclose(x[3:6], stick_insect.body_euler_angles(q), atol=0)
    np.testing.assert_allclose(x[6:], thesis_insect.foot_positions(q).ravel(), rtol=0, atol=1e-15)


# ----------------------------------------------------------------------------- bad input
def test_missing_urdf_raises_model_file_error_naming_the_path(tmp_path):
    """A URDF path that does not exist raises ModelFileError naming it."""
    missing = tmp_path / "no_such_insect.urdf"
    with pytest.raises(ModelFileError, match="no_such_insect.urdf"):
        insect.load(urdf_path=missing)


def test_unparsable_urdf_and_missing_foot_frame_raise_model_file_error(tmp_path):
    """A file Pinocchio cannot parse, or a foot frame absent from the model, raise ModelFileError naming it."""
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(ModelFileError, match="broken.urdf"):
        insect.LeggedRobot(broken, ["a"])
    with pytest.raises(ModelFileError, match="L7_foot"):
        insect.LeggedRobot(insect.stick_insect_urdf(), ["L1_foot", "L7_foot"])


def test_wrong_sized_configuration_and_velocity_raise_naming_the_shape(stick_insect):
    """q of 24 entries (not 25) or v of 25 (not 24) raise InvalidInputError naming both sizes."""
    q = stick_insect.initial_configuration()
    with pytest.raises(InvalidInputError, match=r"\(25,\).*\(24,\)"):
        stick_insect.mass_matrix(q[:-1])
    with pytest.raises(InvalidInputError, match=r"\(24,\).*\(25,\)"):
        stick_insect.compute_terms(q, np.zeros(25))


def test_non_unit_quaternion_raises_naming_its_norm(stick_insect):
    """A quaternion of norm 1.01 raises InvalidInputError naming the norm; 1 +- 1e-9 is accepted."""
    q = stick_insect.initial_configuration()
    bad = q.copy()
    bad[3:7] *= 1.01
    with pytest.raises(InvalidInputError, match="norm 1.01"):
        stick_insect.gravity(bad)
    close = q.copy()
    close[3:7] *= 1 + 1e-9
    stick_insect.gravity(close)


def test_non_finite_state_raises_naming_the_index(stick_insect):
    """NaN in q or inf in v raises NonFiniteError naming the index."""
    q = stick_insect.initial_configuration()
    bad = q.copy()
    bad[12] = np.nan
    with pytest.raises(NonFiniteError, match=r"\[12\]"):
        stick_insect.foot_positions(bad)
    v = np.zeros(24)
    v[20] = np.inf
    with pytest.raises(NonFiniteError, match=r"\[20\]"):
        stick_insect.nonlinear_effects(q, v)


@pytest.mark.parametrize("leg", ["L2", "R3"])
def test_straight_leg_makes_the_cartesian_jacobian_singular_naming_the_leg(stick_insect, leg):
    """A leg stretched straight (theta3 = 0) raises SingularJacobianError naming it, from every inverse."""
    q = stick_insect.initial_configuration()
    index = LEG_NAMES.index(leg)
    q[7 + 3 * index + 2] = 0.0
    terms = stick_insect.compute_terms(q, np.zeros(24))
    for call in (
        lambda: stick_insect.leg_jacobian_inverses(terms),
        lambda: stick_insect.jacobian_inverse(terms),
        lambda: stick_insect.apply_jacobian_inverse(terms, np.zeros(24)),
    ):
        with pytest.raises(SingularJacobianError, match=rf"leg {leg}\b") as info:
            call()
        assert info.value.leg == leg
        assert info.value.sigma_min < stick_insect.singular_tolerance


def test_leg_near_straight_is_regular_above_the_tolerance(stick_insect):
    """theta3 = 10 deg (the joint limit) keeps every leg's smallest singular value far above the tolerance."""
    q = stick_insect.initial_configuration()
    q[7 + 2 :: 3] = math.radians(10.0)
    terms = stick_insect.compute_terms(q, np.zeros(24))
    inverses = stick_insect.leg_jacobian_inverses(terms)
    np.testing.assert_allclose(inverses @ terms.leg_jacobians, np.broadcast_to(np.eye(3), (6, 3, 3)), atol=1e-9)


def test_every_error_is_a_stick_insect_error():
    """All the project's exceptions share the StickInsectError base, so callers can catch the family."""
    for error in (
        InvalidInputError,
        ModelFileError,
        NonFiniteError,
        SingularJacobianError,
        insect.UnreachableTargetError,
        insect.SolverError,
    ):
        assert issubclass(error, StickInsectError)
