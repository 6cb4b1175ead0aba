"""Terrain specs (sim.terrain_spec): a run's ground named by a string."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError, ModelFileError
from stickinsect.sim import SimulationConfig
from stickinsect.sim.physics import Blocks, FlatGround, HeightField, Slope
from stickinsect.sim.physics.heightfield import MAX_HEIGHTFIELD_FILE_BYTES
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
        ("steps:height=-0.001,depth=0.02", InvalidInputError, r"height='-0.001'.*in \(0, 1000\] m"),
        ("heightfield:path=/nonexistent/field.npy,spacing=0.01", ModelFileError, "nonexistent"),
    ],
)
def test_bad_specs_raise_naming_the_problem(spec, error, words):
    with pytest.raises(error, match=words):
        terrain_from_spec(spec)


def test_configuration_checks_its_terrain_spec_at_once():
    with pytest.raises(InvalidInputError, match="terrain kind"):
        SimulationConfig(terrain="lava")


@pytest.mark.parametrize(
    "spec, words",
    [
        ("steps:height=0.001,depth=0.01,n=1000000000", r"n='1000000000'.*must be in \[1, 1000\], got 1000000000"),
        ("steps:height=0.001,depth=0.01,n=1e400", "whole number"),
        ("flat:height=1e308", r"height='1e308'.*in \[-1000, 1000\] m, got 1e\+308"),
        ("slope:angle=2", r"angle='2'.*\[-1.5708, 1.5708\] rad"),
        ("bumps:amplitude=0.001,wavelength=1e-9", r"wavelength='1e-9'.*\[0.002, 1000\]"),
        ("bumps:amplitude=0.001,seed=1e300", r"seed='1e300'.*\[0, 9.0072e\+15\]"),
        ("slope:angle=0.1,angle=0.2", "angle is given twice"),
        ("heightfield:", "path"),
        ("heightfield:path=,spacing=0.01", "path in 'heightfield:path=,spacing=0.01' is empty"),
    ],
)
def test_every_option_is_bounded_and_given_once(spec, words):
    """Issue 26, D3 and the messages: a value out of its range, or given twice, is refused
    naming the option, the value and the range, before anything is built."""
    with pytest.raises(InvalidInputError, match=words):
        terrain_from_spec(spec)


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda path: path.mkdir(), "is a directory; expected a .npy file"),
        (lambda path: os.mkfifo(path), "is not a regular file"),
        (lambda path: path.write_text("0 1\n2 3\n"), "is not a .npy file; expected a .npy file of a 2-D array"),
        (lambda path: np.savez(path, heights=np.zeros((3, 3))), "is a .npz archive"),
        (lambda path: path.write_bytes(b""), "is an empty file"),
    ],
)
def test_a_file_that_is_no_height_field_says_what_is_expected(tmp_path, make, words):
    """Issue 26, D4 and the messages: a FIFO is refused without blocking (opened O_NONBLOCK,
    its type checked), and a text file gets what format is expected, not numpy's advice."""
    path = tmp_path / "ground.npy"
    make(path)
    if path.with_suffix(".npy.npz").exists():  # numpy.savez appends .npz
        path.with_suffix(".npy.npz").rename(path)
    with pytest.raises(ModelFileError, match=words):
        terrain_from_spec(f"heightfield:path={path},spacing=0.01")


@pytest.mark.parametrize(
    "shape, dtype, words",
    [
        ((100_000, 100_000), "<f8", "10,000,000,000 nodes, above the 4,000,000"),
        ((3, 3, 3), "<f8", "shape \\(3, 3, 3\\)"),
        ((3, 3), "<U4", "holds a <U4 array"),
    ],
)
def test_a_height_fields_header_is_checked_before_its_data_is_read(tmp_path, shape, dtype, words):
    """The shape and type in a .npy header are refused before numpy allocates them (the file
    has only its header here: reading the data would fail differently)."""
    path = tmp_path / "ground.npy"
    with path.open("wb") as file:
        np.lib.format.write_array_header_1_0(file, {"descr": dtype, "fortran_order": False, "shape": shape})
    with pytest.raises(InvalidInputError, match=words):
        terrain_from_spec(f"heightfield:path={path},spacing=0.01")


def test_a_height_field_file_larger_than_allowed_is_refused_by_its_size(tmp_path):
    path = tmp_path / "ground.npy"
    with path.open("wb") as file:
        file.truncate(MAX_HEIGHTFIELD_FILE_BYTES + 1)  # sparse: takes no disk space
    with pytest.raises(InvalidInputError, match=f"{MAX_HEIGHTFIELD_FILE_BYTES + 1:,} bytes, above the"):
        terrain_from_spec(f"heightfield:path={path},spacing=0.01")


def test_a_generated_height_field_is_bounded_before_it_is_sampled():
    with pytest.raises(InvalidInputError, match="nodes, above the 4,000,000 allowed"):
        HeightField.from_function(lambda x, y: 0 * x, (0.0, 1.0), (0.0, 1.0), spacing=1e-6)
