"""The core's body part against the Python reference: the body controller's wrench (4.9, 4.10)
and its height integral, the wrench helpers (4.5-4.7, 4.11), the SVD distribution with leg
dropping (4.7, 4.2.3), the static stability margin and the controller's support rule.

Tolerances. The body controller runs the reference's scalar arithmetic operation for
operation (same libm), so it is held to bitwise equality; so is the stability margin but for
BLAS's dot products (see its test). The SVD distribution solves the same minimum-norm least
squares as LAPACK's dgelsd (by default with a pivoted Householder QR of A^T, or Eigen's COD or
JacobiSVD): the answer is unique for the rank, the two differ by round-off of order cond(A) eps
relative to the largest force. cond of the scaled (4.7) is ~10 for l near the feet's distance
from the CoM and ~300 for l = 1 m (torque rows 50x smaller than the force rows), so forces are
compared with rtol = 1e-12 and atol = 1e-12 (4e-12 at l = 1 m) times the largest force
(measured worst: 8.5e-15 at l = 20 mm, 2.5e-14 at l = 1 m); residuals near zero are pure
round-off and get atol = 1e-12 of the wrench's scale.
"""

from __future__ import annotations

import itertools
import math
from types import SimpleNamespace

import numpy as np
import pytest

from core_parity import same_error
from stickinsect.control.body import BodyController, BodyGains
from stickinsect.control.controller import WalkingController
from stickinsect.control.forces import wrench as reference_wrench
from stickinsect.control.forces.svd import SVDForceDistributor
from stickinsect.control.stability import stability_margin, support_polygon
from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.insect.robot import zyx_euler_rates
from stickinsect.sim.core import _core

MODES = list(itertools.product(("model", "thesis"), ("total", "body"), ("composite", "body")))
LENGTH_SCALES = (0.005, 0.02, 0.1, 1.0)
DROPS = ("most_negative", "all_negative")
SOLVERS = ("householder", "complete_orthogonal", "jacobi")


# ---------------------------------------------------------------------- helpers
def _state(robot, rng, tilt=0.3, spread=0.25):
    """A random state near the thesis pose: joints, small body offset, tilted body, any velocity."""
    q = robot.initial_configuration()
    q[7:] += rng.uniform(-spread, spread, robot.nv - 6)
    q[:3] += rng.uniform(-2e-3, 2e-3, 3)
    axis = rng.normal(size=3)
    angle = rng.uniform(0.0, tilt)
    q[3:6] = math.sin(angle / 2) * axis / np.linalg.norm(axis)
    q[6] = math.cos(angle / 2)
    return q, rng.normal(scale=0.05, size=robot.nv)


def _core_controller(py: BodyController) -> _core.BodyController:
    """The core's controller from the reference's constructor arguments."""
    g = py.gains
    return _core.BodyController(
        py.body_height,
        py.body_mass,
        py.total_mass,
        py.body_inertia,
        py.gravity,
        kp_height=g.kp_height,
        kd_height=g.kd_height,
        ki_height=g.ki_height,
        kp_attitude=g.kp_attitude,
        kd_attitude=g.kd_attitude,
        integral_limit=g.integral_limit,
        feedforward=py.feedforward,
        mass=py.mass_mode,
        inertia=py.inertia_mode,
    )


def _py_controller(robot, feedforward="model", mass="total", inertia="composite", gains=None, height=None):
    return BodyController(
        body_height=0.0105 if height is None else height,
        body_mass=robot.body_mass,
        total_mass=robot.total_mass,
        body_inertia=np.array(robot.model.inertias[1].inertia),
        gravity=robot.gravity_magnitude,
        gains=gains,
        feedforward=feedforward,
        mass=mass,
        inertia=inertia,
    )


def _core_wrench(core, terms, dt, ground_height):
    return core.wrench(terms.v, terms.body_rotation, terms.body_position, terms.M, terms.gravity, dt, ground_height)


def _random_rotation(rng, tilt):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = rng.uniform(-tilt, tilt)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _wrench(rng, weight, torque=5e-3, lateral=0.3):
    """Around the weight, with torques up to ``torque`` * weight * 1 m: large enough to drop legs."""
    return np.concatenate(
        [
            weight * np.array([rng.uniform(-lateral, lateral), rng.uniform(-lateral, lateral), rng.uniform(0.3, 1.5)]),
            weight * rng.uniform(-torque, torque, 3),
        ]
    )


