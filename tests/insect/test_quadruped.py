"""The same identities on example-robot-data's quadrupeds (Solo-12, ANYmal B) through LeggedRobot.

The independent route is ``conftest.ChainModel``: the robot rebuilt in numpy from the
model's joint placements and link inertias, with M by (3.29) and P by (3.28).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from reference import (
    ChainModel,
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
from stickinsect.errors import InvalidInputError, ModelFileError, SingularJacobianError


@pytest.fixture(params=["solo12", "anymal"])
def quadruped(request, solo12, anymal):
    return {"solo12": solo12, "anymal": anymal}[request.param]


@pytest.fixture(scope="session")
def chains(solo12, anymal):
    return {id(solo12): ChainModel(solo12.model), id(anymal): ChainModel(anymal.model)}


def random_state(robot, rng):
    return random_configuration(robot, rng, position_scale=0.5), random_velocity(robot, rng, linear_scale=0.5)


def test_total_mass_is_the_sum_of_the_urdf_masses(quadruped):
    """LeggedRobot.total_mass equals the sum of every <mass> in the URDF file."""
    root = ElementTree.parse(quadruped.urdf_path).getroot()
    masses = [float(element.get("value")) for element in root.iter("mass")]
    assert quadruped.total_mass == pytest.approx(sum(masses), rel=1e-12)


def test_legs_are_three_joints_each_in_the_robots_order(quadruped):
    """Each foot hangs off three joints of its own leg, named after it (HAA, HFE, KFE)."""
    model = quadruped.model
    prefixes = {"solo12": ("FL", "FR", "HL", "HR"), "anymal": ("LF", "RF", "LH", "RH")}
    name = "solo12" if "solo" in str(quadruped.urdf_path) else "anymal"
    for leg, prefix in enumerate(prefixes[name]):
        joints = [
            model.names[j]
            for j in range(2, model.njoints)
            if model.joints[j].idx_v in quadruped.leg_velocity_indices[leg]
        ]
        assert sorted(joints) == sorted(f"{prefix}_{part}" for part in ("HAA", "HFE", "KFE")), joints


def test_foot_positions_match_the_numpy_chain(quadruped, chains, rng):
    """Pinocchio's foot frames equal the numpy product of joint placements and joint rotations."""
    chain = chains[id(quadruped)]
    for _ in range(5):
        q, _ = random_state(quadruped, rng)
        expected = np.array([chain.frame_position(q, frame) for frame in quadruped.foot_frame_ids])
        np.testing.assert_allclose(quadruped.foot_positions(q), expected, rtol=0, atol=1e-14)


def test_mass_matrix_equals_the_lagrangian_sum_over_links(quadruped, chains, rng):
    """M (CRBA) equals sum_i m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i (3.29) of the numpy chain."""
    chain = chains[id(quadruped)]
    for _ in range(5):
        q, _ = random_state(quadruped, rng)
        assert_mass_matrix_close(quadruped.mass_matrix(q), chain.mass_matrix(q), rtol=1e-9)


def test_gravity_is_the_gradient_of_the_potential(quadruped, chains, rng):
    """G(q) equals d/de P(integrate(q, e e_j)), P = g sum m_i z_ci (3.28, 3.31)."""
    chain = chains[id(quadruped)]
    g = quadruped.gravity_magnitude
    for _ in range(3):
        q, _ = random_state(quadruped, rng)
        numeric = gradient_on_manifold(lambda x: chain.potential_energy(x, g), quadruped.model, q, 1e-6)
        assert_vector_close(quadruped.gravity(q), numeric, velocity_blocks(quadruped), rtol=1e-6)


def test_nonlinear_effects_equal_the_lagrangian(quadruped, chains, rng):
    """nle - G (RNEA) equals (3.25) by finite differences of K in (position, ZYX angles, joints), mapped to v."""
    chain = chains[id(quadruped)]
    for _ in range(2):
        q, sdot = random_state(quadruped, rng)
        s = np.concatenate([q[:3], rng.uniform([-math.pi, -1.2, -math.pi], [math.pi, 1.2, math.pi]), q[7:]])
        q_pin, v = thesis_to_pinocchio(s), velocity_map(s) @ sdot
        expected = lagrangian_coriolis(chain.mass_matrix, s, sdot, step=1e-5)
        coriolis = quadruped.nonlinear_effects(q_pin, v) - quadruped.gravity(q_pin)
        assert_vector_close(coriolis, expected, velocity_blocks(quadruped), rtol=1e-6)


