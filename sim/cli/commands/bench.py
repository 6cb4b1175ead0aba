"""``stickinsect bench``: microseconds per call of every stage of a step."""

from __future__ import annotations

import argparse
from functools import partial

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.options import argument_type, parse_count


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``bench`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    from stickinsect.sim.bench import STAGES

    parser = subparsers.add_parser(
        "bench",
        help="print microseconds per call of every stage",
        description="Time every stage of a step (or the --stage ones) and print a markdown table. "
        f"Stages: {', '.join(STAGES)}. A stage whose optional package is missing (peer: mujoco, "
        "env: gymnasium) prints a row saying so and which extra installs it.",
    )
    parser.add_argument(
        "--stage", action="append", metavar="STAGE", help=f"only this stage (repeatable): {', '.join(STAGES)}"
    )
    parser.add_argument(
        "--calls",
        type=argument_type(partial(parse_count, "calls")),
        default=2000,
        help="calls per timing, at least 1 (default 2000; the loop stage walks calls x 1e-4 s, at least 0.2 s)",
    )
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Time the chosen stages and print the table (microseconds per call); exit code 0, 2 for an unknown stage."""
    from stickinsect.sim.bench import STAGES, format_table, run

    unknown = sorted(set(arguments.stage or []) - set(STAGES))
    if unknown:
        raise InvalidInputError(f"unknown stage(s) {unknown}; stages are {sorted(STAGES)}")
    print(format_table(run(arguments.stage, arguments.calls)))
    return 0