def _assert_same_distribution(expected, got, wrench, length_scale, force_atol=None):
    """The core's distribution dict equals the reference's Distribution (see the module notes)."""
    np.testing.assert_array_equal(got["dropped_mask"], expected.dropped_mask)
    assert got["legs_dropped"] == expected.legs_dropped
    assert got["iterations"] == expected.iterations
    assert got["method"] == expected.method == "svd"
    assert got["status"] == expected.status
    assert got["fallback_used"] is expected.fallback_used is False
    scale = max(np.abs(expected.forces).max(), 1e-300)
    atol = (force_atol or (4e-12 if length_scale > 0.5 else 1e-12)) * scale
    np.testing.assert_allclose(got["forces"], expected.forces, rtol=1e-12, atol=atol)
    wrench_scale = max(np.abs(wrench[:3]).max(), np.abs(wrench[3:]).max() / length_scale)
    np.testing.assert_allclose(got["residual"], expected.residual, rtol=1e-12, atol=1e-12 * wrench_scale)
    return np.abs(got["forces"] - expected.forces).max() / scale


# ---------------------------------------------------------------------- the body controller
@pytest.mark.parametrize("feedforward, mass, inertia", MODES)
def test_wrench_and_integral_equal_the_reference_bitwise(stick_insect, rng, feedforward, mass, inertia):
    gains = BodyGains(
        kp_height=rng.uniform(100, 600),
        kd_height=rng.uniform(10, 60),
        ki_height=rng.uniform(0, 4000),
        kp_attitude=rng.uniform(100, 600),
        kd_attitude=rng.uniform(10, 60),
        integral_limit=2e-5,
    )
    reference = _py_controller(stick_insect, feedforward, mass, inertia, gains)
    core = _core_controller(reference)
    assert core.mass == reference.mass
    clipped = 0
    for _ in range(40):
        q, v = _state(stick_insect, rng)
        terms = stick_insect.compute_terms(q, v)
        for dt, ground in ((0.0, 0.0), (1e-4, 0.0), (2.5e-3, rng.uniform(-2e-3, 2e-3)), (0.0, 1e-3), (1e-2, 0.0)):
            expected = reference.wrench(terms, dt, ground)
            got = _core_wrench(core, terms, dt, ground)
            np.testing.assert_array_equal(got, expected)
            assert core.height_integral == reference.height_integral
            clipped += abs(reference.height_integral) == gains.integral_limit
    assert clipped > 0  # the anti-windup bound was exercised


def test_wrench_without_integral_limit_and_with_settable_integral(stick_insect, rng):
    gains = BodyGains(integral_limit=math.inf)
    reference = _py_controller(stick_insect, gains=gains)
    core = _core_controller(reference)
    for _ in range(20):
        q, v = _state(stick_insect, rng)
        terms = stick_insect.compute_terms(q, v)
        integral = rng.uniform(-1e-2, 1e-2)
        reference.height_integral = integral
        core.height_integral = integral
        np.testing.assert_array_equal(_core_wrench(core, terms, 1e-3, 0.0), reference.wrench(terms, 1e-3, 0.0))
        assert core.height_integral == reference.height_integral
    core.reset()
    reference.reset()
    assert core.height_integral == reference.height_integral == 0.0


def test_wrench_holds_the_insect_at_rest(stick_insect):
    """Physics: level, at the desired height, at rest: the thesis wrench is the weight, the model
    one the body rows of G (the whole insect's weight with its lever arm about the body frame)."""
    q = stick_insect.initial_configuration()
    terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
    height = float(terms.body_position[2])
    thesis = _core_controller(_py_controller(stick_insect, "thesis", "total", "body", height=height))
    np.testing.assert_allclose(
        _core_wrench(thesis, terms, 1e-3, 0.0),
        [0, 0, stick_insect.total_mass * stick_insect.gravity_magnitude, 0, 0, 0],
        rtol=1e-15,
        atol=1e-18,
    )
    assert thesis.height_integral == 0.0
    model = _core_controller(_py_controller(stick_insect, height=height))
    np.testing.assert_allclose(_core_wrench(model, terms, 0.0, 0.0), terms.gravity[:6], rtol=1e-15, atol=1e-18)
    # Pushed down 1 mm: the PID pushes up by m K_p dz.
    lowered = terms.body_position.copy()
    lowered[2] -= 1e-3
    up = model.wrench(terms.v, terms.body_rotation, lowered, terms.M, terms.gravity)
    assert up[2] - terms.gravity[2] == pytest.approx(stick_insect.total_mass * 400.0 * 1e-3, rel=1e-12)


