"""Cases on Ray (sim.experiments.ray_runner), on the tests' local Ray: outcomes equal the
sequential runs bit for bit, each finished case is in the results file, resume skips the
done cases, the progress bar counts cases (kill and signals: tests/sim/cli/test_ray_options.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.ray_runner import (
    MAX_DEFAULT_BATCH,
    RunOptions,
    case_record,
    default_batch_size,
    run_batch,
    run_cases,
)
from stickinsect.sim.experiments.results_file import case_key
from stickinsect.sim.experiments.sweep import sweep_row_fields
from stickinsect.sim.output_files import strict_json
from stickinsect.sim.simulation import simulate

#: Summary entries that time the run (wall clock), so differ between two runs of a case.
TIMINGS = ("wall_time_s", "steps_per_second")
CONFIGS = [
    SimulationConfig(duration=0.1, record_interval=0.01).replace(r=r, method=method)
    for r in (0.5, 1.0)
    for method in ("svd", "qp")
]


def _deterministic(record: dict) -> dict:
    return {**record, "summary": {k: v for k, v in record["summary"].items() if k not in TIMINGS}}


def text(record: dict) -> str:
    """A record without its timings as the results file writes it: strict JSON (tuples and lists
    alike, an undefined number null: the summary's gait descriptors of a short walk are NaN)."""
    return strict_json(_deterministic(record), sort_keys=True)


@pytest.fixture(scope="module")
def sequential() -> list[dict]:
    """Each case's record from simulate in this process, one after another."""
    return [_deterministic(case_record(config, simulate(config), sweep_row_fields)) for config in CONFIGS]


def _lines(path) -> list[dict]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def test_outcomes_equal_the_sequential_runs_bit_for_bit_in_case_order(ray_cluster, sequential, tmp_path):
    path = tmp_path / "runs.jsonl"
    outcomes = run_cases(CONFIGS, sweep_row_fields, RunOptions(results=path, batch_size=3))
    assert [text(outcome.record) for outcome in outcomes] == list(map(text, sequential))
    assert all(outcome.result is None for outcome in outcomes)  # none asked to be kept
    # Every case once in the file (in the order the batches ended), the same records read back from JSON.
    assert sorted(map(text, _lines(path))) == sorted(map(text, sequential))


def test_kept_runs_come_back_whole(ray_cluster):
    wanted = CONFIGS[1]
    outcomes = run_cases(CONFIGS[:2], options=RunOptions(batch_size=1), keep=wanted.__eq__)
    assert outcomes[0].result is None and outcomes[0].record["row"] is None
    np.testing.assert_array_equal(outcomes[1].result.q, simulate(wanted).q)


def test_resume_skips_the_cases_in_the_file_matched_by_configuration(ray_cluster, sequential, tmp_path):
    path = tmp_path / "runs.jsonl"
    run_cases(CONFIGS[:2], sweep_row_fields, RunOptions(results=path))
    first = _lines(path)
    # Other cases, another order, a duplicate: only the two new ones run.
    configs = [CONFIGS[3], CONFIGS[1], CONFIGS[2], CONFIGS[0], CONFIGS[3]]
    outcomes = run_cases(configs, sweep_row_fields, RunOptions(results=path, resume=True))
    lines = _lines(path)

    def exact(record: dict) -> str:  # timings included: a rerun would differ
        return json.dumps(record, sort_keys=True)

    assert list(map(exact, lines[:2])) == list(map(exact, first)) and len(lines) == 4
    assert sorted(case_key(line["config"]) for line in lines) == sorted(case_key(config) for config in CONFIGS)
    done = {case_key(line["config"]): exact(line) for line in first}  # in the order their batches ended
    assert [exact(outcome.record) for outcome in outcomes[1::2]] == [done[case_key(CONFIGS[i])] for i in (1, 0)]
    assert [text(outcome.record) for outcome in outcomes] == [text(sequential[i]) for i in (3, 1, 2, 0, 3)]
    # Everything done: nothing runs, nothing is appended.
    run_cases(CONFIGS, sweep_row_fields, RunOptions(results=path, resume=True))
    assert len(_lines(path)) == 4


def test_without_resume_the_file_starts_anew(ray_cluster, tmp_path):
    path = tmp_path / "runs.jsonl"
    path.write_text("not a record\n", encoding="utf-8")
    run_cases(CONFIGS[:1], options=RunOptions(results=path))
    assert [case_key(line["config"]) for line in _lines(path)] == [case_key(CONFIGS[0])]


def test_the_progress_bar_counts_cases_from_those_already_done(ray_cluster, tmp_path, capsys):
    path = tmp_path / "runs.jsonl"
    run_cases(CONFIGS[:1], options=RunOptions(results=path))
    run_cases(CONFIGS[:3], options=RunOptions(results=path, resume=True, progress=True))
    bar = capsys.readouterr().err
    assert "1/3" in bar and "3/3" in bar and "case" in bar


def test_run_batch_is_simulate_per_config():
    (result,) = run_batch(CONFIGS[:1])
    np.testing.assert_array_equal(result.q, simulate(CONFIGS[0]).q)


@pytest.mark.parametrize(("cases", "workers", "size"), [(1, 2, 1), (32, 2, 4), (200, 2, MAX_DEFAULT_BATCH), (9, 1, 3)])
def test_the_default_batch_gives_each_worker_several_batches(cases, workers, size):
    assert default_batch_size(cases, workers) == size


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"workers": 0}, "workers must be >= 1, got 0"),
        ({"batch_size": 0}, "batch size must be >= 1 case, got 0"),
        ({"resume": True}, "resume needs a results file"),
    ],
)
def test_bad_options_are_refused_naming_the_value(options, message):
    with pytest.raises(InvalidInputError, match=message):
        RunOptions(**options)
