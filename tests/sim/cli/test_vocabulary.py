"""One vocabulary across the subcommands (sim/cli/options.py): ``--workers`` everywhere (the
former ``coordination --processes`` warns), ``--set NAME=VALUE`` and ``--NAME VALUE`` alike on
every subcommand that runs walks, no field option that the subcommand silently overrides,
``results FILE``, ``--version``."""

from __future__ import annotations

import json
import subprocess

import pytest

import stickinsect
from stickinsect.sim.cli.main import build_parser, main
from stickinsect.sim.cli.options import changes_from_default, config_from_arguments
from stickinsect.sim.config import SimulationConfig

#: The subcommands that run walks, each with the arguments it needs besides the fields.
WALKING = {"run": [], "push-test": [], "coordination": ["recovery"], "sweep": []}


def parsed(command: str, *options: str):
    return build_parser().parse_args([command, *WALKING[command], *options])


def configured(command: str, *options: str) -> SimulationConfig:
    arguments = parsed(command, *options)
    if command == "sweep":  # the sweep takes changes to the default configuration
        return SimulationConfig().replace(**changes_from_default(arguments))
    return config_from_arguments(arguments)


@pytest.mark.parametrize("command", list(WALKING))
def test_set_and_the_field_options_are_the_same_on_every_walking_subcommand(command):
    by_flags = configured(command, "--friction", "0.5", "--qp-wrench-weights", "1,1,1,2,2,2", "--push-angle", "-90")
    by_set = configured(
        command, "--set", "friction=0.5", "--set", "qp_wrench_weights=1,1,1,2,2,2", "--set", "push_angle=-90"
    )
    assert by_flags == by_set != SimulationConfig()
    assert by_flags.friction == 0.5 and by_flags.controller.qp_wrench_weights[3] == 2.0
    assert by_flags.push_angle == pytest.approx(-1.5707963267948966, rel=1e-15)  # degrees in, radians kept


def test_the_sweep_takes_the_preset_too():
    assert configured("sweep", "--preset", "beyond").friction == SimulationConfig.beyond_thesis().friction


@pytest.mark.parametrize(
    ("command", "options", "message"),
    [
        ("push-test", ["--duration", "5"], "push-test sets duration itself (each trial runs to its push's end"),
        ("push-test", ["--set", "duration=5"], "--set duration: push-test sets duration itself"),
        ("push-test", ["--push-time", "2"], "push-test sets push_time itself (--push-times)"),
        ("push-test", ["--push-force", "0.1"], "push-test sets push_force itself (--forces)"),
        ("push-test", ["--method", "qp"], "push-test sets method itself (--methods)"),
        ("sweep", ["--r", "0.5"], "sweep sets r itself (--ratios)"),
        ("sweep", ["--set", "r=0.5"], "--set r: sweep sets r itself (--ratios)"),
        ("coordination", ["recovery", "--gait", "rules"], "coordination sets gait itself (--gaits)"),
        ("coordination", ["speed", "--r", "0.5"], "coordination speed sets r itself (--ratios)"),
        ("coordination", ["obstacles", "--terrain", "flat"], "coordination obstacles sets terrain itself"),
    ],
)
def test_a_field_the_subcommand_sets_itself_is_refused_not_overridden(capsys, monkeypatch, command, options, message):
    from stickinsect.sim.experiments import ray_runner

    monkeypatch.setattr(ray_runner, "run_cases", lambda *a, **k: pytest.fail("walks started"))
    assert main([command, *options]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "Traceback" not in err


def test_workers_everywhere_and_the_former_processes_warns(capsys):
    for command in ("sweep", "push-test", "results", "coordination"):
        extra = ["speed"] if command == "coordination" else []
        assert build_parser().parse_args([command, *extra, "--workers", "3"]).workers == 3
    arguments = build_parser().parse_args(["coordination", "speed", "--processes", "1"])
    assert arguments.workers == 1
    assert capsys.readouterr().err == "stickinsect coordination: warning: --processes is deprecated; use --workers\n"
    assert main(["coordination", "--help"]) == 0
    help_text = capsys.readouterr().out
    assert "--workers N" in help_text and "--processes" not in help_text
    assert main(["sweep", "--workers", "0"]) == 2
    assert "argument --workers: workers must be at least 1, got 0" in capsys.readouterr().err


def test_version(stickinsect_command):
    completed = subprocess.run([*stickinsect_command, "--version"], capture_output=True, text=True, check=True)
    assert completed.stdout == f"stickinsect {stickinsect.__version__}\n"


def _record(r: float, method: str) -> dict:
    """A results-file line as run_cases writes it (a real walk's summary, 0.01 s)."""
    from stickinsect.sim.simulation import simulate

    result = simulate(SimulationConfig(duration=0.01).replace(r=r, method=method))
    summary = json.loads(json.dumps(result.summary(), default=float))
    return {"config": summary["config"], "row": {}, "summary": summary}


def test_results_file_tabulates_without_running_a_walk(tmp_path, capsys, monkeypatch):
    from stickinsect.sim.experiments import ray_runner

    path = tmp_path / "results.jsonl"
    path.write_text("".join(json.dumps(_record(r, m)) + "\n" for r, m in ((0.5, "svd"), (1 / 3, "qp"))))
    monkeypatch.setattr(ray_runner, "run_cases", lambda *a, **k: pytest.fail("walks started"))
    assert main(["results", str(path), "--output", str(tmp_path / "table.md")]) == 0
    out = capsys.readouterr().out
    assert "| 1/2 | svd | exact | yes | 0.01 |" in out and "| 1/3 | qp | exact | yes | 0.01 |" in out
    assert (tmp_path / "table.md").read_text(encoding="utf-8") == out


@pytest.mark.parametrize(
    ("content", "options", "message"),
    [
        (None, [], "cannot read the results file"),
        ('{"x": 1}\n', [], "line 1 is no walk's record"),
        ("not json\n", [], "line 1 is no walk's record"),
        ("\n", [], "holds no walk"),
        ('{"x": 1}\n', ["--figures", "figs"], "--figures needs walks run now"),
    ],
)
def test_a_bad_results_file_is_one_line(tmp_path, capsys, content, options, message):
    path = tmp_path / "results.jsonl"
    if content is not None:
        path.write_text(content)
    assert main(["results", str(path), *options]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err
