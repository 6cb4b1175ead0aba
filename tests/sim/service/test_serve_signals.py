"""How ``stickinsect serve`` ends (sim.service.lifecycle): SIGTERM and SIGINT shut it down
like EXIT (the run stopped, the recording closed) with exit code 143 / 130, and an
unreachable ``--connect`` viewer does not keep it alive after EXIT."""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from stickinsect.sim.service.client import SimulationClient
from stickinsect.sim.service.processes import start_server


def rerun_verify(path: Path) -> subprocess.CompletedProcess:
    executable = Path(sys.executable).with_name("rerun")
    command = [str(executable)] if executable.exists() else [sys.executable, "-m", "rerun"]
    return subprocess.run(command + ["rrd", "verify", str(path)], capture_output=True, text=True, timeout=60)


def dead_port() -> int:
    """A loopback port nobody listens on (bound, then released)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.mark.parametrize("signum, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_during_a_run_shuts_the_server_down_like_exit(tmp_path, signum, code):
    recording = tmp_path / "runs.rrd"
    service = start_server(save_path=recording)
    try:
        client = SimulationClient(service.url, timeout=20.0)
        client.reset()
        client.sim(600.0)
        deadline = time.monotonic() + 20.0
        while not client.updates():
            assert time.monotonic() < deadline, "no UPDATE"
            time.sleep(0.01)
        start = time.monotonic()
        service.process.send_signal(signum)
        assert service.process.wait(timeout=30.0) == code
        assert time.monotonic() - start < 15.0
        client.close()
    finally:
        if service.process.poll() is None:
            service.process.kill()
        service.close(grace=10.0)
    result = rerun_verify(recording)
    assert result.returncode == 0, result.stderr


@pytest.mark.long
def test_serve_with_an_unreachable_viewer_answers_exit_and_ends():
    """The recording's close is bounded (lifecycle.RECORDER_CLOSE_TIMEOUT, 10 s), then
    Rerun gives up its connection (5 s)."""
    service = start_server(connect_url=f"rerun+http://127.0.0.1:{dead_port()}/proxy")
    try:
        with SimulationClient(service.url, timeout=20.0) as client:
            client.reset()
            client.sim(0.05)
            client.wait_done(timeout=30.0)
            assert client.exit().command == "EXIT"
        assert service.process.wait(timeout=40.0) == 0
    finally:
        if service.process.poll() is None:
            service.process.kill()
        service.close(grace=10.0)
