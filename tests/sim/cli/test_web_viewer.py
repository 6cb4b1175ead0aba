"""The browser viewer of ``run --serve-web`` and ``replay --serve-web`` (sim/cli/ports.py):
served headless on the ports of ``--grpc-port`` / ``--web-port`` (0: free ones), until a
stop signal; a taken port is a one-line error naming the option, before anything starts."""

from __future__ import annotations

import signal
import socket
import subprocess
import urllib.request
from collections.abc import Iterator

import pytest

from stickinsect.sim.cli.main import main
from stickinsect.sim.cli.ports import web_viewer_url

BOUND = 120.0  # seconds: a generous bound against a hang


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("replay") / "walk.rrd"
    assert main(["run", "--duration", "0.01", "--quiet", "--save", str(path)]) == 0
    return str(path)


@pytest.fixture
def taken_port() -> Iterator[int]:
    """A loopback port another program listens on while the test runs."""
    with socket.socket() as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen()
        yield listener.getsockname()[1]


def _serve_and_stop(command: list[str], environment: dict[str, str], cwd) -> tuple[int, list[str], int]:
    """Start ``command``, read its output up to the "serving" line, fetch the page it names,
    send SIGINT; its exit code, its output lines and the page's HTTP status."""
    process = subprocess.Popen(command, env=environment, cwd=cwd, stdout=subprocess.PIPE, text=True)
    lines: list[str] = []
    try:
        assert process.stdout is not None
        for line in process.stdout:
            lines.append(line.rstrip("\n"))
            if line.startswith("serving the recording"):
                break
        (url,) = [line.split()[2] for line in lines if line.startswith("web viewer: ")]
        with urllib.request.urlopen(url, timeout=30) as page:
            status = page.status
    finally:
        process.send_signal(signal.SIGINT)
        process.communicate(timeout=BOUND)
    return process.returncode, lines, status


def test_replay_serves_the_web_viewer_without_a_display(stickinsect_command, headless_environment, recording, tmp_path):
    command = [*stickinsect_command, "replay", recording, "--serve-web", "--grpc-port", "0", "--web-port", "0"]
    code, lines, status = _serve_and_stop(command, headless_environment, tmp_path)
    assert status == 200 and code == 130  # stopped by SIGINT
    assert lines[0].startswith("web viewer: http://127.0.0.1:") and "?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A" in lines[0]


def test_run_serves_the_web_viewer_on_the_given_ports(stickinsect_command, headless_environment, tmp_path):
    with socket.socket() as probe:  # two free ports, released for the run
        probe.bind(("127.0.0.1", 0))
        grpc_port = probe.getsockname()[1]
    command = [*stickinsect_command, "run", "--duration", "0.01", "--serve-web"]
    command += ["--grpc-port", str(grpc_port), "--web-port", "0"]
    code, lines, status = _serve_and_stop(command, headless_environment, tmp_path)
    assert status == 200 and code == 0  # the walk was done; SIGINT ended the serving
    assert f"rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc_port}%2Fproxy" in lines[0]
    assert lines[1].startswith("walked: 0.01 s")


@pytest.mark.parametrize("flag", ["--grpc-port", "--web-port"])
@pytest.mark.parametrize("command", ["run", "replay"])
def test_a_taken_port_is_one_line_naming_the_option(
    stickinsect_command, recording, taken_port, tmp_path, command, flag
):
    arguments = ["run", "--duration", "0.01", "--summary", "walk.json"] if command == "run" else ["replay", recording]
    completed = subprocess.run(
        [*stickinsect_command, *arguments, "--serve-web", flag, str(taken_port)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=BOUND,
        check=False,
    )
    assert completed.returncode == 2 and completed.stdout == ""
    assert completed.stderr.count("\n") == 1 and "Traceback" not in completed.stderr
    assert completed.stderr.startswith(f"stickinsect {command}: error: {flag} {taken_port} is taken on ")
    assert f"or {flag} 0 for a free one" in completed.stderr
    assert not (tmp_path / "walk.json").exists()  # refused before the walk


@pytest.mark.parametrize("command", ["run", "replay"])
def test_a_port_without_serve_web_is_refused_not_ignored(capsys, recording, command):
    arguments = ["run", "--duration", "0.01"] if command == "run" else ["replay", recording]
    assert main([*arguments, "--web-port", "9091", "--grpc-port", "9877"]) == 2
    assert capsys.readouterr().err == (
        f"stickinsect {command}: error: --grpc-port and --web-port apply only with --serve-web\n"
    )


@pytest.mark.parametrize("port", ["70000", "-1", "http"])
def test_a_port_out_of_range_is_a_usage_error(capsys, port):
    assert main(["run", "--serve-web", "--web-port", port]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--web-port must" in err and port in err


def test_replay_help_offers_the_web_viewer(capsys):
    assert main(["replay", "--help"]) == 0
    help_text = capsys.readouterr().out
    assert "--serve-web" in help_text and "--web-port PORT" in help_text and "--grpc-port PORT" in help_text


def test_the_page_url_quotes_the_recording_url():
    assert web_viewer_url(9876, 9090) == "http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy"
