"""The run's options (sim.cli.options): one per configuration field, from the schema;
presets; bad values as one-line errors with exit code 2."""

from __future__ import annotations

import dataclasses
import math
from fractions import Fraction

import pytest

from stickinsect.control import ControllerConfig
from stickinsect.schema import settings
from stickinsect.sim.cli.main import build_parser, main
from stickinsect.sim.cli.options import COMMON_FIELDS, cli_setting, config_from_arguments, readable
from stickinsect.sim.config import PRESETS, SimulationConfig, field_settings


def run_config(*options: str) -> SimulationConfig:
    return config_from_arguments(build_parser().parse_args(["run", *options]))


def help_text(capsys, command: str = "run", flag: str = "--help-all") -> str:
    assert main([command, flag]) == 0
    return " ".join(capsys.readouterr().out.split())  # argparse wraps lines


def test_every_field_of_both_configs_is_an_option(capsys):
    names = [f.name for f in dataclasses.fields(ControllerConfig)]
    names += [f.name for f in dataclasses.fields(SimulationConfig) if f.name != "controller"]
    assert list(field_settings()) == names
    text = help_text(capsys)
    for name in names:
        assert f"--{name.replace('_', '-')} " in text


def test_help_all_shows_help_unit_range_choices_and_a_readable_default(capsys):
    text = help_text(capsys)
    assert "--r FLOAT speed ratio r = t_swing / t_stance (2.9) (in (0, 1]; default 1/3)" in text
    assert "--leg-kp FLOAT leg PD proportional gain K_p (4.2) (unit 1/s^2; in [0, 1e+08]; default 10000)" in text
    assert (
        "--dt FLOAT time step (the thesis's Euler: 1e-4; the default gains need at most 2e-4) "
        "(unit s; in [1e-06, 0.01]; default 0.0001)"
    ) in text
    assert "--method {svd,qp}" in text and "(one of svd, qp; default svd)" in text
    assert "--qp-wrench-weights X,X,X,X,X,X" in text and "6 comma-separated numbers; default 1,1,1,1,1,1" in text
    assert "--friction NONE|FLOAT" in text and "--preset {beyond,default,thesis}" in text
    assert "0.3333333333333333" not in text
    unwrapped = "".join(text.split())  # argparse also breaks lines at hyphens
    for name in field_settings():  # every help line is the schema's, in the command line's units
        meta, shown, _ = cli_setting(name)
        default = SimulationConfig().to_dict()[name]
        described = meta.describe(readable(shown(default) if isinstance(default, float) else default))
        assert "".join(described.split()) in unwrapped


def test_angles_are_degrees_on_the_command_line_and_radians_in_the_api(capsys):
    text = help_text(capsys)
    assert (
        "--fall-tilt FLOAT the body counts as fallen when |roll| or |pitch| exceeds this "
        "(unit deg; in (0, 180]; default 45)" in text
    )
    assert (
        "--push-angle FLOAT the push's direction from the walking direction (unit deg; in [-360, 360]; default 90)"
        in text
    )
    assert run_config("--fall-tilt", "45", "--push-angle", "90") == SimulationConfig()
    assert run_config("--push-angle", "-30").push_angle == pytest.approx(-math.pi / 6, rel=1e-15)
    assert run_config("--set", "fall_tilt=30").fall_tilt == pytest.approx(math.pi / 6, rel=1e-15)
    assert main(["run", "--fall-tilt", "200"]) == 2
    assert "argument --fall-tilt: fall_tilt must be in (0, 180] deg, got 200.0" in capsys.readouterr().err


def test_help_is_short_and_names_help_all(capsys):
    assert main(["run", "--help"]) == 0
    out = capsys.readouterr().out
    assert len(out.splitlines()) < 70  # was 361 lines with every field
    text = " ".join(out.split())
    assert "--help-all" in text and "--set NAME=VALUE" in text and "angles in degrees" in text
    for name in COMMON_FIELDS:
        assert f"--{name.replace('_', '-')} " in text
    assert "--qp-wrench-weights" not in text  # every field: --help-all
    assert run_config("--qp-wrench-weights", "1,1,1,2,2,2").controller.qp_wrench_weights[3] == 2.0  # still parsed


@pytest.mark.parametrize("value", [1 / 3, 0.25, 1e-4, 10000.0, 2.5e-3, 2 / 3, 0.1, (1.0, 0.5), None, True])
def test_readable_defaults_read_back_as_the_value(value):
    text = readable(value)
    assert len(text) <= 12
    if isinstance(value, float):
        assert float(Fraction(text)) == value


