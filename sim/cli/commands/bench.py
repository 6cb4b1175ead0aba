"""``stickinsect bench``: microseconds per call of every stage of a step."""

from __future__ import annotations

import argparse

from stickinsect.insect.errors import InvalidInputError


def add_parser(subparsers) -> None:
    """Add the ``bench`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser("bench", help="print microseconds per call of every stage")
    parser.add_argument("--stage", action="append", help="only this stage (repeatable)")
    parser.add_argument("--calls", type=int, default=2000, help="calls per timing (default 2000)")
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Time the chosen stages and print the table (microseconds per call); exit code 0, 2 for an unknown stage."""
    from stickinsect.sim.bench import STAGES, format_table, run

    unknown = sorted(set(arguments.stage or []) - set(STAGES))
    if unknown:
        raise InvalidInputError(f"unknown stage(s) {unknown}; stages are {sorted(STAGES)}")
    print(format_table(run(arguments.stage, arguments.calls)))
    return 0
