"""Tests of the gait analysis (Section 2.2, Eqs. 2.10-2.11; thesis 4.4 and 4.4.3 statements)."""

from __future__ import annotations

from fractions import Fraction as F
from itertools import pairwise

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stickinsect.control.gait import analysis as gait
from stickinsect.control.gait.cpg import PatternGenerator
from stickinsect.control.gait.theory import EDGES, desired_phase_differences
from stickinsect.errors import InvalidInputError, NonFiniteError


def brute_force_legs_down(r: F, n: int = 2000) -> tuple[int, int]:
    """Legs down at n sample instants of the ideal cycle, from the offsets alone."""
    P = 1 + r
    offsets = gait.steady_state_offsets(r)
    counts = []
    for k in range(n):
        u = F(k, n) * P
        counts.append(sum(((u + o) % P) < 1 for o in offsets))
    return min(counts), max(counts)


def test_thresholds_are_exact():
    th = gait.thresholds()
    assert th == gait.Thresholds(F(1, 9), True, F(3, 7), True)


@pytest.mark.parametrize(
    "r, expected",
    [
        (F(1, 10), (5, 6)),
        (F(1, 9), (5, 6)),  # windows of L1 and R3 touch: still five down
        (F(1, 9) + F(1, 10**9), (4, 6)),
        (F(1, 7), (4, 6)),  # below the thesis's 1/6, yet only four down at times
        (F(1, 6), (4, 6)),
        (F(1, 3), (4, 5)),
        (F(3, 7), (4, 5)),
        (F(3, 7) + F(1, 10**9), (3, 5)),
        (F(1, 2), (3, 5)),  # thesis 4.4.3 says "below 1/2 at least four": false on (3/7, 1/2]
        (F(1), (3, 3)),  # tripod
    ],
)
def test_legs_in_stance_range_at_key_ratios(r, expected):
    assert gait.legs_in_stance_range(r) == expected
    lo, hi = gait.legs_in_stance_range(float(r))
    assert isinstance(lo, int) and isinstance(hi, int)


def test_exact_range_agrees_with_dense_sampling_between_critical_ratios():
    cuts = [F(0)] + gait.critical_ratios() + [F(1)]
    for lo, hi in pairwise(cuts):
        r = (lo + hi) / 2
        assert gait.legs_in_stance_range(r) == brute_force_legs_down(r)


def test_property_fails_just_above_each_threshold_and_holds_below():
    th = gait.thresholds()
    for k, r_star in ((5, th.five), (4, th.four)):
        for r in np.linspace(0.001, float(r_star), 40):
            assert gait.legs_in_stance_range(r)[0] >= k
        assert gait.legs_in_stance_range(r_star + F(1, 10**6))[0] < k


@settings(max_examples=200, derandomize=True, database=None, deadline=None)
@given(r=st.fractions(min_value=F(1, 10**6), max_value=1, max_denominator=10**6))
def test_adjacent_legs_never_swing_together(r):
    """Section 2.2: adjacent ipsilateral and contralateral swings do not overlap, any r."""
    assert not gait.adjacent_swing_overlap(r)
    lo, _ = gait.legs_in_stance_range(r)
    assert lo >= 3  # hence at least three legs always down


def test_adjacent_legs_never_swing_together_at_critical_ratios():
    for r in gait.critical_ratios() + [F(1)]:
        assert not gait.adjacent_swing_overlap(r), r


def test_overlapping_pairs_are_the_non_adjacent_ones():
    assert gait.overlapping_pairs(F(1, 10)) == []
    assert gait.overlapping_pairs(F(1, 8)) == [(1, 6), (3, 4)]  # diagonal L1-R3, L3-R1
    assert gait.overlapping_pairs(F(1)) == [(1, 3), (1, 5), (2, 4), (2, 6), (3, 5), (4, 6)]


@pytest.mark.parametrize("r", [F(1, 10), F(1, 3), F(1, 2), F(7, 9), F(1)])
def test_duty_factor_and_swing_windows(r):
    assert gait.duty_factor(r) == 1 / (1 + r)
    for windows in gait.swing_windows(r):
        assert sum(b - a for a, b in windows) == r / (1 + r)
        assert all(0 <= a < b <= 1 for a, b in windows)
    # L1 touches down at s = 0, so its swing ends the cycle
    assert gait.swing_windows(r)[0] == ((1 / (1 + r), F(1)),)


