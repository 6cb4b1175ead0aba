"""The thesis-vs-exact comparison of ``stickinsect compare-dynamics`` (sim/experiments/compare_dynamics.py)."""

from __future__ import annotations

import numpy as np

from stickinsect.sim.experiments.compare_dynamics import compare_thesis_and_exact, differences_markdown


def test_thesis_body_falls_where_the_exact_body_is_held(stick_insect):
    """Under the static holding torque the thesis's scheme (3.7) loses the support that the
    grounded legs pass on to the body: its body acceleration differs from the exact one by
    about 0.23 g (2.3 m/s^2) whatever the stance."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    differences = compare_thesis_and_exact(robot, q0, samples=40, seed=1)
    assert sum(d.linear.size for d in differences) >= 20
    for d in differences:
        assert d.feet_down >= 3
        assert 1.5 < np.median(d.linear) < 3.5
        assert np.median(d.angular) > 1.0
    assert differences_markdown(differences).count("\n") == len(differences) + 1
