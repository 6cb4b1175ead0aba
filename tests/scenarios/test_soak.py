"""A soak test (issue 16): ten minutes of simulated walking on the compiled core, with the
process's memory held to what the run's history needs."""

from __future__ import annotations

import gc
import os

import pytest

from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.simulation import Simulation


def _resident_bytes() -> int:
    """This process's resident set size (Linux's /proc/self/statm)."""
    with open("/proc/self/statm", encoding="ascii") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@pytest.mark.long
def test_a_ten_minute_walk_keeps_walking_and_its_memory_bounded():
    simulation = Simulation(SimulationConfig(duration=600.0))
    simulation.run(0.01)  # every import and allocation of a first run made
    gc.collect()
    before = _resident_bytes()
    result = simulation.run(600.0)
    gc.collect()
    growth = _resident_bytes() - before
    history = sum(value.nbytes for value in vars(result).values() if hasattr(value, "nbytes"))
    print(
        f"10-minute walk: {result.steps} steps in {result.wall_time_s:.0f} s on {result.config.backend}; "
        f"RSS growth {growth / 2**20:.1f} MiB, of which the result's arrays {history / 2**20:.1f} MiB"
    )
    assert result.config.backend == "core"
    assert not result.fell, result.fall_reason
    assert result.time[-1] - result.time[0] == pytest.approx(600.0)
    # Beyond the result's own arrays, at most 32 MiB (allocator slack): nothing grows per step.
    assert growth - history < 32 * 2**20
