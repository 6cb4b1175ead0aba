"""``stickinsect compare-dynamics``: the thesis's scheme (3.7) against the exact dynamics."""

from __future__ import annotations

import argparse


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``compare-dynamics`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser(
        "compare-dynamics", help="thesis (3.7) vs exact body accelerations on random stances"
    )
    parser.add_argument("--samples", type=int, default=200, help="random states (default 200)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Compare the thesis's (3.7) and the exact body accelerations on random stances, print the table; exit code 0."""
    import stickinsect.insect as insect
    from stickinsect.sim.experiments.compare_dynamics import compare_thesis_and_exact, differences_markdown

    robot = insect.load()
    differences = compare_thesis_and_exact(robot, robot.initial_configuration(), arguments.samples, arguments.seed)
    print(differences_markdown(differences))
    return 0
