"""``stickinsect results``: the thesis's walks (4.4) rerun, tabulated and drawn."""

from __future__ import annotations

import argparse
from pathlib import Path

from stickinsect.sim.cli.options import add_output_option, check_output_options
from stickinsect.sim.output_files import check_output_directory, write_text_atomic


def add_parser(subparsers) -> None:
    """Add the ``results`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser("results", help="rerun the thesis's walks (4.4) and tabulate them")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds per walk (default 10)")
    parser.add_argument("--processes", type=int, default=2, help="walks run in parallel (default 2)")
    add_output_option(parser, "--output", "write the markdown table here, atomically")
    parser.add_argument("--figures", type=Path, default=None,
                        help="write Figs. 4.8-4.20 (PNG) in this directory (checked before the walks; created if "
                             "missing)")
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Rerun the thesis's walks (4.4), write the table and figures; exit code 0."""
    from stickinsect.sim.experiments import walks

    check_output_options(arguments, "--output")
    if arguments.figures:
        check_output_directory(arguments.figures, "--figures")
    # The thesis's three speeds in both dynamics, and the tripod r = 1 it could not walk.
    cases = walks.walk_cases(duration=arguments.duration)
    cases += walks.walk_cases(ratios=(1.0,), dynamics=walks.DYNAMICS, duration=arguments.duration)
    runs = walks.run_walks(cases, processes=arguments.processes)
    table = walks.results_markdown([run.summary() for run in runs])
    print(table)
    if arguments.output:
        write_text_atomic(arguments.output, table + "\n")
    if arguments.figures:
        for case, run in zip(cases, runs):
            if case.dynamics == "exact" and case.method == "svd":
                walks.write_figures(run, arguments.figures, f"walk_r{case.r:.2f}_{case.method}")
    return 0
