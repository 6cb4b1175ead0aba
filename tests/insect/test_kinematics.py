"""Kinematics: the Appendix A chain, its inverse, the ZYX Euler angles (A.1), leg Jacobians,
mirror symmetry and the thesis's initial condition."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from reference import (
    MIRROR,
    ThesisInsect,
    random_configuration,
    random_velocity,
    rx,
    ry,
    rz,
)
from stickinsect.errors import InvalidInputError, UnreachableTargetError
from stickinsect.insect.kinematics import foot_position_body, leg_inverse_kinematics, rotation_zyx
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES
from stickinsect.insect.robot import zyx_euler_angles, zyx_euler_rates

P = DEFAULT_PARAMETERS
LOWER, UPPER = np.array(P.joint_lower), np.array(P.joint_upper)


def random_leg_angles(rng, size=None, margin=1e-6):
    return rng.uniform(LOWER + margin, UPPER - margin, size=None if size is None else (size, 3))


def wrap(angle):
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


# ----------------------------------------------------------------------------- the chain
def test_closed_form_foot_position_is_the_appendix_chain(rng, thesis_insect):
    """kinematics.foot_position_body equals (3.9) with (A.2)-(A.5) and SPEC's offsets, for every leg."""
    for angles in random_leg_angles(rng, 20):
        for leg, name in enumerate(LEG_NAMES):
            expected = thesis_insect.foot_position_body(leg, angles)
            np.testing.assert_allclose(foot_position_body(P, leg, angles), expected, rtol=0, atol=1e-15)
            np.testing.assert_allclose(foot_position_body(P, name, angles), expected, rtol=0, atol=1e-15)


def test_chain_at_zero_angles_is_the_stretched_leg_along_x0(thesis_insect):
    """At zero angles the foot is l1 + l2 + l3 along x_0 = (0, cos a, -sin a) from the attachment point."""
    reach = sum(segment.length for segment in P.segments)
    for leg in range(6):
        side = P.side_sign(leg)
        direction = np.array([0.0, side * math.cos(P.alpha), -math.sin(P.alpha)])
        expected = P.attachment_point(leg) + reach * direction
        np.testing.assert_allclose(thesis_insect.foot_position_body(leg, np.zeros(3)), expected, atol=1e-15)
        np.testing.assert_allclose(foot_position_body(P, leg, np.zeros(3)), expected, atol=1e-15)


def test_pinocchio_feet_are_the_appendix_chain_in_the_inertial_frame(stick_insect, thesis_insect, rng):
    """Pinocchio's foot frames (URDF) are at ^I R_B ^B p_E + ^I p_B of the Appendix chain, any pose."""
    for _ in range(10):
        q = random_configuration(stick_insect, rng)
        np.testing.assert_allclose(stick_insect.foot_positions(q), thesis_insect.foot_positions(q), rtol=0, atol=1e-15)


def test_foot_positions_body_are_the_appendix_chain(stick_insect, thesis_insect, rng):
    """foot_positions_body (method and ModelTerms property) equal the chain's ^B p_E for any body pose."""
    for _ in range(5):
        q = random_configuration(stick_insect, rng)
        expected = np.array([thesis_insect.foot_position_body(k, q[7 + 3 * k : 10 + 3 * k]) for k in range(6)])
        np.testing.assert_allclose(stick_insect.foot_positions_body(q), expected, rtol=0, atol=1e-15)
        terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
        np.testing.assert_allclose(terms.foot_positions_body, expected, rtol=0, atol=1e-15)


def test_mirror_symmetry_right_leg_is_the_mirrored_left_leg(stick_insect, rng):
    """With equal angles, each right foot and leg Jacobian (body axes) mirror the left one in the x-z plane."""
    for _ in range(5):
        angles = random_leg_angles(rng, 3)
        q = np.concatenate(
            [[0.01, -0.02, 0.008], random_configuration(stick_insect, rng)[3:7], angles.ravel(), angles.ravel()]
        )
        feet = stick_insect.foot_positions_body(q)
        terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
        jacobians = terms.leg_jacobians_body
        for k in range(3):
            np.testing.assert_allclose(feet[k + 3], MIRROR @ feet[k], rtol=0, atol=1e-15)
            np.testing.assert_allclose(jacobians[k + 3], MIRROR @ jacobians[k], rtol=0, atol=1e-15)


def test_positive_theta1_protracts_every_leg(stick_insect):
    """A positive theta1 moves every foot forward (+x in B), on both sides (equal-angle mirror convention)."""
    base = np.array([0.0, math.radians(45.0), math.radians(100.0)])
    for leg in range(6):
        forward = foot_position_body(P, leg, base + [0.1, 0.0, 0.0])[0]
        backward = foot_position_body(P, leg, base - [0.1, 0.0, 0.0])[0]
        assert forward > backward, LEG_NAMES[leg]


