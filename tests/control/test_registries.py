"""The plug-in axes of the controller: a gait generator and a force distributor registered from
outside the package drive a walk; the registered ``cpg``, ``svd`` and ``qp`` meet their contracts;
the controller drives a quadruped's four feet."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from stickinsect.control import ControllerConfig, WalkingController
from stickinsect.control.forces import (
    DISTRIBUTORS,
    Distribution,
    ForceDistributor,
    grasp_matrix,
    register_distributor,
    wrench_of_forces,
    wrench_residual,
)
from stickinsect.control.gait import GAIT_GENERATORS, GaitGenerator, register_gait_generator
from stickinsect.control.gait.cpg import DEFAULT_THETA0
from stickinsect.errors import InvalidInputError
from stickinsect.sim import SimulationConfig, simulate

PARAMETERS = insect.DEFAULT_PARAMETERS
NOMINAL_FEET = np.array([PARAMETERS.nominal_foot_position(leg) for leg in range(6)])


class Standstill(GaitGenerator):
    """Never swings: every leg at phase 0 (the start of its stance), rate 0."""

    def __init__(self, n_legs: int) -> None:
        self._n_legs = n_legs

    @property
    def n_legs(self) -> int:
        return self._n_legs

    @property
    def phases(self) -> np.ndarray:
        return np.zeros(self._n_legs)

    @property
    def rates(self) -> np.ndarray:
        return np.zeros(self._n_legs)

    def step(self, dt, sensed=None) -> None:
        pass

    def set_speed(self, r) -> None:
        pass

    def reset(self, phases=None) -> None:
        pass


class PseudoInverse(ForceDistributor):
    """The plain pseudo-inverse of (4.7): minimum-norm forces, pulling allowed."""

    def distribute(self, feet, in_contact, wrench, ground_frame=None) -> Distribution:
        feet = np.asarray(feet, dtype=float)
        in_contact = np.asarray(in_contact, dtype=bool)
        forces = np.zeros_like(feet)
        if in_contact.any():
            forces[in_contact] = (np.linalg.pinv(grasp_matrix(feet[in_contact])) @ wrench).reshape(-1, 3)
        return Distribution(forces, 0, np.zeros(len(feet), dtype=bool), wrench_residual(feet, forces, wrench), "pinv")


@pytest.fixture
def outside_parts():
    """Register the two test parts for one test, then remove them again."""
    register_gait_generator("standstill", lambda config, n_legs: Standstill(n_legs))
    register_distributor("pinv", lambda config, n_feet, weight: PseudoInverse())
    yield
    del GAIT_GENERATORS["standstill"]
    del DISTRIBUTORS["pinv"]


def gravity_wrench(robot) -> np.ndarray:
    """The wrench that holds the robot's weight, level body: (0, 0, m g, 0, 0, 0)."""
    return np.array([0.0, 0.0, robot.total_mass * robot.gravity_magnitude, 0.0, 0.0, 0.0])


# ---------------------------------------------------------------------- parts from outside
def test_a_registered_gait_generator_holds_the_insect_standing(outside_parts):
    """The standstill generator through the whole simulation, started with the feet where it
    wants them (phase 0, L/2 ahead of the hips): no leg ever swings, the body stays within
    0.5 mm of H_B for 0.2 s and nothing falls."""
    result = simulate(SimulationConfig(duration=0.2, start_pose="gait").replace(gait="standstill"))
    assert not result.fell
    assert result.in_stance.all()
    assert np.abs(result.body_height - PARAMETERS.body_height).max() < 0.5e-3
    assert result.legs_dropped == 0


def test_the_pseudo_inverse_meets_the_gravity_wrench_on_six_feet(outside_parts, stick_insect):
    """pinv(A) w of (4.7) on the six nominal feet meets the weight exactly (1e-12 W)."""
    wrench = gravity_wrench(stick_insect)
    distributor = DISTRIBUTORS["pinv"](ControllerConfig(method="pinv"), 6, wrench[2])
    distribution = distributor.distribute(NOMINAL_FEET, np.ones(6, bool), wrench)
    np.testing.assert_allclose(
        wrench_of_forces(NOMINAL_FEET, distribution.forces), wrench, rtol=0, atol=1e-12 * wrench[2]
    )
    assert (distribution.forces[:, 2] > 0).all()  # the level stance needs no pull


