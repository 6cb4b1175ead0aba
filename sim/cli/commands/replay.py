"""``stickinsect replay``: open a saved ``.rrd`` recording in the Rerun viewer."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("replay", help="open a saved .rrd recording in the viewer")
    parser.add_argument("recording", type=Path)
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    from stickinsect.sim.viz import replay

    replay(arguments.recording)
    return 0