def test_euler_rates_equal_the_reference(rng):
    for _ in range(200):
        angles = rng.uniform(-1.5, 1.5, 3)
        omega = rng.normal(size=3)
        np.testing.assert_array_equal(_core.zyx_euler_rates(angles, omega), zyx_euler_rates(angles, omega))
    singular = np.array([0.1, math.pi / 2, 0.2])
    same_error(
        lambda: zyx_euler_rates(singular, np.ones(3)),
        lambda: _core.zyx_euler_rates(singular, np.ones(3)),
        InvalidInputError,
    )


def test_wrench_at_pitch_90_degrees_is_refused_as_in_the_reference(stick_insect):
    reference = _py_controller(stick_insect)
    core = _core_controller(reference)
    q = stick_insect.initial_configuration()
    q[3:7] = [0.0, math.sin(math.pi / 4), 0.0, math.cos(math.pi / 4)]  # pitch 90 deg about y
    terms = stick_insect.compute_terms(q, np.zeros(stick_insect.nv))
    same_error(lambda: reference.wrench(terms), lambda: _core_wrench(core, terms, 0.0, 0.0), InvalidInputError)


@pytest.mark.parametrize(
    "name", ["kp_height", "kd_height", "ki_height", "kp_attitude", "kd_attitude", "integral_limit"]
)
@pytest.mark.parametrize("value", [-1.0, math.nan, -1e-5])
def test_bad_gains_are_refused_with_the_reference_message(stick_insect, name, value):
    inertia = np.eye(3)
    same_error(
        lambda: BodyGains(**{name: value}),
        lambda: _core.BodyController(0.01, 1e-3, 1e-3, inertia, 9.81, **{name: value}),
        InvalidInputError,
    )


@pytest.mark.parametrize("mode", [{"feedforward": "gravity"}, {"mass": "legs"}, {"inertia": "total"}])
def test_bad_modes_are_refused_with_the_reference_message(mode):
    inertia = np.eye(3)
    same_error(
        lambda: BodyController(0.01, 1e-3, 1e-3, inertia, 9.81, **mode),
        lambda: _core.BodyController(0.01, 1e-3, 1e-3, inertia, 9.81, **mode),
        InvalidInputError,
    )


# ---------------------------------------------------------------------- the wrench helpers
def test_wrench_helpers_equal_the_reference(stick_insect, rng):
    for k in range(0, 7):
        feet = rng.normal(scale=0.02, size=(k, 3))
        forces = rng.normal(scale=3e-3, size=(k, 3))
        wrench = rng.normal(scale=3e-3, size=6)
        for ell in LENGTH_SCALES:
            np.testing.assert_array_equal(
                np.abs(_core.grasp_matrix(feet, ell)), np.abs(reference_wrench.grasp_matrix(feet, ell))
            )  # +-0 aside
            np.testing.assert_array_equal(_core.grasp_matrix(feet, ell), reference_wrench.grasp_matrix(feet, ell) + 0.0)
            expected = reference_wrench.wrench_residual(feet, forces, wrench, ell)
            np.testing.assert_allclose(_core.wrench_residual(feet, forces, wrench, ell), expected, rtol=1e-14)
        np.testing.assert_allclose(
            _core.wrench_of_forces(feet, forces),
            reference_wrench.wrench_of_forces(feet, forces),
            rtol=1e-14,
            atol=1e-19,
        )
    # (4.11) on the robot's own leg Jacobians.
    q, v = _state(stick_insect, rng)
    jacobians = stick_insect.compute_terms(q, v).leg_jacobians_body
    forces = rng.normal(scale=3e-3, size=(6, 3))
    np.testing.assert_allclose(
        _core.torques_from_forces(list(jacobians), forces),
        reference_wrench.torques_from_forces(jacobians, forces),
        rtol=1e-14,
        atol=1e-20,
    )


def test_wrench_of_forces_is_force_and_moment_sum(rng):
    """Physics (4.5-4.7): sum f and sum p x f."""
    feet = rng.normal(size=(5, 3))
    forces = rng.normal(size=(5, 3))
    np.testing.assert_allclose(
        _core.wrench_of_forces(feet, forces),
        np.concatenate([forces.sum(0), np.cross(feet, forces).sum(0)]),
        rtol=1e-13,
        atol=1e-14,
    )


