"""The table of metrics: the summary's metrics are its rows, over the one second-half window."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.sim import Simulation, SimulationConfig
from stickinsect.sim import metrics as metrics_module
from stickinsect.sim.metrics import METRICS, Metric, run_metrics, second_half, second_half_start


@pytest.fixture(scope="module")
def result():
    return Simulation(SimulationConfig(duration=0.4)).run()


def test_second_half_window():
    t = np.arange(11) * 0.1
    np.testing.assert_array_equal(second_half(t), t >= 0.5)
    assert second_half(np.zeros(0)).shape == (0,)
    assert second_half_start(4000) == 2000 and second_half_start(3) == 1


def test_summary_metrics_are_the_tables_rows(result):
    summary = result.summary()
    assert set(summary) == {"config"} | {metric.name for metric in METRICS}
    assert list(result.metrics) == [metric.name for metric in METRICS]


def test_windowed_metrics_by_hand(result):
    """Mean forward speed is the body's x displacement over the second half's time; the
    height error is measured from H_B; the angles are the largest |yaw|, |pitch|, |roll|."""
    half = result.time >= 0.5 * result.time[-1]
    x, t = result.q[half, 0], result.time[half]
    assert result.metrics["mean_forward_speed"] == (x[-1] - x[0]) / (t[-1] - t[0])
    error = result.q[half, 2] - result.desired_body_height
    assert result.metrics["height_rms_error"] == pytest.approx(math.sqrt(np.mean(error**2)), rel=1e-15)
    for column, name in enumerate(("max_abs_yaw", "max_abs_pitch", "max_abs_roll")):
        assert result.metrics[name] == np.abs(result.euler_zyx[half, column]).max()
    assert result.metrics["steps_per_second"] == pytest.approx(result.steps / result.wall_time_s)


def test_windowed_metrics_are_nan_without_two_samples(result):
    short = Simulation(SimulationConfig(duration=1e-4, record_interval=1e-4)).run()
    assert len(short.time) == 2 and int(second_half(short.time).sum()) == 1
    for metric in METRICS:
        if metric.windowed:
            assert math.isnan(short.metrics[metric.name]), metric.name
    assert short.metrics["steps"] == 1


def test_a_new_metric_is_one_row(result, monkeypatch):
    row = Metric("final_x", "m", "body x at the end", lambda r, window: float(r.q[-1, 0]))
    monkeypatch.setattr(metrics_module, "METRICS", METRICS + (row,))
    assert run_metrics(result)["final_x"] == result.q[-1, 0]


def test_loaded_feet_are_read_from_the_contact_forces(result):
    """A foot carries the body when the ground's upward force on it is at least
    support_load_share of the weight m g: the same rule for every generator."""
    from stickinsect.insect import load
    from stickinsect.sim.metrics import loaded_feet

    robot = load()
    assert result.body_weight == pytest.approx(robot.total_mass * 9.81, rel=1e-12)
    threshold = result.config.support_load_share * result.body_weight
    np.testing.assert_array_equal(loaded_feet(result), result.contact_forces[:, :, 2] >= threshold)
    half = second_half(result.time)
    counts = loaded_feet(result)[half].sum(axis=1)
    assert result.metrics["min_loaded_feet"] == counts.min()
    assert result.metrics["under_three_loaded_share"] == np.mean(counts < 3)


def test_longest_stretch_under_three_loaded_feet_by_hand(result):
    """Three samples short of support in a row, then one, then two: the longest is three
    record intervals; a share of 1 makes every foot count as unloaded."""
    import dataclasses

    forces = np.zeros_like(result.contact_forces)
    forces[:, :3, 2] = 0.5 * result.body_weight  # three feet carry everywhere
    half = np.flatnonzero(second_half(result.time))
    short = (0, 1, 2, 4, 6, 7)  # offsets in the window with only two feet carrying
    for offset in short:
        forces[half[offset], 2, 2] = 0.0
    shorted = dataclasses.replace(result, contact_forces=forces)
    metrics = run_metrics(shorted)
    assert metrics["min_loaded_feet"] == 2
    assert metrics["longest_under_three_loaded_s"] == pytest.approx(3 * result.config.record_interval)
    assert metrics["under_three_loaded_share"] == pytest.approx(len(short) / len(half))
    everything = dataclasses.replace(shorted, config=result.config.replace(support_load_share=1.0))
    assert run_metrics(everything)["min_loaded_feet"] == 0
