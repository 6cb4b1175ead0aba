"""``stickinsect replay``: open a saved ``.rrd`` recording in the Rerun viewer."""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from stickinsect.insect.errors import InvalidInputError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``replay`` subcommand's parser to ``subparsers``, with :func:`handle` as its handler."""
    parser = subparsers.add_parser(
        "replay", help="open a saved .rrd recording in the viewer (verified first; a file cut short is repaired)"
    )
    parser.add_argument("recording", type=Path)
    parser.add_argument(
        "--no-repair",
        action="store_true",
        help="refuse a recording that does not verify instead of opening a repaired copy "
        "(<name>.repaired.rrd, written by rerun rrd optimize)",
    )
    parser.set_defaults(handler=handle)


def handle(arguments: argparse.Namespace) -> int:
    """Verify (and repair) the file, open it; the viewer's exit code (non-zero when it
    could not start, e.g. without a display), 2 for a file that cannot be opened."""
    from stickinsect.sim.viz.replay import playable_recording, replay_command

    playable, note = playable_recording(arguments.recording, repair=not arguments.no_repair)
    if note is not None:
        print(f"stickinsect replay: warning: {note}", file=sys.stderr)
    try:
        code = subprocess.run(replay_command(playable), check=False).returncode
    except OSError as error:
        raise InvalidInputError(f"the Rerun viewer cannot be started: {error}") from None
    if code != 0:
        print(
            f"stickinsect replay: error: the viewer exited with code {code} (it needs a display; "
            f"'rerun rrd verify {playable}' checks the file without one)",
            file=sys.stderr,
        )
        return code if code > 0 else 1
    return 0