def test_a_registered_distributor_carries_a_walk(outside_parts):
    """The pseudo-inverse as the controller's distribution: 0.2 s of walking, the body held
    within 1 mm of H_B, and the planned forces meet the wrench to the solver's tolerance."""
    result = simulate(SimulationConfig(duration=0.2).replace(method="pinv"))
    assert not result.fell
    assert np.abs(result.body_height - PARAMETERS.body_height).max() < 1e-3
    assert result.force_residual < 1e-9 * PARAMETERS.total_mass * 9.81


def test_a_bad_registry_name_names_the_choices():
    with pytest.raises(InvalidInputError, match="cpg"):
        ControllerConfig(gait="no-such-gait")
    with pytest.raises(InvalidInputError, match="svd"):
        ControllerConfig(method="no-such-method")


# ---------------------------------------------------------------------- the registered parts
def test_cpg_meets_the_gait_generator_contract():
    generator = GAIT_GENERATORS["cpg"](ControllerConfig(), 6)
    assert isinstance(generator, GaitGenerator) and generator.n_legs == 6
    np.testing.assert_allclose(generator.phases, DEFAULT_THETA0)
    for _ in range(300):
        generator.step(1e-3, sensed={"in_contact": np.ones(6, bool)})
        phases, rates = generator.phases_and_rates()
        np.testing.assert_array_equal(phases, generator.phases)
        np.testing.assert_allclose(rates, generator.rates, rtol=1e-12)
        assert ((generator.phases >= 0) & (generator.phases < 2)).all()
        np.testing.assert_array_equal(generator.in_stance, generator.phases < 1)
    assert (generator.rates > 0).all()  # the coupling never stops an oscillator (docs/cpg.md)
    before = generator.phases
    generator.set_speed(0.6)
    np.testing.assert_allclose(generator.phases, before, atol=1e-15)
    generator.reset()
    np.testing.assert_allclose(generator.phases, DEFAULT_THETA0)
    with pytest.raises(InvalidInputError, match="6 legs"):
        GAIT_GENERATORS["cpg"](ControllerConfig(), 4)


def test_the_cpg_reuses_its_first_stage_without_changing_the_answer():
    """step() after phases_and_rates() (the RK4 first stage reused) equals step() alone."""
    reused = GAIT_GENERATORS["cpg"](ControllerConfig(), 6)
    fresh = GAIT_GENERATORS["cpg"](ControllerConfig(), 6)
    for _ in range(100):
        reused.phases_and_rates()
        reused.step(1e-3)
        fresh.step(1e-3)
    np.testing.assert_array_equal(reused.phases, fresh.phases)


@pytest.mark.parametrize("method", ["svd", "qp"])
def test_distributors_meet_the_contract(method, stick_insect):
    """Same arguments for both: the feet in contact carry the weight without pulling, the
    feet in the air carry nothing, and a tilted ground frame tilts the answer with it."""
    wrench = gravity_wrench(stick_insect)
    distributor = DISTRIBUTORS[method](ControllerConfig(method=method), 6, wrench[2])
    assert isinstance(distributor, ForceDistributor)
    tripod = np.array([1, 0, 1, 0, 1, 0], bool)
    distribution = distributor.distribute(NOMINAL_FEET, tripod, wrench, np.eye(3))
    assert isinstance(distribution, Distribution) and distribution.method == method
    assert (distribution.forces[~tripod] == 0).all()
    assert (distribution.forces[tripod, 2] >= 0).all()
    # The QP's force regularisation (1e-5) costs it a relative 1e-5 of the wrench.
    np.testing.assert_allclose(wrench_of_forces(NOMINAL_FEET, distribution.forces), wrench, atol=2e-5 * wrench[2])
    level = distributor.distribute(NOMINAL_FEET, tripod, wrench, None)
    np.testing.assert_allclose(level.forces, distribution.forces, atol=1e-9 * wrench[2])
    # A body pitched by 0.1 rad: the ground normal in body axes is the last column of ^B R_I.
    ground_frame = pin.rpy.rpyToMatrix(0.0, 0.1, 0.0).T
    weight_body = np.concatenate((ground_frame @ wrench[:3], np.zeros(3)))
    tilted = distributor.distribute(NOMINAL_FEET, tripod, weight_body, ground_frame)
    assert (tilted.forces[tripod] @ ground_frame[:, 2] >= -1e-12 * wrench[2]).all()