def test_push_test_has_the_same_options(capsys):
    text = help_text(capsys, "push-test")
    assert "--qp-wrench-weights X,X,X,X,X,X" in text and "--forces" in text
    assert "--preset {beyond,default,thesis}" in text
    assert "--set NAME=VALUE" in text


def test_no_option_is_the_default_configuration():
    assert run_config() == SimulationConfig() == PRESETS["default"]()
    # The thesis preset is the defaults with the thesis's centred strokes (issue 22).
    thesis = SimulationConfig(stroke_shift=(0.0, 0.0, 0.0), touchdown_depth=0.0)
    assert PRESETS["thesis"]() == thesis != SimulationConfig()


def test_tuples_and_nullable_fields():
    config = run_config("--qp-wrench-weights", "1,1,1,2,2,2", "--friction", "0.4", "--seed", "none", "--r", "1/2")
    assert config.controller.qp_wrench_weights == (1.0, 1.0, 1.0, 2.0, 2.0, 2.0)
    assert config.friction == 0.4 and config.seed is None and config.controller.r == 0.5
    assert run_config("--fallback-to-svd", "yes").controller.fallback_to_svd is True


def test_preset_beyond_is_beyond_thesis_plus_the_options():
    assert run_config("--preset", "beyond") == SimulationConfig.beyond_thesis()
    config = run_config(
        "--preset",
        "beyond",
        "--r",
        "0.5",
        "--friction",
        "none",
        "--qp-wrench-weights",
        "1,1,1,2,2,2",
        "--duration",
        "3",
    )
    assert config == SimulationConfig.beyond_thesis(
        r=0.5, friction=None, qp_wrench_weights=(1, 1, 1, 2, 2, 2), duration=3.0
    )
    assert config.controller.method == "qp" and config.controller.support_legs == "stable"
    assert run_config("--preset", "thesis", "--method", "qp") == SimulationConfig.thesis().replace(method="qp")


def test_block_options_carry_the_block():
    config = run_config("--block-leg", "L2", "--block-time", "3", "--block-duration", "0.3")
    assert config == SimulationConfig(block_leg="L2", block_time=3.0, block_duration=0.3)
    assert run_config("--block-leg", "none").block_leg is None


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--r", "1.5"], "argument --r: r must be in (0, 1], got 1.5"),
        (["--r", "fast"], "argument --r: r must be a number, got 'fast'"),
        (["--dt", "0"], "argument --dt: dt must be in [1e-06, 0.01] s, got 0.0"),
        (["--method", "newton"], "argument --method: method must be one of ('svd', 'qp'), got 'newton'"),
        (["--seed", "1.5"], "argument --seed: seed must be a whole number, got '1.5'"),
        (["--friction", "none", "--leg-kp", "-1"], "argument --leg-kp: leg_kp must be in [0, 1e+08] 1/s^2, got -1.0"),
        (["--qp-wrench-weights", "1,1,1"], "qp_wrench_weights must hold 6 numbers, got 3"),
        (["--qp-wrench-weights", "1,1,1,1,1,-2"], "qp_wrench_weights[5] must be in [0, 1e+06], got -2.0"),
        (["--block-leg", "L4"], "block_leg must be one of ('L1', 'L2', 'L3', 'R1', 'R2', 'R3'), got 'L4'"),
        (["--block-duration", "-0.3"], "block_duration must be in (0, 3600] s, got -0.3"),
        (["--fallback-to-svd", "maybe"], "fallback_to_svd must be true or false, got 'maybe'"),
        (["--preset", "fastest"], "argument --preset: invalid choice: 'fastest'"),
        (
            ["--record-interval", "1e-5", "--duration", "0.01"],
            "record_interval 1e-05 must be at least dt 0.0001 s (one step)",
        ),
    ],
)
def test_bad_values_are_one_line_and_exit_code_2(options, message, capsys):
    assert main(["run", "--quiet", *options]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("stickinsect run: error: ") and message in err
    assert "Traceback" not in err


def test_options_are_never_abbreviated(capsys):
    """--height-k is a prefix of --height-kp and --height-kd: refused, not guessed."""
    assert main(["run", "--quiet", "--height-k", "3"]) == 2
    assert "unrecognized arguments: --height-k 3" in capsys.readouterr().err


def test_settings_of_every_field_are_the_dataclasses():
    declared = {f.name: meta for config in (ControllerConfig, SimulationConfig) for f, meta in settings(config)}
    assert field_settings() == declared
