"""What the feedback gait generators read: the Sensed record and sense() (control/gait/sensed.py)."""

from __future__ import annotations

import numpy as np
import pytest

import stickinsect.insect as insect
from stickinsect.control import ControllerConfig, WalkingController
from stickinsect.control.gait.sensed import OBSTRUCTION_LAG, Sensed, sense
from stickinsect.errors import InvalidInputError

ROBOT = insect.load()
L, H = 12e-3, 4e-3


def _terms():
    return ROBOT.compute_terms(ROBOT.initial_configuration(), np.zeros(ROBOT.nv))


def _sense(phases, desired, in_contact=None, loads=None, load_threshold=0.0):
    terms = _terms()
    contact = np.ones(6, bool) if in_contact is None else in_contact
    return sense(terms, contact, loads, 1.5, phases, desired, ROBOT.attachment_points, L, H, 8e-3, load_threshold)


def test_sense_reports_the_state_in_body_coordinates():
    terms = _terms()
    feet = terms.foot_positions_body
    sensed = _sense(np.full(6, 0.5), feet, loads=np.arange(6.0))
    assert np.array_equal(sensed.feet, feet)
    assert np.allclose(sensed.stroke, feet[:, 0] - ROBOT.attachment_points[:, 0])
    # The thesis's initial feet are level with their attachment points: forward 0.
    assert np.allclose(sensed.stroke, 0.0, atol=1e-12)
    assert np.allclose(sensed.height, 0.0, atol=1e-12)  # ... and on the stance line, H_B below them
    assert sensed.time == 1.5 and sensed.in_contact.all() and np.array_equal(sensed.normal_loads, np.arange(6.0))
    expected_com = terms.body_rotation.T @ (terms.centre_of_mass - terms.body_position)
    assert np.allclose(sensed.centre_of_mass, expected_com)
    assert not sensed.obstructed.any()
    with pytest.raises(ValueError):
        sensed.feet[0, 0] = 1.0  # read-only


def test_unknown_loads_are_zero_and_shapes_are_checked():
    feet = _terms().foot_positions_body
    assert not _sense(np.zeros(6), feet).normal_loads.any()
    with pytest.raises(InvalidInputError):
        _sense(np.zeros(5), feet)
    with pytest.raises(InvalidInputError):
        _sense(np.zeros(6), feet, loads=np.zeros(4))


def test_a_foot_carries_by_its_load_not_by_its_phase_or_contact():
    feet = _terms().foot_positions_body
    loads = np.array([0.0, 0.4, 0.5, 0.6, 2.0, 0.49])
    phases = np.array([0.5, 0.5, 1.2, 1.7, 0.2, 0.9])  # the swing feet 2 and 3 still loaded
    sensed = _sense(phases, feet, loads=loads, load_threshold=0.5)
    assert sensed.carrying.tolist() == [False, False, True, True, True, False]
    with pytest.raises(InvalidInputError, match="load_threshold"):
        _sense(phases, feet, loads=loads, load_threshold=-1.0)


def test_the_controller_senses_carrying_at_the_simulations_share_of_the_weight():
    terms = _terms()
    weight = ROBOT.total_mass * ROBOT.gravity_magnitude
    loads = np.array([0.04, 0.06, 0.2, 0.0, 0.11, 0.09]) * weight
    default = WalkingController(ROBOT, ControllerConfig(gait="rules"))
    sensed = default.step(terms, np.ones(6, bool), 1e-4, loads).sensed
    assert sensed.load_threshold == pytest.approx(0.05 * weight)
    assert sensed.carrying.tolist() == [False, True, True, False, True, True]
    strict = WalkingController(ROBOT, ControllerConfig(gait="rules"), support_load_share=0.1)
    assert strict.step(terms, np.ones(6, bool), 1e-4, loads).sensed.carrying.tolist() == [
        False,
        False,
        True,
        False,
        True,
        False,
    ]


def test_a_swinging_foot_lagging_its_path_is_obstructed_only_mid_swing():
    feet = _terms().foot_positions_body
    desired = feet.copy()
    desired[:, 0] += 1.01 * OBSTRUCTION_LAG * L  # every desired foot ahead of the foot by > L/4
    phases = np.array([0.5, 1.05, 1.3, 1.7, 1.9, 1.3])
    contact = np.zeros(6, bool)
    obstructed = _sense(phases, desired, contact).obstructed
    # stance, swing start (before the window), mid swing, late in the window, after it, mid swing
    assert obstructed.tolist() == [False, False, True, True, False, True]
    desired[:, 0] = feet[:, 0] + 0.99 * OBSTRUCTION_LAG * L  # just under the lag: not obstructed
    assert not _sense(phases, desired, contact).obstructed.any()


def test_a_swinging_foot_held_on_the_ground_below_its_path_is_obstructed():
    feet = _terms().foot_positions_body
    desired = feet.copy()
    desired[:, 2] += 0.5 * H  # the path is half a lift above the foot
    phases = np.full(6, 1.4)
    contact = np.array([True, False, True, False, True, False])
    assert _sense(phases, desired, contact).obstructed.tolist() == contact.tolist()


def test_support_margin_is_the_stability_margin_on_the_ground():
    sensed = _sense(np.zeros(6), _terms().foot_positions_body)
    all_feet = sensed.support_margin(np.ones(6, bool))
    assert all_feet > 5e-3  # the centre of mass well inside the six feet
    # One side alone: the centre of mass lies outside the line of its feet.
    assert sensed.support_margin(np.array([True, True, True, False, False, False])) < 0.0
    tripod = sensed.support_margin(np.array([True, False, True, False, True, False]))
    assert 0.0 < tripod < all_feet
    with pytest.raises(InvalidInputError):
        sensed.support_margin(np.ones(5, bool))


def test_sensed_checks_shapes():
    with pytest.raises(InvalidInputError):
        Sensed(
            0.0,
            np.zeros((6, 3)),
            np.zeros(5),
            np.zeros(6),
            np.zeros(6, bool),
            np.zeros(6),
            np.zeros(6, bool),
            np.zeros(3),
            np.eye(3),
            0.0,
        )


def test_the_controller_builds_the_senses_only_for_a_generator_that_reads_them():
    terms = _terms()
    contact = np.ones(6, bool)
    cpg = WalkingController(ROBOT, ControllerConfig())
    assert cpg.step(terms, contact, 1e-4).sensed is None
    rules = WalkingController(ROBOT, ControllerConfig(gait="rules"))
    out = rules.step(terms, contact, 1e-4, np.full(6, 0.01))
    assert isinstance(out.sensed, Sensed) and np.array_equal(out.sensed.normal_loads, np.full(6, 0.01))
    assert out.sensed.time == 0.0 and rules.time == 1e-4
    assert np.array_equal(out.sensed.feet, terms.foot_positions_body)
