"""``stickinsect urdf``: regenerate ``urdf/stick_insect.urdf`` from the parameters."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("urdf", help="regenerate urdf/stick_insect.urdf from the parameters")
    parser.add_argument("--output", type=Path, default=None, help="file to write (default: the package's)")
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    from stickinsect.insect.urdf import write_urdf

    print(write_urdf(arguments.output))
    return 0
