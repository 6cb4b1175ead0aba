"""Files a client names: a ``heightfield`` terrain's path, served only from inside the
server's data directory (``stickinsect serve --data-dir``), and only as a regular ``.npy``.

Without a data directory a client cannot name a file at all. Every refusal has the same
message, which repeats only the name the client gave: it says nothing about whether
anything exists outside the data directory.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import numpy as np

from stickinsect.insect.errors import InvalidInputError
from stickinsect.sim.physics.terrain_spec import parse_spec


class DataDirectory:
    """The directory whose ``.npy`` files clients may name.

    Parameters
    ----------
    path : str or Path
        An existing directory; symbolic links in it are followed only while they stay inside.

    Raises
    ------
    InvalidInputError
        ``path`` is not a directory, or its absolute path holds ``,`` or ``=`` (which a
        terrain spec cannot carry).
    """

    def __init__(self, path: str | Path) -> None:
        root = Path(os.path.realpath(path))
        if not root.is_dir():
            raise InvalidInputError(f"--data-dir must be an existing directory, got {str(path)!r}")
        if "," in str(root) or "=" in str(root):
            raise InvalidInputError(
                f"--data-dir cannot hold ',' or '=' (terrain specs split on them), got {str(root)!r}"
            )
        self.root = root

    def resolve(self, name: str) -> Path:
        """The real path of the regular ``.npy`` file ``name`` (relative to the data
        directory) that holds a numpy array.

        Raises
        ------
        InvalidInputError
            Anything else: an absolute name, ``..``, a link out, a missing file, a FIFO or
            directory, another suffix, a file numpy cannot read (never opened unless regular).
        """
        refusal = InvalidInputError(
            f"terrain file {name!r} is not a readable .npy file in the server's data directory "
            "(give a path relative to it)"
        )
        relative = Path(name)
        if not name or relative.is_absolute() or ".." in relative.parts:
            raise refusal
        path = Path(os.path.realpath(self.root / relative))
        if not path.is_relative_to(self.root) or path.suffix != ".npy":
            raise refusal
        try:
            if not stat.S_ISREG(os.stat(path).st_mode):  # a FIFO would block the reader
                raise refusal
            np.load(path, mmap_mode="r", allow_pickle=False)  # reads the header only
        except (OSError, ValueError, EOFError):
            raise refusal from None
        return path


def served_terrain(spec: str, data_directory: DataDirectory | None) -> str:
    """A client's terrain spec, its ``heightfield`` path resolved in the data directory
    (other terrains unchanged).

    Raises
    ------
    InvalidInputError
        A heightfield without a data directory, or a file it does not serve
        (:meth:`DataDirectory.resolve`); a malformed spec.
    """
    kind, options = parse_spec(spec)
    if kind != "heightfield":
        return spec
    if data_directory is None:
        raise InvalidInputError(
            "heightfield terrains name a file on the server, and this server serves none (start it with --data-dir DIR)"
        )
    options["path"] = str(data_directory.resolve(options.get("path", "")))
    return "heightfield:" + ",".join(f"{key}={value}" for key, value in options.items())


__all__ = ["DataDirectory", "served_terrain"]
