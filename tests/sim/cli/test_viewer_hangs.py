"""No hangs: ``run --spawn`` without a display, ``run --connect`` to a port nobody
listens on and ``run``/``serve --connect`` to a port that accepts and never speaks gRPC
end by themselves within a bound, with a one-line error and exit code 2, before the walk;
``--connect notaurl`` is refused the same way."""

from __future__ import annotations

import socket
import subprocess
import time

import pytest

from stickinsect.sim.cli.main import main

BOUND = 60.0  # seconds; each takes a few


def _dead_port() -> int:
    """A loopback port nobody listens on (bound, then released)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _run_headless(command, environment, tmp_path) -> tuple[subprocess.CompletedProcess, float]:
    start = time.monotonic()
    completed = subprocess.run(command, env=environment, cwd=tmp_path, capture_output=True, text=True, timeout=BOUND)
    return completed, time.monotonic() - start


@pytest.mark.parametrize("outputs", [["--spawn"], ["--connect", "dead port"]], ids=["spawn", "connect"])
def test_a_viewer_that_cannot_be_reached_ends_the_run_by_itself(
    tmp_path, stickinsect_command, headless_environment, outputs
):
    outputs = [f"rerun+http://127.0.0.1:{_dead_port()}/proxy" if item == "dead port" else item for item in outputs]
    summary = tmp_path / "s.json"
    command = [*stickinsect_command, "run", "--duration", "0.5", "--quiet", "--summary", str(summary), *outputs]
    completed, elapsed = _run_headless(command, headless_environment, tmp_path)
    assert completed.returncode == 2, completed.stderr
    assert "stickinsect run: error: no " in completed.stderr and "Traceback" not in completed.stderr
    assert not summary.exists()  # refused before the walk
    assert elapsed < BOUND


@pytest.mark.parametrize("command", ["run", "serve"])
def test_a_port_that_accepts_and_never_speaks_grpc_is_refused_within_a_bound(
    tmp_path, stickinsect_command, headless_environment, mute_viewer, command
):
    """Before the greeting check, Rerun waited for ever in ``set_sinks`` (issue 16)."""
    url = mute_viewer()
    summary = tmp_path / "s.json"
    arguments = (
        ["run", "--duration", "0.5", "--quiet", "--summary", str(summary)]
        if command == "run"
        else ["serve", "--port", "0"]
    )
    completed, elapsed = _run_headless(
        [*stickinsect_command, *arguments, "--connect", url], headless_environment, tmp_path
    )
    assert completed.returncode == 2, completed.stderr
    assert f"no Rerun viewer answers at {url!r}" in completed.stderr and "gRPC (HTTP/2) greeting" in completed.stderr
    assert "Traceback" not in completed.stderr and not summary.exists()
    assert elapsed < BOUND


def test_a_malformed_connect_url_is_refused_before_the_walk(capsys, monkeypatch):
    from stickinsect.sim.simulation import Simulation

    monkeypatch.setattr(Simulation, "run", lambda *args, **kwargs: pytest.fail("the walk started"))
    assert main(["run", "--duration", "0.01", "--connect", "notaurl", "--quiet"]) == 2
    error = capsys.readouterr().err
    assert "'notaurl'" in error and "rerun+http://" in error