def test_input_checks_raise_the_reference_errors():
    feet = np.zeros((3, 3))
    wrench = np.zeros(6)
    same_error(
        lambda: reference_wrench.check_inputs(feet, [True, False], wrench),
        lambda: _core.check_inputs(feet, [True, False], wrench),
        InvalidInputError,
    )
    bad = feet.copy()
    bad[1, 2] = math.nan
    same_error(
        lambda: reference_wrench.check_inputs(bad, [True] * 3, wrench),
        lambda: _core.check_inputs(bad, [True] * 3, wrench),
        NonFiniteError,
    )
    bad_wrench = np.array([0.0, 1e-5, math.inf, 0.1, -2.5e-3, 1e20])
    same_error(
        lambda: reference_wrench.check_inputs(feet, [True] * 3, bad_wrench),
        lambda: _core.check_inputs(feet, [True] * 3, bad_wrench),
        NonFiniteError,
    )
    same_error(
        lambda: reference_wrench.check_inputs(np.zeros((3, 2)), [True] * 3, wrench),
        lambda: _core.check_inputs(np.zeros((3, 2)), [True] * 3, wrench),
        InvalidInputError,
    )
    same_error(
        lambda: reference_wrench.check_inputs(feet, [True] * 3, np.zeros(5)),
        lambda: _core.check_inputs(feet, [True] * 3, np.zeros(5)),
        InvalidInputError,
    )
    for frame in (
        np.diag([1.0, 1.0, 1.1]),
        np.array([[1.0, 1e-7, 0], [0, 1, 0], [0, 0, 1]]),
        np.full((3, 3), math.nan),
        -np.eye(3) * 2,
    ):
        same_error(
            lambda frame=frame: reference_wrench.check_ground_frame(frame),
            lambda frame=frame: _core.check_ground_frame(frame),
            InvalidInputError,
        )
    _core.check_ground_frame(_random_rotation(np.random.default_rng(3), 1.0))  # a rotation passes
    for ell in (0.0, -0.02, math.nan, math.inf):
        same_error(
            lambda ell=ell: reference_wrench.check_length_scale(ell),
            lambda ell=ell: _core.check_length_scale(ell),
            InvalidInputError,
        )


# ---------------------------------------------------------------------- the SVD distribution
def _robot_feet(robot, rng):
    """Feet in body coordinates at a random state of the robot."""
    q, v = _state(robot, rng, spread=0.35)
    return robot.compute_terms(q, v).foot_positions_body


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("drop", DROPS)
@pytest.mark.parametrize("length_scale", LENGTH_SCALES)
def test_svd_equals_the_reference_on_every_support_set(stick_insect, rng, drop, length_scale, solver):
    reference = SVDForceDistributor(length_scale, drop)
    core = _core.SvdDistributor(6, length_scale, drop, solver)
    weight = stick_insect.total_mass * stick_insect.gravity_magnitude
    dropping_rounds = worst = 0
    supports = [np.array(mask, bool) for mask in itertools.product((False, True), repeat=6)]  # 0..6 feet
    for trial in range(6):
        feet = _robot_feet(stick_insect, rng)
        frame = None if trial % 3 == 0 else _random_rotation(rng, 0.4)
        for contact in supports:
            wrench = _wrench(rng, weight)
            expected = reference.distribute(feet, contact, wrench, frame)
            got = core.distribute(feet, contact, wrench, frame)
            worst = max(worst, _assert_same_distribution(expected, got, wrench, length_scale))
            dropping_rounds += expected.iterations > 1
    assert dropping_rounds > 50  # many support sets needed legs dropped
    print(f"svd {solver} {drop} l={length_scale}: worst |df| / max|f| = {worst:.2e}")


@pytest.mark.parametrize("drop", DROPS)
def test_svd_equals_the_reference_on_random_feet_and_wrenches(rng, drop):
    """Wider feet and wrenches than the robot's (any number of feet, torque-heavy wrenches)."""
    for length_scale in LENGTH_SCALES:
        reference = SVDForceDistributor(length_scale, drop)
        core = _core.SvdDistributor(6, length_scale, drop)
        for _ in range(300):
            n = int(rng.integers(1, 9))
            feet = rng.normal(scale=0.02, size=(n, 3))
            contact = rng.random(n) < 0.8
            wrench = rng.normal(scale=1e-2, size=6) * np.array([1, 1, 1, 0.02, 0.02, 0.02])
            wrench[2] = abs(wrench[2])
            _assert_same_distribution(
                reference.distribute(feet, contact, wrench),
                core.distribute(feet, contact, wrench),
                wrench,
                length_scale,
            )


