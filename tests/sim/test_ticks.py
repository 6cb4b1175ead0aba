"""A run's tick (Simulation.run): called at least every TICK_SECONDS of wall time between
samples, on both backends, without changing the run (issue 26, D5), and summaries that stay
strict JSON when a metric is undefined."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stickinsect.sim.cli.main import main
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.simulation import Simulation

#: A run with a single sample after its start: without ticks nothing could act for its whole length.
SPARSE = SimulationConfig(duration=1.0, record_interval=1.0)


@pytest.mark.parametrize("backend", ["core", "python"])
def test_a_tick_can_stop_a_run_between_two_samples(backend):
    ticks = []

    def tick(simulation: Simulation) -> None:
        ticks.append(simulation.time)
        simulation.stop("tick")

    result = Simulation(SPARSE.replace(backend=backend)).run(duration=1.0 if backend == "core" else 0.2, tick=tick)
    assert result.config.backend == backend
    assert result.stopped and result.stop_reason == "tick"
    assert len(ticks) == 1 and 0.0 < ticks[0] < result.config.duration
    assert len(result.time) == 1  # stopped before the next sample was due


def test_ticks_do_not_change_the_run():
    """A pause at a tick is between two steps: the run is the same, bit for bit."""
    config = SimulationConfig(duration=2.0, record_interval=1.0)
    plain = Simulation(config).run()
    ticked = []
    with_ticks = Simulation(config).run(tick=lambda simulation: ticked.append(simulation.time))
    assert ticked  # 10,000 steps between two samples take longer than a tick (50 ms) even on the core
    for name in ("time", "q", "v", "phases", "contact_forces"):
        np.testing.assert_array_equal(getattr(with_ticks, name), getattr(plain, name), err_msg=name)


def _refuse_constant(name: str) -> None:
    raise AssertionError(f"{name} in a summary is not JSON")


def test_a_summary_with_undefined_metrics_is_strict_json(tmp_path, capsys):
    """Issue 26, D5: `run --record-interval` longer than the run recorded one sample, and the
    summary held bare NaN (not JSON); an undefined number is null."""
    summary = tmp_path / "summary.json"
    code = main(["run", "--quiet", "--duration", "0.05", "--record-interval", "1", "--summary", str(summary)])
    assert code == 0
    values = json.loads(summary.read_text(encoding="utf-8"), parse_constant=_refuse_constant)
    assert values["mean_forward_speed"] is None and values["duration_s"] == 0.0
