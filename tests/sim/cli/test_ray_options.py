"""The Ray options of ``sweep``, ``push-test`` and ``results`` (sim.cli.ray_options), with
real ``stickinsect sweep`` processes joining the tests' local Ray by ``--address``: a
sweep killed mid-way (SIGKILL) keeps its finished cases and ``--resume`` completes it with
every case exactly once; SIGINT and SIGTERM keep the finished cases and exit 130 and 143."""

from __future__ import annotations

import json
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest

from stickinsect.sim.cli.main import build_parser
from stickinsect.sim.experiments.results_file import case_key
from stickinsect.sim.experiments.sweep import sweep_cases

RATIOS = (0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
DURATION = 0.4
#: The sweep's cases: one walk per Ray task, so the results file grows case by case.
SWEEP = [
    "sweep",
    "--ratios",
    ",".join(map(str, RATIOS)),
    "--methods",
    "svd,qp",
    "--duration",
    str(DURATION),
    "--batch-size",
    "1",
    "--set",
    "record_interval=0.01",
]


def _expected_keys() -> list[str]:
    cases = sweep_cases(RATIOS, methods=("svd", "qp"), duration=DURATION, record_interval=0.01)
    return sorted(case_key(case.config()) for case in cases)


def _keys(path: Path) -> list[str]:
    return sorted(case_key(json.loads(line)["config"]) for line in path.read_text(encoding="utf-8").splitlines())


def _start_and_wait_for(command: list[str], path: Path, cases: int) -> subprocess.Popen:
    """Start the sweep and return once ``cases`` finished cases are in ``path``."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline and process.poll() is None:
        if path.exists() and len(path.read_bytes().splitlines()) >= cases:
            return process
        time.sleep(0.05)
    process.kill()
    raise AssertionError(f"the sweep did not finish {cases} cases: {process.communicate()[1]}")


@pytest.mark.parametrize("command", ["sweep", "push-test", "results"])
def test_every_many_walk_command_has_the_ray_options(command):
    arguments = build_parser().parse_args(
        [command, "--workers", "3", "--results", "x.jsonl", "--resume", "--address", "head:6379", "--batch-size", "2"]
    )
    assert (arguments.workers, arguments.results, arguments.resume, arguments.address, arguments.batch_size) == (
        3,
        Path("x.jsonl"),
        True,
        "head:6379",
        2,
    )
    assert build_parser().parse_args([command]).results == Path(f"{command}.jsonl")


def test_a_killed_sweep_keeps_its_finished_cases_and_resume_completes_it_once_each(
    tmp_path, stickinsect_command, ray_cluster
):
    results = tmp_path / "sweep.jsonl"
    command = [*stickinsect_command, *SWEEP, "--address", ray_cluster, "--results", str(results)]
    process = _start_and_wait_for(command, results, 3)
    process.send_signal(signal.SIGKILL)
    process.communicate(timeout=30.0)
    kept = _keys(results)
    assert 3 <= len(kept) < len(_expected_keys()) and len(set(kept)) == len(kept)
    resumed = subprocess.run([*command, "--resume"], capture_output=True, text=True, timeout=300.0)
    assert resumed.returncode == 0, resumed.stderr
    assert _keys(results) == _expected_keys()  # every case exactly once
    assert resumed.stdout.count("| exact |") == len(_expected_keys())  # the whole table, resumed rows too


@pytest.mark.parametrize(("signal_number", "exit_code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_stop_signal_keeps_the_finished_cases_and_exits_with_the_signals_code(
    tmp_path, stickinsect_command, ray_cluster, signal_number, exit_code
):
    results = tmp_path / "sweep.jsonl"
    command = [*stickinsect_command, *SWEEP, "--address", ray_cluster, "--results", str(results)]
    process = _start_and_wait_for(command, results, 2)
    process.send_signal(signal_number)
    _, stderr = process.communicate(timeout=60.0)
    assert process.returncode == exit_code, stderr
    assert "Traceback" not in stderr
    name = signal.Signals(signal_number).name
    assert f"stopped by {name} after" in stderr and "--resume" in stderr
    kept = _keys(results)
    assert 2 <= len(kept) < len(_expected_keys()) and set(kept) <= set(_expected_keys())


def test_an_address_where_no_cluster_answers_is_an_error_before_any_walk(tmp_path, stickinsect_command):
    with socket.socket() as probe:  # a port that nothing listens on once the probe is closed
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    results = tmp_path / "sweep.jsonl"
    finished = subprocess.run(
        [*stickinsect_command, *SWEEP, "--address", f"127.0.0.1:{port}", "--results", str(results)],
        capture_output=True,
        text=True,
        timeout=60.0,
    )
    assert finished.returncode == 2
    assert f"no Ray cluster answers at '127.0.0.1:{port}' within 5 s" in finished.stderr
    assert finished.stderr.count("\n") == 1 and results.read_text(encoding="utf-8") == ""
