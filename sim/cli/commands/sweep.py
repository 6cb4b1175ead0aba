"""``stickinsect sweep``: walks over a range of speeds r, with their static stability."""

from __future__ import annotations

import argparse

from stickinsect.sim.cli.options import (
    add_config_options,
    add_methods_option,
    add_output_option,
    argument_type,
    changes_from_default,
    check_output_options,
    comma_separated,
    parse_number,
)
from stickinsect.sim.cli.ray_options import add_ray_options, report_stop, run_options
from stickinsect.sim.experiments.sweep import DEFAULT_RATIOS, ratio_label
from stickinsect.sim.output_files import write_text_atomic

#: The fields the sweep sets itself, and its option that does (sweep_cases refuses them as changes).
SWEPT_BY = {"r": "--ratios", "method": "--methods", "dynamics": "--dynamics", "duration": "--duration"}


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    defaults = ",".join(ratio_label(r) for r in DEFAULT_RATIOS)
    parser = subparsers.add_parser("sweep", help="walk over a range of speeds r and tabulate stability")
    parser.add_argument(
        "--ratios",
        type=argument_type(comma_separated(parse_number)),
        default=list(DEFAULT_RATIOS),
        help=f"comma-separated r in (0, 1], fractions allowed (default {defaults})",
    )
    add_methods_option(parser)
    parser.add_argument(
        "--dynamics",
        type=comma_separated(str),
        default=["exact"],
        help="comma-separated dynamics modes, exact and/or thesis (default exact)",
    )
    parser.add_argument("--duration", type=float, default=20.0, help="simulated seconds per walk (default 20)")
    add_ray_options(parser, "sweep.jsonl")
    add_output_option(parser, "--output", "write the markdown table here, atomically")
    add_output_option(parser, "--plot", "write the plot (PNG) here")
    add_config_options(parser, set_by=SWEPT_BY)
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Walk over the speeds r on Ray and write the stability table (and plot); exit code 0, or
    130 / 143 when SIGINT / SIGTERM stops the sweep (the finished cases kept in ``--results``)."""
    from stickinsect.sim.experiments.ray_runner import SweepStopped
    from stickinsect.sim.experiments.sweep import sweep, sweep_markdown, write_sweep

    check_output_options(arguments, "--output", "--plot", "--results")
    try:
        rows = sweep(
            arguments.ratios,
            methods=arguments.methods,
            dynamics=arguments.dynamics,
            duration=arguments.duration,
            options=run_options(arguments),
            **changes_from_default(arguments),
        )
    except SweepStopped as stopped:
        return report_stop(stopped, arguments)
    table = sweep_markdown(rows)
    print(table)
    if arguments.output:
        write_text_atomic(arguments.output, table + "\n")
    write_sweep(rows, None, arguments.plot)
    return 0
