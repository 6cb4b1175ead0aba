"""``stickinsect serve``: the simulation server of 4.3.2 on a WebSocket (``docs/server.md``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from stickinsect.sim.service.protocol import DEFAULT_TIME_INTERVAL
from stickinsect.sim.service.server import DEFAULT_HOST, DEFAULT_PORT


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``serve`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser("serve", help="serve the simulation over a WebSocket (Table 4.3 commands)")
    parser.add_argument(
        "--host", default=DEFAULT_HOST, help=f"interface to listen on (default {DEFAULT_HOST}: this machine only)"
    )
    parser.add_argument(
        "--port", type=int, default=DEFAULT_PORT, help=f"TCP port (default {DEFAULT_PORT}; 0 picks a free one)"
    )
    parser.add_argument("--save", type=Path, default=None, help="record the runs to this .rrd file")
    parser.add_argument("--connect", default=None, metavar="URL", help="stream the runs to a Rerun viewer (gRPC URL)")
    parser.add_argument(
        "--time-interval",
        type=float,
        default=DEFAULT_TIME_INTERVAL,
        help=f"simulated seconds between state updates (default {DEFAULT_TIME_INTERVAL})",
    )
    parser.add_argument(
        "--token",
        default=None,
        help="token every client must present (default: $STICKINSECT_TOKEN); required when --host "
        "is not a loopback address",
    )
    parser.add_argument(
        "--allow-origin",
        action="append",
        default=[],
        metavar="ORIGIN",
        help="also accept WebSocket connections from pages of this origin, e.g. https://lab.example.org "
        "(repeatable; this machine's pages are always accepted)",
    )
    parser.add_argument(
        "--data-dir",
        type=Path,
        default=None,
        metavar="DIR",
        help="let clients name .npy files in DIR as heightfield terrains (default: no files)",
    )
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Serve until EXIT (exit code 0), SIGINT (130) or SIGTERM (143)."""
    from stickinsect.sim.service.server import serve

    return serve(
        arguments.host,
        arguments.port,
        save_path=arguments.save,
        connect_url=arguments.connect,
        time_interval=arguments.time_interval,
        token=arguments.token,
        allowed_origins=arguments.allow_origin,
        data_dir=arguments.data_dir,
    )