@pytest.mark.parametrize("drop", DROPS)
@pytest.mark.parametrize("length_scale", LENGTH_SCALES)
def test_svd_rank_deficient_supports_equal_the_reference(rng, drop, length_scale):
    """One foot (6 x 3: least squares), two feet (rank 5), feet on a line (rank 5), coincident feet."""
    reference = SVDForceDistributor(length_scale, drop)
    core = _core.SvdDistributor(6, length_scale, drop)
    for _ in range(50):
        wrench = _wrench(rng, 9.4e-3)
        base = rng.normal(scale=0.01, size=3)
        direction = rng.normal(size=3)
        line = base + np.outer([-1.0, 0.0, 0.5, 1.0, 2.0, 0.25], direction) * 0.01
        level_line = np.array([[x, 0.0165, -0.008] for x in (0.017, 0.003, -0.011, 0.024, -0.02, 0.0)])
        pair = rng.normal(scale=0.015, size=(6, 3))
        coincident = np.repeat(rng.normal(scale=0.015, size=(3, 3)), 2, axis=0)
        for feet, contact in (
            (pair, [1, 0, 0, 1, 0, 0]),
            (pair, [0, 0, 1, 0, 0, 0]),
            (line, [1] * 6),
            (line, [1, 1, 1, 0, 0, 0]),
            (level_line, [1] * 6),
            (level_line, [0, 1, 1, 0, 1, 0]),
            (coincident, [1] * 6),
            (coincident, [1, 1, 0, 0, 1, 1]),
        ):
            contact = np.array(contact, bool)
            _assert_same_distribution(
                reference.distribute(feet, contact, wrench),
                core.distribute(feet, contact, wrench),
                wrench,
                length_scale,
            )


@pytest.mark.parametrize(
    "solver, offset",
    [
        (solver, offset)
        for solver in SOLVERS
        for offset in (1e-3, 1e-5, 1e-7, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-15, 0.0)
        if not (solver == "complete_orthogonal" and 1e-13 <= offset <= 1e-10)  # the COD's own rank decisions
    ],
)
def test_svd_nearly_collinear_feet_equal_the_reference(rng, solver, offset):
    """Four feet with one ``offset`` (m) off a line: from well-posed through dgelsd's rank
    threshold (offset / l ~ 1e-10) to exactly rank 5. The default solver hands pivots near the
    threshold to JacobiSVD, so its rank decisions are dgelsd's; the COD's own pivoted QR
    decides there by itself (offsets 1e-13..1e-10 m: it differs by up to 1e-9 and may drop
    other legs), so it is not held to the reference there. Forces: atol 1e-11 of the largest,
    for cond(A) up to ~1e3 at offset 1e-5 m (measured worst 9e-13)."""
    reference = SVDForceDistributor()
    core = _core.SvdDistributor(6, solver=solver)
    for _ in range(100):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        feet = rng.normal(scale=0.01, size=3) + np.outer(rng.uniform(-1, 1, 4), direction) * 0.02
        across = np.cross(direction, rng.normal(size=3))
        feet[2] += offset * across / np.linalg.norm(across)
        wrench = np.r_[rng.normal(scale=1e-3, size=2), 9.4e-3, rng.normal(scale=2e-5, size=3)]
        contact = np.ones(4, bool)
        _assert_same_distribution(
            reference.distribute(feet, contact, wrench),
            core.distribute(feet, contact, wrench),
            wrench,
            0.02,
            force_atol=1e-11,
        )


@pytest.mark.parametrize("drop", DROPS)
def test_svd_mirror_symmetric_stance_equals_the_reference(stick_insect, drop):
    """The thesis pose is mirror-symmetric, so a sagittal wrench gives left and right legs tied
    normal forces: the drops (the first of the lowest) and forces must still be the reference's."""
    terms = stick_insect.compute_terms(stick_insect.initial_configuration(), np.zeros(stick_insect.nv))
    feet = terms.foot_positions_body
    weight = stick_insect.total_mass * stick_insect.gravity_magnitude
    reference = SVDForceDistributor(drop=drop)
    core = _core.SvdDistributor(6, drop=drop)
    dropped = 0
    for fx, tau, fz in itertools.product(
        np.linspace(-0.5, 0.5, 5) * weight, np.linspace(-4e-4, 4e-4, 17), (0.5 * weight, weight)
    ):
        for contact in ([1] * 6, [1, 1, 0, 1, 1, 0], [0, 1, 1, 0, 1, 1], [1, 0, 1, 1, 0, 1]):
            contact = np.array(contact, bool)
            wrench = np.array([fx, 0.0, fz, 0.0, tau, 0.0])
            expected = reference.distribute(feet, contact, wrench)
            _assert_same_distribution(expected, core.distribute(feet, contact, wrench), wrench, 0.02)
            dropped += expected.legs_dropped > 0
    assert dropped > 100


