"""The speed sweep (sim.experiments.sweep): rows equal direct runs, the margin is control.stability's,
the table and the plot (the ``sweep`` subcommand: tests/sim/cli/test_sweep_command.py)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pinocchio as pin
import pytest

import stickinsect.insect as insect
from stickinsect.control.stability import stability_margins
from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.sim.experiments.ray_runner import RunOptions
from stickinsect.sim.experiments.sweep import (
    SweepRow,
    centre_of_mass_history,
    ratio_label,
    run_stability_margins,
    sweep,
    sweep_cases,
    sweep_markdown,
    sweep_plot,
    sweep_row,
    write_sweep,
)
from stickinsect.sim.simulation import simulate

DURATION = 0.3
RATIOS = (0.5, 1.0)


@pytest.fixture(scope="module")
def rows(ray_cluster) -> list[SweepRow]:
    """A short sweep on the tests' local Ray, one walk per task."""
    return sweep(RATIOS, methods=("svd", "qp"), duration=DURATION, options=RunOptions(batch_size=1))


@pytest.fixture(scope="module")
def direct():
    """r = 1 with the QP, run directly: (case, result)."""
    case = sweep_cases([1.0], methods=("qp",), duration=DURATION)[0]
    return case, simulate(case.config())


def test_rows_come_in_case_order_and_equal_a_direct_run_bit_for_bit(rows, direct):
    assert [(row.r, row.method, row.dynamics) for row in rows] == [
        (0.5, "svd", "exact"),
        (0.5, "qp", "exact"),
        (1.0, "svd", "exact"),
        (1.0, "qp", "exact"),
    ]
    case, result = direct
    row = rows[3]
    assert row == sweep_row(result)  # every field, exactly (no NaN in these runs)
    assert row.walks and row.fall_reason is None and row.fall_time is None
    metrics = result.metrics
    assert row.speed_error == metrics["mean_forward_speed"] / metrics["path_speed"] - 1.0
    assert (row.max_roll, row.max_pitch) == (metrics["max_abs_roll"], metrics["max_abs_pitch"])
    assert (row.min_legs_down, row.legs_dropped) == (metrics["min_legs_down"], metrics["legs_dropped"])


def test_the_margin_is_control_stability_on_the_runs_histories(rows, direct):
    _, result = direct
    robot = insect.load()
    # The centre of mass independently: the mass-weighted mean of every link's.
    com = []
    for q in result.q:
        pin.forwardKinematics(robot.model, robot.data, q)
        inertias = robot.model.inertias
        masses = np.array([inertias[i].mass for i in range(1, robot.model.njoints)])
        centres = np.array([robot.data.oMi[i].act(inertias[i].lever) for i in range(1, robot.model.njoints)])
        com.append(masses @ centres / masses.sum())
    com = np.array(com)
    np.testing.assert_allclose(centre_of_mass_history(result.q), com, rtol=0.0, atol=1e-15)
    margins = stability_margins(com[:, :2], result.foot_positions, result.in_contact)
    np.testing.assert_allclose(run_stability_margins(result), margins, rtol=0.0, atol=1e-15)
    half = result.time >= 0.5 * result.time[-1]
    row = rows[3]
    assert row.min_stability_margin == pytest.approx(margins[half].min(), abs=1e-15)
    assert row.mean_stability_margin == pytest.approx(margins[half].mean(), abs=1e-15)
    assert row.outside_fraction == np.mean(margins[half] < 0.0)
    # The start: six feet on the ground around the centre of mass, several mm inside.
    assert result.in_contact[0].all() and margins[0] > 5e-3


def test_optional_summary_metrics_are_the_runs_or_none(direct):
    _, result = direct
    row = sweep_row(result)
    for name in ("slip_events", "force_residual", "max_joint_torque"):
        expected = result.metrics.get(name)
        assert getattr(row, name) == (None if expected is None else float(expected))
    assert (
        sweep_row(
            dataclasses.replace(
                result,
                metrics={
                    k: v
                    for k, v in result.metrics.items()
                    if k not in ("slip_events", "force_residual", "max_joint_torque")
                },
            )
        ).slip_events
        is None
    )


def test_markdown_has_one_line_per_row_and_the_columns(rows):
    table = sweep_markdown(rows).splitlines()
    assert len(table) == 2 + len(rows)
    header = [cell.strip() for cell in table[0].strip("|").split("|")]
    assert header == [
        "r",
        "method",
        "dynamics",
        "walks",
        "speed error (%)",
        "max roll (deg)",
        "max pitch (deg)",
        "min margin (mm)",
        "mean margin (mm)",
        "CoM outside (%)",
        "min legs down",
        "SVD drops",
        "slips",
        "force residual",
        "max joint torque (uN m)",
    ]
    cells = [cell.strip() for cell in table[2].strip("|").split("|")]
    assert len(cells) == len(header)
    row = rows[0]
    assert cells[:4] == ["1/2", "svd", "exact", "yes"]
    assert cells[4] == f"{100 * row.speed_error:.1f}"
    assert cells[7] == f"{1e3 * row.min_stability_margin:.2f}"
    assert cells[10] == str(row.min_legs_down)
    assert cells[12] == ("-" if row.slip_events is None else f"{row.slip_events:g}")
    assert cells[14] == ("-" if row.max_joint_torque is None else f"{1e6 * row.max_joint_torque:.1f}")
    assert table[4].startswith("| 1 | svd | exact | yes |")


