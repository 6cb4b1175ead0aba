"""The core's CPG, foot path and leg controller equal the reference's (control.gait.cpg,
control.footpath, control.legs) and the way control.controller.WalkingController.step calls them.

The CPG and the scalar foot path run the reference's operations in the reference's order on
the same libm, so they agree bit for bit here; the tests allow the 1e-12 of the brief (the
phases' absolute error, they live in [0, 2)). The leg torques are sums of three products
that numpy may take through BLAS (another summation order, possibly fused multiply-adds):
there the bound is a few ulps of the largest term, written at each assertion.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from stickinsect.control.config import ControllerConfig
from stickinsect.control.controller import WalkingController
from stickinsect.control.footpath import FootPath, stance_plane_path
from stickinsect.control.gait.cpg import DEFAULT_THETA0, PatternGenerator
from stickinsect.control.gait.theory import validate_gains
from stickinsect.control.legs import LegController, foot_velocities_body
from stickinsect.errors import StickInsectError
from stickinsect.sim.core import _core
from stickinsect.sim.core.walk import core_foot_path

R_VALUES = (0.1, 1.0 / 3.0, 0.5, 1.0)
PHASE_ATOL = 1e-12  # the brief's per-call agreement on phases in [0, 2)


def _raised(call):
    """(class, message) of the reference error ``call`` raises."""
    with pytest.raises(StickInsectError) as info:
        call()
    return type(info.value), str(info.value)


def _same_error(core_call, reference_call):
    assert _raised(core_call) == _raised(reference_call)


# ---------------------------------------------------------------------------------------
# The CPG
# ---------------------------------------------------------------------------------------
def _pair(r, theta0, gain=None, sigma_max=None, t_swing=0.25):
    reference = PatternGenerator(r=r, t_swing=t_swing, gains=gain, sigma_max=sigma_max, theta0=theta0)
    core = _core.Cpg(6, r, t_swing, gain, sigma_max, theta0)
    return reference, core


def _compare_run(reference, core, rng, steps, dt, nominal_every=3, skip_every=7):
    """Step both for ``steps`` steps, comparing phases (and rates) before every step. Some
    steps follow a nominal phases_and_rates, some none at all (RK4 then evaluates its first
    stage itself), the rest a coupled one whose first stage the step reuses."""
    worst = 0.0
    for k in range(steps):
        if k % skip_every != 0:
            nominal = k % nominal_every == 0
            theta_ref, rates_ref = reference.phases_and_rates(nominal=nominal)
            theta, rates = core.phases_and_rates(nominal)
            np.testing.assert_allclose(theta, theta_ref, rtol=0, atol=PHASE_ATOL)
            np.testing.assert_allclose(rates, rates_ref, rtol=1e-12, atol=0)
            worst = max(worst, float(np.abs(theta - theta_ref).max()))
        np.testing.assert_allclose(core.phases, reference.phases, rtol=0, atol=PHASE_ATOL)
        np.testing.assert_allclose(core.transformed_phase, reference.transformed_phase, rtol=0, atol=PHASE_ATOL)
        if k % 50 == 0:
            np.testing.assert_allclose(core.rates, reference.rates, rtol=1e-12, atol=0)
            assert core.in_stance == reference.in_stance.tolist()
        reference.step(dt)
        core.step(dt)
    np.testing.assert_allclose(core.phases, reference.phases, rtol=0, atol=PHASE_ATOL)
    assert core.time == pytest.approx(reference.time, rel=1e-15)
    return worst


@pytest.mark.parametrize("r", R_VALUES)
def test_cpg_one_second_from_random_phases(r, rng):
    for _ in range(3):
        theta0 = rng.uniform(0.0, 2.0, 6)
        reference, core = _pair(r, theta0)
        _compare_run(reference, core, rng, steps=1000, dt=1e-3)


@pytest.mark.parametrize("r", R_VALUES)
def test_cpg_gains_sigma_and_step_sizes(r, rng):
    theta0 = rng.uniform(0.0, 2.0, 6)
    # a fixed scalar gain and sigma_max, large steps (several wraps per second)
    reference, core = _pair(r, theta0, gain=3.0, sigma_max=0.4, t_swing=0.1)
    _compare_run(reference, core, rng, steps=200, dt=5e-3)
    # every g_ij different (the loop conditions of Theorem 2.1 broken: the reference warns)
    mapping = {
        pair: float(rng.uniform(0.5, 4.0))
        for pair in validate_gains({e: 1.0 for e in ((2, 1), (3, 2), (5, 4), (6, 5), (4, 1), (5, 2), (6, 3))})
    }
    gains = np.zeros((6, 6))
    for (i, j), value in mapping.items():
        gains[i - 1, j - 1] = value
    with pytest.warns(Warning):
        reference = PatternGenerator(r=r, t_swing=0.25, gains=mapping, theta0=theta0)
    core = _core.Cpg(6, r, 0.25, gains=gains, theta0=theta0)
    np.testing.assert_array_equal(core.gains, gains)
    _compare_run(reference, core, rng, steps=300, dt=1e-3)


def test_cpg_default_start_and_constants(rng):
    for r in R_VALUES:
        reference = PatternGenerator(r=r)
        core = _core.Cpg(6, r, 0.25)
        np.testing.assert_array_equal(core.phases, reference.phases)
        assert (core.r, core.t_swing, core.omega, core.period, core.sigma_max, core.cycle_time) == (
            reference.r,
            reference.t_swing,
            reference.omega,
            reference.period,
            reference.sigma_max,
            reference.cycle_time,
        )
        np.testing.assert_array_equal(core.desired_differences, reference.desired_differences)
        expected = np.zeros((6, 6))
        for (i, j), value in reference.gains.items():
            expected[i - 1, j - 1] = value
        np.testing.assert_array_equal(core.gains, expected)
        assert core.n_legs == 6 and core.time == 0.0


@pytest.mark.parametrize("r", R_VALUES)
def test_cpg_rates_function(r, rng):
    reference, core = _pair(r, rng.uniform(0.0, 2.0, 6))
    for _ in range(300):
        # random transformed phases, also outside [0, 1 + r) (the wrap of the differences)
        tilde = rng.uniform(-3.0, 3.0, 6)
        np.testing.assert_allclose(
            core.transformed_derivative(tilde), reference.transformed_derivative(tilde), rtol=1e-13, atol=0
        )


def test_cpg_edge_phases():
    """Phases on the stance/swing switches and next to the wrap."""
    below_two = np.nextafter(2.0, 0.0)
    starts = [
        np.zeros(6),
        np.ones(6),
        np.full(6, below_two),
        np.array([0.0, 1.0, below_two, np.nextafter(1.0, 0.0), 1e-300, -1e-17]),
        np.array([2.0, 4.5, -0.5, -3.0, 7.25, 1.0 + 1e-15]),
    ]
    for r in R_VALUES:
        for theta0 in starts:
            reference, core = _pair(r, theta0)
            theta_ref, rates_ref = reference.phases_and_rates()
            theta, rates = core.phases_and_rates(False)
            np.testing.assert_array_equal(theta, theta_ref)
            np.testing.assert_array_equal(rates, rates_ref)
            assert np.all(theta < 2.0)
            for dt in (1e-3, 0.3, 1e-9):
                reference.step(dt)
                core.step(dt)
                np.testing.assert_allclose(core.phases, reference.phases, rtol=0, atol=PHASE_ATOL)


def test_cpg_speed_changes_keep_the_phases(rng):
    theta0 = rng.uniform(0.0, 2.0, 6)
    reference, core = _pair(1.0 / 3.0, theta0)
    r_path = [0.5, 0.1, 1.0, 0.25, 0.25, 1.0 / 3.0]
    for r in r_path:
        _compare_run(reference, core, rng, steps=50, dt=1e-3)
        before = core.phases.copy()
        reference.set_speed(r)
        core.set_speed(r)
        np.testing.assert_allclose(core.phases, before, rtol=0, atol=1e-15)  # theta does not jump
        np.testing.assert_allclose(core.phases, reference.phases, rtol=0, atol=PHASE_ATOL)
        assert core.r == reference.r and core.omega == reference.omega
    # t_swing and the gain
    reference.t_swing = 0.4
    core.set_t_swing(0.4)
    _compare_run(reference, core, rng, steps=50, dt=1e-3)
    reference.gains = 2.5
    core.set_gain(2.5)
    _compare_run(reference, core, rng, steps=50, dt=1e-3)
    reference.gains = None
    core.set_gain(None)
    np.testing.assert_array_equal(core.gains[0, 1], reference.gains[1, 2])
    _compare_run(reference, core, rng, steps=50, dt=1e-3)
    # reset: phases and time; without phases the default start
    reference.reset()
    core.reset()
    np.testing.assert_array_equal(core.phases, reference.phases)
    np.testing.assert_array_equal(_core.Cpg.default_phases(), DEFAULT_THETA0)
    theta1 = rng.uniform(-2.0, 4.0, 6)
    reference.reset(theta1)
    core.reset(theta1)
    assert core.time == 0.0
    _compare_run(reference, core, rng, steps=100, dt=1e-3)


def test_cpg_configure(rng):
    theta0 = rng.uniform(0.0, 2.0, 6)
    reference, core = _pair(1.0 / 3.0, theta0)
    for changes in ({"r": 0.5}, {"t_swing": 0.3}, {"cpg_gain": 1.5}, {"r": 0.1, "t_swing": 0.2, "cpg_gain": None}, {}):
        config = ControllerConfig(r=reference.r, t_swing=reference.t_swing).with_changes(**changes)
        if "cpg_gain" not in changes:
            config = dataclasses.replace(config, cpg_gain=reference._gains_spec)
        reference.configure(config)
        core.configure(config.r, config.t_swing, config.cpg_gain, config.cpg_sigma_max)
        assert (core.r, core.t_swing, core.omega) == (reference.r, reference.t_swing, reference.omega)
        _compare_run(reference, core, rng, steps=60, dt=1e-3)
    config = ControllerConfig(cpg_sigma_max=0.3)
    _same_error(
        lambda: core.configure(config.r, config.t_swing, config.cpg_gain, config.cpg_sigma_max),
        lambda: reference.configure(config),
    )


def test_cpg_errors():
    theta = np.array([0.5, 0.25, 0.0, 0.0, 0.75, 0.5])
    for r in (0.0, -0.1, 1.5, 1.0 + 1e-16 * 3, math.nan, math.inf, -math.inf, -0.0):
        _same_error(lambda r=r: _core.Cpg(6, r, 0.25), lambda r=r: PatternGenerator(r=r))
        core = _core.Cpg(6, 0.5, 0.25)
        _same_error(lambda core=core, r=r: core.set_speed(r), lambda r=r: PatternGenerator(r=0.5).set_speed(r))
    for t_swing in (0.0, -1.0, math.nan, math.inf):
        _same_error(
            lambda t_swing=t_swing: _core.Cpg(6, 0.5, t_swing),
            lambda t_swing=t_swing: PatternGenerator(t_swing=t_swing),
        )
        _same_error(
            lambda t_swing=t_swing: _core.Cpg(6, 0.5, 0.25).set_t_swing(t_swing),
            lambda t_swing=t_swing: setattr(PatternGenerator(), "t_swing", t_swing),
        )
    for value in (0.0, -2.0, math.nan, math.inf):
        _same_error(
            lambda value=value: _core.Cpg(6, 0.5, 0.25, sigma_max=value),
            lambda value=value: PatternGenerator(sigma_max=value),
        )
        _same_error(
            lambda value=value: _core.Cpg(6, 0.5, 0.25, gain=value), lambda value=value: PatternGenerator(gains=value)
        )
        _same_error(
            lambda value=value: _core.Cpg(6, 0.5, 0.25).set_gain(value),
            lambda value=value: setattr(PatternGenerator(), "gains", value),
        )
    # the default gain 0.25 r / t_swing underflows to 0
    _same_error(lambda: _core.Cpg(6, 1e-300, 1e300), lambda: PatternGenerator(r=1e-300, t_swing=1e300))
    for bad in (
        theta[:5],
        np.append(theta, 0.0),
        np.array([0.5, np.nan, 0.0, 0.0, 0.75, 0.5]),
        np.array([np.inf, -np.inf, np.nan, 1e-5, 3.0, 1e9]),
    ):
        _same_error(lambda bad=bad: _core.Cpg(6, 0.5, 0.25, theta0=bad), lambda bad=bad: PatternGenerator(theta0=bad))
        _same_error(lambda bad=bad: _core.Cpg(6, 0.5, 0.25).reset(bad), lambda bad=bad: PatternGenerator().reset(bad))
    for dt in (0.0, -1e-3, math.nan, math.inf):
        _same_error(lambda dt=dt: _core.Cpg(6, 0.5, 0.25).step(dt), lambda dt=dt: PatternGenerator().step(dt))
    from stickinsect.control.gait.cpg import pattern_generator_from_config

    _same_error(lambda: _core.Cpg(4, 0.5, 0.25), lambda: pattern_generator_from_config(ControllerConfig(), 4))
    bad_gains = np.ones((6, 6))
    bad_gains[4, 1] = -1.0  # g_52
    mapping = {
        pair: 1.0 for pair in validate_gains({e: 1.0 for e in ((2, 1), (3, 2), (5, 4), (6, 5), (4, 1), (5, 2), (6, 3))})
    }
    mapping[5, 2] = -1.0
    _same_error(lambda: _core.Cpg(6, 0.5, 0.25, gains=bad_gains), lambda: PatternGenerator(gains=mapping))


# ---------------------------------------------------------------------------------------
# The foot path
# ---------------------------------------------------------------------------------------
def _paths(stick_insect, r, profile, depth):
    slope = -ControllerConfig().stride_length * r if profile == "matched" else 0.0
    reference = FootPath.from_robot(stick_insect, touchdown_slope=slope, touchdown_depth=depth)
    core = _core.FootPath(
        reference.stride_length,
        reference.lift_height,
        reference.stance_width,
        reference.body_height,
        reference.attachment_points,
        reference.sides,
        reference.touchdown_slope,
        reference.touchdown_depth,
    )
    return reference, core


EDGE_THETA = np.array([0.0, np.nextafter(1.0, 0.0), 1.0, np.nextafter(2.0, 0.0), 0.5, 1.5])


@pytest.mark.parametrize("r", R_VALUES)
@pytest.mark.parametrize("profile", ("thesis", "matched"))
@pytest.mark.parametrize("depth", (0.0, 1.5e-3))
def test_foot_path_desired_equals_desired_scalar(stick_insect, rng, r, profile, depth):
    reference, core = _paths(stick_insect, r, profile, depth)
    for k in range(300):
        theta = EDGE_THETA if k == 0 else rng.uniform(0.0, 2.0, 6)
        rates = rng.uniform(0.1, 10.0, 6) * np.where(theta < 1.0, r, 1.0)
        position_ref, velocity_ref = reference.desired_scalar(theta.tolist(), rates.tolist())
        position, velocity = core.desired(theta, rates)
        np.testing.assert_array_equal(position, position_ref)
        np.testing.assert_array_equal(velocity, velocity_ref)
        # the checked array form (numpy's vectorised sin/cos and another operation order)
        position_ref, velocity_ref = reference.desired(theta, rates)
        position, velocity = core.desired_checked(theta, rates)
        np.testing.assert_allclose(position, position_ref, rtol=1e-14, atol=1e-18)
        np.testing.assert_allclose(velocity, velocity_ref, rtol=1e-14, atol=1e-18)
        shifted = theta + 2.0 * rng.integers(-2, 3)  # wrapped into [0, 2) by both
        relative_ref, derivative_ref = reference.relative(shifted)
        relative, derivative = core.relative(shifted)
        np.testing.assert_allclose(relative, relative_ref, rtol=1e-12, atol=1e-17)
        np.testing.assert_allclose(derivative, derivative_ref, rtol=1e-12, atol=1e-17)


def test_foot_path_touchdown_slope_is_settable(stick_insect, rng):
    reference, core = _paths(stick_insect, 1.0 / 3.0, "matched", 0.0)
    for r in (0.1, 0.5, 1.0):
        reference = dataclasses.replace(reference, touchdown_slope=-reference.stride_length * r)
        core.touchdown_slope = -core.stride_length * r
        theta = rng.uniform(1.0, 2.0, 6)  # the slope acts in swing
        rates = rng.uniform(1.0, 5.0, 6)
        for a, b in zip(
            core.desired(theta, rates), reference.desired_scalar(theta.tolist(), rates.tolist()), strict=True
        ):
            np.testing.assert_array_equal(a, b)


def test_stance_plane_path(rng):
    theta = np.concatenate((EDGE_THETA, rng.uniform(0.0, 2.0, 200)))
    for slope, depth in ((0.0, 0.0), (-4e-3, 0.0), (-12e-3, 2e-3), (3e-3, 1e-3)):
        reference = stance_plane_path(theta, 12e-3, 4e-3, slope, depth)
        core = np.array([_core.stance_plane_path(t, 12e-3, 4e-3, slope, depth) for t in theta]).T
        for a, b in zip(core, reference, strict=True):
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-17)


@pytest.mark.filterwarnings(
    "ignore:invalid value encountered in remainder:RuntimeWarning"
)  # the reference's np.mod(inf, 2)
def test_foot_path_errors(stick_insect):
    good = dict(
        stride_length=12e-3,
        lift_height=4e-3,
        stance_width=14e-3,
        body_height=8e-3,
        attachment_points=stick_insect.attachment_points,
        sides=stick_insect.side_signs,
    )
    changes = [
        {"stride_length": -1e-3},
        {"lift_height": math.nan},
        {"stance_width": math.inf},
        {"body_height": 0.0},
        {"body_height": -0.0},
        {"touchdown_depth": -1e-9},
        {"attachment_points": stick_insect.attachment_points[:5]},
        {"attachment_points": np.zeros((6, 2))},
    ]
    for change in changes:
        arguments = {**good, **change}
        _same_error(
            lambda arguments=arguments: _core.FootPath(**arguments), lambda arguments=arguments: FootPath(**arguments)
        )
    reference = FootPath(**good)
    core = _core.FootPath(**good)
    for theta in (np.zeros(5), np.array([0.5, np.nan, 0.0, np.inf, 1.0, -np.inf])):
        _same_error(lambda theta=theta: core.relative(theta), lambda theta=theta: reference.relative(theta))
    _same_error(
        lambda: core.desired_checked(np.zeros(6), np.zeros(4)), lambda: reference.desired(np.zeros(6), np.zeros(4))
    )


# ---------------------------------------------------------------------------------------
# The leg controller
# ---------------------------------------------------------------------------------------
MODES = ("always", "air", "swing")


def _torque_tolerance(forces, jacobians, gravity):
    """Bound for tau = J^T F + G: a few ulps of the largest product (numpy's matmul may sum
    in another order, through BLAS)."""
    scale = np.abs(forces)[:, :, None] * np.abs(jacobians)
    return 8 * np.finfo(float).eps * (scale.sum(axis=1) + np.abs(gravity))


@pytest.mark.parametrize("mode", MODES)
def test_leg_torques_random(mode, rng):
    reference = LegController(1.0e4, 100.0, 2e-5, 1.2e-3, mode)
    core = _core.LegController(1.0e4, 100.0, 2e-5, 1.2e-3, mode)
    assert core.gravity_compensation == mode
    for _ in range(300):
        desired, desired_velocity, actual, actual_velocity, gravity = (
            rng.normal(scale=s, size=(6, 3)) for s in (1e-2, 0.1, 1e-2, 0.1, 1e-4)
        )
        jacobians = rng.normal(scale=1e-2, size=(6, 3, 3))
        in_contact, in_stance = rng.random(6) < 0.5, rng.random(6) < 0.6
        expected = reference.torques(
            desired, desired_velocity, actual, actual_velocity, jacobians, gravity, in_contact, in_stance
        )
        got = core.torques(
            desired,
            desired_velocity,
            actual,
            actual_velocity,
            list(jacobians),
            gravity,
            in_contact.tolist(),
            in_stance.tolist(),
        )
        forces = np.where(in_contact, 0.3e-3, 2e-5)[:, None] * (
            1e4 * np.abs(desired - actual) + 100 * np.abs(desired_velocity - actual_velocity)
        )
        assert np.all(np.abs(got - expected) <= _torque_tolerance(forces, jacobians, gravity))
        np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-14 * np.abs(expected).max())
        for k in range(6):
            assert (
                core.compensated(bool(in_contact[k]), bool(in_stance[k]))
                == reference.compensated(in_contact, in_stance)[k]
            )
            assert core.effective_mass(bool(in_contact[k])) == (0.25 * 1.2e-3 if in_contact[k] else 2e-5)


def test_foot_velocities_body(rng):
    for _ in range(50):
        jacobians = rng.normal(size=(6, 3, 3))
        v = rng.normal(size=24)
        indices = np.arange(6, 24).reshape(6, 3)
        expected = foot_velocities_body(jacobians, v, indices)
        got = _core.LegController.foot_velocities_body(list(jacobians), v[indices])
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-15 * np.abs(expected).max())


def test_leg_controller_errors():
    for arguments in (
        (-1.0, 100.0, 1e-5, 1e-3),
        (1.0, math.nan, 1e-5, 1e-3),
        (1.0, 1.0, math.inf, 1e-3),
        (1.0, 1.0, 1e-5, -1e-3),
    ):
        _same_error(
            lambda arguments=arguments: _core.LegController(*arguments),
            lambda arguments=arguments: LegController(*arguments),
        )
    for mode in ("never", "Swing", "it's", ""):
        _same_error(
            lambda mode=mode: _core.LegController(1.0, 1.0, 1.0, 1.0, mode),
            lambda mode=mode: LegController(1.0, 1.0, 1.0, 1.0, mode),
        )


# ---------------------------------------------------------------------------------------
# The three together, as WalkingController.step calls them
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "changes",
    [
        {},
        {"r": 0.1, "swing_profile": "matched", "phase_rate": "nominal"},
        {"r": 0.5, "leg_gravity_compensation": "swing", "touchdown_depth": 1e-3},
        {"r": 1.0, "leg_gravity_compensation": "air", "swing_profile": "matched", "cpg_gain": 2.0},
    ],
)
def test_controller_leg_torques(stick_insect, rng, changes):
    config = ControllerConfig().with_changes(**changes)
    theta0 = rng.uniform(0.0, 2.0, 6)
    controller = WalkingController(stick_insect, config, theta0=theta0)
    path = controller.foot_path
    cpg = _core.Cpg(6, config.r, config.t_swing, config.cpg_gain, config.cpg_sigma_max, theta0)
    foot_path = core_foot_path(path)
    legs = controller.leg_controller
    leg_controller = _core.LegController(legs.kp, legs.kd, legs.leg_mass, legs.body_mass, legs.gravity_compensation)
    q0 = stick_insect.initial_configuration()
    dt = 1e-4
    for k in range(40):
        q = q0.copy()
        q[7:] += rng.uniform(-0.1, 0.1, 18)
        q[:3] += rng.uniform(-1e-3, 1e-3, 3)
        v = rng.normal(scale=0.05, size=24)
        terms = stick_insect.compute_terms(q, v)
        in_contact = rng.random(6) < 0.7
        out = controller.step(terms, in_contact, dt)

        theta, rates = cpg.phases_and_rates(config.phase_rate == "nominal")
        np.testing.assert_allclose(theta, out.phases, rtol=0, atol=PHASE_ATOL)
        desired, desired_velocity = foot_path.desired(theta, rates)
        np.testing.assert_allclose(desired, out.desired_feet_body, rtol=1e-13, atol=1e-17)
        np.testing.assert_allclose(desired_velocity, out.desired_feet_velocity_body, rtol=1e-12, atol=1e-16)
        jacobians = list(terms.leg_jacobians_body)
        feet_velocity = _core.LegController.foot_velocities_body(jacobians, terms.v[6:].reshape(6, 3))
        torques = leg_controller.torques(
            desired,
            desired_velocity,
            terms.foot_positions_body,
            feet_velocity,
            jacobians,
            terms.gravity[6:].reshape(6, 3),
            in_contact.tolist(),
            (theta < 1.0).tolist(),
        )
        # PD terms of opposite signs cancel: the bound is relative to the largest torque
        np.testing.assert_allclose(torques, out.leg_torques, rtol=1e-10, atol=1e-12 * np.abs(out.leg_torques).max())
        cpg.step(dt)
        if k == 20 and "r" in changes:  # a speed change mid-run, as WalkingController.set_r
            controller.set_r(0.25)
            cpg.set_speed(0.25)
            if config.swing_profile == "matched":
                foot_path.touchdown_slope = -path.stride_length * 0.25