def test_svd_without_feet_and_when_every_leg_drops(rng):
    reference = SVDForceDistributor()
    core = _core.SvdDistributor(6)
    feet = rng.normal(scale=0.02, size=(6, 3))
    wrench = np.array([1e-3, -2e-3, 9e-3, 1e-5, 2e-5, -1e-5])
    nobody = np.zeros(6, bool)
    got = core.distribute(feet, nobody, wrench)
    _assert_same_distribution(reference.distribute(feet, nobody, wrench), got, wrench, 0.02)
    assert got["iterations"] == 0 and not got["forces"].any()
    assert got["residual"] == pytest.approx(np.linalg.norm(np.r_[wrench[:3], wrench[3:] / 0.02]), rel=1e-15)
    pull = np.array([0.0, 0.0, -9e-3, 0.0, 0.0, 0.0])  # the ground cannot pull: every leg is dropped
    for drop in DROPS:
        expected = SVDForceDistributor(drop=drop).distribute(feet, ~nobody, pull)
        got = _core.SvdDistributor(6, drop=drop).distribute(feet, ~nobody, pull)
        _assert_same_distribution(expected, got, pull, 0.02)
        assert got["legs_dropped"] == 6 and got["dropped_mask"].all() and not got["forces"].any()


def test_svd_zero_normal_forces_are_never_negative(rng):
    """Wrenches whose minimum-norm answer has an exactly zero normal force on one foot: round-off
    gives +-1e-19, and negatives above the threshold become exact zeros (the reference's "tiny"
    branch); no foot is dropped, both agree, and no returned normal force is negative."""
    reference = SVDForceDistributor()
    core = _core.SvdDistributor(6)
    hit = zeroed = 0
    for _ in range(400):
        n = int(rng.integers(3, 7))
        feet = rng.normal(scale=0.02, size=(n, 3))
        feet[:, 2] = -0.008 + rng.normal(scale=1e-3, size=n)
        normal = np.array([0.0, 0.0, 1.0])
        matrix = reference_wrench.grasp_matrix(feet, 0.02)
        y = rng.normal(size=6)
        y[2] = 3.0 + abs(y[2])  # mostly upward forces
        zero = int(rng.integers(n))
        column = matrix[:, 3 * zero : 3 * zero + 3] @ normal
        y -= column * (column @ y) / (column @ column)  # x = A^T y has x_zero . n = 0
        x = (matrix.T @ y).reshape(n, 3)
        if (np.delete(x[:, 2], zero) <= 0.0).any():
            continue
        wrench = matrix @ x.ravel()
        wrench[3:] *= 0.02
        contact = np.ones(n, bool)
        expected = reference.distribute(feet, contact, wrench)
        got = core.distribute(feet, contact, wrench)
        if expected.legs_dropped:
            continue
        hit += 1
        _assert_same_distribution(expected, got, wrench, 0.02)
        assert (got["forces"][:, 2] >= 0.0).all()
        assert abs(got["forces"][zero, 2]) <= 1e-12 * np.abs(got["forces"]).max()
        zeroed += got["forces"][zero, 2] == 0.0 and expected.forces[zero, 2] == 0.0
    assert hit > 100 and zeroed > 10  # both took the exact-zero branch


def test_svd_forces_produce_the_wrench_when_they_can(stick_insect, rng):
    """Physics (4.7): three or more feet not in a line and no leg dropped meet the wrench exactly."""
    core = _core.SvdDistributor(6)
    met = 0
    for _ in range(200):
        feet = _robot_feet(stick_insect, rng)
        contact = rng.random(6) < 0.7
        wrench = _wrench(rng, 9.4e-3, torque=1e-3, lateral=0.05)
        got = core.distribute(feet, contact, wrench)
        if contact.sum() >= 3 and got["legs_dropped"] == 0:
            met += 1
            np.testing.assert_allclose(_core.wrench_of_forces(feet, got["forces"]), wrench, rtol=1e-12, atol=1e-15)
            assert got["residual"] < 1e-14
        assert (got["forces"][~contact | got["dropped_mask"]] == 0.0).all()
        assert (got["forces"][:, 2] >= 0.0).all()  # level body: normal = body z
    assert met > 50


