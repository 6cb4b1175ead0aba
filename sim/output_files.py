"""Output files: checked before the work that fills them, written atomically.

A missing directory of an output path is created (with its parents) when the path is
checked, before any simulation, so ``--save`` and ``--summary`` behave the same; a path
that cannot be written (a directory given as a file, a parent that is a file, a
read-only or immutable directory, ``/proc``) is refused then, naming the option, the
path and the reason. Text files are written to a temporary file in the same directory
and renamed over the target (:func:`os.replace`), so a reader never sees half a file.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from stickinsect.errors import InvalidInputError


def _writable_directory(directory: Path, what: str) -> None:
    """Create ``directory`` if missing and prove that a file can be made in it."""
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise InvalidInputError(f"{what}: {str(directory)!r} is not a directory") from None
    except OSError as error:
        raise InvalidInputError(f"{what}: cannot create the directory {str(directory)!r}: {error.strerror}") from None
    try:
        descriptor, probe = tempfile.mkstemp(dir=directory, prefix=".stickinsect-probe-")
        os.close(descriptor)
        os.unlink(probe)
    except OSError as error:
        raise InvalidInputError(f"{what}: cannot write in {str(directory)!r}: {error.strerror}") from None


def check_output_file(path: str | Path, option: str) -> Path:
    """Check, before the work, that the file ``path`` can be written (its directory is
    created if missing).

    Parameters
    ----------
    path : str or Path
    option : str
        What names the path to the user (``"--summary"``), for the message.

    Returns
    -------
    Path

    Raises
    ------
    InvalidInputError
        ``path`` is a directory or another non-regular file, or its directory cannot
        be created or written in.
    """
    path = Path(path)
    what = f"{option} {str(path)!r}"
    if path.is_dir():
        raise InvalidInputError(f"{what} is a directory, expected a file")
    if path.exists() and not path.is_file():
        raise InvalidInputError(f"{what} is not a regular file")
    _writable_directory(path.parent, what)
    return path


def check_output_directory(path: str | Path, option: str) -> Path:
    """Check, before the work, that files can be written in the directory ``path``
    (created if missing); raises :class:`InvalidInputError` as :func:`check_output_file`."""
    path = Path(path)
    _writable_directory(path, f"{option} {str(path)!r}")
    return path


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically: a temporary file in the same
    directory, flushed to disk, then renamed over ``path``. The file gets the mode a new
    file would (``0o666`` less the umask).

    Raises
    ------
    InvalidInputError
        The file cannot be written (the message names it and the reason); ``path`` is
        then unchanged.
    """
    path = Path(path)
    try:
        descriptor, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as error:
        raise InvalidInputError(f"cannot write {str(path)!r}: {error.strerror}") from None
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            file.write(text)
            file.flush()
            os.fsync(file.fileno())
        os.chmod(temporary, 0o666 & ~_umask())
        os.replace(temporary, path)
    except BaseException as error:
        Path(temporary).unlink(missing_ok=True)
        if isinstance(error, OSError):
            raise InvalidInputError(f"cannot write {str(path)!r}: {error.strerror}") from None
        raise


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def jsonable(value: Any) -> Any:
    """Plain JSON values: numpy to Python, non-finite floats to null (an undefined metric,
    such as a speed over fewer than two samples, is ``null``, never a bare ``NaN``)."""
    if isinstance(value, dict):
        return {str(key): jsonable(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [jsonable(item) for item in value]
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def strict_json(value: Any, **options: Any) -> str:
    """``value`` as strict JSON text (:func:`jsonable`; ``allow_nan=False`` guards the rest);
    ``options`` go to :func:`json.dumps`."""
    return json.dumps(jsonable(value), allow_nan=False, **options)


__all__ = ["check_output_directory", "check_output_file", "jsonable", "strict_json", "write_text_atomic"]
