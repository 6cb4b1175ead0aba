"""The core's Python-style number text (common/python_text.cpp) equals Python's and numpy's, so the
core's error messages equal the reference's word for word."""

from __future__ import annotations

import math

import numpy as np

from stickinsect.sim.core import _core


def test_float_repr(rng):
    values = [
        0.0,
        -0.0,
        0.5,
        2.0,
        1.0 / 3.0,
        1e16,
        1e15,
        1.5e16,
        123456789012345678.0,
        1e-4,
        1e-5,
        0.00012,
        5e-324,
        1.7976931348623157e308,
        math.nan,
        math.inf,
        -math.inf,
        1e22,
        1.5e-7,
        100.0,
        -2.5e-10,
        0.1 + 0.2,
        123.456,
        9.81,
    ]
    values += list(rng.normal(size=50) * 10.0 ** rng.integers(-30, 30, 50))
    for value in values:
        assert _core.python_repr(value) == repr(float(value))
    assert _core.python_list(np.array([0.5, np.nan, 1.0])) == repr([0.5, math.nan, 1.0])
    for text in ("swing", "it's", 'say "x"', "a\\b", ""):
        assert _core.python_str(text) == repr(text)


def test_numpy_str(rng):
    arrays = [
        np.array([0.5, np.nan, 0.0, 0.0, 0.75, 0.5]),
        np.array([np.inf, -np.inf, np.nan, 1e-5, 3.0, 1e9]),
        np.array([np.nan] * 6),
        np.array([1.0, 2.0, 3.0, -4.0, 5.5, np.nan]),
        np.array([1.0 / 3.0, 2.0 / 3.0, np.nan, 1.0, 1.5, 1.25]),
        np.array([1234.5, 0.001, np.nan, 0.0, 0.0, 0.0]),
        np.array([-1e-20, 0.0, np.inf, 1.0, 2.0, 3.0]),
        rng.uniform(-2.0, 2.0, 6),
        rng.normal(size=6) * 1e6,
        rng.normal(size=6) * 1e-3,
        np.array([0.1 + 0.2, 1e-300, np.nan, 1e300, -0.0, 12.0]),
        np.array([np.pi * 1e7, np.e, np.nan, 1.0, 10.0, 100.0]),
        rng.uniform(0.0, 2.0, 20),  # wraps at 75 columns
        np.array([]),
    ]
    for array in arrays:
        assert _core.numpy_str(array) == str(array)