def test_svd_grows_beyond_its_preallocated_feet(rng):
    reference = SVDForceDistributor(0.02, "all_negative")
    core = _core.SvdDistributor(2, 0.02, "all_negative")
    for n in (6, 1, 8, 3):
        feet = rng.normal(scale=0.02, size=(n, 3))
        wrench = _wrench(rng, 9.4e-3)
        contact = np.ones(n, bool)
        _assert_same_distribution(
            reference.distribute(feet, contact, wrench), core.distribute(feet, contact, wrench), wrench, 0.02
        )


def test_svd_errors_equal_the_reference():
    same_error(
        lambda: SVDForceDistributor(drop="least_negative"),
        lambda: _core.SvdDistributor(6, drop="least_negative"),
        InvalidInputError,
    )
    for ell in (0.0, -1.0, math.nan):
        same_error(
            lambda ell=ell: SVDForceDistributor(ell), lambda ell=ell: _core.SvdDistributor(6, ell), InvalidInputError
        )
    reference, core = SVDForceDistributor(), _core.SvdDistributor(6)
    feet = np.zeros((6, 3))
    feet[2, 1] = math.inf
    wrench = np.ones(6)
    same_error(
        lambda: reference.distribute(feet, np.ones(6, bool), wrench),
        lambda: core.distribute(feet, np.ones(6, bool), wrench),
        NonFiniteError,
    )
    same_error(
        lambda: reference.distribute(np.zeros((6, 3)), np.ones(5, bool), wrench),
        lambda: core.distribute(np.zeros((6, 3)), np.ones(5, bool), wrench),
        InvalidInputError,
    )
    skew = np.eye(3) + 1e-3
    same_error(
        lambda: reference.distribute(np.zeros((6, 3)), np.ones(6, bool), wrench, skew),
        lambda: core.distribute(np.zeros((6, 3)), np.ones(6, bool), wrench, skew),
        InvalidInputError,
    )
    assert core.drop == "most_negative" and core.length_scale == 0.02


# ---------------------------------------------------------------------- stability and support
def _point_sets(rng):
    """0..8 points: random, with repeats, on a line, on an integer grid (many collinear), one point."""
    for n in range(0, 9):
        for _ in range(30):
            yield rng.normal(scale=0.02, size=(n, 2))
        yield np.round(rng.normal(scale=2.0, size=(n, 2))) * 0.005  # grid: repeats and collinear points
        t = rng.normal(size=(n, 1))
        yield np.array([0.01, -0.02]) + t * np.array([0.003, 0.001])  # a line
        if n:
            pts = rng.normal(scale=0.02, size=(n, 2))
            yield np.concatenate([pts, pts[::-1], -0.0 * pts[:1]])  # repeats, a signed zero


def test_support_polygon_equals_the_reference(rng):
    for points in _point_sets(rng):
        np.testing.assert_array_equal(_core.support_polygon(points), support_polygon(points))


def test_stability_margin_equals_the_reference(rng):
    """Bitwise but for the distance to a segment: the reference's 2-vector dot products go through
    BLAS ddot (which may fuse multiply-adds), so they can round differently in the last place of
    the coordinates (~0.02 m): 1e-16 m absolute."""
    inside = outside = 0
    bitwise = total = 0
    for points in _point_sets(rng):
        for com in (
            rng.normal(scale=0.01, size=2),
            points.mean(axis=0) if len(points) else np.zeros(2),
            points[0] if len(points) else np.ones(2),
        ):
            expected = stability_margin(com, points)
            got = _core.stability_margin(com, points)
            if math.isinf(expected):
                assert got == expected
            else:
                np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-16)
            bitwise += got == expected
            total += 1
            inside += expected > 0
            outside += expected < 0
    assert inside > 100 and outside > 100
    assert bitwise > 0.9 * total
    assert _core.stability_margin(np.zeros(2), np.zeros((0, 2))) == -math.inf


def test_stability_margin_of_a_square_is_the_distance_to_its_edges():
    """Physics: the margin is + the distance to the boundary inside, - the distance outside."""
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]])
    assert _core.stability_margin(np.array([0.5, 0.25]), square) == 0.25
    assert _core.stability_margin(np.array([2.0, 0.5]), square) == -1.0
    assert _core.stability_margin(np.array([2.0, 2.0]), square) == -math.sqrt(2.0)


def test_stability_errors_equal_the_reference():
    points = np.zeros((3, 2))
    bad = points.copy()
    bad[0, 1] = math.nan
    same_error(
        lambda: stability_margin(np.zeros(2), bad), lambda: _core.stability_margin(np.zeros(2), bad), NonFiniteError
    )
    same_error(
        lambda: stability_margin(np.array([math.inf, 0.0]), points),
        lambda: _core.stability_margin(np.array([math.inf, 0.0]), points),
        NonFiniteError,
    )
    same_error(lambda: support_polygon(bad), lambda: _core.support_polygon(bad), NonFiniteError)


