"""Bounded work for every input: durations, steps and lengths have ranges, and bad
terrain input is the project's error naming the value (issue 16, defect 5)."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.control.config import LEG_REACH
from stickinsect.insect.errors import InvalidInputError, ModelFileError, NonFiniteError
from stickinsect.sim.cli.main import main
from stickinsect.sim.config import MAX_DURATION, MAX_RECORDED_SAMPLES, SimulationConfig
from stickinsect.sim.physics.terrain_spec import terrain_from_spec
from stickinsect.sim.simulation import Simulation


@pytest.mark.parametrize("changes, limit", [
    ({"duration": 1e9}, "3600"),
    ({"duration": 1e6}, "3600"),
    ({"duration": 3000.0, "record_interval": 1e-3}, f"{MAX_RECORDED_SAMPLES:,}"),
    ({"stride_length": 1e9}, "0.0512"),
    ({"lift_height": 1.0}, "0.0256"),
    ({"touchdown_depth": 1.0}, "0.0256"),
    ({"support_margin": -1.0}, "-0.0256"),
])
def test_unbounded_work_is_refused_naming_the_limit(changes, limit):
    with pytest.raises(InvalidInputError, match=limit.replace(".", r"\.")):
        SimulationConfig().replace(**changes)


def test_the_leg_reach_is_the_stick_insects_three_segments():
    assert LEG_REACH == pytest.approx(25.6e-3)


def test_a_run_longer_than_the_maximum_is_refused_before_allocating():
    with pytest.raises(InvalidInputError, match="3600"):
        Simulation(SimulationConfig(duration=0.01)).run(duration=1e9)


def test_the_longest_duration_at_the_default_interval_is_allowed():
    assert SimulationConfig(duration=MAX_DURATION).duration == MAX_DURATION


@pytest.mark.parametrize("argument", ["--duration=1e9", "--stride-length=1e9", "--seed=-1",
                                      "--terrain=bumps:amplitude=0.001,seed=-1"])
def test_the_cli_refuses_in_one_line(capsys, argument):
    assert main(["run", argument, "--quiet"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "Traceback" not in error


def test_a_negative_terrain_seed_is_refused_naming_it():
    with pytest.raises(InvalidInputError, match="seed=-1"):
        terrain_from_spec("bumps:amplitude=0.001,seed=-1")


@pytest.mark.parametrize("content, error", [
    (b"", ModelFileError),
    (b"\x93NUMPY\x01\x00", ModelFileError),  # a header cut short
    (None, NonFiniteError),  # a readable array of NaN
])
def test_a_bad_heightfield_file_names_its_path(tmp_path, content, error):
    path = tmp_path / "ground.npy"
    if content is None:
        np.save(path, np.full((3, 3), np.nan))
    else:
        path.write_bytes(content)
    with pytest.raises(error, match="ground.npy"):
        terrain_from_spec(f"heightfield:path={path},spacing=0.01")
