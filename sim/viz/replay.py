"""Opening a saved recording (``.rrd``) in the Rerun viewer, verified (and repaired if cut
short) first."""

from __future__ import annotations

import subprocess
import warnings
from pathlib import Path

from stickinsect.errors import InvalidInputError
from stickinsect.sim.viz.rrd_files import check_is_recording, repair_recording, verify_recording
from stickinsect.sim.viz.viewer import viewer_command


def playable_recording(path: str | Path, repair: bool = True) -> tuple[Path, str | None]:
    """The file to open for ``path``: itself if it verifies (``rerun rrd verify``:
    footer and all), else, with ``repair``, a repaired copy
    (:func:`~stickinsect.sim.viz.rrd_files.repair_recording`); and a note saying what
    was wrong and done (None when the file is sound).

    Raises
    ------
    InvalidInputError
        Naming the path: missing, not a recording, or broken beyond repair (or broken
        and ``repair`` false).
    """
    path = check_is_recording(path)
    problem = verify_recording(path)
    if problem is None:
        return path, None
    if not repair:
        raise InvalidInputError(f"recording {str(path)!r} does not verify: {problem}")
    repaired = repair_recording(path)
    return repaired, f"{str(path)!r} does not verify ({problem}); opening the repaired copy {str(repaired)!r}"


def replay_command(path: str | Path) -> list[str]:
    """The command that opens a saved recording in the viewer (after checking that the
    file is a recording; :func:`playable_recording` also verifies it). Its gRPC server
    listens on loopback only (:func:`~stickinsect.sim.viz.viewer.viewer_command`)."""
    return viewer_command(str(check_is_recording(path)))


def replay(path: str | Path, wait: bool = True, repair: bool = True) -> int | subprocess.Popen:
    """Open a saved ``.rrd`` in the Rerun viewer, verified first (:func:`playable_recording`:
    a file cut short is repaired to ``<stem>.repaired.rrd`` and opened with a warning).

    Raises :class:`InvalidInputError` naming the path if it is missing, not a recording
    or cannot be repaired. Returns the viewer's exit code (non-zero: it failed, e.g. no
    display), or the process if ``wait`` is false.
    """
    playable, note = playable_recording(path, repair=repair)
    if note is not None:
        warnings.warn(note, stacklevel=2)
    command = replay_command(playable)
    if not wait:
        return subprocess.Popen(command)
    return subprocess.run(command, check=False).returncode


__all__ = ["playable_recording", "replay", "replay_command"]
