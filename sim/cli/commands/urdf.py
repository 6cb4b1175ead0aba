"""``stickinsect urdf``: regenerate ``urdf/stick_insect.urdf`` from the parameters."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(subparsers) -> None:
    """Add the ``urdf`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser("urdf", help="regenerate urdf/stick_insect.urdf from the parameters")
    parser.add_argument("--output", type=Path, default=None, help="file to write (default: the package's)")
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Write ``urdf/stick_insect.urdf`` (or ``--output``) and print its path; exit code 0."""
    from stickinsect.insect.urdf import write_urdf

    print(write_urdf(arguments.output))
    return 0