# ----------------------------------------------------------------------------- the leg Jacobian
def test_leg_jacobian_in_body_axes_is_the_derivative_of_the_chain(stick_insect, rng):
    """leg_jacobians_body equals central differences of foot_position_body in each joint angle."""
    step = 1e-6
    for _ in range(5):
        q = random_configuration(stick_insect, rng)
        terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
        for leg in range(6):
            angles = q[7 + 3 * leg : 10 + 3 * leg]
            numeric = np.column_stack(
                [
                    (foot_position_body(P, leg, angles + step * e) - foot_position_body(P, leg, angles - step * e))
                    / (2 * step)
                    for e in np.eye(3)
                ]
            )
            scale = np.max(np.abs(numeric))
            np.testing.assert_allclose(terms.leg_jacobians_body[leg], numeric, rtol=0, atol=1e-7 * scale)


def test_leg_jacobian_blocks_are_the_foot_jacobian_columns(stick_insect, rng):
    """J_ii is foot i's Jacobian on its own leg's columns; the other legs' columns are exactly zero."""
    q = random_configuration(stick_insect, rng)
    terms = stick_insect.compute_terms(q, random_velocity(stick_insect, rng))
    np.testing.assert_array_equal(stick_insect.leg_velocity_indices, 6 + np.arange(18).reshape(6, 3))
    for leg in range(6):
        own = stick_insect.leg_velocity_indices[leg]
        np.testing.assert_array_equal(terms.leg_jacobians[leg], terms.foot_jacobians[leg][:, own])
        others = np.setdiff1d(np.arange(6, 24), own)
        np.testing.assert_array_equal(terms.foot_jacobians[leg][:, others], 0.0)


# ----------------------------------------------------------------------------- inverse kinematics
def test_inverse_kinematics_round_trip(rng):
    """Reachable angles inside the limits -> foot -> inverse kinematics -> the same angles, every leg."""
    l1, l2, l3 = (segment.length for segment in P.segments)
    checked = 0
    for angles in random_leg_angles(rng, 200):
        t1, t2, t3 = angles
        # distance of the foot from the coxa axis; the closed form assumes the foot on the
        # outward side of the axis (theta1 in (-90, 90) deg), as the limits intend
        if l1 + l2 * math.cos(t2) + l3 * math.cos(t2 - t3) < 1e-3:
            continue
        checked += 1
        for leg in range(6):
            foot = foot_position_body(P, leg, angles)
            np.testing.assert_allclose(leg_inverse_kinematics(P, leg, foot), angles, rtol=0, atol=1e-9)
    assert checked > 100


def test_stick_insect_inverse_kinematics_puts_the_pinocchio_foot_on_target(stick_insect):
    """StickInsect.configuration_for_feet places Pinocchio's feet at the requested body-frame points."""
    targets = np.array([P.nominal_foot_position(leg) + [0.002 * (leg - 2.5), 0.0, 0.001] for leg in range(6)])
    q = stick_insect.configuration_for_feet(targets, body_height=0.007)
    np.testing.assert_allclose(stick_insect.foot_positions_body(q), targets, rtol=0, atol=1e-14)


@pytest.mark.parametrize("leg", LEG_NAMES)
def test_far_point_is_unreachable_naming_the_leg(leg):
    """A point beyond l1 + l2 + l3 raises UnreachableTargetError naming the leg and the reach."""
    index = LEG_NAMES.index(leg)
    far = P.attachment_point(index) + np.array([0.0, P.side_sign(index) * 0.05, 0.0])
    with pytest.raises(UnreachableTargetError, match=rf"leg {leg}\b.*exceeds") as info:
        leg_inverse_kinematics(P, leg, far)
    assert info.value.leg == leg


def test_points_too_close_on_the_axis_or_outside_the_limits_are_unreachable():
    """Too near the femur joint, on the coxa axis, or needing a joint past its limit: each raises, naming the leg."""
    l1 = P.coxa.length
    femur_joint = P.attachment_point(1) + P.leg_base_rotation(1) @ np.array([l1, 0.0, 0.0])
    with pytest.raises(UnreachableTargetError, match=r"leg L2\b.*folded"):
        leg_inverse_kinematics(P, "L2", femur_joint + np.array([0.0, 0.0, 1e-4]))
    on_axis = P.attachment_point(3) + P.leg_base_rotation(3)[:, 2] * 0.005
    with pytest.raises(UnreachableTargetError, match=r"leg R1\b.*coxa axis"):
        leg_inverse_kinematics(P, "R1", on_axis)
    # reachable by the geometry but with theta1 = 80 deg, past the 60 deg limit
    beyond = foot_position_body(P, "R3", [math.radians(80.0), math.radians(40.0), math.radians(100.0)])
    with pytest.raises(UnreachableTargetError, match=r"leg R3\b.*joint 1"):
        leg_inverse_kinematics(P, "R3", beyond)
    angles = leg_inverse_kinematics(P, "R3", beyond, check_limits=False)
    np.testing.assert_allclose(angles, np.radians([80.0, 40.0, 100.0]), atol=1e-9)


