"""The foot path (4.1): shape, continuity at stance/swing changes and under changes of r."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import stickinsect.insect as insect
from stickinsect.control.footpath import FootPath, nominal_phase_rates
from stickinsect.control.gait.cpg import PatternGenerator
from stickinsect.errors import InvalidInputError

ROBOT = insect.load()
PATH = FootPath.from_robot(ROBOT)
L, H, W, HB = PATH.stride_length, PATH.lift_height, PATH.stance_width, PATH.body_height


def test_stance_is_flat_and_swing_is_a_half_ellipse():
    theta = np.array([0.0, 0.5, 0.999, 1.0, 1.5, 1.999])
    relative, _ = PATH.relative(theta)
    assert np.allclose(relative[:3, 2], -HB)
    assert np.allclose(relative[:3, 0], L * (0.5 - theta[:3]))
    assert relative[4, 2] == pytest.approx(H - HB)  # top of the swing
    assert relative[4, 0] == pytest.approx(0.0, abs=1e-15)
    assert np.allclose(relative[:3, 1], W) and np.allclose(relative[3:, 1], -W)  # L1-L3 left, R1-R3 right


@pytest.mark.parametrize("change", [1.0, 2.0])
def test_position_continuous_at_phase_changes(change):
    eps = 1e-9
    before, _ = PATH.relative(np.full(6, change - eps))
    after, _ = PATH.relative(np.full(6, change % 2.0 + eps))
    assert np.abs(before - after).max() < 1e-6 * L


def test_desired_is_attachment_plus_path_and_scalar_form_agrees():
    rng = np.random.default_rng(3)
    theta = rng.uniform(0, 2, 6)
    rate = rng.uniform(0.1, 4, 6)
    position, velocity = PATH.desired(theta, rate)
    fast_position, fast_velocity = PATH.desired_scalar(theta.tolist(), rate.tolist())
    assert np.allclose(position, fast_position, atol=1e-15)
    assert np.allclose(velocity, fast_velocity, atol=1e-15)
    relative, _ = PATH.relative(theta)
    assert np.allclose(position - PATH.attachment_points, relative)


@settings(max_examples=60, derandomize=True, deadline=None)
@given(st.floats(0.0, 1.999), st.floats(0.05, 5.0))
def test_velocity_is_the_chain_rule_derivative(theta0, rate):
    theta = np.full(6, theta0)
    h = 1e-7
    if int(theta0) != int(theta0 + h * rate):
        return
    p0, v0 = PATH.desired(theta, np.full(6, rate))
    p1, _ = PATH.desired(theta + h * rate, np.full(6, rate))
    assert np.allclose((p1 - p0) / h, v0, atol=1e-6 * L * (1 + rate))


def test_position_continuous_when_r_changes_during_a_walk():
    generator = PatternGenerator(r=0.5)
    dt = 1e-3
    for step in range(2000):
        before, _ = PATH.desired(generator.phases, np.zeros(6))
        if step % 97 == 0:
            generator.r = [0.1, 1 / 3, 0.5, 0.9][step // 97 % 4]
            after, _ = PATH.desired(generator.phases, np.zeros(6))
            assert np.abs(after - before).max() < 1e-12
        generator.step(dt)
        later, _ = PATH.desired(generator.phases, np.zeros(6))
        # One step moves a foot by at most its top speed times dt (plus coupling).
        assert np.abs(later - before).max() < 2.0 * 0.5 * np.pi * L / 0.25 * dt + 1e-12


def test_nominal_rates_are_2_12():
    assert np.allclose(nominal_phase_rates(np.array([0.2, 1.2]), 0.5, 0.25), [2.0, 4.0])


def test_rejects_bad_input():
    with pytest.raises(InvalidInputError):
        PATH.relative(np.zeros(5))
    with pytest.raises(InvalidInputError):
        FootPath.from_robot(ROBOT, stride_length=-1.0)


@pytest.mark.parametrize("r_before, r_after", [(0.5, 0.1), (0.1, 0.9), (1 / 3, 1.0)])
def test_desired_feet_continuous_when_r_changes_at_a_stance_swing_change(r_before, r_after):
    """r changes while L1 is at the very end of its stance (theta just below 1) and L2 at
    the very end of its swing (just below 2), through ``WalkingController.set_r``: the
    desired feet the controller uses do not move at the change, and the next step, which
    carries L1 into swing and L2 into stance at the new r, moves every foot by O(dt)."""
    import stickinsect.insect as insect
    from stickinsect.control import ControllerConfig, WalkingController

    robot = insect.load()
    terms = robot.compute_terms(robot.initial_configuration(), np.zeros(robot.nv))
    contact = np.ones(6, bool)
    eps, dt = 1e-6, 1e-4
    theta0 = [1.0 - eps, 2.0 - eps, 0.5, 1.5, 0.0, 1.0]
    controller = WalkingController(robot, ControllerConfig(r=r_before), theta0=theta0)
    path = controller.foot_path
    generator = controller.gait_generator
    before = path.desired(generator.phases, np.zeros(6))[0]
    controller.set_r(r_after)
    assert generator.r == r_after
    assert np.abs(generator.phases - theta0).max() < 1e-12  # the phases do not move
    at_change = controller.step(terms, contact, dt)  # the feet at the phases before this step
    assert np.abs(at_change.desired_feet_body - before).max() < 1e-12
    assert np.abs(path.desired(at_change.phases, np.zeros(6))[0] - before).max() < 1e-12
    assert list(at_change.in_stance[:2]) == [True, False]
    later = controller.step(terms, contact, dt)
    assert list(later.in_stance[:2]) == [False, True]  # L1 lifted off, L2 touched down
    # A foot moves at most pi max(L, H) times dtheta/dt <= 1.75 / t_swing (coupling
    # changes the oscillator's speed by at most 75 %) in swing, less in stance.
    bound = np.pi * max(L, H) * 1.75 / controller.config.t_swing * dt
    step_change = np.abs(later.desired_feet_body - at_change.desired_feet_body).max()
    assert 0.0 < step_change <= bound
    # ... and the same holds with the path evaluated directly at the generator's phases.
    direct = path.desired(generator.phases, np.zeros(6))[0]
    assert np.abs(direct - later.desired_feet_body).max() <= bound


MODIFIED = FootPath.from_robot(ROBOT, touchdown_slope=-L * 0.8, touchdown_depth=1e-3)


@pytest.mark.parametrize("change", [1.0, 2.0])
def test_matched_and_reaching_path_is_continuous_and_its_forms_agree(change):
    """With a touchdown slope and depth the path stays continuous at both switches,
    the scalar fast path equals the vectorised one, and the velocity is the chain rule."""
    eps = 1e-9
    before, _ = MODIFIED.relative(np.full(6, change - eps))
    after, _ = MODIFIED.relative(np.full(6, (change + eps) % 2.0))
    np.testing.assert_allclose(before, after, atol=1e-10)
    rng = np.random.default_rng(3)
    theta, rate = rng.uniform(0, 2, 6), rng.uniform(0.5, 4.0, 6)
    position, velocity = MODIFIED.desired(theta, rate)
    fast_position, fast_velocity = MODIFIED.desired_scalar(theta.tolist(), rate.tolist())
    np.testing.assert_allclose(fast_position, position, atol=1e-15)
    np.testing.assert_allclose(fast_velocity, velocity, atol=1e-15)
    h = 1e-7
    numeric = (MODIFIED.relative(theta + h)[0] - MODIFIED.relative(theta - h)[0]) / (2 * h)
    np.testing.assert_allclose(MODIFIED.relative(theta)[1], numeric, atol=1e-7)


def test_matched_swing_lands_at_rest_on_the_ground_and_reaches_below_it():
    """Ground-speed matching: at the end of the swing the foot moves backwards relative to
    the body exactly as in stance (at rest over the ground), and with a touchdown depth d
    the swing ends d below the stance line."""
    r = 0.8
    t_swing = 0.25
    end_of_swing = np.full(6, 2.0 - 1e-12)
    swing_rates = np.full(6, 1.0 / t_swing)
    stance_rates = np.full(6, r / t_swing)
    _, swing_velocity = MODIFIED.desired(end_of_swing, swing_rates)
    _, stance_velocity = MODIFIED.desired(np.full(6, 0.3), stance_rates)
    np.testing.assert_allclose(swing_velocity[:, 0], stance_velocity[:, 0], rtol=1e-9)
    position, _ = MODIFIED.relative(end_of_swing)
    np.testing.assert_allclose(position[:, 2], -HB - 1e-3, atol=1e-12)
    _, thesis_velocity = PATH.desired(end_of_swing, swing_rates)
    np.testing.assert_allclose(thesis_velocity[:, 0], 0.0, atol=1e-9)  # the thesis's lands at body speed
