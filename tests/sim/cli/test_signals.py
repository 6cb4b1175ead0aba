"""SIGINT and SIGTERM during ``stickinsect run`` end the walk as STOP does: the summary
says so, the recording verifies, and the exit code is the signal's (128 + its number)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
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


#: Delays (s) after the console script starts. The first part of them is the interpreter's own
#: start (site and the .pth files, before any line of stickinsect runs; `python -c pass` takes
#: about 0.05 s here, more on a loaded machine): delays within twice that are left out.
_START_UP_DELAYS = (0.05, 0.1, 0.25, 0.4, 0.55, 0.7, 0.85, 1.0)


@pytest.mark.parametrize("signal_number, exit_code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_at_any_moment_of_the_start_up_ends_with_its_code(stickinsect_command, signal_number, exit_code):
    """Issue 26, D4: the console script's imports (about 0.65 s of them, before the walk)
    took a signal as a KeyboardInterrupt traceback, or SIGTERM's default death, until the
    command line's main ran; its entry module now installs the handlers before anything heavy."""
    began = time.monotonic()
    subprocess.run([sys.executable, "-c", "pass"], check=True, timeout=60)
    interpreter_start = time.monotonic() - began
    delays = [delay for delay in _START_UP_DELAYS if delay > 2.0 * interpreter_start]
    assert len(delays) >= 4, f"the interpreter alone takes {interpreter_start:.2f} s to start"
    command = [*stickinsect_command, "run", "--quiet", "--duration", "60"]  # still walking at 1 s
    for delay in delays:
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            time.sleep(delay)
            process.send_signal(signal_number)
            _, stderr = process.communicate(timeout=60.0)
        finally:
            process.kill()
        assert (process.returncode, "Traceback" in stderr) == (exit_code, False), f"at {delay} s: {stderr}"


#: A sitecustomize that raises a signal when a module's import begins: a start-up interrupted
#: at an exact point, whatever the machine's speed.
_SIGNAL_AT_IMPORT = """
import os, signal, sys

_module, _signal = os.environ["SIGNAL_AT_IMPORT"].split(":")


class _RaiseAtImport:
    def find_spec(self, name, path=None, target=None):
        if name == _module:
            sys.meta_path.remove(self)
            signal.raise_signal(getattr(signal, _signal))
        return None


sys.meta_path.insert(0, _RaiseAtImport())
"""


@pytest.mark.parametrize(
    "module",
    [
        "stickinsect.sim.cli",
        "numpy",
        "pinocchio",
        "stickinsect.control",
        "stickinsect.sim.simulation",
        "stickinsect.sim.core._core",
    ],
)
@pytest.mark.parametrize("name, exit_code", [("SIGINT", 130), ("SIGTERM", 143)])
def test_a_signal_while_the_console_script_imports_a_module_ends_with_its_code(
    tmp_path, stickinsect_command, module, name, exit_code
):
    (tmp_path / "sitecustomize.py").write_text(_SIGNAL_AT_IMPORT, encoding="utf-8")
    environment = {**os.environ, "PYTHONPATH": str(tmp_path), "SIGNAL_AT_IMPORT": f"{module}:{name}"}
    command = [*stickinsect_command, "run", "--quiet", "--duration", "0.01"]
    finished = subprocess.run(command, capture_output=True, text=True, timeout=60, env=environment)
    assert (finished.returncode, "Traceback" in finished.stderr) == (exit_code, False), finished.stderr
