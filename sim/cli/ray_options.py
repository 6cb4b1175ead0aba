"""The options of the commands that run many walks on Ray (``sweep``, ``push-test``,
``results``): where the cases run, where each finished case is kept, and how a stop
signal ends them (:mod:`stickinsect.sim.experiments.ray_runner`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from stickinsect.sim.cli.options import add_output_option, add_workers_option
from stickinsect.sim.experiments.ray_runner import MAX_DEFAULT_BATCH, RunOptions, SweepStopped


def add_ray_options(parser: argparse.ArgumentParser, results: str) -> None:
    """Add ``--workers``, ``--address``, ``--results`` (default ``results``), ``--resume``
    and ``--batch-size``."""
    add_workers_option(
        parser, "CPUs of the local Ray, so batches of walks running at once (default 2; ignored with --address)"
    )
    parser.add_argument(
        "--address",
        default=None,
        metavar="HOST:PORT",
        help="join a running Ray cluster (the address `ray start --head` prints) instead of starting a local one",
    )
    add_output_option(
        parser,
        "--results",
        f"append every finished case here as it ends, one JSON line with its full config and summary "
        f"(default {results}; started anew unless --resume)",
    )
    parser.set_defaults(results=Path(results))
    parser.add_argument(
        "--resume",
        action="store_true",
        help="skip the cases already in --results (matched by their full configuration)",
    )
    parser.add_argument(
        "--batch-size",
        type=int,
        default=None,
        metavar="N",
        help=f"walks per Ray task (default: about 4 tasks per CPU of the Ray, at most {MAX_DEFAULT_BATCH})",
    )


def run_options(arguments: argparse.Namespace) -> RunOptions:
    """The parsed options as :class:`RunOptions`; a progress bar when standard error is a terminal."""
    return RunOptions(
        workers=arguments.workers,
        address=arguments.address,
        results=arguments.results,
        resume=arguments.resume,
        batch_size=arguments.batch_size,
        progress=sys.stderr.isatty(),
    )


def report_stop(stopped: SweepStopped, arguments: argparse.Namespace) -> int:
    """Say on standard error how far a stopped sweep got and how to finish it; its exit code."""
    print(
        f"stickinsect {arguments.command}: {stopped}; the finished ones are in {arguments.results} "
        f"(--resume runs the rest)",
        file=sys.stderr,
    )
    return stopped.exit_code


__all__ = ["add_ray_options", "report_stop", "run_options"]
