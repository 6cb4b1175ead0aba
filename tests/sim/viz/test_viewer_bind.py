"""The viewers this toolkit starts (``replay``, ``run --spawn``) listen on loopback only
(issue 26): the ``rerun`` binary's default is ``--bind 0.0.0.0``, and Rerun 0.41's
``rr.spawn`` has no bind address, so they are started with ``--bind 127.0.0.1``. Checked on
the viewer's own log line, headless: it listens before it finds there is no display."""

from __future__ import annotations

import os
import socket
import subprocess

import pytest

from stickinsect.sim.viz.replay import replay_command
from stickinsect.sim.viz.viewer import viewer_command


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _listening_line(command: list[str]) -> str:
    """The viewer's "Listening for gRPC connections on ..." line, run without a display."""
    environment = {key: value for key, value in os.environ.items() if key not in ("DISPLAY", "WAYLAND_DISPLAY")}
    log = ""
    for _ in range(5):  # the viewer may end on the missing display before its server logs
        try:
            finished = subprocess.run(command, env=environment, capture_output=True, text=True, timeout=60)
            log = finished.stdout + finished.stderr
        except subprocess.TimeoutExpired as expired:  # a viewer that found a display after all
            log = (expired.stdout or b"").decode() + (expired.stderr or b"").decode()
        lines = [line for line in log.splitlines() if "Listening for gRPC connections on" in line]
        if lines:
            return lines[0]
    pytest.skip(f"the viewer did not start its gRPC server here: {log[-300:]!r}")


def test_a_spawned_viewer_listens_on_loopback_only():
    port = _free_port()
    line = _listening_line(viewer_command("--port", str(port), "--expect-data-soon"))
    assert f"on 127.0.0.1:{port}" in line and "0.0.0.0" not in line


def test_the_replay_viewer_listens_on_loopback_only(tmp_path):
    from stickinsect.insect import load
    from stickinsect.sim.simulation import simulate
    from stickinsect.sim.viz import record_run

    recording = tmp_path / "walk.rrd"
    record_run(simulate(duration=0.02), load(), save_path=recording)
    command = replay_command(recording)
    assert command[-1] == str(recording)
    line = _listening_line([*command[:-1], "--port", str(_free_port()), command[-1]])
    assert "on 127.0.0.1:" in line and "0.0.0.0" not in line
