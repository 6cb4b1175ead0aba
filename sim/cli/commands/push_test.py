"""``stickinsect push-test``: which pushes a walk survives, per force distribution."""

from __future__ import annotations

import argparse

from stickinsect.sim.cli.options import (
    add_config_options,
    add_methods_option,
    add_output_option,
    argument_type,
    check_output_options,
    comma_separated,
    config_from_arguments,
    parse_number,
)
from stickinsect.sim.cli.ray_options import add_ray_options, report_stop, run_options
from stickinsect.sim.experiments.push_test import DEFAULT_FORCES, DEFAULT_PUSH_TIMES
from stickinsect.sim.output_files import write_text_atomic

#: The fields each trial sets (trial_config), and the option that does.
TRIAL_FIELDS_SET_BY = {
    "method": "--methods",
    "push_force": "--forces",
    "push_time": "--push-times",
    "duration": "each trial runs to its push's end and then --settle s",
}


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``push-test`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser("push-test", help="which pushes the walk survives, per method")
    add_methods_option(parser)
    parser.add_argument(
        "--forces",
        type=argument_type(comma_separated(parse_number)),
        default=list(DEFAULT_FORCES),
        help=f"comma-separated push forces in N (default {','.join(f'{f:g}' for f in DEFAULT_FORCES)})",
    )
    parser.add_argument(
        "--push-times",
        type=argument_type(comma_separated(parse_number)),
        default=list(DEFAULT_PUSH_TIMES),
        help="comma-separated push start times in s, phases of the gait "
        f"(default {','.join(f'{t:g}' for t in DEFAULT_PUSH_TIMES)})",
    )
    parser.add_argument("--settle", type=float, default=1.0, help="seconds simulated after the push (default 1)")
    add_ray_options(parser, "push-test.jsonl")
    add_output_option(parser, "--output", "write the markdown table here, atomically")
    add_config_options(parser, set_by=TRIAL_FIELDS_SET_BY)
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Run the push trials for each method on Ray and print (or write) which pushes the walk
    survives; exit code 0, or 130 / 143 when SIGINT / SIGTERM stops them (the finished trials
    kept in ``--results``)."""
    from stickinsect.insect import load
    from stickinsect.sim.experiments.push_test import push_table, push_trials
    from stickinsect.sim.experiments.ray_runner import SweepStopped

    check_output_options(arguments, "--output", "--results")
    config = config_from_arguments(arguments)
    try:
        trials = push_trials(
            config,
            methods=arguments.methods,
            forces=arguments.forces,
            push_times=arguments.push_times,
            settle=arguments.settle,
            options=run_options(arguments),
        )
    except SweepStopped as stopped:
        return report_stop(stopped, arguments)
    robot = load()
    table = push_table(trials, config, robot.total_mass * robot.gravity_magnitude)
    print(table)
    if arguments.output:
        write_text_atomic(arguments.output, table + "\n")
    return 0
