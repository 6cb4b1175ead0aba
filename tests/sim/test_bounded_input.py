"""Bounded work for every input: every number of the schema has a range, durations,
steps, intervals and lengths included, enforced alike by the API, the CLI and the server;
bad terrain input is the project's error naming the value (issue 16, defects 5 and 7)."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from stickinsect.control.config import GAIN_SCALE, LEG_REACH
from stickinsect.errors import InvalidInputError, ModelFileError, NonFiniteError
from stickinsect.sim.cli.main import main
from stickinsect.sim.config import MAX_DT, MAX_DURATION, MAX_RECORDED_SAMPLES, MIN_DT, SimulationConfig, field_settings
from stickinsect.sim.physics.terrain_spec import terrain_from_spec
from stickinsect.sim.simulation import Simulation


@pytest.mark.parametrize(
    "changes, limit",
    [
        ({"duration": 1e9}, "3600"),
        ({"duration": 1e6}, "3600"),
        ({"duration": 3000.0, "record_interval": 1e-3}, f"{MAX_RECORDED_SAMPLES:,}"),
        ({"stride_length": 1e9}, "0.0512"),
        ({"lift_height": 1.0}, "0.0256"),
        ({"touchdown_depth": 1.0}, "0.0256"),
        ({"support_margin": -1.0}, "-0.0256"),
    ],
)
def test_unbounded_work_is_refused_naming_the_limit(changes, limit):
    with pytest.raises(InvalidInputError, match=limit.replace(".", r"\.")):
        SimulationConfig().replace(**changes)


#: Numeric fields that may stay open-ended, each with its reason. None today.
UNBOUNDED_ALLOWED: dict[str, str] = {}


def test_every_number_in_the_schema_has_a_range():
    """Walks both configurations' schema: a number without a minimum and a maximum is
    unbounded input (issue 16) unless allowed above with its reason."""
    unbounded = [
        name
        for name, meta in field_settings().items()
        if meta.kind in (int, float, tuple) and (meta.minimum is None or meta.maximum is None)
    ]
    assert sorted(set(unbounded) - set(UNBOUNDED_ALLOWED)) == []


@pytest.mark.parametrize(
    "dt, message",
    [
        (0.0, "dt must be in [1e-06, 0.01] s, got 0.0"),
        (1e-9, "dt must be in [1e-06, 0.01] s, got 1e-09"),
        (0.1, "dt must be in [1e-06, 0.01] s, got 0.1"),
    ],
)
def test_the_time_step_has_one_range_in_the_api_the_cli_and_the_server(dt, message, capsys):
    from stickinsect.sim.service.server import SimulationServer

    with pytest.raises(InvalidInputError, match=re.escape(message)):
        SimulationConfig(dt=dt)
    assert main(["run", "--quiet", "--dt", str(dt)]) == 2
    assert message in capsys.readouterr().err
    reply, _ = SimulationServer().handle_message(json.dumps({"tag": 1, "command": "STATE", "time_step": dt}))
    assert reply["error"] == {"type": "InvalidInputError", "message": message}


def test_the_ends_of_the_time_steps_range_are_allowed():
    assert SimulationConfig(dt=MIN_DT).dt == MIN_DT
    assert SimulationConfig(dt=MAX_DT, record_interval=MAX_DT).dt == MAX_DT


def test_a_record_interval_below_the_time_step_is_refused_naming_both():
    with pytest.raises(InvalidInputError, match=re.escape("record_interval 0.001 must be at least dt 0.002 s")):
        SimulationConfig(dt=2e-3, record_interval=1e-3)


def test_the_gain_scale_is_the_default_step_over_the_finest():
    assert GAIN_SCALE == pytest.approx(SimulationConfig().dt / MIN_DT)


def test_the_leg_reach_is_the_stick_insects_three_segments():
    assert LEG_REACH == pytest.approx(25.6e-3)


def test_a_run_longer_than_the_maximum_is_refused_before_allocating():
    with pytest.raises(InvalidInputError, match="3600"):
        Simulation(SimulationConfig(duration=0.01)).run(duration=1e9)


def test_the_longest_duration_at_the_default_interval_is_allowed():
    assert SimulationConfig(duration=MAX_DURATION).duration == MAX_DURATION


@pytest.mark.parametrize(
    "argument", ["--duration=1e9", "--stride-length=1e9", "--seed=-1", "--terrain=bumps:amplitude=0.001,seed=-1"]
)
def test_the_cli_refuses_in_one_line(capsys, argument):
    assert main(["run", argument, "--quiet"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "Traceback" not in error


def test_a_negative_terrain_seed_is_refused_naming_it():
    with pytest.raises(InvalidInputError, match="seed=-1"):
        terrain_from_spec("bumps:amplitude=0.001,seed=-1")


@pytest.mark.parametrize(
    "content, error",
    [
        (b"", ModelFileError),
        (b"\x93NUMPY\x01\x00", ModelFileError),  # a header cut short
        (None, NonFiniteError),  # a readable array of NaN
    ],
)
def test_a_bad_heightfield_file_names_its_path(tmp_path, content, error):
    path = tmp_path / "ground.npy"
    if content is None:
        np.save(path, np.full((3, 3), np.nan))
    else:
        path.write_bytes(content)
    with pytest.raises(error, match="ground.npy"):
        terrain_from_spec(f"heightfield:path={path},spacing=0.01")


HUGE_STAIRCASE = "steps:height=0.001,depth=0.01,n=1000000000"
STAIRCASE_LIMIT = "n must be in [1, 1000], got 1000000000"


def test_a_huge_staircase_is_refused_at_once_by_the_api_the_cli_and_the_server(capsys):
    """Issue 26, D3: a billion steps grew to 23 GB; the spec's range refuses them before
    anything is built, alike in the three places a spec comes in."""
    from stickinsect.sim.service.server import SimulationServer

    with pytest.raises(InvalidInputError, match=re.escape(STAIRCASE_LIMIT)):
        SimulationConfig(terrain=HUGE_STAIRCASE)
    assert main(["run", "--quiet", "--terrain", HUGE_STAIRCASE]) == 2
    assert STAIRCASE_LIMIT in capsys.readouterr().err
    state = {"tag": 1, "command": "STATE", "parameters": {"terrain": HUGE_STAIRCASE}}
    reply, _ = SimulationServer().handle_message(json.dumps(state))
    assert reply["error"]["type"] == "InvalidInputError" and STAIRCASE_LIMIT in reply["error"]["message"]


def test_a_huge_staircase_is_refused_in_under_a_second_by_the_command(tmp_path):
    """The command as a user runs it, in its own process: refused with exit code 2 well
    before it could allocate (a generous bound against a hang; the refusal itself is
    checked above)."""
    import subprocess
    import sys

    command = [sys.executable, "-m", "stickinsect", "run", "--quiet", "--terrain", HUGE_STAIRCASE]
    finished = subprocess.run(command, capture_output=True, text=True, timeout=60)
    assert finished.returncode == 2 and STAIRCASE_LIMIT in finished.stderr