@pytest.mark.parametrize("rule", ["stance", "contact", "stable"])
def test_support_rule_equals_the_controllers(stick_insect, rng, rule):
    changed = 0
    for trial in range(40):
        q, v = _state(stick_insect, rng, spread=0.4)
        q[:2] += rng.normal(scale=5e-3, size=2)
        terms = stick_insect.compute_terms(q, v)
        margin = rng.uniform(-5e-3, 8e-3)
        controller = SimpleNamespace(config=SimpleNamespace(support_legs=rule, support_margin=margin))
        for contact_bits, stance_bits in itertools.islice(
            itertools.product(itertools.product((0, 1), repeat=6), repeat=2), trial, None, 97
        ):
            in_contact = np.array(contact_bits, bool)
            in_stance = np.array(stance_bits, bool)
            expected = WalkingController._support(controller, terms, in_contact, in_stance)
            got = _core.support_legs(rule, terms.centre_of_mass, terms.foot_positions, in_contact, in_stance, margin)
            np.testing.assert_array_equal(got, expected)
            changed += not np.array_equal(expected, in_contact & in_stance)
    if rule == "stance":
        assert changed == 0
    else:
        assert changed > 0  # lifting feet did carry the body
    with pytest.raises(InvalidInputError, match="support_legs"):
        _core.support_legs("sometimes", terms.centre_of_mass, terms.foot_positions, in_contact, in_stance, 0.0)


# ---------------------------------------------------------------------- in lock-step with a walk
def _lockstep(stick_insect, duration, **controller_changes):
    """Run the reference's walk and, at every controller step, the core's support rule, body
    controller and SVD distribution on the same terms; returns the worst force disagreement."""
    from stickinsect.control.config import ControllerConfig
    from stickinsect.sim.simulation import Simulation, SimulationConfig

    controller_config = ControllerConfig(**controller_changes)
    simulation = Simulation(SimulationConfig(controller=controller_config, backend="python"), robot=stick_insect)
    controller = simulation.controller
    c = controller.config
    body = _core_controller(controller.body_controller)
    distributor = _core.SvdDistributor(stick_insect.n_feet, c.length_scale, c.svd_drop)
    original = controller.step
    record = {"steps": 0, "worst": 0.0, "drops": 0}

    def step(terms, in_contact, dt, normal_loads=None):
        ground_before = controller.ground_height
        output = original(terms, in_contact, dt, normal_loads)
        in_contact = np.asarray(in_contact, bool)
        support = _core.support_legs(
            c.support_legs, terms.centre_of_mass, terms.foot_positions, in_contact, output.in_stance, c.support_margin
        )
        if c.body_height_reference == "feet" and support.any():
            ground = float(terms.foot_positions[support, 2].mean())
        else:
            ground = ground_before
        wrench = _core_wrench(body, terms, dt, ground)
        np.testing.assert_array_equal(wrench, output.wrench)
        assert body.height_integral == controller.body_controller.height_integral
        got = distributor.distribute(terms.foot_positions_body, support, wrench, terms.body_rotation.T)
        record["worst"] = max(
            record["worst"], _assert_same_distribution(output.distribution, got, wrench, c.length_scale)
        )
        record["steps"] += 1
        record["drops"] += got["legs_dropped"]
        return output

    controller.step = step
    result = simulation.run(duration)
    assert result.fall_reason is None
    assert record["steps"] == int(round(duration / simulation.config.dt)) + 1
    return record


@pytest.mark.parametrize(
    "changes",
    [
        {},
        {"support_legs": "stable", "svd_drop": "all_negative", "body_height_reference": "feet"},
        {
            "support_legs": "contact",
            "length_scale": 0.05,
            "body_feedforward": "thesis",
            "body_mass_model": "body",
            "body_inertia_model": "body",
        },
    ],
)
def test_core_parts_follow_a_reference_walk_step_by_step(stick_insect, changes):
    """The core's support rule, wrench and SVD distribution at every step of a 0.15 s walk of the
    reference (the start's load transfer and the first lift-offs, with legs dropped): wrench and
    integral bitwise, forces and drops as in _assert_same_distribution."""
    record = _lockstep(stick_insect, 0.15, **changes)
    print(f"lock-step {changes}: {record}")
