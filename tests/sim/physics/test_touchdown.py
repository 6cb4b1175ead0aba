"""Touchdown location (thesis 3.2.1): the clearance quadratic and its cheap bound."""

from __future__ import annotations

import numpy as np

from stickinsect.sim.physics.touchdown import first_root


def test_touchdown_bound_never_skips_a_root():
    """The cheap bound of locate_touchdown skips only quadratics first_root says never reach 0."""
    rng = np.random.default_rng(3)
    h = 1e-4
    skipped = 0
    for _ in range(20000):
        c0 = abs(rng.normal(scale=1e-5))
        c1 = rng.normal(scale=0.1)
        c2 = rng.normal(scale=50.0)
        if c0 + h * (min(c1, 0.0) + h * min(c2, 0.0)) > 0.0:
            skipped += 1
            assert first_root(c0, c1, c2, h) == np.inf
    assert skipped > 1000
