"""SIGINT and SIGTERM during ``stickinsect run`` end the walk as STOP does: the summary
says so, the recording verifies, and the exit code is the signal's (128 + its number)."""

from __future__ import annotations

import json
import signal
import subprocess
import time

import pytest

from stickinsect.sim.signals import exit_on_signals, stop_on_signals


@pytest.mark.parametrize("signal_number, exit_code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_during_run_writes_the_summary_and_closes_the_recording(
    tmp_path, stickinsect_command, rerun_command, signal_number, exit_code
):
    recording, summary = tmp_path / "x.rrd", tmp_path / "x.json"
    command = [
        *stickinsect_command,
        "run",
        "--duration",
        "10",
        "--save",
        str(recording),
        "--summary",
        str(summary),
        "--quiet",
    ]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 30.0
        # The recording is written beside its path until it is closed (issue 26, D6).
        while not any(tmp_path.glob("x.partial-*.rrd")) and time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.05)
        time.sleep(1.0)  # the walk has begun
        process.send_signal(signal_number)
        _, stderr = process.communicate(timeout=30.0)
    finally:
        process.kill()
    assert process.returncode == exit_code, stderr
    assert "Traceback" not in stderr
    content = json.loads(summary.read_text(encoding="utf-8"))
    assert content["stopped"] is True and content["stop_reason"] == signal.Signals(signal_number).name
    assert content["duration_s"] < 10.0
    verified = subprocess.run(
        [*rerun_command, "rrd", "verify", str(recording)], capture_output=True, text=True, timeout=30.0
    )
    assert verified.returncode == 0, verified.stderr


def test_the_previous_handlers_are_restored():
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with stop_on_signals(lambda name: None):
        assert signal.getsignal(signal.SIGTERM) is not before[1]
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


def test_a_signal_calls_the_stop_and_names_itself():
    reasons = []
    with stop_on_signals(reasons.append) as stop:
        signal.raise_signal(signal.SIGTERM)
    assert reasons == ["SIGTERM"] and stop.exit_code == 143


def test_outside_a_walk_a_signal_exits_quietly_with_its_code():
    """Issue 26, D4: before a command installs its own handlers, a signal ends the process
    with 128 + its number and no KeyboardInterrupt traceback; the handlers are then restored."""
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    for signal_number, exit_code in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
        with pytest.raises(SystemExit) as leaving, exit_on_signals():
            signal.raise_signal(signal_number)
        assert leaving.value.code == exit_code
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


#: A command whose start is interrupted: the signal comes while main imports the commands.
_SIGNAL_WHILE_IMPORTING = """
import importlib, signal, sys
cli = importlib.import_module("stickinsect.sim.cli.main")
build_parser = cli.build_parser
def interrupted():
    signal.raise_signal(getattr(signal, sys.argv[1]))
    return build_parser()
cli.build_parser = interrupted
raise SystemExit(cli.main(["run", "--quiet", "--duration", "0.01"]))
"""


@pytest.mark.parametrize("name, exit_code", [("SIGINT", 130), ("SIGTERM", 143)])
def test_a_signal_while_the_command_starts_ends_it_with_its_code(name, exit_code):
    import sys

    finished = subprocess.run(
        [sys.executable, "-c", _SIGNAL_WHILE_IMPORTING, name], capture_output=True, text=True, timeout=60
    )
    assert finished.returncode == exit_code and "Traceback" not in finished.stderr, finished.stderr


def test_a_fifo_height_field_is_refused_at_once(tmp_path, stickinsect_command):
    """Issue 26, D4: a FIFO as height field blocked the run for ever, deaf to SIGTERM; it is
    opened without blocking and refused as not a regular file (a bound against a hang)."""
    import os

    fifo = tmp_path / "ground.npy"
    os.mkfifo(fifo)
    command = [*stickinsect_command, "run", "--quiet", "--terrain", f"heightfield:path={fifo},spacing=0.01"]
    finished = subprocess.run(command, capture_output=True, text=True, timeout=60)
    assert finished.returncode == 2 and "is not a regular file" in finished.stderr, finished.stderr
