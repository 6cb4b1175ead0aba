"""The thesis's oscillators closed by reflexes (control/gait/hybrid.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gait_senses import FOOT_LOAD, LOAD_THRESHOLD, ROBOT, constructed
from stickinsect.control import ControllerConfig, PatternGenerator
from stickinsect.control.footpath import FootPath
from stickinsect.control.gait import GAIT_GENERATORS
from stickinsect.control.gait.hybrid import Reflexes, ReflexOscillators
from stickinsect.errors import InvalidInputError, NonFiniteError

L, H = 12e-3, 4e-3
PATH = FootPath.from_robot(ROBOT)
R = 1 / 3
DT = 1e-4


def _hybrid(phases, **reflexes) -> ReflexOscillators:
    return ReflexOscillators(PatternGenerator(r=R, theta0=phases), lift_height=H, reflexes=Reflexes(**reflexes))


def _desired(hybrid):
    theta, rates = hybrid.phases_and_rates()
    return PATH.desired(theta, rates, hybrid.path_offsets())[0]


def test_registered_from_the_schema_around_the_cpg():
    config = ControllerConfig(gait="hybrid", hybrid_stumble_lift=1e-3)
    hybrid = GAIT_GENERATORS["hybrid"](config, 6)
    assert isinstance(hybrid.oscillators, PatternGenerator) and hybrid.reflexes.stumble_lift == 1e-3
    assert hybrid.senses and hybrid.steady_phases([0.25]).shape == (1, 6)


def test_without_events_the_phases_are_the_oscillators():
    phases = [0.5, 0.25, 0.1, 0.1, 0.75, 0.5]
    hybrid, cpg = _hybrid(phases), PatternGenerator(r=R, theta0=phases)
    for _ in range(50):
        hybrid.step(DT, constructed(np.zeros(6)))
        cpg.step(DT)
    assert np.array_equal(hybrid.phases, cpg.phases)
    assert hybrid.path_offsets().lift == (0.0,) * 6


def test_load_gate_holds_a_leg_while_the_others_cannot_carry_and_releases_it():
    phases = [1.0 - 1e-7, 0.3, 0.3, 1.3, 1.3, 0.3]  # L1 at its stance's end; R1 and R2 swing
    hybrid = _hybrid(phases)
    # L2, L3, R3 carry: a line of three on two sides... but L1 leaving leaves only three,
    # and the centre of mass sits far in front of them: it must wait.
    contact = [True, True, True, False, False, True]
    hybrid.step(DT, constructed(np.zeros(6), in_contact=contact, centre_of_mass=(0.03, 0.0, 0.0)))
    assert hybrid.phases[0] < 1.0 and hybrid.signals()["gated"][0] == 1.0
    assert hybrid.phases_and_rates()[1][0] == 0.0  # its foot is held still
    for _ in range(5):
        hybrid.step(DT, constructed(np.zeros(6), in_contact=contact, centre_of_mass=(0.03, 0.0, 0.0)))
    assert hybrid.phases[0] < 1.0
    # The centre of mass among the three others' feet: it lifts.
    among = constructed(np.zeros(6)).feet[[1, 2, 5]].mean(axis=0)
    hybrid.step(DT, constructed(np.zeros(6), in_contact=contact, centre_of_mass=among))
    assert hybrid.phases[0] >= 1.0 and hybrid.signals()["gated"][0] == 0.0


def test_load_gate_needs_three_other_carrying_feet():
    hybrid = _hybrid([1.0 - 1e-7, 0.3, 1.3, 1.3, 0.3, 1.3])  # only L2 and R2 carry besides L1
    hybrid.step(DT, constructed(np.zeros(6), in_contact=[True, True, False, False, True, False]))
    assert hybrid.phases[0] < 1.0


def test_a_stumble_lifts_higher_and_retries_without_lowering_the_foot():
    hybrid = _hybrid([0.3, 0.3, 0.3, 0.3, 1.4, 0.3])  # R2 in mid swing
    before = _desired(hybrid)
    hybrid.step(DT, constructed(np.zeros(6), obstructed=[False] * 4 + [True, False]))
    after = _desired(hybrid)
    assert hybrid.signals()["stumbles"][4] == 1.0 and hybrid.stumbles == 1
    assert hybrid.path_offsets().lift[4] == pytest.approx(2e-3)
    # Set back by the retreat, 0.2, but not below where the higher swing is as high as before.
    lowest = 1.0 + math.asin(H * math.sin(math.pi * 0.4) / (H + 2e-3)) / math.pi
    assert hybrid.phases[4] == pytest.approx(max(1.2, lowest), abs=1e-3) and lowest > 1.2
    assert after[4, 0] < before[4, 0]  # the foot goes back ...
    assert after[4, 2] >= before[4, 2]  # ... and not lower
    # Still obstructed at the same point of the swing: no second response (it is retrying).
    hybrid.step(DT, constructed(np.zeros(6), obstructed=[False] * 4 + [True, False]))
    assert hybrid.stumbles == 1
    # Past the point and obstructed again: higher again, up to the bound.
    while hybrid.phases[4] < 1.45:
        hybrid.step(1e-3, constructed(np.zeros(6)))
    for _ in range(4):
        hybrid.step(DT, constructed(np.zeros(6), obstructed=[False] * 4 + [True, False]))
        while hybrid.phases[4] < 1.45:
            hybrid.step(1e-3, constructed(np.zeros(6)))
    assert hybrid.path_offsets().lift[4] == pytest.approx(6e-3)


def test_a_stumble_late_in_the_swing_keeps_the_height_too():
    hybrid = _hybrid([0.3, 0.3, 0.3, 0.3, 1.75, 0.3])
    before = _desired(hybrid)
    hybrid.step(DT, constructed(np.zeros(6), obstructed=[False] * 4 + [True, False]))
    assert _desired(hybrid)[4, 2] >= before[4, 2]


def test_a_foot_without_ground_at_its_swings_end_reaches_down_and_forward():
    hybrid = _hybrid([0.3, 0.3, 0.3, 0.3, 0.3, 2.0 - 1e-6])
    airborne = [True] * 5 + [False]
    start = _desired(hybrid)
    for _ in range(100):
        hybrid.step(DT, constructed(np.zeros(6), in_contact=airborne))
    assert hybrid.phases[5] > 1.9 and hybrid.signals()["searching"][5] == 1.0
    assert hybrid.path_offsets().depth[5] == pytest.approx(100 * DT * 16e-3)
    reached = _desired(hybrid)
    assert reached[5, 2] < start[5, 2] and reached[5, 0] > start[5, 0]
    # The bounds.
    for _ in range(10000):
        hybrid.step(DT, constructed(np.zeros(6), in_contact=airborne))
        if hybrid.phases[5] < 1.0:
            break
    assert hybrid.phases[5] < 1.0  # gave up at the bounds: the stance starts
    assert hybrid.path_offsets().depth[5] == pytest.approx(6e-3) and hybrid.path_offsets().aep[5] == pytest.approx(3e-3)


def test_a_search_ends_at_the_touchdown_with_the_stance_starting_there():
    hybrid = _hybrid([0.3, 0.3, 0.3, 0.3, 0.3, 2.0 - 1e-6])
    for _ in range(50):
        hybrid.step(DT, constructed(np.zeros(6), in_contact=[True] * 5 + [False]))
    before = _desired(hybrid)
    hybrid.step(DT, constructed(np.zeros(6)))  # touchdown
    assert hybrid.phases[5] < 0.01 and hybrid.signals()["searching"][5] == 0.0
    assert np.abs(_desired(hybrid)[5] - before[5]).max() < 1e-5  # no jump (the stance's own advance)


def test_deterministic():
    runs = []
    for _ in range(2):
        hybrid = _hybrid([0.5, 0.25, 0.1, 0.1, 0.75, 0.5])
        for k in range(2000):
            theta = hybrid.phases
            hybrid.step(
                1e-3,
                constructed(np.zeros(6), in_contact=theta < 1.0, obstructed=np.abs(theta - 1.4) < 0.01, time=k * 1e-3),
            )
        runs.append((hybrid.phases, hybrid.path_offsets()))
    assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]


def test_needs_the_senses_and_checks_its_parameters():
    with pytest.raises(InvalidInputError):
        _hybrid(None).step(DT, {"in_contact": np.ones(6, bool)})
    with pytest.raises(InvalidInputError):
        Reflexes(stumble_lift=3e-3, stumble_max_lift=2e-3)
    with pytest.raises(NonFiniteError, match="reflex parameter search_depth must be finite, got nan"):
        Reflexes(search_depth=math.nan)
    with pytest.raises(InvalidInputError, match="reflex parameter gate_margin must be a real number"):
        Reflexes(gate_margin="wide")
    with pytest.raises(InvalidInputError):
        ReflexOscillators(object())


def test_a_gate_that_never_opens_ends_in_a_named_deadlock():
    hybrid = ReflexOscillators(PatternGenerator(r=R), lift_height=H, deadlock_cycles=0.5)
    hybrid.reset(np.full(6, 0.9))
    hybrid.oscillators.gains = 1e-9  # (nearly) uncoupled: all reach their stance's end together
    for _ in range(int(math.ceil(0.8 * hybrid.oscillators.cycle_time / 1e-3))):
        hybrid.step(1e-3, constructed(np.zeros(6), in_contact=[True] * 6, centre_of_mass=(0.05, 0.0, 0.0)))
    assert hybrid.failure() is not None and hybrid.failure().startswith("gait deadlock")


def test_support_is_counted_by_load_not_by_the_stance_flag():
    hybrid = _hybrid([0.5, 0.25, 0.1, 0.1, 0.75, 0.5])
    hybrid.watchdog.support_time = 0.01
    loads = np.array([FOOT_LOAD, FOOT_LOAD] + [0.5 * LOAD_THRESHOLD] * 4)  # all stance, two loaded
    for _ in range(200):
        hybrid.step(DT, constructed(np.zeros(6), loads=loads))
    assert "gait lost support: 2 feet" in hybrid.failure()


@pytest.mark.long
def test_walks_at_the_path_speed_on_flat_ground():
    """``stickinsect run --gait hybrid --r 0.33 --duration 10``: within 5 % of L r / t_swing."""
    from stickinsect.sim import SimulationConfig, simulate

    result = simulate(SimulationConfig(duration=10.0).replace(gait="hybrid", r=0.33))
    assert not result.fell, result.fall_reason
    assert abs(result.metrics["mean_forward_speed"] / result.path_speed - 1.0) < 0.05
