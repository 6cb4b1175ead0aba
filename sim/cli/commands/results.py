"""``stickinsect results``: the thesis's walks (4.4) rerun, tabulated and drawn."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.options import add_output_option, check_output_options
from stickinsect.sim.cli.ray_options import add_ray_options, report_stop, run_options
from stickinsect.sim.experiments.walks import WalkCase
from stickinsect.sim.output_files import check_output_directory, write_text_atomic


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``results`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser(
        "results",
        help="rerun the thesis's walks (4.4) and tabulate them, or tabulate a results file",
        description="Without FILE: rerun the thesis's walks (4.4) on Ray, tabulate and draw them. With FILE "
        "(the JSON lines --results writes, of results, sweep or push-test): tabulate its walks, running none.",
    )
    parser.add_argument(
        "file",
        nargs="?",
        type=Path,
        default=None,
        metavar="FILE",
        help="tabulate the walks of this results file (one JSON line per walk) instead of running any",
    )
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds per walk (default 10)")
    add_ray_options(parser, "results.jsonl")
    add_output_option(parser, "--output", "write the markdown table here, atomically")
    parser.add_argument(
        "--figures",
        type=Path,
        default=None,
        help="write Figs. 4.8-4.20 (PNG) in this directory (checked before the walks; created if missing)",
    )
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Rerun the thesis's walks (4.4) on Ray, write the table and the figures of the walks run
    now; exit code 0, or 130 / 143 when SIGINT / SIGTERM stops them (the finished walks kept in
    ``--results``)."""
    from stickinsect.sim.experiments import walks
    from stickinsect.sim.experiments.ray_runner import SweepStopped

    if arguments.file is not None:
        return _tabulate(arguments)
    check_output_options(arguments, "--output", "--results")
    if arguments.figures:
        check_output_directory(arguments.figures, "--figures")
    # The thesis's three speeds in both dynamics, and the tripod r = 1 it could not walk.
    cases = walks.walk_cases(duration=arguments.duration)
    cases += walks.walk_cases(ratios=(1.0,), dynamics=walks.DYNAMICS, duration=arguments.duration)
    try:
        outcomes = walks.run_walks(cases, run_options(arguments), keep=_has_figures if arguments.figures else None)
    except SweepStopped as stopped:
        return report_stop(stopped, arguments)
    table = walks.results_markdown([outcome.record["summary"] for outcome in outcomes])
    print(table)
    if arguments.output:
        write_text_atomic(arguments.output, table + "\n")
    if arguments.figures:
        for case, outcome in zip(cases, outcomes, strict=True):
            if outcome.result is not None:  # None: read back from --results, drawn when it ran
                walks.write_figures(outcome.result, arguments.figures, f"walk_r{case.r:.2f}_{case.method}")
    return 0


def _tabulate(arguments: argparse.Namespace) -> int:
    """Print (and write ``--output``) the table of the walks in ``arguments.file``; exit code 0.

    Raises
    ------
    InvalidInputError
        An option that runs walks (``--figures``, ``--resume``), or a file that cannot be read
        or holds a line that is no walk's record (naming the file and the line).
    """
    from stickinsect.sim.experiments.walks import results_markdown

    for flag in ("--figures", "--resume"):
        if getattr(arguments, flag[2:]):
            raise InvalidInputError(f"{flag} needs walks run now; with FILE the walks are only read from it")
    check_output_options(arguments, "--output")
    path = arguments.file
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise InvalidInputError(f"cannot read the results file {str(path)!r}: {error.strerror}") from None
    summaries = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            summaries.append(record["summary"])
        except (json.JSONDecodeError, KeyError, TypeError):
            raise InvalidInputError(
                f"{str(path)!r} line {number} is no walk's record (a JSON object with a 'summary', "
                f"as --results writes): {line[:60]!r}"
            ) from None
    if not summaries:
        raise InvalidInputError(f"{str(path)!r} holds no walk")
    try:
        table = results_markdown(summaries)
    except (KeyError, TypeError) as error:
        raise InvalidInputError(f"{str(path)!r} holds a summary without {error}") from None
    print(table)
    if arguments.output:
        write_text_atomic(arguments.output, table + "\n")
    return 0


def _has_figures(case: WalkCase) -> bool:
    """The walks whose figures are drawn: exact dynamics, the thesis's SVD."""
    return case.dynamics == "exact" and case.method == "svd"
