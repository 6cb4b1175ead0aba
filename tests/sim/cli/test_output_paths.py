"""Output paths are checked before any walk (one-line error, exit code 2), ``--save``
and ``--summary`` alike create a missing directory, and text outputs are written
atomically (a temporary file in the same directory, then a rename)."""

from __future__ import annotations

import json
import os

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.main import main
from stickinsect.sim.output_files import check_output_file, write_text_atomic
from stickinsect.sim.simulation import Simulation


@pytest.fixture
def no_walk(monkeypatch):
    """Any simulation started fails the test: the paths must be refused before."""

    def refuse(*args, **kwargs):
        raise AssertionError("a simulation was started before the output paths were checked")

    monkeypatch.setattr(Simulation, "__init__", refuse)


def _unwritable_cases(tmp_path):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    return {
        "a directory": (tmp_path, "is a directory"),
        "below a file": (a_file / "x.json", "is not a directory"),
        "in /proc": ("/proc/stickinsect-test/x.json", "cannot"),
        "a device": ("/dev/null", "not a regular file"),
    }


@pytest.mark.parametrize("option", ["--summary", "--save"])
@pytest.mark.parametrize("case", ["a directory", "below a file", "in /proc", "a device"])
def test_an_unwritable_output_is_refused_before_the_walk(tmp_path, capsys, no_walk, option, case):
    path, reason = _unwritable_cases(tmp_path)[case]
    assert main(["run", "--duration", "0.01", option, str(path), "--quiet"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and option in error and str(path) in error and reason in error


def test_save_and_summary_both_create_a_missing_directory(tmp_path):
    summary, recording = tmp_path / "new" / "s.json", tmp_path / "other" / "deep" / "r.rrd"
    assert main(["run", "--duration", "0.02", "--summary", str(summary), "--save", str(recording), "--quiet"]) == 0
    assert json.loads(summary.read_text())["stopped"] is False and recording.stat().st_size > 0


def test_sweep_and_results_check_their_outputs_first(tmp_path, capsys):
    assert main(["sweep", "--ratios", "0.5", "--output", str(tmp_path)]) == 2
    assert "--output" in capsys.readouterr().err
    assert main(["results", "--figures", "/proc/stickinsect-test"]) == 2
    assert "--figures" in capsys.readouterr().err


def test_an_atomic_write_replaces_the_file_whole_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "out.json"
    path.write_text("old")
    write_text_atomic(path, "new\n")
    assert path.read_text() == "new\n" and os.listdir(tmp_path) == ["out.json"]
    assert path.stat().st_mode & 0o777 == 0o666 & ~_umask()


def test_a_failed_atomic_write_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "out.json"
    path.write_text("old")

    def fail(source, target):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(InvalidInputError, match="No space left"):
        write_text_atomic(path, "new")
    assert path.read_text() == "old" and os.listdir(tmp_path) == ["out.json"]


def test_check_output_file_returns_the_path(tmp_path):
    assert check_output_file(tmp_path / "a" / "b.json", "--summary") == tmp_path / "a" / "b.json"


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask
