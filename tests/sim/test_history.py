"""The table of recorded quantities: the buffers, the result's arrays and the recorder's
samples all follow it, in the frames and units it states."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.sim import Simulation, SimulationConfig
from stickinsect.sim.derived import euler_zyx, quaternion_matrices, world_to_body
from stickinsect.sim.history import RECORDED, RECORDER_FIELDS, robot_sizes
from stickinsect.sim.viz.samples import SAMPLE_FIELDS


class ListRecorder:
    """A recorder that keeps every sample it is given."""

    def __init__(self) -> None:
        self.samples: list[dict] = []
        self.flushes = 0

    def append(self, **sample) -> None:
        self.samples.append({name: np.array(value) for name, value in sample.items()})

    def flush(self) -> None:
        self.flushes += 1


@pytest.fixture(scope="module")
def recorded_run():
    recorder = ListRecorder()
    simulation = Simulation(
        SimulationConfig(duration=0.6, push_force=0.01, push_time=0.1, push_duration=0.1), recorder=recorder
    )
    return simulation, simulation.run(), recorder


def test_result_arrays_have_the_tables_shapes_and_dtypes(recorded_run):
    simulation, result, _ = recorded_run
    sizes = robot_sizes(simulation.robot)
    samples = len(result.time)
    assert samples == round(0.6 / result.config.record_interval) + 1
    for quantity in RECORDED:
        array = getattr(result, quantity.name)
        assert array.shape == (samples, *quantity.sample_shape(sizes)), quantity.name
        assert array.dtype == np.dtype(quantity.dtype), quantity.name


def test_recorder_gets_the_recorded_fields_of_every_sample(recorded_run):
    _, result, recorder = recorded_run
    assert len(recorder.samples) == len(result.time)
    assert recorder.flushes >= 2  # about every half second, and at the end
    for k in (0, len(result.time) // 2, len(result.time) - 1):
        sample = recorder.samples[k]
        assert tuple(sample) == RECORDER_FIELDS
        for name in RECORDER_FIELDS:
            np.testing.assert_array_equal(sample[name], getattr(result, name)[k])
    assert set(RECORDER_FIELDS) <= set(SAMPLE_FIELDS)  # a recording takes every one


def test_frames_of_the_table_agree(recorded_run):
    """Body-frame feet are R^T (p - r) of the world ones; the ZYX angles are the quaternion's (A.1)."""
    _, result, _ = recorded_run
    R = quaternion_matrices(result.q[:, 3:7])
    body = world_to_body(result.foot_positions, result.q[:, :3], R)
    np.testing.assert_allclose(result.foot_positions_body, body, atol=1e-12)
    np.testing.assert_allclose(result.euler_zyx, euler_zyx(R), atol=1e-12)


def test_push_and_speed_ratio_are_recorded_in_si_units(recorded_run):
    """The push acts as 10 mN, horizontal along push_angle, in its window only; r is the config's."""
    _, result, _ = recorded_run
    config = result.config
    inside = (result.time >= 0.1) & (result.time < 0.2 - 1e-12)
    angle = config.push_angle
    expected = [0.01 * np.cos(angle), 0.01 * np.sin(angle), 0.0]
    np.testing.assert_allclose(result.push_force[inside], [expected] * int(inside.sum()), atol=1e-15)
    outside = (result.time < 0.1 - 1e-12) | (result.time > 0.2 + 1e-12)
    assert not result.push_force[outside].any()
    assert np.all(result.r == result.config.controller.r)
