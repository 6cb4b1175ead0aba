"""Files a client names: a ``heightfield`` terrain's path, served only from inside the
server's data directory (``stickinsect serve --data-dir``), and only as a regular ``.npy``.

Without a data directory a client cannot name a file at all. Every refusal has the same
message, which repeats only the name the client gave: it says nothing about whether
anything exists outside the data directory. Replies show a served file by the name the
client gave (:func:`shown_terrain`), never by its real path on the server.
"""

from __future__ import annotations

import os
from pathlib import Path

from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.sim.physics.heightfield import check_height_file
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
        #: The name a client last gave each served file, by its real path (as many as the
        #: directory has files).
        self._client_names: dict[str, str] = {}

    def resolve(self, name: str) -> Path:
        """The real path of the regular ``.npy`` file ``name`` (relative to the data
        directory) that holds a numpy array.

        Raises
        ------
        InvalidInputError
            Anything else: an absolute name, ``..``, a NUL byte, a link out, a missing file, a
            FIFO or directory, another suffix, a file that is not a height field's ``.npy``
            (:func:`~stickinsect.sim.physics.heightfield.check_height_file`: opened without
            blocking, its header read only).
        """
        refusal = InvalidInputError(
            f"terrain file {name!r} is not a readable .npy file in the server's data directory "
            "(give a path relative to it)"
        )
        relative = Path(name)
        if not name or "\0" in name or relative.is_absolute() or ".." in relative.parts:
            raise refusal
        path = Path(os.path.realpath(self.root / relative))
        if not path.is_relative_to(self.root) or path.suffix != ".npy":
            raise refusal
        try:
            check_height_file(path)
        except StickInsectError:
            raise refusal from None
        self._client_names[str(path)] = name
        return path

    def client_name(self, path: str) -> str:
        """The name a client gave the served file at ``path`` (``path`` itself if none did)."""
        return self._client_names.get(path, path)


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
    return _spec(options)


def shown_terrain(spec: str, data_directory: DataDirectory | None) -> str:
    """A served terrain spec as a reply shows it: a ``heightfield``'s path as the client
    named it (:func:`served_terrain` the other way), other terrains unchanged."""
    kind, options = parse_spec(spec)
    if kind != "heightfield" or data_directory is None:
        return spec
    options["path"] = data_directory.client_name(options.get("path", ""))
    return _spec(options)


def _spec(options: dict[str, str]) -> str:
    return "heightfield:" + ",".join(f"{key}={value}" for key, value in options.items())


__all__ = ["DataDirectory", "served_terrain", "shown_terrain"]
