"""Standing still on rigid feet: the grounded feet's drift (thesis 3.4, future work 5.2.1)."""

from __future__ import annotations

import pytest

from stickinsect.sim.experiments.standing import standing_drift

DT = 1e-4


def test_standing_drift_short(stick_insect):
    """Semi-implicit Euler with projection holds the grounded feet on their anchors."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    report = standing_drift(robot, q0, duration=0.2, dt=DT)
    assert report.liftoffs == 0
    assert report.max_drift < 1e-9


@pytest.mark.long
@pytest.mark.parametrize("scheme,dynamics", [("semi_implicit", "exact"), ("euler", "thesis")])
def test_standing_drift_10s(stick_insect, scheme, dynamics):
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    report = standing_drift(robot, q0, duration=10.0, dt=DT, scheme=scheme, dynamics=dynamics)
    print(f"{scheme}/{dynamics}: max drift {report.max_drift:.3e} m, liftoffs {report.liftoffs}")
    if scheme == "semi_implicit":
        assert report.max_drift < 1e-9