def test_the_fallback_wraps_the_qp_only_when_asked():
    from stickinsect.control.forces import FallbackDistributor, QPForceDistributor, SVDForceDistributor

    robot = insect.load()
    plain = WalkingController(robot, ControllerConfig(method="qp"))
    wrapped = WalkingController(robot, ControllerConfig(method="qp", fallback_to_svd=True))
    assert isinstance(plain.force_distributor, QPForceDistributor)
    assert isinstance(wrapped.force_distributor, FallbackDistributor)
    assert isinstance(wrapped.force_distributor.secondary, SVDForceDistributor)


def test_ground_friction_is_the_qps_pyramid_unless_the_config_sets_one(stick_insect):
    config = ControllerConfig(method="qp")
    controller = WalkingController(stick_insect, config, ground_friction=0.4)
    assert controller.force_distributor.settings.mu == 0.4 and controller.config == config
    own = WalkingController(stick_insect, config.with_changes(qp_friction=0.9), ground_friction=0.4)
    assert own.force_distributor.settings.mu == 0.9
    assert WalkingController(stick_insect, config).force_distributor.settings.mu is None


def test_stance_width_and_body_height_default_to_the_robots(stick_insect):
    controller = WalkingController(stick_insect)
    assert controller.foot_path.stance_width == PARAMETERS.stance_width
    assert controller.foot_path.body_height == PARAMETERS.body_height
    assert controller.config.stance_width is None and controller.config.body_height is None


# ---------------------------------------------------------------------- any number of feet
def solo_standing(robot) -> np.ndarray:
    """solo12 standing level with its feet on z = 0: knees bent, base at the height that
    puts the lowest foot on the ground (every foot is, by symmetry)."""
    q = pin.neutral(robot.model)
    bend = {"FL": (0.8, -1.6), "FR": (0.8, -1.6), "HL": (-0.8, 1.6), "HR": (-0.8, 1.6)}
    for leg, name in enumerate(robot.leg_names):
        hfe, kfe = bend[name]
        q[robot.leg_configuration_indices[leg][1:]] = (hfe, kfe)
    q[2] = -robot.foot_positions(q)[:, 2].min()
    return q


def test_the_controller_computes_leg_and_body_torques_for_solo12s_four_feet(outside_parts, solo12):
    """N = 4: the foot path takes solo12's hips and sides, the SVD carries the weight on the
    four feet (4.7) exactly, and the body torques are -J_l^T f (4.11)."""
    q = solo_standing(solo12)
    terms = solo12.compute_terms(q, np.zeros(solo12.nv))
    height = float(q[2])
    config = ControllerConfig(gait="standstill", stance_width=0.05, body_height=height)
    controller = WalkingController(solo12, config)
    assert controller.foot_path.attachment_points.shape == (4, 3)
    np.testing.assert_array_equal(controller.foot_path.sides, [1, -1, 1, -1])
    out = controller.step(terms, np.ones(4, bool), 1e-3)
    assert out.tau.shape == (solo12.nv,) and (out.tau[:6] == 0).all()
    assert out.leg_torques.shape == out.body_torques.shape == (4, 3)
    # Level, at rest, at the desired height: the wrench is the weight (the model's gravity).
    np.testing.assert_allclose(
        out.wrench[:3], [0, 0, solo12.total_mass * solo12.gravity_magnitude], rtol=1e-9, atol=1e-9
    )
    np.testing.assert_allclose(
        wrench_of_forces(terms.foot_positions_body, out.forces), out.wrench, atol=1e-9 * out.wrench[2]
    )
    expected = -np.einsum("kij,ki->kj", terms.leg_jacobians_body, out.forces)
    np.testing.assert_allclose(out.body_torques, expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(out.tau[solo12.leg_velocity_indices], out.leg_torques + out.body_torques, rtol=1e-12)
