"""Reaching a Rerun viewer: its URL checked, its port probed, the ``rerun`` binary found,
and Rerun's own blocking calls bounded.

Rerun's gRPC sink has no timeout of its own: streaming to a port that accepts TCP but
never speaks gRPC (HTTP/2), Rerun waits for ever in ``set_sinks`` (which flushes the
blueprint) and in ``disconnect``, and so does its exit handler. These checks make that a
one-line error before the walk: :func:`viewer_address` refuses a URL that is not
``rerun+http://HOST:PORT/...``, :func:`check_viewer_reachable` one whose port does not
answer an HTTP/2 greeting within a timeout; :func:`finished_within` bounds a call that
may still block (a viewer that goes silent mid-run).
"""

from __future__ import annotations

import os
import shutil
import socket
import ssl
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from urllib.parse import urlsplit

from stickinsect.errors import InvalidInputError

#: URL schemes of Rerun's gRPC endpoints, with the port each implies.
VIEWER_SCHEMES = {"rerun": 443, "rerun+https": 443, "rerun+http": 80}

#: Seconds a viewer's port has to answer before a recorder refuses it.
CONNECT_TIMEOUT = 3.0
#: What a gRPC client sends first: HTTP/2's connection preface and an empty SETTINGS frame
#: (RFC 9113, 3.4 and 6.5); a gRPC server's first frame in reply is its own SETTINGS.
HTTP2_GREETING = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes([0, 0, 0, 0x4, 0, 0, 0, 0, 0])
_FRAME_HEADER_BYTES = 9  # length (3), type (1), flags (1), stream (4)
_SETTINGS_FRAME = 0x4


def viewer_address(url: str) -> tuple[str, int]:
    """The host and port of a Rerun gRPC URL (``rerun+http://127.0.0.1:9876/proxy``).

    Raises
    ------
    InvalidInputError
        ``url`` has another scheme, no host, or a bad port (the message names it and
        the expected form).
    """
    expected = "expected a Rerun URL like rerun+http://127.0.0.1:9876/proxy"
    try:
        parts = urlsplit(str(url))
        port = parts.port
    except ValueError as error:
        raise InvalidInputError(f"{expected}, got {url!r} ({error})") from None
    if parts.scheme not in VIEWER_SCHEMES or not parts.hostname:
        raise InvalidInputError(f"{expected}, got {url!r} (schemes: {', '.join(VIEWER_SCHEMES)})")
    return parts.hostname, port if port is not None else VIEWER_SCHEMES[parts.scheme]


def check_viewer_reachable(
    url: str,
    timeout: float = CONNECT_TIMEOUT,
    what: str = "Rerun viewer",
    hint: str = "start one (rerun --serve-grpc) or check the URL",
) -> None:
    """Check that a gRPC server answers at ``url``: a TCP connection (TLS for
    ``rerun+https``/``rerun``), then :data:`HTTP2_GREETING` answered by a SETTINGS frame,
    all within ``timeout`` seconds; ``what`` and ``hint`` word the error.

    A port that accepts the connection and stays silent is refused too: Rerun's gRPC
    sink would wait for it for ever.

    Raises
    ------
    InvalidInputError
        The URL is bad (:func:`viewer_address`) or no gRPC server answers there in time.
    """
    host, port = viewer_address(url)
    deadline = time.monotonic() + timeout
    try:
        connection = socket.create_connection((host, port), timeout=timeout)
    except OSError as error:
        reason = _reason(error)
        raise InvalidInputError(f"no {what} answers at {url!r} within {timeout:g} s ({reason}); {hint}") from None
    with connection:
        try:
            stream = connection
            if urlsplit(url).scheme != "rerun+http":  # rerun:// and rerun+https:// are TLS
                context = ssl.create_default_context()
                context.set_alpn_protocols(["h2"])
                stream = context.wrap_socket(connection, server_hostname=host)
            stream.sendall(HTTP2_GREETING)
            header = _receive(stream, _FRAME_HEADER_BYTES, deadline)
        except OSError as error:
            reason = (
                "it accepted the connection but sent no gRPC (HTTP/2) greeting"
                if isinstance(error, TimeoutError)
                else _reason(error)
            )
            raise InvalidInputError(f"no {what} answers at {url!r} within {timeout:g} s ({reason}); {hint}") from None
    if len(header) < _FRAME_HEADER_BYTES or header[3] != _SETTINGS_FRAME:
        raise InvalidInputError(
            f"no {what} answers at {url!r}: the port answered, but not as a gRPC (HTTP/2) server; {hint}"
        )


