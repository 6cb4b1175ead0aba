"""SIGINT and SIGTERM during ``stickinsect run`` end the walk as STOP does: the summary
says so, the recording verifies, and the exit code is the signal's (128 + its number)."""

from __future__ import annotations

import json
import signal
import subprocess
import time

import pytest

from stickinsect.sim.signals import stop_on_signals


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
        while not recording.exists() and time.monotonic() < deadline and process.poll() is None:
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
