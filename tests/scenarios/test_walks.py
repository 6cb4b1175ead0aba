"""The thesis's walks (4.4) reproduced: r = 1/10, 1/3, 1/2 for 10 s from its initial condition.

Long: each walk is 100,000 steps. CI runs them (``pytest -m long``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.sim import SimulationConfig, simulate

pytestmark = pytest.mark.long

DURATION = 10.0


def _report(result) -> str:
    m = result.metrics
    return (
        f"r={result.config.controller.r:.3g} {result.config.controller.method}/{result.config.dynamics}: "
        f"fell={result.fell} ({result.fall_reason}) speed {m['mean_forward_speed'] * 1e3:.2f} of "
        f"{m['path_speed'] * 1e3:.2f} mm/s, height rms {m['height_rms_error'] * 1e3:.3f} mm, "
        f"roll {math.degrees(m['max_abs_roll']):.2f} pitch {math.degrees(m['max_abs_pitch']):.2f} "
        f"yaw {math.degrees(m['max_abs_yaw']):.2f} deg, min legs down {m['min_legs_down']}"
    )


@pytest.mark.parametrize("method", ["svd", "qp"])
@pytest.mark.parametrize("r", [0.1, 1.0 / 3.0, 0.5])
def test_exact_dynamics_walk_does_not_fall_and_keeps_the_path_speed(r, method):
    """Exact dynamics: no fall in 10 s, mean speed within 10 % of the foot path's L r / t_swing."""
    result = simulate(SimulationConfig(duration=DURATION).replace(r=r, method=method))
    print(_report(result))
    assert not result.fell, result.fall_reason
    speed, path = result.metrics["mean_forward_speed"], result.metrics["path_speed"]
    assert abs(speed - path) <= 0.10 * path
    # The body is controlled: height within 1 mm, attitude within 10 deg (reported above).
    assert result.metrics["height_rms_error"] < 1e-3
    assert max(result.metrics["max_abs_roll"], result.metrics["max_abs_pitch"]) < math.radians(10.0)
    if method == "qp":
        assert result.metrics["legs_dropped"] == 0


@pytest.mark.parametrize("r", [0.1, 1.0 / 3.0, 0.5])
def test_thesis_dynamics_walk_ends_cleanly_whatever_happens(r):
    """Thesis dynamics (Eq. 3.7 literally): walking or fallen, the result says which and holds no garbage."""
    result = simulate(SimulationConfig(duration=DURATION, dynamics="thesis").replace(r=r, method="svd"))
    print(_report(result))
    assert np.all(np.isfinite(result.q)) and np.all(np.isfinite(result.v))
    assert result.fell == (result.fall_reason is not None)
    if not result.fell:
        assert result.metrics["duration_s"] == pytest.approx(DURATION, abs=result.config.record_interval)
