"""The JSON-lines results file (sim.experiments.results_file): appended per case, read
back by configuration when resuming, a torn last line dropped."""

from __future__ import annotations

import json

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.results_file import ResultsFile, case_key


def _record(r: float) -> dict:
    """A record as JSON reads it back (tuples as lists)."""
    config = json.loads(json.dumps(SimulationConfig().replace(r=r).to_dict()))
    return {"config": config, "summary": {"fell": False}, "row": {"r": r}}


def test_the_key_is_the_whole_configuration():
    config = SimulationConfig().replace(r=0.5, qp_wrench_weights=(1.0, 1.0, 1.0, 2.0, 2.0, 2.0))
    assert case_key(config) == case_key(json.loads(json.dumps(config.to_dict())))  # tuples read back as lists
    assert case_key(config) != case_key(config.replace(seed=1))
    assert case_key(config) != case_key(config.replace(r=0.5 + 1e-16 * 5))  # floats exactly


def test_appended_records_are_read_back_when_resuming_and_dropped_otherwise(tmp_path):
    path = tmp_path / "runs.jsonl"
    with ResultsFile(path, resume=False) as results:
        results.append(_record(0.5))
        results.append(_record(1.0))
    lines = path.read_text(encoding="utf-8").splitlines()
    assert [json.loads(line) for line in lines] == [_record(0.5), _record(1.0)]
    with ResultsFile(path, resume=True) as results:
        assert results.records == {case_key(_record(r)["config"]): _record(r) for r in (0.5, 1.0)}
        results.append(_record(0.25))
    assert len(path.read_text(encoding="utf-8").splitlines()) == 3
    with ResultsFile(path, resume=False) as results:
        assert results.records == {}
    assert path.read_text(encoding="utf-8") == ""


def test_a_torn_last_line_is_dropped_and_the_file_continues_clean(tmp_path):
    path = tmp_path / "runs.jsonl"
    whole = json.dumps(_record(0.5)) + "\n"
    path.write_text(whole + json.dumps(_record(1.0))[:40], encoding="utf-8")  # killed mid-write
    with ResultsFile(path, resume=True) as results:
        assert list(results.records) == [case_key(_record(0.5)["config"])]
        results.append(_record(1.0))
    assert [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()] == [_record(0.5), _record(1.0)]


def test_a_line_that_is_not_a_record_is_refused_naming_it(tmp_path):
    path = tmp_path / "runs.jsonl"
    path.write_text(json.dumps(_record(0.5)) + '\n{"no config": 1}\n', encoding="utf-8")
    with pytest.raises(InvalidInputError, match="runs.jsonl.*line 2"):
        ResultsFile(path, resume=True)


def test_a_file_that_cannot_be_opened_is_an_input_error(tmp_path):
    with pytest.raises(InvalidInputError, match="cannot open the results file"):
        ResultsFile(tmp_path / "missing" / "runs.jsonl", resume=False)


def test_a_line_that_is_not_utf8_is_skipped_with_a_warning_naming_it(tmp_path):
    """Issue 26, D8: invalid UTF-8 gave a UnicodeDecodeError traceback in sweep --resume and
    results --resume; it is skipped as a torn line is, and said."""
    path = tmp_path / "runs.jsonl"
    whole = (json.dumps(_record(0.5)) + "\n").encode("utf-8")
    path.write_bytes(b'{"config": "\xff\xfe"}\n' + whole)
    with pytest.warns(UserWarning, match=r"runs.jsonl.*not UTF-8 text at line 1"):
        results = ResultsFile(path, resume=True)
    with results:
        assert list(results.records) == [case_key(_record(0.5)["config"])]


def test_an_undefined_metric_is_written_as_null(tmp_path):
    path = tmp_path / "runs.jsonl"
    record = {**_record(0.5), "summary": {"mean_forward_speed": float("nan")}}
    with ResultsFile(path, resume=False) as results:
        results.append(record)
    assert json.loads(path.read_text(encoding="utf-8"))["summary"] == {"mean_forward_speed": None}


def test_a_fifo_as_results_file_is_refused_without_blocking(tmp_path):
    """Issue 26, D4: no blocking open of a user's path (a FIFO waited for a reader for ever)."""
    import os

    path = tmp_path / "runs.jsonl"
    os.mkfifo(path)
    for resume in (False, True):
        with pytest.raises(InvalidInputError, match="is not a regular file"):
            ResultsFile(path, resume=resume)