def test_markdown_of_a_fall_and_of_the_optional_metrics(rows):
    fallen = dataclasses.replace(
        rows[0],
        r=1.0 / 3.0,
        walks=False,
        fall_reason="body too low",
        fall_time=1.25,
        min_stability_margin=-math.inf,
        slip_events=3.0,
        force_residual=0.0125,
        max_joint_torque=1.5e-4,
    )
    missing = dataclasses.replace(rows[0], slip_events=None, force_residual=None, max_joint_torque=None)
    cells = [cell.strip() for cell in sweep_markdown([fallen]).splitlines()[2].strip("|").split("|")]
    assert cells[0] == "1/3"
    assert cells[3] == "falls at 1.25 s: body too low"
    assert cells[7] == "-inf"
    assert cells[12:] == ["3", "0.0125", "150.0"]
    cells = [cell.strip() for cell in sweep_markdown([missing]).splitlines()[2].strip("|").split("|")]
    assert cells[12:] == ["-", "-", "-"]


@pytest.mark.parametrize(
    ("r", "label"), [(0.1, "1/10"), (1.0 / 3.0, "1/3"), (0.5, "1/2"), (1.0, "1"), (0.123, "0.123")]
)
def test_ratio_labels_are_fractions_where_r_is_one(r, label):
    assert ratio_label(r) == label


def test_plot_and_table_are_written(rows, tmp_path):
    markdown, plot = tmp_path / "sweep.md", tmp_path / "plots" / "sweep.png"
    write_sweep(rows, markdown, plot)
    assert markdown.read_text(encoding="utf-8") == sweep_markdown(rows) + "\n"
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    fallen = dataclasses.replace(rows[0], walks=False, fall_time=0.1, fall_reason="x", min_stability_margin=-math.inf)
    assert sweep_plot([fallen, rows[1]], tmp_path / "fallen.png").stat().st_size > 0


def test_config_changes_reach_every_case_and_bad_ones_are_rejected():
    cases = sweep_cases(
        [1.0 / 3.0, 0.5], methods=("qp",), dynamics=("exact", "thesis"), duration=2.0, qp_friction=0.5, seed=3
    )
    assert [(case.dynamics, case.r) for case in cases] == [
        ("exact", 1.0 / 3.0),
        ("exact", 0.5),
        ("thesis", 1.0 / 3.0),
        ("thesis", 0.5),
    ]
    for case in cases:
        config = case.config()
        assert (config.controller.qp_friction, config.seed, config.duration, config.controller.method) == (
            0.5,
            3,
            2.0,
            "qp",
        )
    with pytest.raises(InvalidInputError, match="no field 'stance_widht'; did you mean 'stance_width'"):
        sweep_cases([0.5], stance_widht=0.5)
    with pytest.raises(InvalidInputError, match="\\['r'\\] are swept"):
        sweep_cases([0.5], r=0.5)
    with pytest.raises(InvalidInputError, match="method"):
        sweep_cases([0.5], methods=("lstsq",))
    with pytest.raises(InvalidInputError, match="dynamics"):
        sweep_cases([0.5], dynamics=("euler",))
    with pytest.raises(InvalidInputError, match="ratios"):
        sweep_cases([])


@pytest.mark.parametrize("r", [0.0, -0.5, 1.5])
def test_a_ratio_outside_0_1_is_rejected_naming_it_and_the_limit(r):
    with pytest.raises(InvalidInputError) as raised:
        sweep([0.5, r], duration=DURATION)
    assert f"got {r}" in str(raised.value) and "(0, 1]" in str(raised.value)


def test_a_nan_ratio_is_rejected():
    with pytest.raises(NonFiniteError, match="nan"):
        sweep_cases([math.nan])


@pytest.mark.long
def test_the_centre_of_mass_stays_inside_the_support_polygon_up_to_the_tripod(ray_cluster):
    """10-s walks: at r = 1/2 the centre of mass stays more than 2 mm inside the support polygon.
    At r = 1 it was outside it for 46 % of the second half, on one or two feet (issue 7); since
    issue 22's shifted strokes the tripod keeps three feet down and the centre of mass inside
    (measured: 2.16 mm at least, 0 % outside)."""
    half, tripod = sweep([0.5, 1.0], methods=("svd",), duration=10.0)
    assert half.walks and half.min_legs_down == 3
    assert half.min_stability_margin > 2e-3 and half.outside_fraction == 0.0
    assert tripod.walks and tripod.min_legs_down == 3
    assert tripod.min_stability_margin > 1e-3 and tripod.outside_fraction == 0.0
