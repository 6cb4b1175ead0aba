"""``stickinsect push-test``: which pushes a walk survives, per force distribution."""

from __future__ import annotations

import argparse
from pathlib import Path

from stickinsect.sim.cli.options import (
    add_config_options,
    argument_type,
    comma_separated,
    config_from_arguments,
    parse_number,
)
from stickinsect.sim.config import field_setting
from stickinsect.sim.experiments.push_test import DEFAULT_FORCES, DEFAULT_PUSH_TIMES


def add_parser(subparsers) -> None:
    """Add the ``push-test`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    methods = field_setting("method").allowed()
    parser = subparsers.add_parser("push-test", help="which pushes the walk survives, per method")
    parser.add_argument("--methods", type=comma_separated(str), default=list(methods),
                        help=f"comma-separated force distributions (default {','.join(methods)})")
    parser.add_argument("--forces", type=argument_type(comma_separated(parse_number)), default=list(DEFAULT_FORCES),
                        help=f"comma-separated push forces in N (default {','.join(f'{f:g}' for f in DEFAULT_FORCES)})")
    parser.add_argument("--push-times", type=argument_type(comma_separated(parse_number)),
                        default=list(DEFAULT_PUSH_TIMES),
                        help="comma-separated push start times in s, phases of the gait "
                             f"(default {','.join(f'{t:g}' for t in DEFAULT_PUSH_TIMES)})")
    parser.add_argument("--settle", type=float, default=1.0, help="seconds simulated after the push (default 1)")
    parser.add_argument("--processes", type=int, default=2, help="walks in parallel (default 2)")
    parser.add_argument("--output", type=Path, default=None, help="write the markdown table here")
    add_config_options(parser)
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Run the push trials for each method and print (or write) which pushes the walk survives; exit code 0."""
    from stickinsect.insect import load
    from stickinsect.sim.experiments.push_test import push_table, push_trials

    config = config_from_arguments(arguments)
    trials = push_trials(config, methods=arguments.methods, forces=arguments.forces, push_times=arguments.push_times,
                         settle=arguments.settle, processes=arguments.processes)
    robot = load()
    table = push_table(trials, config, robot.total_mass * robot.gravity_magnitude)
    print(table)
    if arguments.output:
        arguments.output.write_text(table + "\n", encoding="utf-8")
    return 0
