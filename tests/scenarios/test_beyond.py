"""Issue 7's claims, walked: every speed to the tripod on finite friction, slips,
uneven ground and pushes (long; CI runs them)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.sim import SimulationConfig, simulate
from stickinsect.sim.experiments.sweep import sweep

pytestmark = pytest.mark.long

#: The attitude bound the issue asks us to state: roll and pitch over the second half.
ATTITUDE_BOUND = math.radians(5.0)
BEYOND = {
    key: value
    for key, value in SimulationConfig.beyond_thesis().to_dict().items()
    if key in ("friction", "start_pose", "support_legs", "swing_profile", "fallback_to_svd")
}


@pytest.fixture(scope="module")
def speed_range(ray_cluster):
    """QP in exact dynamics on mu = 0.5 feet, 20 s at the slowest, a middle and the tripod speed."""
    return sweep([0.1, 0.6, 1.0], methods=("qp",), duration=20.0, **BEYOND)


@pytest.mark.parametrize("index", [0, 1, 2])
def test_every_speed_to_the_tripod_walks_20_s_on_finite_friction(speed_range, index):
    row = speed_range[index]
    assert row.walks, row.fall_reason
    assert abs(row.speed_error) < 0.10
    assert max(row.max_roll, row.max_pitch) < ATTITUDE_BOUND


def test_mu_0_3_still_walks_at_r_one_half_and_counts_its_slips():
    result = simulate(SimulationConfig.beyond_thesis(friction=0.3, duration=10.0).replace(r=0.5))
    assert not result.fell, result.fall_reason
    assert abs(result.metrics["mean_forward_speed"] / result.metrics["path_speed"] - 1.0) < 0.10
    assert max(result.metrics["max_abs_roll"], result.metrics["max_abs_pitch"]) < ATTITUDE_BOUND
    assert result.metrics["slip_events"] > 0  # feet do slip (briefly, at touchdowns); the summary counts them


def test_feet_touch_down_where_the_stepped_ground_is():
    """Up a staircase of three 1 mm steps: the walk goes on, and every grounded foot
    stands on the terrain's surface (on the steps' tops, not on a flat plane's)."""
    config = SimulationConfig.beyond_thesis(
        duration=6.0, terrain="steps:height=0.001,depth=0.02,n=3,start=0.03"
    ).replace(r=0.5, body_height_reference="feet")
    simulation_result = simulate(config)
    assert not simulation_result.fell, simulation_result.fall_reason
    assert simulation_result.metrics["mean_forward_speed"] > 0.8 * simulation_result.metrics["path_speed"]
    from stickinsect.sim.physics.terrain_spec import terrain_from_spec

    ground = terrain_from_spec(config.terrain)
    feet = simulation_result.foot_positions[simulation_result.in_contact]
    clearance = ground.clearances(feet)
    assert np.abs(clearance).max() < 1e-6
    levels = np.round(ground.heights(feet) * 1e3, 6)
    assert {1.0, 2.0, 3.0} <= set(levels.tolist())  # feet stood on every step's top


def test_both_methods_survive_a_push_of_sixteen_times_the_weight():
    """A 10 ms sideways push of 150 mN (16 times the weight, 1.6 m/s of sideways speed
    change for the body) at r = 1/3 on mu = 0.5 feet: both distributions walk on
    (``stickinsect push-test`` maps the limits over three gait phases: docs/beyond.md)."""
    for method in ("svd", "qp"):
        config = SimulationConfig.beyond_thesis(duration=2.01, push_force=0.15, push_time=1.0).replace(
            r=0.3333333333, method=method
        )
        result = simulate(config)
        assert not result.fell, (method, result.fall_reason)
        assert result.push_force[:, 1].max() == pytest.approx(0.15)
