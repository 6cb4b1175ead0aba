"""Opening a saved recording (``.rrd``) in the Rerun viewer."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from stickinsect.insect.errors import InvalidInputError


def _check_recording(path) -> Path:
    path = Path(path)
    if not path.is_file():
        raise InvalidInputError(f"recording {str(path)!r} does not exist")
    with open(path, "rb") as file:
        magic = file.read(4)
    if magic not in (b"RRF2", b"RRF0", b"RRF1", b"RRIO"):
        raise InvalidInputError(f"{str(path)!r} is not a Rerun recording (.rrd)")
    return path


def replay_command(path) -> list[str]:
    """The command that opens a saved recording in the viewer (after checking the file)."""
    path = _check_recording(path)
    executable = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    if not os.access(executable, os.X_OK):
        return [sys.executable, "-m", "rerun", str(path)]
    return [executable, str(path)]


def replay(path, wait: bool = True) -> int | subprocess.Popen:
    """Open a saved ``.rrd`` in the Rerun viewer.

    Raises :class:`InvalidInputError` naming the path if it is missing or not a
    recording. Returns the viewer's exit code, or the process if ``wait`` is false.
    """
    command = replay_command(path)
    if not wait:
        return subprocess.Popen(command)
    return subprocess.run(command, check=False).returncode



__all__ = ["replay", "replay_command"]
