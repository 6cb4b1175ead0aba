"""Outputs are never destroyed by a refused run (issue 26, D6, D7): a recording is written
beside its path and renamed over it on close, so a viewer that takes no data leaves an
existing ``--save`` file byte-identical; ``serve --save`` refuses a path it cannot write as
``run`` does, in one line."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.viz.recorder import RerunRecorder, partial_recording_path

PREVIOUS = b"a previous recording (5.3 MB in the report) " * 100


def test_a_refused_viewer_leaves_the_saved_file_as_it_was(stick_insect, mute_viewer, tmp_path):
    saved = tmp_path / "walk.rrd"
    saved.write_bytes(PREVIOUS)
    with pytest.raises(InvalidInputError, match="took no data"):
        RerunRecorder(stick_insect, save_path=saved, connect_url=mute_viewer(greeting=True), connect_timeout=1.0)
    assert saved.read_bytes() == PREVIOUS
    assert sorted(tmp_path.iterdir()) == [saved]  # no partial recording left behind


def test_a_closed_recording_replaces_the_file_and_leaves_no_partial(stick_insect, tmp_path):
    saved = tmp_path / "walk.rrd"
    saved.write_bytes(PREVIOUS)
    recorder = RerunRecorder(stick_insect, save_path=saved)
    assert saved.read_bytes() == PREVIOUS  # while recording, the data goes beside it
    recorder.close()
    assert recorder.close_error is None
    assert saved.read_bytes()[:4] in (b"RRF2", b"RRF0", b"RRF1", b"RRIO")  # the new recording
    assert not partial_recording_path(saved).exists() and sorted(tmp_path.iterdir()) == [saved]


def _command(*arguments: str) -> list[str]:
    return [sys.executable, "-m", "stickinsect", *arguments]


def test_run_refused_by_its_viewer_keeps_the_save_file(mute_viewer, tmp_path):
    saved = tmp_path / "walk.rrd"
    saved.write_bytes(PREVIOUS)
    url = mute_viewer(greeting=True)
    finished = subprocess.run(
        _command("run", "--duration", "0.05", "--quiet", "--save", str(saved), "--connect", url),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert finished.returncode == 2 and "took no data" in finished.stderr, finished.stderr
    assert saved.read_bytes() == PREVIOUS


@pytest.mark.parametrize("target", ["directory", "under a file"])
def test_serve_refuses_a_save_path_it_cannot_write_in_one_line(tmp_path, target):
    blocker = tmp_path / "blocker"
    if target == "directory":
        blocker.mkdir()
        path = blocker
    else:
        blocker.write_text("a file, not a folder")
        path = blocker / "walk.rrd"
    finished = subprocess.run(
        _command("serve", "--port", "0", "--save", str(path)),
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "STICKINSECT_TOKEN": ""},
    )
    assert finished.returncode == 2, finished.stderr
    assert finished.stderr.startswith("stickinsect serve: error: --save") and finished.stderr.count("\n") == 1
    assert "Traceback" not in finished.stderr
