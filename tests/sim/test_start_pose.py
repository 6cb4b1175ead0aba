"""The random start posture (issue 22 item 5): start_pose="random" in sim/simulation.py's reset."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim import Simulation, SimulationConfig


def _start(seed: int | None, gait: str = "rules") -> Simulation:
    return Simulation(
        SimulationConfig(start_pose="random", seed=seed, duration=0.01, backend="python").replace(gait=gait)
    )


def test_the_same_seed_gives_the_same_pose_another_seed_another():
    first, again, other = _start(3), _start(3), _start(4)
    assert np.array_equal(first.q, again.q)
    assert np.array_equal(first.controller.gait_generator.phases, again.controller.gait_generator.phases)
    assert not np.allclose(first.q, other.q)


def test_every_foot_is_reached_on_the_ground_within_its_stroke():
    for seed in range(5):
        simulation = _start(seed)
        controller = simulation.controller
        path = controller.foot_path
        terms = simulation.robot.compute_terms(simulation.q, np.zeros(simulation.robot.nv))
        feet = terms.foot_positions_body
        stroke = feet[:, 0] - path.stroke_centres[:, 0]
        assert (np.abs(stroke) <= 0.5 * path.stride_length + 1e-9).all()
        # Reachable: the legs' inverse kinematics put each foot where it was drawn, on the ground
        # (not touchdown_depth into it, where the stance path starts).
        theta = controller.gait_generator.phases
        desired, _ = path.desired(theta, np.zeros(6))
        assert np.allclose(feet[:, :2], desired[:, :2], rtol=0, atol=1e-9)
        assert np.allclose(simulation.robot.foot_positions(simulation.q)[:, 2], 0.0, atol=1e-9)
        assert simulation.contact.in_contact.all()


def test_the_draw_is_uniform_over_the_stroke():
    strokes = np.concatenate([_start(seed, gait="cpg").controller.gait_generator.phases for seed in range(30)])
    assert (strokes >= 0.0).all() and (strokes < 1.0).all()  # every leg starts in stance
    counts, _ = np.histogram(strokes, bins=4, range=(0.0, 1.0))
    assert counts.min() >= 25  # 180 draws, 45 a quarter expected


def test_a_random_start_needs_a_seed():
    with pytest.raises(InvalidInputError, match="seed"):
        _start(None)
