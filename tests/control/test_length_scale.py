"""The SVD's torque weighting 1/l (DEFAULT_LENGTH_SCALE) against the literal pseudo-inverse of
(4.7) (l = 1 m): on random stances they agree wherever the wrench can be met exactly."""

from __future__ import annotations

import numpy as np

import stickinsect.insect as insect
from stickinsect.control.forces import distribute_svd_detailed
from stickinsect.control.forces.wrench import DEFAULT_LENGTH_SCALE

PARAMETERS = insect.DEFAULT_PARAMETERS
NOMINAL_FEET = np.array([PARAMETERS.nominal_foot_position(leg) for leg in range(6)])
WEIGHT = PARAMETERS.total_mass * PARAMETERS.gravity


def random_stances(rng, n: int):
    """Feet within 2 mm of the nominal ones, random contact sets (at least one foot), and
    the weight plus random horizontal forces (0.2 W) and torques (0.2 W x 20 mm)."""
    for _ in range(n):
        feet = NOMINAL_FEET + rng.uniform(-2e-3, 2e-3, size=(6, 3))
        in_contact = rng.random(6) < 0.6
        if not in_contact.any():
            in_contact[rng.integers(6)] = True
        wrench = np.concatenate(
            (
                [0.0, 0.0, WEIGHT] + rng.uniform(-0.2, 0.2, 3) * WEIGHT * [1, 1, 0],
                rng.uniform(-0.2, 0.2, 3) * WEIGHT * 0.02,
            )
        )
        yield feet, in_contact, wrench


def length_scale_differences(rng, n: int = 2000) -> tuple[float, float]:
    """Largest |f(l = 20 mm) - f(l = 1 m)| in units of the weight: where the weighted SVD
    meets the wrench exactly, and where it cannot (one or two feet left after dropping)."""
    met, unmet = 0.0, 0.0
    for feet, in_contact, wrench in random_stances(rng, n):
        weighted = distribute_svd_detailed(feet, in_contact, wrench, length_scale=DEFAULT_LENGTH_SCALE)
        literal = distribute_svd_detailed(feet, in_contact, wrench, length_scale=1.0)
        difference = float(np.abs(weighted.forces - literal.forces).max()) / WEIGHT
        if weighted.residual < 1e-9 * WEIGHT and literal.residual < 1e-9 * WEIGHT:
            met = max(met, difference)
        else:
            unmet = max(unmet, difference)
    return met, unmet


def test_weighted_and_literal_svd_agree_where_the_wrench_is_met(rng):
    met, _ = length_scale_differences(rng)
    assert met < 1e-9