def test_unknown_leg_and_bad_target_raise_invalid_input():
    """An unknown leg name or index, or a non-finite target, raise InvalidInputError naming it."""
    with pytest.raises(InvalidInputError, match="L4"):
        foot_position_body(P, "L4", np.zeros(3))
    with pytest.raises(InvalidInputError, match="6"):
        leg_inverse_kinematics(P, 6, np.zeros(3))
    with pytest.raises(InvalidInputError, match="nan"):
        leg_inverse_kinematics(P, "L1", [0.0, float("nan"), 0.0])


# ----------------------------------------------------------------------------- ZYX Euler angles
def test_rotation_zyx_is_a1(rng):
    """rotation_zyx equals (A.1) as printed and Rz(q4) Ry(q5) Rx(q6)."""
    for yaw, pitch, roll in rng.uniform(-math.pi, math.pi, (20, 3)):
        R = rotation_zyx(yaw, pitch, roll)
        np.testing.assert_allclose(R, ThesisInsect.A1(yaw, pitch, roll), atol=1e-15)
        np.testing.assert_allclose(R, rz(yaw) @ ry(pitch) @ rx(roll), atol=1e-15)


def test_euler_angles_invert_a1(stick_insect, rng):
    """zyx_euler_angles(A.1(q4, q5, q6)) returns (q4, q5, q6) and a configuration built from them reports them."""
    for _ in range(20):
        angles = rng.uniform([-math.pi, -0.49 * math.pi, -math.pi], [math.pi, 0.49 * math.pi, math.pi])
        np.testing.assert_allclose(zyx_euler_angles(rotation_zyx(*angles)), angles, atol=1e-12)
        q = insect.configuration_from_pose([0.01, 0.02, 0.008], *angles, np.zeros(18))
        np.testing.assert_allclose(stick_insect.body_euler_angles(q), angles, atol=1e-12)
        np.testing.assert_allclose(pin.Quaternion(q[3:7]).toRotationMatrix(), ThesisInsect.A1(*angles), atol=1e-14)


def test_euler_rates_are_the_derivative_of_the_angles_along_the_motion(stick_insect, rng):
    """body_euler_rates(q, v) equals central differences of body_euler_angles along pin.integrate(q, +-eps v)."""
    step = 1e-6
    for _ in range(10):
        angles = rng.uniform([-math.pi, -1.3, -math.pi], [math.pi, 1.3, math.pi])
        q = insect.configuration_from_pose([0.0, 0.0, 0.008], *angles, random_configuration(stick_insect, rng)[7:])
        v = random_velocity(stick_insect, rng)
        plus = stick_insect.body_euler_angles(pin.integrate(stick_insect.model, q, step * v))
        minus = stick_insect.body_euler_angles(pin.integrate(stick_insect.model, q, -step * v))
        numeric = wrap(plus - minus) / (2 * step)
        np.testing.assert_allclose(stick_insect.body_euler_rates(q, v), numeric, rtol=1e-6, atol=1e-8)


def test_euler_rates_are_singular_at_pitch_90_degrees():
    """At pitch = +-90 deg the ZYX rates raise InvalidInputError naming the pitch."""
    with pytest.raises(InvalidInputError, match="pitch 1.57"):
        zyx_euler_rates(np.array([0.3, math.pi / 2, 0.1]), np.array([0.1, 0.2, 0.3]))


# ----------------------------------------------------------------------------- initial condition
def test_initial_condition_feet_on_the_ground_lateral_of_the_coxae(stick_insect, thesis_insect):
    """The thesis's start: body level at H_B, every foot on z = 0, W straight out from its attachment point."""
    q = stick_insect.initial_configuration()
    np.testing.assert_allclose(q[:3], [0.0, 0.0, P.body_height], atol=1e-15)
    np.testing.assert_allclose(stick_insect.body_euler_angles(q), 0.0, atol=1e-15)
    for feet in (stick_insect.foot_positions(q), thesis_insect.foot_positions(q)):
        for leg in range(6):
            attachment = P.attachment_point(leg)
            expected = [attachment[0], attachment[1] + P.side_sign(leg) * P.stance_width, 0.0]
            np.testing.assert_allclose(feet[leg], expected, rtol=0, atol=1e-14)
    angles = q[7:].reshape(6, 3)
    np.testing.assert_allclose(angles[3:], angles[:3], atol=1e-15)  # mirror stance: equal angles
    assert np.all(angles[:, 0] == pytest.approx(0.0, abs=1e-12)), "no protraction at the start"
