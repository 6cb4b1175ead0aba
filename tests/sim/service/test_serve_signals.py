"""How ``stickinsect serve`` ends (sim.signals, sim.service.lifecycle): SIGTERM and SIGINT shut it down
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
from stickinsect.sim.service.processes import start_rerun_proxy, start_server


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


def test_serve_refuses_an_unreachable_viewer_at_once():
    """``serve --connect`` to a port nobody listens on is refused before serving (the
    connect probe, 3 s), one line and exit code 2, instead of a server that cannot close."""
    started = time.monotonic()
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "stickinsect",
            "serve",
            "--port",
            "0",
            "--connect",
            f"rerun+http://127.0.0.1:{dead_port()}/proxy",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2 and "no Rerun viewer answers" in result.stderr
    assert time.monotonic() - started < 30.0


@pytest.mark.long
def test_serve_whose_viewer_goes_away_answers_exit_and_ends():
    """The viewer (a Rerun proxy) dies after the server connected: EXIT is answered and the
    process ends by itself, the recording's close bounded (lifecycle.RECORDER_CLOSE_TIMEOUT,
    10 s) and Rerun giving up its connection."""
    proxy = start_rerun_proxy()
    service = start_server(connect_url=proxy.url)
    try:
        proxy.process.kill()
        proxy.process.wait(timeout=10.0)
        with SimulationClient(service.url, timeout=20.0) as client:
            client.reset()
            client.sim(0.05)
            client.wait_done(timeout=30.0)
            assert client.exit().command == "EXIT"
        assert service.process.wait(timeout=40.0) in (0, 2)
    finally:
        if service.process.poll() is None:
            service.process.kill()
        service.close(grace=10.0)
        proxy.close(grace=1.0)


def test_a_signal_ends_a_sparse_run_at_once_and_its_done_reaches_the_client():
    """Issue 26, D5: with record_interval 60 s, SIGTERM to the server took 19 s and the client
    got no DONE. The run ticks every 50 ms, and the signal stops it (DONE sent) before the
    server closes the connection."""
    service = start_server()
    try:
        client = SimulationClient(service.url, timeout=20.0)
        client.state(record_interval=60.0)
        ack = client.sim(60.0)
        time.sleep(0.5)  # the run is under way, between two samples
        start = time.monotonic()
        service.process.send_signal(signal.SIGTERM)
        assert service.process.wait(timeout=30.0) == 143
        elapsed = time.monotonic() - start
        deadline = time.monotonic() + 10.0
        done = []
        while not done and time.monotonic() < deadline:
            done = [message for message in client.updates() if message["command"] == "DONE"]
            time.sleep(0.01)
        client.close()
    finally:
        if service.process.poll() is None:
            service.process.kill()
        service.close(grace=10.0)
    assert done and done[0]["tag"] == ack.tag and done[0]["stopped"] is True
    assert elapsed < 10.0  # a bound against a hang; it was 19 s
