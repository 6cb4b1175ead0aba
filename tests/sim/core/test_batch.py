"""The core's pool of threads for batched walks (sim/core/src/sim/batch.cpp, bind/batch.cpp): every
walk runs once per round whatever the number of threads, a walk's error stays with it, and bad
rounds are refused. Results against runs alone: tests/sim/test_batch.py."""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap

import pytest

from stickinsect.errors import InvalidInputError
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
    with pytest.raises(InvalidInputError, match="buffers 1 are another walk's in the batch"):
        pool.run(walks, [buffers[0], buffers[0]], 1, [10, 10], [0, 0])


def test_a_thread_that_cannot_start_raises_and_stops_the_started_ones():
    """Issue 26, D2: under an address-space limit, Batch(threads=1000) hung in
    pthread_cond_destroy (the started threads still waited on the pool's condition). Now the
    failure raises, the started threads are joined, and the process goes on."""
    code = textwrap.dedent(
        """
        import re, resource
        from stickinsect.errors import StickInsectError
        from stickinsect.sim.core import _core

        status = open("/proc/self/status").read()
        size = int(re.search(r"VmSize:\\s+(\\d+) kB", status).group(1)) * 1024
        # 200 MB more: room for a few dozen 8 MB thread stacks, not for 1000
        resource.setrlimit(resource.RLIMIT_AS, (size + 200 * 2**20, resource.RLIM_INFINITY))
        try:
            _core.Batch(1000)
            print("started all")
        except StickInsectError as error:
            print(type(error).__name__, error)
        print("threads", _core.Batch(2).threads)
        """
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
    first, second = done.stdout.splitlines()
    assert re.fullmatch(
        r"StickInsectError thread (\d+) of 1000 could not be started \(.+\); the (\d+) started were stopped", first
    ), first
    started = int(re.search(r"the (\d+) started", first).group(1))
    assert int(re.search(r"thread (\d+)", first).group(1)) == started + 2  # the caller is thread 1
    assert second == "threads 2"


def test_the_pool_size_is_bounded():
    with pytest.raises(InvalidInputError, match=r"threads must be in \[1, 1024\], got 1025"):
        _core.Batch(1025)
    with pytest.raises(InvalidInputError, match=r"threads must be in \[1, 1024\], got -5"):
        _core.Batch(-5)