def test_stance_pattern_samples():
    s, down = gait.stance_pattern(F(1, 3), n=300)
    assert down.shape == (300, 6) and s.shape == (300,)
    assert down.sum(axis=1).min() == 4 and down.sum(axis=1).max() == 5
    np.testing.assert_allclose(down.mean(axis=0), 0.75, atol=1 / 300)


def test_speed_fractions_of_thesis_4_4():
    """4.4: r = 1/10, 1/3, 1/2 are 2/11, 1/2, 2/3 of full speed: true of the stride
    frequency at fixed t_swing, not of the forward speed L r / t_swing (which gives r)."""
    for r, thesis in ((F(1, 10), F(2, 11)), (F(1, 3), F(1, 2)), (F(1, 2), F(2, 3))):
        fr = gait.speed_fractions(r)
        assert fr["stride_frequency"] == thesis
        assert fr["body"] == r != thesis


def test_legs_down_table_covers_zero_to_one():
    table = gait.legs_down_table()
    assert table[0][0] == 0 and table[-1][1] == 1
    assert all(a[1] == b[0] for a, b in pairwise(table))
    assert [row[1] for row in table] == [F(1, 9), F(1, 5), F(3, 11), F(3, 7), F(1)]


# --------------------------------------------------------------------------- histories
@pytest.mark.parametrize("r", [0.1, 1 / 3, 0.5, 1.0])
def test_recorded_cpg_history_matches_exact_analysis(r):
    pg = PatternGenerator(r=r)
    steps_per_cycle = 1000
    dt = pg.cycle_time / steps_per_cycle
    times, theta = pg.record(12 * pg.cycle_time, dt)
    stats = gait.analyse_history(times, theta, t_start=6 * pg.cycle_time)
    lo, hi = gait.legs_in_stance_range(r)
    # sampling can only miss short events, never invent any
    assert lo <= stats.legs_down_min and stats.legs_down_max <= hi
    if r != 1.0:  # at r = 1 legs lift and land at the same instant: not resolvable by sampling
        assert (stats.legs_down_min, stats.legs_down_max) == (lo, hi)
    np.testing.assert_allclose(stats.duty_factor, float(gait.duty_factor(r)), atol=3 / steps_per_cycle)
    assert not stats.adjacent_swing_overlap or max(stats.adjacent_overlap_time.values()) <= 2 * dt
    np.testing.assert_allclose(stats.cycle_period, pg.cycle_time, rtol=1e-3)
    expected = desired_phase_differences(r) / (1 + r)
    err = (stats.phase_differences - expected + 0.5) % 1 - 0.5
    np.testing.assert_allclose(err, 0, atol=3 / steps_per_cycle)


def test_history_from_stance_flags_and_overlap_detection():
    s, down = gait.stance_pattern(F(1, 2), n=400)
    times = np.concatenate([s, s + 1, s + 2])
    flags = np.concatenate([down, down, down])
    stats = gait.analyse_history(times, stance=flags)
    assert (stats.legs_down_min, stats.legs_down_max) == (3, 5)
    assert not stats.adjacent_swing_overlap
    # make L1 and L2 swing together for 0.1 s
    flags = flags.copy()
    flags[(times > 0.2) & (times <= 0.3), 0:2] = False
    stats = gait.analyse_history(times, stance=flags)
    assert stats.adjacent_swing_overlap
    assert stats.adjacent_overlap_time[(1, 2)] == pytest.approx(0.1, abs=2 / 400)
    assert stats.adjacent_overlap_time[(4, 5)] == 0.0


def test_history_bad_input():
    t = np.linspace(0, 1, 11)
    with pytest.raises(InvalidInputError):
        gait.analyse_history(t)
    with pytest.raises(InvalidInputError):
        gait.analyse_history(t, np.zeros((10, 6)))
    with pytest.raises(InvalidInputError):
        gait.analyse_history(t[::-1], np.zeros((11, 6)))
    with pytest.raises(NonFiniteError):
        gait.analyse_history(t, np.full((11, 6), np.nan))


@pytest.mark.parametrize("r", [0, -0.5, 1.5, float("nan"), "fast"])
def test_bad_r(r):
    with pytest.raises(InvalidInputError):
        gait.legs_in_stance_range(r)


def test_edges_and_adjacent_pairs_agree():
    assert sorted(gait.ADJACENT_PAIRS) == sorted((min(e), max(e)) for e in EDGES)
