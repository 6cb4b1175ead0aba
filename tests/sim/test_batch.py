"""Batched worlds (sim/batch.py): N configurations stepped together on the core's threads give
each the result it gives alone, bit for bit, in order; a world that falls or fails ends so
without stopping the others; a configuration for the Python backend runs there."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from limp_insect import LIMP
from stickinsect.errors import InvalidInputError
from stickinsect.sim import Batch, simulate_many
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.simulation import simulate

C = SimulationConfig
#: Limp legs and no height feedback: the body sinks and falls (test_simulation's fall), the
#: leg damping setting how soon.


def _assert_identical(alone, batched) -> None:
    """Every field of the two results equal, bit for bit, but the wall time (and the rate from it)."""
    for field in dataclasses.fields(alone):
        name = field.name
        if name in ("wall_time_s", "metrics"):
            continue
        a, b = getattr(alone, name), getattr(batched, name)
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=name)
            assert a.dtype == b.dtype, name
        else:
            assert a == b, name
    timed = {"steps_per_second", "real_time_factor", "wall_time_s"}
    for key, value in alone.metrics.items():
        if key not in timed:
            assert batched.metrics[key] == value or (value != value and batched.metrics[key] != batched.metrics[key]), (
                key
            )


@pytest.fixture(scope="module")
def configs():
    return [
        C(duration=0.15),
        C(duration=0.1, seed=3).replace(method="qp"),
        C(duration=0.4).replace(**LIMP),  # falls
        C(duration=0.4).replace(**(LIMP | {"leg_kd": 20.0})),  # falls later
        C(duration=0.12, push_force=2e-3, push_time=0.02, push_duration=0.05),
        C(duration=0.05, backend="python"),  # the Python backend, in the calling thread
    ]


@pytest.mark.parametrize("threads", [1, 2])
def test_each_world_is_its_run_alone_bit_for_bit(configs, threads):
    batched = simulate_many(configs, threads=threads)
    assert len(batched) == len(configs)
    for config, result in zip(configs, batched, strict=True):
        _assert_identical(simulate(config), result)


def test_worlds_fall_at_different_times_and_the_others_finish(configs):
    results = simulate_many(configs, threads=2)
    fallen = [r for r in results if r.fell]
    assert len(fallen) == 2 and all("too low" in r.fall_reason for r in fallen)
    assert fallen[0].time[-1] < fallen[1].time[-1]  # the damped legs hold a little longer
    for config, result in zip(configs, results, strict=True):
        if not result.fell:
            assert result.time[-1] == pytest.approx(config.duration)


def test_a_python_backend_world_says_so(configs):
    results = simulate_many(configs[-2:], threads=2)
    assert results[0].config.backend == "core" and results[0].backend_reason is None
    assert results[1].config.backend == "python" and results[1].backend_reason == "backend 'python' asked for"


def test_a_world_whose_numerics_fail_ends_with_the_reason_and_the_others_finish():
    # A 10 ms step is far beyond the stiff leg gains' stability: between samples a leg is driven
    # straight and its Jacobian turns singular (the core raises SingularJacobianError mid-run).
    failing = C(duration=0.5, dt=1e-2, record_interval=5e-2)
    alone = simulate(failing)
    assert alone.fell and "singular" in alone.fall_reason
    fine = C(duration=0.05)
    results = simulate_many([fine, failing, fine], threads=2)
    _assert_identical(alone, results[1])
    assert not results[0].fell and not results[2].fell
    _assert_identical(results[0], results[2])


def test_incremental_steps_are_the_whole_run():
    config = C(duration=0.1)
    batch = Batch([config, config.replace(seed=1)], threads=2)
    times = []
    while states := batch.advance(3):
        times.append([states[i]["time"].item() for i in sorted(states)])
    assert times[0] == pytest.approx([0.01, 0.01])  # three samples: 0, 5 and 10 ms
    assert len(times) == 7  # 21 samples (0 to 100 ms) in threes
    assert all(batch.finished(i) for i in range(2))
    _assert_identical(simulate(config), batch.result(0))
    _assert_identical(simulate(config.replace(seed=1)), batch.result(1))


def test_a_world_can_be_reset_alone():
    config = C(duration=0.05)
    batch = Batch([config, config], threads=1)
    batch.advance(2)
    batch.reset(1, config.replace(seed=2))
    assert batch.latest(0)["time"] == pytest.approx(0.005)
    results = batch.results()
    _assert_identical(simulate(config), results[0])
    _assert_identical(simulate(config.replace(seed=2)), results[1])


def test_bad_arguments_raise_the_projects_error():
    with pytest.raises(InvalidInputError, match="threads"):
        Batch([C()], threads=0)
    with pytest.raises(InvalidInputError, match="configuration 1 must be a SimulationConfig, got dict"):
        Batch([C(duration=0.1), {"duration": 0.1}], threads=1)
    with pytest.raises(InvalidInputError, match="samples"):
        Batch([C(duration=0.1)]).advance(0)


def test_latest_before_any_sample_is_refused_not_uninitialised_memory():
    """Issue 26, D10: latest(0) before advance read an empty buffer's row -1 (time 6.9e-310)."""
    batch = Batch([C(duration=0.02)], threads=1)
    with pytest.raises(InvalidInputError, match=r"world 0 has recorded no sample yet: advance\(\) first"):
        batch.latest(0)
    batch.advance(1)
    assert batch.latest(0)["time"] == 0.0


def test_advance_names_the_limit_and_refuses_indices_of_no_world():
    """Issue 26, D10: advance(2**31) raised nanobind's TypeError and advance(1, [-1]) stepped the
    last world. A count up to the limit runs the worlds to their end."""
    config = C(duration=0.02)
    batch = Batch([config, config.replace(seed=1)], threads=1)
    limit = r"samples must be an integer in \[1, 9223372036854775807\], got 9223372036854775808"
    with pytest.raises(InvalidInputError, match=limit):
        batch.advance(2**63)
    for indices, message in (([-1], r"\[0, 1\], got -1"), ([2], r"\[0, 1\], got 2"), ([0, 0], "distinct")):
        with pytest.raises(InvalidInputError, match=message):
            batch.advance(1, indices)
    with pytest.raises(InvalidInputError, match=r"world index must be an integer in \[0, 1\], got 5"):
        batch.latest(5)
    assert batch.advance(2**31, [1]).keys() == {1} and batch.finished(1) and not batch.finished(0)
    _assert_identical(simulate(config.replace(seed=1)), batch.result(1))


def test_threads_above_the_cores_bound_are_refused():
    with pytest.raises(InvalidInputError, match=r"threads must be an integer in \[1, 1024\], got 2000"):
        Batch([C()], threads=2000)