def test_coriolis_power_is_half_the_rate_of_the_mass_matrix(quadruped, rng):
    """v^T (nle - G) = v^T Mdot v / 2, Mdot by central differences along pin.integrate."""
    for _ in range(3):
        q, v = random_state(quadruped, rng)
        M_dot = central_difference(quadruped.mass_matrix, quadruped.model, q, v, 1e-6)
        power = v @ (quadruped.nonlinear_effects(q, v) - quadruped.gravity(q))
        assert power == pytest.approx(0.5 * v @ M_dot @ v, rel=1e-6)


def test_foot_jacobians_and_drift_are_derivatives_along_the_motion(quadruped, rng):
    """J v = d/de feet(integrate(q, e v)) and Jdot v = d/de [J(integrate(q, e v)) v]."""
    for _ in range(3):
        q, v = random_state(quadruped, rng)
        velocity = central_difference(quadruped.foot_positions, quadruped.model, q, v, 1e-6)
        J = quadruped.foot_jacobians(q)
        np.testing.assert_allclose(J @ v, velocity, rtol=0, atol=1e-7 * np.max(np.abs(velocity)))
        rate = central_difference(lambda x, v=v: quadruped.foot_jacobians(x) @ v, quadruped.model, q, v, 1e-6)
        drift = quadruped.foot_drift_accelerations(q, v)
        np.testing.assert_allclose(drift, rate, rtol=0, atol=1e-6 * np.max(np.abs(rate)))
        terms = quadruped.compute_terms(q, v)
        np.testing.assert_allclose(terms.foot_drift, drift, rtol=1e-12, atol=1e-14)


def test_leg_blocks_and_cartesian_inverse(quadruped, rng):
    """J_ii are foot i's own-leg columns (others zero); J^-1 J = I and apply_jacobian_inverse(J v) = v."""
    q, v = random_state(quadruped, rng)
    terms = quadruped.compute_terms(q, v)
    for leg in range(4):
        own = quadruped.leg_velocity_indices[leg]
        np.testing.assert_array_equal(terms.leg_jacobians[leg], terms.foot_jacobians[leg][:, own])
        np.testing.assert_array_equal(terms.foot_jacobians[leg][:, np.setdiff1d(np.arange(6, 18), own)], 0.0)
    J = quadruped.cartesian_jacobian(terms)
    np.testing.assert_allclose(quadruped.jacobian_inverse(terms) @ J, np.eye(18), rtol=0, atol=1e-9)
    assert_vector_close(quadruped.apply_jacobian_inverse(terms, J @ v), v, velocity_blocks(quadruped), 1e-9)


def test_straight_knee_is_singular_naming_the_leg(solo12):
    """Solo-12 with its hind-right knee straight (KFE = 0) raises SingularJacobianError naming HR."""
    q = pin.neutral(solo12.model)
    q[7:] = np.tile([0.0, 0.8, -1.6], 4)
    knee = solo12.leg_velocity_indices[3][2] + 1
    q[knee] = 0.0
    terms = solo12.compute_terms(q, np.zeros(solo12.nv))
    with pytest.raises(SingularJacobianError, match=r"leg HR\b") as info:
        solo12.jacobian_inverse(terms)
    assert info.value.leg == "HR"


def test_bad_input_on_the_quadruped(solo12):
    """Unknown robot names and wrong-sized or non-unit configurations raise the project's errors."""
    with pytest.raises(ModelFileError, match="spot"):
        insect.load_quadruped("spot")
    q = pin.neutral(solo12.model)
    with pytest.raises(InvalidInputError, match=r"\(19,\)"):
        solo12.mass_matrix(q[:-1])
    q[3:7] = [0.0, 0.0, 0.0, 0.5]
    with pytest.raises(InvalidInputError, match="norm 0.5"):
        solo12.mass_matrix(q)
