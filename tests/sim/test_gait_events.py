"""Gait events and descriptors (sim/gait_events.py): synthetic event trains with known
answers, the ideal pattern of chapter 2 (2.10, 2.11) and a real walk."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.control.gait import analysis
from stickinsect.control.gait.theory import ipsilateral_difference, steady_state_phases
from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.gait_events import gait_descriptors, gait_events, phase_lags
from stickinsect.sim.simulation import simulate


def _train(period: float, duty: float, offsets, duration: float, dt: float = 1e-3):
    """Contact flags of feet lifting off at ``offsets + n period``, each down for the last
    ``duty`` of its cycle."""
    t = np.arange(0.0, duration, dt)
    cycle = np.mod((t[:, None] - np.asarray(offsets)[None, :]) / period, 1.0)
    return t, cycle >= 1.0 - duty


def test_events_are_the_first_samples_of_the_new_state():
    t = np.arange(6) * 0.1
    flags = np.array([[1], [1], [0], [0], [1], [1]], dtype=bool)
    events = gait_events(t, flags)
    assert events.liftoffs[0].tolist() == [0.2]
    assert events.touchdowns[0].tolist() == [0.4]


def test_synthetic_train_gives_its_period_duty_and_lags():
    period, duty = 0.8, 0.7
    # L1, L2, L3 lift 0.3 cycle after the leg behind; the right side half a cycle before the left.
    left = np.array([0.6, 0.3, 0.0]) * period
    offsets = np.concatenate([left, left - 0.5 * period])
    t, flags = _train(period, duty, offsets, duration=20.0)
    found = gait_descriptors(t, flags, t_start=2.0)
    assert found.step_period_s == pytest.approx(period, abs=1e-3)  # events to a sample
    assert found.duty_factor == pytest.approx(duty, abs=2e-3)  # one sample (1 ms) in 0.8 s
    assert found.ipsilateral_phase_lag == pytest.approx(0.3, abs=2e-3)
    assert found.contralateral_phase_lag == pytest.approx(0.5, abs=2e-3)


def test_lag_sign_follows_which_leg_lifts_first():
    period = 1.0
    # L2 lifts 0.2 cycle *before* L3 this time: the lag L3 -> L2 is 0.8, not 0.2.
    offsets = np.array([0.0, 0.0, 0.2, 0.5, 0.5, 0.7])
    t, flags = _train(period, 0.6, offsets, duration=10.0)
    when, lags = phase_lags(gait_events(t, flags), [(3, 2)])
    assert lags == pytest.approx(np.full(lags.size, 0.8), abs=2e-3)
    assert np.all(np.diff(when) > 0)


def test_hops_shorter_than_min_travel_are_not_steps():
    """A foot off the ground briefly in its stance, without moving, is no step; a swing that
    carries it forward is."""
    t = np.arange(8) * 0.1
    flags = np.array([[1], [0], [0], [1], [0], [1], [1], [0]], dtype=bool)
    x = np.array([0.0, 0.002, 0.006, 0.010, 0.0101, 0.0102, 0.0102, 0.011])
    feet = np.stack([x, np.zeros(8), np.zeros(8)], axis=1)[:, None, :]
    events = gait_events(t, flags, feet, min_travel=0.005)
    assert events.liftoffs[0] == pytest.approx([0.1, 0.7]) and events.touchdowns[0] == pytest.approx([0.3])
    assert gait_events(t, flags).liftoffs[0] == pytest.approx([0.1, 0.4, 0.7])  # no positions: every change


def test_too_few_events_give_nan():
    t, flags = _train(1.0, 0.6, np.zeros(6), duration=10.0)
    flags[:, 1:] = True  # every leg but L1 held down: no pair has lags
    found = gait_descriptors(t, flags)
    assert found.step_period_s == pytest.approx(1.0, abs=1e-9)
    assert math.isnan(found.ipsilateral_phase_lag) and math.isnan(found.contralateral_phase_lag)
    short = gait_descriptors(t, flags, t_start=9.5)  # not one complete cycle
    assert all(math.isnan(v) for v in (short.step_period_s, short.duty_factor, short.ipsilateral_phase_lag))


def test_mismatched_shapes_are_rejected():
    with pytest.raises(InvalidInputError, match=r"\(5, feet\)"):
        gait_events(np.arange(5.0), np.zeros((4, 6), dtype=bool))


@pytest.mark.parametrize("r", [0.1, 1 / 3, 0.5, 1.0])
def test_ideal_pattern_has_the_designed_duty_factor_and_lags(r):
    n = 1000  # samples a cycle: the events are exact to 1/n cycle
    s = np.arange(8 * n) / n
    stance = np.mod(steady_state_phases(r, np.mod(s, 1.0)), 2.0) < 1.0
    found = gait_descriptors(s, stance)  # time in cycles: period 1
    assert found.step_period_s == pytest.approx(1.0, abs=1e-9)
    assert found.duty_factor == pytest.approx(float(analysis.duty_factor(r)), abs=2.0 / n)
    assert found.ipsilateral_phase_lag == pytest.approx(ipsilateral_difference(r) / (1 + r), abs=2.0 / n)
    assert found.contralateral_phase_lag == pytest.approx(0.5, abs=2.0 / n)


#: How far a real walk's descriptors may lie from the designed pattern's (cycles): the feet
#: touch down and lift off a few ms from the oscillators' phase 0 and 1.
WALK_BOUND = 0.03


def test_a_walk_reports_the_designed_gait_in_its_summary():
    config = SimulationConfig(duration=4.0)
    summary = simulate(config).summary()
    r = config.controller.r
    assert summary["config"]["gait"] == "cpg"
    assert summary["step_period_s"] == pytest.approx((1 + r) * config.controller.t_swing / r, rel=0.02)
    assert summary["duty_factor"] == pytest.approx(1 / (1 + r), abs=WALK_BOUND)
    assert summary["ipsilateral_phase_lag"] == pytest.approx(ipsilateral_difference(r) / (1 + r), abs=WALK_BOUND)
    assert summary["contralateral_phase_lag"] == pytest.approx(0.5, abs=WALK_BOUND)
