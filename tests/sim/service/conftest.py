"""Fixtures of the server's tests: a data directory (``serve --data-dir``) with a good
height field beside the files it must refuse."""

from __future__ import annotations

import os

import numpy as np
import pytest


@pytest.fixture
def data_dir(tmp_path):
    """``tmp_path/maps``: ``flat.npy`` (a good field), ``link_in.npy`` (a link to it),
    and ``notes.txt``, ``empty.npy``, ``fifo.npy``, ``link_out.npy`` (a link to
    ``tmp_path/outside.npy``) to refuse."""
    inside = tmp_path / "maps"
    inside.mkdir()
    np.save(inside / "flat.npy", np.zeros((20, 20)))
    np.save(tmp_path / "outside.npy", np.zeros((20, 20)))
    (inside / "notes.txt").write_text("text")
    (inside / "empty.npy").write_bytes(b"")
    (inside / "link_out.npy").symlink_to(tmp_path / "outside.npy")
    (inside / "link_in.npy").symlink_to(inside / "flat.npy")
    os.mkfifo(inside / "fifo.npy")
    return inside
