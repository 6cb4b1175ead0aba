"""Reaching a Rerun viewer: its URL checked, its port probed, the ``rerun`` binary found.

A recorder that streams to a viewer nobody runs would buffer the whole run and then
wait for ever at its last flush; these checks make that a one-line error before the
walk: :func:`viewer_address` refuses a URL that is not ``rerun+http://HOST:PORT/...``,
:func:`check_viewer_reachable` one whose port does not answer within a timeout.
"""

from __future__ import annotations

import shutil
import socket
import sys
from pathlib import Path
from urllib.parse import urlsplit

from stickinsect.insect.errors import InvalidInputError

#: URL schemes of Rerun's gRPC endpoints, with the port each implies.
VIEWER_SCHEMES = {"rerun": 443, "rerun+https": 443, "rerun+http": 80}

#: Seconds a viewer's port has to answer before a recorder refuses it.
CONNECT_TIMEOUT = 3.0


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
    """Check that something listens at ``url``'s host and port (a TCP connection within
    ``timeout`` seconds); ``what`` and ``hint`` word the error.

    Raises
    ------
    InvalidInputError
        The URL is bad (:func:`viewer_address`) or nothing answers there in time.
    """
    host, port = viewer_address(url)
    try:
        with socket.create_connection((host, port), timeout=timeout):
            pass
    except OSError as error:
        reason = error.strerror or type(error).__name__
        raise InvalidInputError(
            f"no {what} answers at {url!r} within {timeout:g} s ({reason}); {hint}"
        ) from None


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


__all__ = ["CONNECT_TIMEOUT", "VIEWER_SCHEMES", "check_viewer_reachable", "rerun_executable", "viewer_address"]
