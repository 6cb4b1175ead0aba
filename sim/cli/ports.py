"""The ports of the browser viewer (``--serve-web`` of ``run`` and ``replay``): ``--grpc-port``
(the recording's gRPC server, Rerun's 9876) and ``--web-port`` (the viewer's page, Rerun's
9090), each checked free before anything starts, 0 for a free one picked now.

Rerun 0.41 reports a taken port badly: a taken page port is ``RuntimeError: Failed to create
server: Address already in use`` out of ``rr.serve_web_viewer``, and a taken gRPC port is no
error at all (``rr.GrpcServerSink`` logs "sending on a disconnected channel" and the viewer
stays empty). So the ports are tried here first, and a taken one is
:class:`~stickinsect.errors.InvalidInputError` naming the option and the port.
"""

from __future__ import annotations

import argparse
import errno
import socket
from contextlib import ExitStack
from functools import partial
from urllib.parse import quote

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.options import argument_type

#: Rerun's default port of its gRPC server.
DEFAULT_GRPC_PORT = 9876
#: Rerun's default port of its web viewer's page.
DEFAULT_WEB_PORT = 9090
#: The interface the recording's gRPC server listens on: this machine only (issue 16).
LOOPBACK = "127.0.0.1"


def parse_port(flag: str, text: str) -> int:
    """A TCP port 0..65535 from text (0: a free one).

    Raises
    ------
    InvalidInputError
        Naming ``flag``: no whole number, or outside 0..65535.
    """
    try:
        port = int(text.strip())
    except ValueError:
        raise InvalidInputError(f"{flag} must be a port number, got {text!r}") from None
    if not 0 <= port <= 65535:
        raise InvalidInputError(f"{flag} must lie in 0..65535, got {port}")
    return port


def add_port_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--grpc-port`` and ``--web-port`` (given without ``--serve-web``, they are
    refused by :func:`reserve_ports`)."""
    for flag, default, what in (
        ("--grpc-port", DEFAULT_GRPC_PORT, f"the recording's gRPC server, on {LOOPBACK} only"),
        ("--web-port", DEFAULT_WEB_PORT, "the web viewer's page"),
    ):
        parser.add_argument(
            flag,
            type=argument_type(partial(parse_port, flag)),
            default=None,
            metavar="PORT",
            help=f"with --serve-web: the port of {what} (default {default}; 0 picks a free one)",
        )


def reserve_ports(arguments: argparse.Namespace, web_host: str) -> tuple[int, int]:
    """The gRPC and web ports of ``--serve-web``: each given port checked free (the web page's
    on ``web_host``, the gRPC server's on :data:`LOOPBACK`), a 0 replaced by a free port.

    Raises
    ------
    InvalidInputError
        A port option without ``--serve-web``, or a port that is taken (naming the option,
        the port and what to do).
    """
    given = {flag: getattr(arguments, flag[2:].replace("-", "_")) for flag in ("--grpc-port", "--web-port")}
    if not arguments.serve_web:
        extra = [flag for flag, port in given.items() if port is not None]
        if extra:
            raise InvalidInputError(
                f"{' and '.join(extra)} {'apply' if len(extra) > 1 else 'applies'} only with --serve-web"
            )
        return DEFAULT_GRPC_PORT, DEFAULT_WEB_PORT
    wanted = [
        ("--grpc-port", LOOPBACK, DEFAULT_GRPC_PORT if given["--grpc-port"] is None else given["--grpc-port"]),
        ("--web-port", web_host, DEFAULT_WEB_PORT if given["--web-port"] is None else given["--web-port"]),
    ]
    with ExitStack() as held:  # both held until both are known, so two 0s get two ports
        ports = []
        for flag, host, port in wanted:
            probe = held.enter_context(socket.socket(socket.AF_INET, socket.SOCK_STREAM))
            try:
                probe.bind((host, port))
            except OSError as error:
                if error.errno != errno.EADDRINUSE:
                    raise InvalidInputError(f"{flag} {port} cannot be used on {host}: {error.strerror}") from None
                raise InvalidInputError(
                    f"{flag} {port} is taken on {host} (another program listens there); "
                    f"choose another port, or {flag} 0 for a free one"
                ) from None
            ports.append(probe.getsockname()[1])
    return ports[0], ports[1]


def web_viewer_url(grpc_port: int, web_port: int) -> str:
    """The page that opens the recording served on ``grpc_port``: ``http://127.0.0.1:9090/?url=...``
    (the recording's URL quoted, as Rerun prints it: a bare ``+`` in a query reads as a space)."""
    recording = f"rerun+http://{LOOPBACK}:{grpc_port}/proxy"
    return f"http://{LOOPBACK}:{web_port}/?url={quote(recording, safe='')}"


__all__ = [
    "DEFAULT_GRPC_PORT",
    "DEFAULT_WEB_PORT",
    "LOOPBACK",
    "add_port_options",
    "parse_port",
    "reserve_ports",
    "web_viewer_url",
]
