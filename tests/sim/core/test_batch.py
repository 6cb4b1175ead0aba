"""The core's pool of threads for batched walks (sim/core/src/batch.cpp, bind_batch.cpp): every
walk runs once per round whatever the number of threads, a walk's error stays with it, and bad
rounds are refused. Results against runs alone: tests/sim/test_batch.py."""

from __future__ import annotations

import pytest

from stickinsect.insect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.core import _core
from stickinsect.sim.simulation import Simulation


def _walks(n: int, duration: float = 0.02):
    simulations = [Simulation(SimulationConfig(duration=duration, seed=k)) for k in range(n)]
    runs = [s.begin_run() for s in simulations]
    return [s.core_walk(r).native for s, r in zip(simulations, runs, strict=True)], runs


@pytest.mark.parametrize("threads", [1, 2, 5])
def test_every_walk_runs_its_samples_once_per_round(threads):
    walks, runs = _walks(7)
    pool = _core.Batch(threads)
    assert pool.threads == threads
    failed = pool.run(walks, [r.history.buffers for r in runs], 2, [r.n_steps for r in runs], [0] * 7)
    assert failed == [] and [w.row for w in walks] == [2] * 7 and not any(w.finished for w in walks)
    pool.run(walks, [r.history.buffers for r in runs], 100, [r.n_steps for r in runs], [0] * 7)
    assert all(w.finished and w.step == r.n_steps for w, r in zip(walks, runs, strict=True))


def test_bad_rounds_are_refused():
    walks, runs = _walks(2)
    pool = _core.Batch(2)
    buffers = [r.history.buffers for r in runs]
    with pytest.raises(InvalidInputError, match="threads"):
        _core.Batch(0)
    with pytest.raises(InvalidInputError, match="appears twice"):
        pool.run([walks[0], walks[0]], buffers, 1, [10, 10], [0, 0])
    with pytest.raises(InvalidInputError, match="n_steps must have one entry per walk"):
        pool.run(walks, buffers, 1, [10], [0, 0])
    with pytest.raises(InvalidInputError, match="raised no error"):
        pool.raise_error(0)
