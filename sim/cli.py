"""The ``stickinsect`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from insect.errors import StickInsectError


def _command_urdf(arguments: argparse.Namespace) -> int:
    from insect.urdf import write_urdf

    print(write_urdf(arguments.output))
    return 0


def _command_bench(arguments: argparse.Namespace) -> int:
    from sim import bench

    unknown = sorted(set(arguments.stage or []) - set(bench.STAGES))
    if unknown:
        print(f"unknown stage(s) {unknown}; stages are {sorted(bench.STAGES)}", file=sys.stderr)
        return 2
    print(bench.format_table(bench.run(arguments.stage, arguments.calls)))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="stickinsect",
        description="Simulate and control Marvin's (1992) walking stick insect.",
    )
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    urdf = commands.add_parser("urdf", help="regenerate urdf/stick_insect.urdf from the parameters")
    urdf.add_argument("--output", type=Path, default=None, help="file to write")
    urdf.set_defaults(handler=_command_urdf)

    bench = commands.add_parser("bench", help="print microseconds per call of every stage")
    bench.add_argument("--stage", action="append", help="only this stage (repeatable)")
    bench.add_argument("--calls", type=int, default=2000, help="calls per timing (default 2000)")
    bench.set_defaults(handler=_command_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    arguments = parser.parse_args(argv)
    if not hasattr(arguments, "handler"):
        parser.print_help()
        return 0
    try:
        return arguments.handler(arguments)
    except StickInsectError as error:
        print(f"stickinsect: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
