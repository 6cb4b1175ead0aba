"""Checking and repairing ``.rrd`` files with Rerun's own tools (``rerun rrd verify``,
``rerun rrd optimize``).

A recording cut short (the process killed by SIGKILL, a power loss) has its data but no
footer, and ``rerun rrd verify`` fails with "Missing RRD footer". ``rerun rrd optimize``
reads such a file to its last whole message and writes a complete copy that verifies;
:func:`repair_recording` does that next to the file, leaving the original untouched.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

from stickinsect.errors import InvalidInputError
from stickinsect.sim.viz.viewer import rerun_executable

#: Seconds Rerun's tools get to check or repair one file.
TOOL_TIMEOUT = 120.0

#: The first bytes of the .rrd encodings Rerun reads.
RRD_MAGIC = (b"RRF2", b"RRF0", b"RRF1", b"RRIO")


def check_is_recording(path: str | Path) -> Path:
    """``path`` as a Path if it is a file that starts like an ``.rrd``.

    Raises
    ------
    InvalidInputError
        Naming the path, if it is missing or not a Rerun recording.
    """
    path = Path(path)
    if not path.is_file():
        raise InvalidInputError(f"recording {str(path)!r} does not exist")
    with open(path, "rb") as file:
        magic = file.read(4)
    if magic not in RRD_MAGIC:
        raise InvalidInputError(f"{str(path)!r} is not a Rerun recording (.rrd)")
    return path


def _rrd_tool(arguments: list[str], timeout: float) -> subprocess.CompletedProcess:
    try:
        return subprocess.run(
            [*rerun_executable(), "rrd", *arguments], capture_output=True, text=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired:
        raise InvalidInputError(f"rerun rrd {arguments[0]} did not finish within {timeout:g} s") from None
    except OSError as error:
        raise InvalidInputError(f"Rerun's command line cannot be started: {error}") from None


def verify_recording(path: str | Path, timeout: float = TOOL_TIMEOUT) -> str | None:
    """What ``rerun rrd verify`` finds wrong with the recording (its message), or None
    when the file is complete and sound."""
    checked = _rrd_tool(["verify", str(path)], timeout)
    if checked.returncode == 0:
        return None
    lines = [
        line.strip()
        for line in (checked.stderr + checked.stdout).splitlines()
        if line.strip() and not line.startswith("Error: Verification failed")
    ]
    return "; ".join(lines[:3]) or f"rerun rrd verify exited with code {checked.returncode}"


def repaired_path(path: str | Path) -> Path:
    """Where :func:`repair_recording` writes the repaired copy: ``walk.rrd`` ->
    ``walk.repaired.rrd``."""
    path = Path(path)
    return path.with_name(f"{path.stem}.repaired{path.suffix or '.rrd'}")


def repair_recording(path: str | Path, timeout: float = TOOL_TIMEOUT) -> Path:
    """Write a complete copy of a recording cut short (:func:`repaired_path`) with
    ``rerun rrd optimize``, check that it verifies, and return its path.

    Raises
    ------
    InvalidInputError
        The copy cannot be written or does not verify (the message says why).
    """
    target = repaired_path(path)
    optimized = _rrd_tool(["optimize", str(path), "-o", str(target)], timeout)
    if optimized.returncode != 0:
        raise InvalidInputError(f"{str(path)!r} cannot be repaired: {optimized.stderr.strip()[-300:]}")
    problem = verify_recording(target, timeout)
    if problem is not None:
        raise InvalidInputError(f"{str(path)!r} cannot be repaired: the copy {str(target)!r} fails: {problem}")
    return target


__all__ = ["RRD_MAGIC", "TOOL_TIMEOUT", "check_is_recording", "repair_recording", "repaired_path", "verify_recording"]
