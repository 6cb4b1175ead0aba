"""Requests at and past the protocol's limits (sim.service.protocol) get a documented
error reply: deep nesting, huge integers, non-finite numbers, long messages, durations."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.service.protocol import (
    ERROR_TYPES,
    INTERNAL_ERROR,
    MAX_DURATION,
    MAX_MESSAGE_CHARS,
    MAX_NESTING,
    decode,
    encode,
    nesting_depth,
)
from stickinsect.sim.service.server import SimulationServer

DOCUMENTED_TYPES = {kind.__name__ for kind in ERROR_TYPES} | {INTERNAL_ERROR}


@pytest.fixture(scope="module")
def simulation_server() -> SimulationServer:
    return SimulationServer()


def error_of(simulation_server: SimulationServer, text: str) -> dict:
    reply, after = simulation_server.handle_message(text)
    assert reply["ok"] is False and after is None
    encode(reply)  # the reply itself can be sent
    return reply["error"]


@pytest.mark.parametrize("depth", [MAX_NESTING + 1, 600, 900, 30_000])
def test_deep_nesting_is_a_protocol_error(simulation_server, depth):
    error = error_of(simulation_server, '{"tag": ' + "[" * depth + "]" * depth + ', "command": "STATE"}')
    assert error["type"] == "ProtocolError"
    assert f"limit is {MAX_NESTING}" in error["message"]


def test_brackets_inside_strings_do_not_nest():
    assert nesting_depth('{"a": "[[[[{{{{\\"[[[["}') == 1
    assert decode('{"tag": 1, "command": "' + "[" * 50 + '"}')["command"] == "[" * 50


@pytest.mark.parametrize(
    "text",
    [
        '{"tag": ' + "9" * 5000 + ', "command": "STATE"}',
        '{"tag": 1, "command": "STATE", "r": ' + "1" * 4301 + "}",
    ],
)
def test_integers_over_4300_digits_are_a_protocol_error(simulation_server, text):
    error = error_of(simulation_server, text)
    assert error["type"] == "ProtocolError" and "4300 digits" in error["message"]


def test_tags_beyond_2_53_are_a_protocol_error(simulation_server):
    error = error_of(simulation_server, json.dumps({"tag": 2**53, "command": "STATE"}))
    assert error["type"] == "ProtocolError" and "2**53" in error["message"]


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity", "1e999", "-1e400"])
def test_non_finite_numbers_are_a_protocol_error(simulation_server, number):
    reply, _ = simulation_server.handle_message('{"tag": 7, "command": "STATE", "r": ' + number + "}")
    assert reply["tag"] == 7 and reply["error"]["type"] == "ProtocolError"
    assert reply["error"]["message"].startswith("r must be finite, got ")


def test_a_message_over_the_size_limit_is_a_protocol_error(simulation_server):
    text = json.dumps({"tag": 1, "command": "STATE", "parameters": {"terrain": "x" * MAX_MESSAGE_CHARS}})
    error = error_of(simulation_server, text)
    assert error["type"] == "ProtocolError" and str(MAX_MESSAGE_CHARS) in error["message"]


@pytest.mark.parametrize("duration", [1e9, 1e308, MAX_DURATION * 1.001])
def test_a_sim_longer_than_the_limit_is_refused_up_front(simulation_server, duration):
    error = error_of(simulation_server, json.dumps({"tag": 1, "command": "SIM", "duration": duration}))
    assert error["type"] == "InvalidInputError"
    assert f"{MAX_DURATION:g}" in error["message"]
    assert not simulation_server.running


def test_a_configured_duration_over_the_limit_is_refused_by_sim(simulation_server):
    reply, _ = simulation_server.handle_message(
        json.dumps({"tag": 1, "command": "STATE", "parameters": {"duration": 1e9}})
    )
    if reply["ok"]:  # the configuration itself allows it: SIM must still refuse
        error = error_of(simulation_server, json.dumps({"tag": 2, "command": "SIM"}))
        assert error["type"] == "InvalidInputError" and f"{MAX_DURATION:g}" in error["message"]
        simulation_server.handle_message(json.dumps({"tag": 3, "command": "STATE", "parameters": {"duration": 10.0}}))
    else:
        assert reply["error"]["type"] == "InvalidInputError"
    assert not simulation_server.running


def test_an_unexpected_exception_is_an_internal_error_that_hides_its_text(simulation_server, monkeypatch, capsys):
    def fail(message):
        raise EOFError("/secret/path ran out")

    monkeypatch.setattr(simulation_server, "_command_reset", fail)
    error = error_of(simulation_server, '{"tag": 1, "command": "RESET"}')
    assert error["type"] == INTERNAL_ERROR and "secret" not in error["message"]
    assert "EOFError" in capsys.readouterr().err


def test_every_error_type_is_documented():
    with open(__file__.split("tests/")[0] + "docs/server.md") as handle:
        text = handle.read()
    for name in DOCUMENTED_TYPES:
        assert f"`{name}`" in text, name


@pytest.mark.parametrize("time_interval", [1e-300, 5e-324, 1e-9])
def test_a_time_interval_below_the_time_step_is_refused_naming_both(simulation_server, time_interval):
    """It used to spin the worker for ever (issue 16, defect 7); now the config's one rule,
    an interval of at least dt, refuses it at start-up and in SIM and STATE alike."""
    with pytest.raises(InvalidInputError, match=rf"time_interval {time_interval!r} must be at least dt 0.0001 s"):
        SimulationServer(time_interval=time_interval)
    for command in ("STATE", "SIM"):
        error = error_of(simulation_server, json.dumps({"tag": 1, "command": command, "time_interval": time_interval}))
        assert error["type"] == "InvalidInputError" and "must be at least dt 0.0001 s" in error["message"]
    assert not simulation_server.running


def test_serve_refuses_a_time_interval_below_the_time_step_at_start_up():
    """In a process of its own: a server that accepted it would serve (until the timeout)."""
    completed = subprocess.run(
        [sys.executable, "-m", "stickinsect", "serve", "--port", "0", "--time-interval", "1e-300"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert completed.returncode == 2 and "time_interval 1e-300 must be at least dt 0.0001 s" in completed.stderr


def test_a_time_step_above_the_time_interval_is_refused_and_changes_nothing():
    server = SimulationServer(time_interval=1e-3)
    error = error_of(server, json.dumps({"tag": 1, "command": "STATE", "time_step": 2e-3}))
    assert "time_interval 0.001 must be at least dt 0.002 s" in error["message"]
    assert server.simulation.config.dt == 1e-4


def test_a_time_interval_of_one_step_means_an_update_per_sample_not_a_wedged_worker():
    server = SimulationServer(time_interval=1e-4)
    pushed: list[dict] = []
    server._push = pushed.append
    server._run(1, 0.05)  # 10 samples of 5 ms: one UPDATE each
    updates = [message for message in pushed if message["command"] == "UPDATE"]
    assert [round(message["time"], 6) for message in updates] == [0.005 * k for k in range(1, 11)]
    assert pushed[-1]["command"] == "DONE"
