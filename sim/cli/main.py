"""The ``stickinsect`` command line: the parser of every subcommand, and ``main``."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from typing import Any, NoReturn

import stickinsect
from stickinsect.errors import StickInsectError
from stickinsect.insect.extras import EXTRAS, missing_extra_message
from stickinsect.sim.signals import exit_on_signals


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line (``stickinsect run: error:
    argument --r: r must be in (0, 1], got 1.5``) and exit code 2; subcommands' parsers
    are of this class too. Options are never abbreviated: with 60 fields, a prefix such
    as ``--height`` would silently pick one of several."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> Parser:
    """The parser of ``stickinsect`` with every subcommand of :data:`COMMANDS`."""
    from stickinsect.sim.cli.commands import COMMANDS  # import-heavy: after main's signal handlers

    parser = Parser(prog="stickinsect", description="Simulate and control Marvin's (1992) walking stick insect.")
    parser.add_argument("--version", action="version", version=f"stickinsect {stickinsect.__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for command in COMMANDS:
        command.add_parser(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one subcommand; its exit code. Bad input (on the command line or found by the
    library), or a missing optional dependency (named with the extra that installs it), is
    one line on standard error and exit code 2, never a traceback. SIGINT and SIGTERM from
    here on end the command with 130 and 143 (:func:`exit_on_signals`; a walk in progress is
    stopped and summarised instead)."""
    with exit_on_signals():
        return _run_command(argv)


def _run_command(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        arguments = parser.parse_args(argv)
    except SystemExit as exit_:  # --help (0) or a usage error (2), already printed
        return int(exit_.code or 0)
    if not hasattr(arguments, "handler"):
        parser.print_help()
        return 0
    try:
        return arguments.handler(arguments)
    except StickInsectError as error:
        print(f"stickinsect {arguments.command}: error: {error}", file=sys.stderr)
        return 2
    except ModuleNotFoundError as error:  # an optional dependency: name the extra that installs it
        if error.name not in EXTRAS:
            raise
        print(f"stickinsect {arguments.command}: error: {missing_extra_message(error.name)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader left (stickinsect results FILE | head): nothing more to say
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so the exit's flush is quiet
        return 128 + signal.SIGPIPE


if __name__ == "__main__":
    raise SystemExit(main())
