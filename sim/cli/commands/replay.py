"""``stickinsect replay``: open a saved ``.rrd`` recording in the Rerun viewer, or serve it to a browser."""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.ports import LOOPBACK, add_port_options, reserve_ports, web_viewer_url
from stickinsect.sim.signals import stop_on_signals

#: Seconds the rerun CLI may take to serve the page (a few on a loaded machine).
STARTUP_TIMEOUT = 60.0


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``replay`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser(
        "replay",
        help="open a saved .rrd recording in the viewer, or serve it to a browser (verified first; "
        "a file cut short is repaired)",
    )
    parser.add_argument("recording", type=Path)
    parser.add_argument(
        "--no-repair",
        action="store_true",
        help="refuse a recording that does not verify instead of opening a repaired copy "
        "(<name>.repaired.rrd, written by rerun rrd optimize)",
    )
    parser.add_argument(
        "--serve-web",
        action="store_true",
        help=f"no display needed: serve the recording and the web viewer on {LOOPBACK} (the page's URL "
        "is printed; from another machine, tunnel both ports, e.g. ssh -L) until Ctrl-C",
    )
    add_port_options(parser)
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Verify (and repair) the file, open it; the viewer's exit code (non-zero when it
    could not start, e.g. without a display), 2 for a file that cannot be opened or a
    taken port. With ``--serve-web``, serve it until SIGINT (130) or SIGTERM (143)."""
    from stickinsect.sim.viz.replay import playable_recording, replay_command

    grpc_port, web_port = reserve_ports(arguments, web_host=LOOPBACK)
    playable, note = playable_recording(arguments.recording, repair=not arguments.no_repair)
    if note is not None:
        print(f"stickinsect replay: warning: {note}", file=sys.stderr)
    command = replay_command(playable)
    if arguments.serve_web:
        # The rerun CLI's own web viewer; replay_command's --bind puts both servers on the loopback only.
        command += ["--serve-web", "--port", str(grpc_port), "--web-viewer-port", str(web_port)]
        return _serve(command, web_port, web_viewer_url(grpc_port, web_port))
    try:
        code = subprocess.run(command, check=False).returncode
    except OSError as error:
        raise InvalidInputError(f"the Rerun viewer cannot be started: {error}") from None
    if code != 0:
        print(
            f"stickinsect replay: error: the viewer exited with code {code} (it needs a display; "
            f"'rerun rrd verify {playable}' checks the file without one; --serve-web needs none)",
            file=sys.stderr,
        )
        return code if code > 0 else 1
    return 0


def _serve(command: list[str], web_port: int, url: str) -> int:
    """Run the rerun CLI's web server until a stop signal (its exit code, 130 / 143) or until
    it ends by itself (an error line and its exit code, at least 1); the page's URL is printed
    once the page answers."""
    with tempfile.TemporaryFile("w+") as log:  # a file, not a pipe: a long log cannot stall it
        try:
            server = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=log, text=True)
        except OSError as error:
            raise InvalidInputError(f"the Rerun web viewer cannot be started: {error}") from None
        with stop_on_signals(lambda _: server.terminate()) as stop:
            if _answers(web_port, server):
                print(f"web viewer: {url}", flush=True)
                print("serving the recording to the web viewer; Ctrl-C to stop", flush=True)
            server.wait()
        if stop.received:
            return stop.exit_code
        log.seek(0)
        last = (log.read().strip().splitlines() or ["no message"])[-1]
    print(
        f"stickinsect replay: error: the Rerun web viewer exited with code {server.returncode}: {last}", file=sys.stderr
    )
    return server.returncode if server.returncode > 0 else 1


def _answers(port: int, server: subprocess.Popen, timeout: float = STARTUP_TIMEOUT) -> bool:
    """Whether the page's port on the loopback accepts a connection before ``server`` ends
    or ``timeout`` seconds pass (then the server is stopped)."""
    deadline = time.monotonic() + timeout
    while server.poll() is None:
        try:
            with socket.create_connection((LOOPBACK, port), timeout=1.0):
                return True
        except OSError:
            if time.monotonic() > deadline:
                server.terminate()
                return False
            time.sleep(0.1)
    return False
