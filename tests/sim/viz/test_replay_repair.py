"""``replay`` verifies the whole file (footer included) before opening it, repairs a
recording cut short (as by SIGKILL) into ``<stem>.repaired.rrd``, and exits non-zero
when the viewer cannot start (here: no display)."""

from __future__ import annotations

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.main import main
from stickinsect.sim.viz import record_run
from stickinsect.sim.viz.replay import playable_recording
from stickinsect.sim.viz.rrd_files import repaired_path, verify_recording


@pytest.fixture(scope="module")
def cut_recording(tmp_path_factory, stick_insect):
    """A recording without its end: the first 80 % of a complete file (no footer)."""
    from stickinsect.sim.simulation import simulate

    folder = tmp_path_factory.mktemp("cut")
    whole = folder / "whole.rrd"
    record_run(simulate(duration=0.3), stick_insect, save_path=whole, send_blueprint=False)
    data = whole.read_bytes()
    cut = folder / "cut.rrd"
    cut.write_bytes(data[: int(len(data) * 0.8)])
    return whole, cut


def test_a_cut_recording_fails_verification_but_starts_like_one(cut_recording):
    whole, cut = cut_recording
    assert verify_recording(whole) is None
    assert "footer" in verify_recording(cut).lower()


def test_a_cut_recording_is_repaired_into_a_copy_that_verifies(cut_recording):
    _, cut = cut_recording
    before = cut.read_bytes()
    playable, note = playable_recording(cut)
    assert playable == repaired_path(cut) and verify_recording(playable) is None
    assert str(cut) in note and "repaired" in note
    assert cut.read_bytes() == before  # the original is left alone


def test_a_cut_recording_is_refused_without_repair(cut_recording):
    with pytest.raises(InvalidInputError, match="does not verify"):
        playable_recording(cut_recording[1], repair=False)


def test_replay_exits_non_zero_when_the_viewer_cannot_start(cut_recording, monkeypatch, capsys):
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):
        monkeypatch.delenv(name, raising=False)
    code = main(["replay", str(cut_recording[1])])
    error = capsys.readouterr().err
    assert code != 0
    assert "warning:" in error and "repaired copy" in error and "the viewer exited" in error
    assert main(["replay", "--no-repair", str(cut_recording[1])]) == 2
