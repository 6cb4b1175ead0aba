"""Opening a saved recording (``.rrd``) in the Rerun viewer."""

from __future__ import annotations

import subprocess
from pathlib import Path

from stickinsect.insect.errors import InvalidInputError
from stickinsect.sim.viz.viewer import rerun_executable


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
    return [*rerun_executable(), str(path)]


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
