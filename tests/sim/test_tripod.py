"""Issue 22 item 2: the CPG's tripod at r = 1 keeps three loaded feet.

The cause of the two-footed tripod was the foot path's geometry: with the thesis's strokes
centred on the attachment points (4.1), a tripod's support triangle leaves the centre of mass
behind its middle-hind edge for the first sixth of its stance, so at r = 1, where no other foot
carries, the body tips back about that edge and lifts the front foot (measured: L1 and R1 in
the air for the first 46 % of their stance). ``stroke_shift`` moves the middle and hind strokes
back, and ``touchdown_depth`` (30 um) lands the hind feet that then still hovered micrometres
above the ground at r = 3/4 (docs/beyond.md, "The tripod at r = 1").
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.control import ControllerConfig, WalkingController
from stickinsect.control.stability import stability_margin
from stickinsect.sim.config import PRESETS, SimulationConfig
from stickinsect.sim.metrics import second_half
from stickinsect.sim.simulation import simulate

#: The two tripods (indices into L1, L2, L3, R1, R2, R3).
TRIPODS = ((0, 4, 2), (3, 1, 5))


def _tripod_margins(robot, config: ControllerConfig) -> np.ndarray:
    """The centre of mass's margin (m) inside each tripod's desired feet, over its stance
    (rows: stance phases 0 .. 1, columns: the tripods), the body level at H_B."""
    controller = WalkingController(robot, config)
    terms = robot.compute_terms(robot.initial_configuration(), np.zeros(robot.nv))
    com = (terms.centre_of_mass - terms.body_position) @ terms.body_rotation
    phases = np.linspace(0.0, 1.0 - 1e-9, 101)
    margins = np.empty((phases.size, len(TRIPODS)))
    for row, theta in enumerate(phases):
        feet, _ = controller.foot_path.desired([theta] * 6, [0.0] * 6)
        for column, tripod in enumerate(TRIPODS):
            margins[row, column] = stability_margin(com[:2], feet[list(tripod), :2])
    return margins


def test_the_thesis_strokes_leave_the_centre_of_mass_outside_the_new_tripod(stick_insect):
    """The mechanism: centred strokes put the centre of mass behind the tripod's middle-hind
    edge at the start of its stance (negative margin), the default shifts keep it at least
    0.5 mm inside each tripod over the whole stance."""
    thesis = _tripod_margins(stick_insect, ControllerConfig(stroke_shift=(0.0, 0.0, 0.0)))
    assert thesis[0].max() < -1e-3  # about 1.8 mm outside at the stance start
    assert (thesis[-1] > 0.0).all()
    shifted = _tripod_margins(stick_insect, ControllerConfig())
    assert shifted.min() > 0.5e-3


def test_the_shift_moves_each_segments_path_forward_on_both_backends(stick_insect):
    from stickinsect.sim.core.walk import core_foot_path

    shift = (1e-3, -2e-3, -4e-3)
    controller = WalkingController(stick_insect, ControllerConfig(stroke_shift=shift))
    centred = WalkingController(stick_insect, ControllerConfig(stroke_shift=(0.0, 0.0, 0.0)))
    theta, rates = [0.1, 0.5, 0.9, 1.2, 1.5, 1.8], [4.0] * 6
    moved, velocity = controller.foot_path.desired_scalar(theta, rates)
    thesis, thesis_velocity = centred.foot_path.desired_scalar(theta, rates)
    np.testing.assert_allclose(moved[:, 0] - thesis[:, 0], np.tile(shift, 2), atol=1e-15)
    np.testing.assert_array_equal(moved[:, 1:], thesis[:, 1:])
    np.testing.assert_array_equal(velocity, thesis_velocity)
    native = core_foot_path(controller.foot_path)
    core_position, core_velocity = native.desired(np.array(theta), np.array(rates))
    np.testing.assert_array_equal(core_position, moved)
    np.testing.assert_array_equal(core_velocity, velocity)


def test_a_robot_without_three_legs_a_side_keeps_its_strokes_centred(solo12, monkeypatch):
    from stickinsect.control.gait import GAIT_GENERATORS
    from tests.control.test_registries import Standstill

    monkeypatch.setitem(GAIT_GENERATORS, "standstill", lambda config, n_legs: Standstill(n_legs))
    config = ControllerConfig(gait="standstill", stance_width=0.1, body_height=0.3)
    controller = WalkingController(solo12, config)
    np.testing.assert_array_equal(controller.foot_path.stroke_shifts, np.zeros(4))


def test_bad_stroke_shifts_name_the_value_and_the_limit(stick_insect):
    from stickinsect.control.footpath import FootPath
    from stickinsect.errors import InvalidInputError

    with pytest.raises(InvalidInputError, match="stroke_shift"):
        ControllerConfig(stroke_shift=(0.0, 0.0, 1.0))
    with pytest.raises(InvalidInputError, match="stroke_shifts must be 6 finite lengths"):
        FootPath.from_robot(stick_insect, stroke_shifts=[0.0, math.nan, 0.0, 0.0, 0.0, 0.0])


#: The thesis preset's 1 s walk at r = 1 before issue 22 (main at 8c69ecb, core): the body's
#: pose at its last sample.
THESIS_WALK_END = [
    0.04821715278186059,
    0.0002565925020283731,
    0.008010803023896375,
    -0.003488203000909888,
    0.004313120306811006,
    0.0011767833929999891,
    0.9999839221776965,
]


def test_the_thesis_preset_walks_as_the_defaults_did_before_issue_22():
    thesis = simulate(PRESETS["thesis"](), duration=1.0, r=1.0)
    spelled_out = simulate(SimulationConfig(stroke_shift=(0.0, 0.0, 0.0), touchdown_depth=0.0, r=1.0, duration=1.0))
    assert thesis.config.backend == "core"
    np.testing.assert_array_equal(thesis.q, spelled_out.q)
    np.testing.assert_array_equal(thesis.contact_forces, spelled_out.contact_forces)
    assert thesis.q[-1, :7].tolist() == THESIS_WALK_END


def _support_walk(config: SimulationConfig, r: float):
    result = simulate(config, duration=6.0, r=r, record_interval=1e-3)
    window = second_half(result.time)
    stance = float(result.in_stance[window].mean())
    contact = float(result.in_contact[window].mean())
    return result, result.metrics, stance, contact


@pytest.mark.long
@pytest.mark.parametrize(
    ("preset", "r"),
    [("default", 1.0 / 3.0), ("default", 0.75), ("default", 1.0), ("beyond", 1.0)],
    ids=["r=1/3", "r=3/4", "r=1", "beyond r=1"],
)
def test_the_cpg_walk_keeps_three_loaded_feet(preset, r):
    """Issue 22's Done-when for the CPG on the core (6 s, the preset's configuration). Measured:
    at least 3 loaded feet at every sample of the default walks' second halves (4 at r = 1/3),
    contact duty within 0.002 of the stance's, speed within 0.2 % of the path's, roll and pitch
    below 0.05 deg; the beyond preset at r = 1: at least 3, contact duty 0.506, roll 0.09 deg."""
    result, metrics, stance, contact = _support_walk(PRESETS[preset](), r)
    assert result.config.backend == "core" and metrics["backend_reason"] is None
    assert not metrics["fell"]
    assert abs(metrics["mean_forward_speed"] / metrics["path_speed"] - 1.0) <= 0.03, metrics
    assert metrics["under_three_loaded_share"] <= 0.01, metrics
    assert metrics["longest_under_three_loaded_s"] <= 0.05, metrics
    assert max(metrics["max_abs_roll"], metrics["max_abs_pitch"]) <= math.radians(3.0), metrics
    assert abs(contact - stance) <= 0.02, (contact, stance)