def _reason(error: OSError) -> str:
    return error.strerror or str(error) or type(error).__name__


def _receive(stream: socket.socket, size: int, deadline: float) -> bytes:
    """Up to ``size`` bytes from ``stream`` (fewer if it closes), by ``deadline``
    (``time.monotonic()``); :class:`TimeoutError` when it stays silent until then."""
    data = b""
    while len(data) < size:
        remaining = deadline - time.monotonic()
        if remaining <= 0.0:
            raise TimeoutError("the port stayed silent")
        stream.settimeout(remaining)
        chunk = stream.recv(size - len(data))
        if not chunk:
            break
        data += chunk
    return data


def finished_within(call: Callable[[], object], timeout: float) -> bool:
    """Run ``call()`` on a thread of its own and wait at most ``timeout`` seconds for it.

    Returns whether it finished; one that did not is left running (a daemon thread: it
    cannot keep the process alive). What ``call`` raised is raised here.
    """
    raised: list[BaseException] = []

    def run() -> None:
        try:
            call()
        except BaseException as error:  # every error, handed to the caller's thread
            raised.append(error)

    thread = threading.Thread(target=run, name="stickinsect-rerun-call", daemon=True)
    thread.start()
    thread.join(timeout)
    if raised:
        raise raised[0]
    return not thread.is_alive()


def rerun_executable() -> list[str]:
    """The command that starts the Rerun viewer of this environment: the binary shipped
    in ``rerun-sdk`` (``rerun_cli``), else ``rerun`` on the PATH, else ``python -m rerun``."""
    try:
        import rerun_cli

        binary = Path(rerun_cli.__file__).with_name("rerun")
        if binary.is_file():
            return [str(binary)]
    except ImportError:
        pass
    found = shutil.which("rerun")
    return [found] if found else [sys.executable, "-m", "rerun"]


#: The address the viewers this toolkit starts listen on for gRPC: loopback only (the
#: ``rerun`` binary's default, ``--bind 0.0.0.0``, offers the recording to the network).
VIEWER_BIND = "127.0.0.1"


def viewer_command(*arguments: str) -> list[str]:
    """The command of a viewer of :func:`rerun_executable` whose gRPC server listens on
    loopback only (``--bind``), with ``arguments`` (a file, ``--port N``)."""
    return [*rerun_executable(), "--bind", VIEWER_BIND, *arguments]


def spawn_viewer(port: int) -> subprocess.Popen:
    """Start a viewer, detached (its own session: a Ctrl-C of the run leaves it open), its
    gRPC server on ``127.0.0.1:port``. Rerun 0.41's ``rr.spawn`` has no bind address (its
    viewer listens on 0.0.0.0), so the binary is started with ``--bind`` as ``rr.spawn``
    would start it; :func:`check_viewer_reachable` then waits for it to listen.

    Raises
    ------
    InvalidInputError
        The binary cannot be started.
    """
    command = viewer_command("--port", str(port), "--expect-data-soon", "--memory-limit", "75%")
    try:
        return subprocess.Popen(
            command, stdin=subprocess.DEVNULL, start_new_session=True, env={**os.environ, "RERUN_APP_ONLY": "true"}
        )
    except OSError as error:
        raise InvalidInputError(f"the Rerun viewer could not be started: {error.strerror}") from None


__all__ = [
    "CONNECT_TIMEOUT",
    "HTTP2_GREETING",
    "VIEWER_BIND",
    "VIEWER_SCHEMES",
    "check_viewer_reachable",
    "finished_within",
    "rerun_executable",
    "spawn_viewer",
    "viewer_address",
    "viewer_command",
]
