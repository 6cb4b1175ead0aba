"""The feedback gaits' deadlock and support checks (control/gait/watchdog.py)."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.control.gait.watchdog import GaitWatchdog
from stickinsect.errors import InvalidInputError

NONE, ONE = np.zeros(6, bool), np.eye(6, dtype=bool)[0]
FOUR = np.array([True, True, True, True, False, False])


def test_no_swing_for_longer_than_the_bound_is_a_deadlock():
    dog = GaitWatchdog(deadlock_time=0.05, support_time=1.0)
    for _ in range(49):
        assert dog.update(1e-3, NONE, FOUR) is None
    assert dog.update(1e-3, ONE, FOUR) is None  # a swing resets the timer
    for _ in range(51):
        reason = dog.update(1e-3, NONE, FOUR)
    assert reason.startswith("gait deadlock") and "0.050 s" in reason
    assert dog.update(1e-3, ONE, FOUR) == reason  # kept


def test_fewer_than_three_carrying_feet_for_longer_than_the_bound_is_lost_support():
    dog = GaitWatchdog(deadlock_time=1.0, support_time=0.01)
    two = np.array([True, True, False, False, False, False])
    for _ in range(9):
        assert dog.update(1e-3, ONE, two) is None
    assert dog.update(1e-3, ONE, FOUR) is None  # three or more: the timer resets
    for _ in range(11):
        reason = dog.update(1e-3, ONE, two)
    assert "gait lost support: 2 feet" in reason
    dog.reset()
    assert dog.failure is None


def test_bounds_are_checked():
    with pytest.raises(InvalidInputError):
        GaitWatchdog(0.0, 1.0)
    with pytest.raises(InvalidInputError):
        GaitWatchdog(1.0, float("nan"))


def test_the_watchdog_reads_the_simulations_support_share_the_metrics_one():
    from stickinsect.sim import Simulation, SimulationConfig

    simulation = Simulation(SimulationConfig(gait="rules", support_load_share=0.2, duration=0.01))
    assert simulation.controller.support_load_share == 0.2
    simulation.set_parameters(support_load_share=0.1)
    assert simulation.controller.support_load_share == 0.1
    assert SimulationConfig().support_load_share == 0.05
