"""``stickinsect push-test`` (sim.experiments.push_test): trials, robust limit, table."""

from __future__ import annotations

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim import SimulationConfig, simulate
from stickinsect.sim.experiments.push_test import PushTrial, push_table, push_trials, robust_limit


def _trial(method, force, time, fell):
    return PushTrial(method, force, time, fell, "body too tilted" if fell else None)


def test_robust_limit_is_the_last_force_before_any_fall():
    trials = [
        _trial("qp", 0.1, 1.0, False),
        _trial("qp", 0.1, 1.2, False),
        _trial("qp", 0.2, 1.0, False),
        _trial("qp", 0.2, 1.2, True),  # one phase fails at 0.2
        _trial("qp", 0.3, 1.0, False),
        _trial("qp", 0.3, 1.2, False),  # non-monotone: not counted
        _trial("svd", 0.1, 1.0, True),
        _trial("svd", 0.1, 1.2, False),
    ]
    assert robust_limit(trials, "qp") == 0.1
    assert robust_limit(trials, "svd") == 0.0
    table = push_table(trials, SimulationConfig(), weight=0.01)
    assert "| 200 | 20.0 | 1/2 |" in table
    assert "| robust limit (mN) | | 100 | 0 |" in table
    assert "body too tilted" in table


def test_a_trial_is_the_walk_simulate_gives(ray_cluster):
    """Each trial is the deterministic run of its configuration with the push set."""
    config = SimulationConfig(record_interval=1e-3)
    (trial,) = push_trials(config, methods=("svd",), forces=(0.02,), push_times=(0.02,), settle=0.03)
    direct = simulate(config.replace(push_force=0.02, push_time=0.02, duration=0.02 + config.push_duration + 0.03))
    assert trial.fell == direct.fell and trial.method == "svd" and trial.force == 0.02


@pytest.mark.parametrize("kwargs", [{"forces": (0.0,)}, {"push_times": (-1.0,)}, {"settle": 0.0}])
def test_bad_trial_settings_are_refused(kwargs):
    with pytest.raises(InvalidInputError):
        push_trials(SimulationConfig(), **kwargs)
