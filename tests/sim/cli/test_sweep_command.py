"""``stickinsect sweep`` (sim.cli.commands.sweep): its options, ``--set`` parsed by the
fields' schema, and the run it starts."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.cli.commands import sweep as sweep_command
from stickinsect.sim.cli.main import Parser, main
from stickinsect.sim.cli.options import parse_assignment
from stickinsect.sim.experiments.sweep import DEFAULT_RATIOS, ratio_label


def parser_with_sweep() -> Parser:
    parser = Parser(prog="stickinsect")
    sweep_command.add_parser(parser.add_subparsers(dest="command"))
    return parser


def test_the_subcommand_parses_every_option(tmp_path):
    parser = parser_with_sweep()
    arguments = parser.parse_args(
        [
            "sweep",
            "--ratios",
            "1/3, 0.5,1",
            "--methods",
            "qp",
            "--dynamics",
            "exact,thesis",
            "--duration",
            "2",
            "--workers",
            "1",
            "--address",
            "127.0.0.1:6379",
            "--results",
            str(tmp_path / "s.jsonl"),
            "--resume",
            "--batch-size",
            "3",
            "--output",
            str(tmp_path / "s.md"),
            "--plot",
            str(tmp_path / "s.png"),
            "--set",
            "qp_friction=0.5",
            "--set",
            "fallback_to_svd=true",
            "--set",
            "max_normal_force=None",
            "--set",
            "qp_backend=qpsolvers",
            "--set",
            "seed=3",
            "--set",
            "dt=1e-4",
            "--set",
            "qp-wrench-weights=1,1,1,2,2,1/2",
        ]
    )
    assert arguments.ratios == [1.0 / 3.0, 0.5, 1.0]
    assert (arguments.methods, arguments.dynamics, arguments.duration) == (["qp"], ["exact", "thesis"], 2.0)
    assert (arguments.workers, arguments.address, arguments.results, arguments.resume, arguments.batch_size) == (
        1,
        "127.0.0.1:6379",
        tmp_path / "s.jsonl",
        True,
        3,
    )
    assert arguments.output == tmp_path / "s.md" and arguments.plot == tmp_path / "s.png"
    assert dict(arguments.changes) == {
        "qp_friction": 0.5,
        "fallback_to_svd": True,
        "max_normal_force": None,
        "qp_backend": "qpsolvers",
        "seed": 3,
        "dt": 1e-4,
        "qp_wrench_weights": (1.0, 1.0, 1.0, 2.0, 2.0, 0.5),
    }
    defaults = parser.parse_args(["sweep"])
    assert defaults.ratios == list(DEFAULT_RATIOS) and ratio_label(defaults.ratios[2]) == "1/3"
    assert (defaults.methods, defaults.dynamics, defaults.duration) == (["svd", "qp"], ["exact"], 20.0)
    assert (defaults.workers, defaults.address, defaults.results, defaults.resume, defaults.batch_size) == (
        2,
        None,
        Path("sweep.jsonl"),
        False,
        None,
    )
    assert (defaults.output, defaults.plot, defaults.changes) == (None, None, [])


@pytest.mark.parametrize("option", [["--ratios", "1/0"], ["--ratios", "fast"], ["--set", "mu"], ["--set", "=1"]])
def test_the_subcommand_rejects_malformed_options(option, capsys):
    with pytest.raises(SystemExit):
        parser_with_sweep().parse_args(["sweep", *option])
    assert "error" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("name", "text", "value"),
    [
        ("max_normal_force", "none", None),
        ("fallback_to_svd", "True", True),
        ("fallback_to_svd", "false", False),
        ("seed", "7", 7),
        ("qp_friction", "0.25", 0.25),
        ("qp_friction", "2/5", 0.4),
        ("push_angle", "-90", -math.pi / 2),  # degrees on the command line, radians in the API
        ("qp_backend", "osqp", "osqp"),
        ("qp_wrench_weights", "1,2,3,4,5,6", (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)),
    ],
)
def test_set_values_are_parsed_by_the_fields_schema(name, text, value):
    parsed_name, parsed = parse_assignment(f"{name}={text}")
    assert parsed_name == name and parsed == value and type(parsed) is type(value)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("mu=0.5", "the configuration has no field 'mu'; it was renamed 'qp_friction'"),
        ("seed=1.5", "seed must be a whole number, got '1.5'"),
        ("qp_friction=-1", "qp_friction must be in [0, 100], got -1.0"),
        ("qp_backend=cplex", "qp_backend must be one of ('osqp', 'qpsolvers'), got 'cplex'"),
        ("fallback_to_svd=maybe", "fallback_to_svd must be true or false, got 'maybe'"),
        ("=1", "expected NAME=VALUE, got '=1'"),
    ],
)
def test_bad_set_values_name_the_value_and_the_limit(text, message, capsys):
    with pytest.raises(InvalidInputError) as caught:
        parse_assignment(text)
    assert message in str(caught.value)
    assert main(["sweep", "--set", text]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


def test_the_subcommand_runs_prints_and_writes(tmp_path, capsys, ray_cluster):
    arguments = parser_with_sweep().parse_args(
        [
            "sweep",
            "--ratios",
            "1/2",
            "--methods",
            "svd",
            "--duration",
            "0.05",
            "--results",
            str(tmp_path / "s.jsonl"),
            "--output",
            str(tmp_path / "s.md"),
            "--plot",
            str(tmp_path / "s.png"),
            "--set",
            "record_interval=0.01",
        ]
    )
    assert arguments.handler(arguments) == 0
    printed = capsys.readouterr().out
    assert printed.startswith("| r | method |") and "| 1/2 | svd | exact | yes |" in printed
    assert (tmp_path / "s.md").read_text(encoding="utf-8") == printed
    assert (tmp_path / "s.png").exists()
    assert len((tmp_path / "s.jsonl").read_text(encoding="utf-8").splitlines()) == 1


def test_the_subcommand_rejects_a_ratio_above_one():
    arguments = parser_with_sweep().parse_args(["sweep", "--ratios", "0.5,1.2", "--duration", "0.05"])
    with pytest.raises(InvalidInputError, match="got 1.2"):
        arguments.handler(arguments)
