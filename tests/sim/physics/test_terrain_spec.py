"""Terrain specs (sim.terrain_spec): a run's ground named by a string."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.insect.errors import InvalidInputError, ModelFileError
from stickinsect.sim import SimulationConfig
from stickinsect.sim.physics import Blocks, FlatGround, HeightField, Slope
from stickinsect.sim.physics.terrain_spec import parse_spec, terrain_from_spec


def test_parse_spec_splits_kind_and_options():
    assert parse_spec("steps:height=1e-3, depth=0.02") == ("steps", {"height": "1e-3", "depth": "0.02"})
    assert parse_spec("flat") == ("flat", {})


def test_each_kind_builds_its_terrain_with_the_given_values():
    flat = terrain_from_spec("flat:height=0.002")
    assert isinstance(flat, FlatGround) and flat.height(0.3, -0.1) == 0.002
    slope = terrain_from_spec("slope:angle=0.1")
    assert isinstance(slope, Slope)
    assert slope.height(0.05, 0.0) == pytest.approx(0.05 * math.tan(0.1))
    steps = terrain_from_spec("steps:height=0.001,depth=0.02,n=2,start=0.01")
    assert isinstance(steps, Blocks)
    np.testing.assert_allclose(
        steps.heights(np.array([[0.0, 0, 0], [0.02, 0, 0], [0.04, 0, 0], [0.1, 0, 0]])), [0.0, 0.001, 0.002, 0.0]
    )
    bumps = terrain_from_spec("bumps:amplitude=5e-4,seed=3")
    again = terrain_from_spec("bumps:amplitude=5e-4,seed=3")
    assert isinstance(bumps, HeightField)
    points = np.random.default_rng(0).uniform(-0.02, 0.2, (20, 3))
    np.testing.assert_array_equal(bumps.heights(points), again.heights(points))  # deterministic
    assert np.abs(bumps.heights(points)).max() <= 5e-4 + 1e-12


def test_heightfield_spec_reads_a_saved_array(tmp_path):
    heights = np.arange(12.0).reshape(3, 4) * 1e-4
    path = tmp_path / "field.npy"
    np.save(path, heights)
    field = terrain_from_spec(f"heightfield:path={path},spacing=0.01,origin_x=-0.01")
    assert field.height(-0.01 + 0.02, 0.01) == pytest.approx(heights[1, 2])


@pytest.mark.parametrize(
    "spec, error, words",
    [
        ("lava", InvalidInputError, "terrain kind"),
        ("steps:height=0.001", InvalidInputError, "depth"),
        ("steps:height=abc,depth=0.02", InvalidInputError, "height='abc'"),
        ("flat:colour=red", InvalidInputError, "unknown option"),
        ("flat:height", InvalidInputError, "key=value"),
        ("steps:height=-0.001,depth=0.02", InvalidInputError, "step_height"),
        ("heightfield:path=/nonexistent/field.npy,spacing=0.01", ModelFileError, "nonexistent"),
    ],
)
def test_bad_specs_raise_naming_the_problem(spec, error, words):
    with pytest.raises(error, match=words):
        terrain_from_spec(spec)


def test_configuration_checks_its_terrain_spec_at_once():
    with pytest.raises(InvalidInputError, match="terrain kind"):
        SimulationConfig(terrain="lava")
