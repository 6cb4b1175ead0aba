"""Terrains (issue 7): flat ground, slopes, height fields and bevelled blocks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.sim.physics import Blocks, ContactState, FlatGround, HeightField, RigidIntegrator, Slope, Terrain

SEED = 7
#: Finite-difference step (m) and the shift (m) of the continuity checks.
FD_STEP = 1e-7
SHIFT = 1e-9


def grid_field():
    """A 4 x 5 (ny x nx) field with unequal spacings and an offset origin."""
    heights = np.random.default_rng(SEED).uniform(-2e-3, 2e-3, (4, 5))
    return HeightField(heights, (2e-3, 3e-3), origin=(-0.004, 0.001))


def bumps(seed=SEED):
    return HeightField.random(1e-3, 0.02, (-0.05, 0.05), (-0.04, 0.04), 1e-3, seed)


def single_block():
    """One 1 mm block on a base at -0.5 mm, 0.2 mm bevel (rate 7.5)."""
    return Blocks([(0.0, 0.02, -0.01, 0.01, 1e-3)], base_height=-5e-4, bevel=2e-4)


def points_xy(xy):
    xy = np.atleast_2d(xy)
    return np.column_stack([xy, np.zeros(len(xy))])


def finite_difference_normals(terrain: Terrain, points: np.ndarray) -> np.ndarray:
    """``(-dh/dx, -dh/dy, 1)`` normalised, by central differences of :meth:`Terrain.height`."""
    normals = []
    for x, y, _ in points:
        dx = (terrain.height(x + FD_STEP, y) - terrain.height(x - FD_STEP, y)) / (2 * FD_STEP)
        dy = (terrain.height(x, y + FD_STEP) - terrain.height(x, y - FD_STEP)) / (2 * FD_STEP)
        normals.append(np.array([-dx, -dy, 1.0]) / math.sqrt(1.0 + dx * dx + dy * dy))
    return np.array(normals)


def away_from(values, lines, margin):
    """Mask of ``values`` farther than ``margin`` from every one of ``lines``."""
    return np.abs(np.asarray(values)[:, None] - np.asarray(lines)[None, :]).min(axis=1) > margin


# ----------------------------------------------------------------------------- flat ground
def test_flat_ground_unchanged():
    ground = FlatGround(0.25)
    points = np.array([[1.0, 2.0, 0.5], [-3.0, 0.0, 0.0]])
    assert ground.height(5.0, -1.0) == 0.25 and ground.is_flat
    np.testing.assert_array_equal(ground.normal(0.0, 0.0), [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(ground.heights(points), [0.25, 0.25])
    np.testing.assert_array_equal(ground.normals(points), [[0, 0, 1], [0, 0, 1]])
    np.testing.assert_array_equal(ground.clearances(points), [0.25, -0.25])
    np.testing.assert_array_equal(ground.surface_points(points), [[1.0, 2.0, 0.25], [-3.0, 0.0, 0.25]])
    assert repr(ground) == "FlatGround(height=0.25)"
    with pytest.raises(InvalidInputError, match="nan"):
        FlatGround(math.nan)


def test_flat_ground_mesh_is_two_triangles():
    vertices, triangles = FlatGround(0.1).mesh((-1.0, 2.0), (0.0, 1.0), 0.01)
    np.testing.assert_array_equal(vertices, [[-1, 0, 0.1], [2, 0, 0.1], [-1, 1, 0.1], [2, 1, 0.1]])
    np.testing.assert_array_equal(triangles, [[0, 1, 3], [0, 3, 2]])


class Bowl(Terrain):
    """A terrain written only with the per-point methods (the ABC's defaults do the rest)."""

    def height(self, x, y):
        return x * x + 2 * y * y

    def normal(self, x, y):
        n = np.array([-2 * x, -4 * y, 1.0])
        return n / np.linalg.norm(n)


def test_abc_defaults_loop_over_points():
    bowl, points = Bowl(), np.array([[1.0, 0.5, 3.0], [0.0, -1.0, 0.0]])
    np.testing.assert_allclose(bowl.heights(points), [1.5, 2.0])
    np.testing.assert_allclose(bowl.clearances(points), [1.5, -2.0])
    np.testing.assert_allclose(bowl.normals(points)[1], np.array([0, 4, 1]) / math.sqrt(17))
    assert not bowl.is_flat
    vertices, triangles = bowl.mesh((0.0, 1.0), (0.0, 1.0), 0.4)  # ceil(2.5) cells: 4 x 4 lines
    assert vertices.shape == (16, 3) and triangles.shape == (18, 3)
    np.testing.assert_allclose(vertices[:, 2], vertices[:, 0] ** 2 + 2 * vertices[:, 1] ** 2)


# ----------------------------------------------------------------------------- slope
def test_slope_heights_and_exact_normals():
    slope = Slope(0.1, -0.2, height=0.003)
    points = np.random.default_rng(SEED).uniform(-0.05, 0.05, (20, 3))
    np.testing.assert_allclose(
        slope.heights(points), 0.003 + points[:, 0] * math.tan(0.1) - points[:, 1] * math.tan(0.2), rtol=1e-14
    )
    expected = np.array([-math.tan(0.1), math.tan(0.2), 1.0])
    np.testing.assert_allclose(slope.normals(points), np.tile(expected / np.linalg.norm(expected), (20, 1)), rtol=1e-15)
    # The normal is perpendicular to both directions in the plane.
    normal = slope.normal(0.0, 0.0)
    assert abs(normal @ [1.0, 0.0, math.tan(0.1)]) < 1e-15
    assert abs(normal @ [0.0, 1.0, -math.tan(0.2)]) < 1e-15
    assert not slope.is_flat and Slope(0.0).is_flat
    assert repr(slope) == "Slope(angle_x=0.1, angle_y=-0.2, height=0.003)"


def test_slope_mesh_is_the_plane():
    vertices, triangles = Slope(0.3, 0.1).mesh((0.0, 1.0), (-1.0, 1.0), 0.05)
    assert vertices.shape == (4, 3) and triangles.shape == (2, 3)
    np.testing.assert_allclose(vertices[:, 2], vertices[:, 0] * math.tan(0.3) + vertices[:, 1] * math.tan(0.1))


# ----------------------------------------------------------------------------- height field
def test_height_field_nodes_equal_the_array():
    field = grid_field()
    ny, nx = field.grid.shape
    x = -0.004 + 2e-3 * np.arange(nx)
    y = 0.001 + 3e-3 * np.arange(ny)
    grid_x, grid_y = np.meshgrid(x, y)
    nodes = points_xy(np.column_stack([grid_x.ravel(), grid_y.ravel()]))
    np.testing.assert_allclose(field.heights(nodes).reshape(ny, nx), field.grid, rtol=0, atol=1e-18)
    assert field.height(x[3], y[2]) == pytest.approx(field.grid[2, 3], abs=1e-18)


def test_height_field_bilinear_by_hand():
    # Rows along y, columns along x: heights[j, i] at (1 + 0.5 i, -1 + 2 j).
    field = HeightField([[0.0, 1.0, 2.0], [3.0, 5.0, 4.0]], (0.5, 2.0), origin=(1.0, -1.0))
    assert field.height(1.25, 0.0) == pytest.approx((0 + 1 + 3 + 5) / 4)
    # Cell i = 1 (h00 = 1, h10 = 2, h01 = 5, h11 = 4) at u = 0.25, w = 0.75.
    u, w = 0.25, 0.75
    expected = 1 * (1 - u) * (1 - w) + 2 * u * (1 - w) + 5 * (1 - u) * w + 4 * u * w
    assert field.height(1.5 + 0.5 * u, -1.0 + 2.0 * w) == pytest.approx(expected, rel=1e-14)
    dh_dx = ((2 - 1) * (1 - w) + (4 - 5) * w) / 0.5
    dh_dy = ((5 - 1) * (1 - u) + (4 - 2) * u) / 2.0
    normal = np.array([-dh_dx, -dh_dy, 1.0]) / math.sqrt(1 + dh_dx**2 + dh_dy**2)
    np.testing.assert_allclose(field.normal(1.5 + 0.5 * u, -1.0 + 2.0 * w), normal, rtol=1e-14)


@pytest.mark.parametrize("make", [grid_field, bumps], ids=["grid", "random"])
def test_height_field_normals_match_finite_differences(make):
    field = make()
    ny, nx = field.grid.shape
    lines_x = field.origin[0] + field.spacing[0] * np.arange(nx)
    lines_y = field.origin[1] + field.spacing[1] * np.arange(ny)
    rng = np.random.default_rng(SEED)
    points = points_xy(rng.uniform([lines_x[0], lines_y[0]], [lines_x[-1], lines_y[-1]], (200, 2)))
    # Central differences straddling a cell edge see the kink: keep the points off them.
    points = points[away_from(points[:, 0], lines_x, 10 * FD_STEP) & away_from(points[:, 1], lines_y, 10 * FD_STEP)]
    assert len(points) > 150
    normals = field.normals(points)
    np.testing.assert_allclose(normals, finite_difference_normals(field, points), rtol=0, atol=1e-7)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-15)
    assert (normals[:, 2] > 0).all()


def test_height_field_continuous_across_cell_edges():
    field = bumps()
    rng = np.random.default_rng(SEED)
    lines_x = field.origin[0] + field.spacing[0] * np.arange(1, field.grid.shape[1] - 1)
    on_edges = np.column_stack([rng.choice(lines_x, 100), rng.uniform(-0.04, 0.04, 100), np.zeros(100)])
    shift = np.array([SHIFT, 0.0, 0.0])
    jumps = field.heights(on_edges + shift) - field.heights(on_edges - shift)
    # |grad h| < 1 here, so a continuous surface changes by less than 2e-9 m.
    assert np.abs(jumps).max() < 2 * SHIFT


def test_height_field_clamps_outside_the_grid():
    field = grid_field()
    ny, nx = field.grid.shape
    x_last = -0.004 + 2e-3 * (nx - 1)
    y_mid = 0.001 + 3e-3 * 1.5  # between rows 1 and 2
    edge = 0.5 * (field.grid[1, -1] + field.grid[2, -1])
    outside = points_xy([[x_last + 1e-3, y_mid], [x_last + 1.0, y_mid]])
    np.testing.assert_allclose(field.heights(outside), [edge, edge], rtol=1e-14)
    # Continuous at the edge; no slope outwards, the edge's slope along it.
    assert abs(field.height(x_last + SHIFT, y_mid) - field.height(x_last - SHIFT, y_mid)) < 1e-8
    normals = field.normals(outside)
    dh_dy = (field.grid[2, -1] - field.grid[1, -1]) / 3e-3
    np.testing.assert_allclose(normals, np.tile([0.0, -dh_dy, 1.0] / np.hypot(dh_dy, 1.0), (2, 1)), rtol=1e-14)
    # Beyond a corner: the corner's height, flat.
    assert field.height(-1.0, -1.0) == field.grid[0, 0]
    np.testing.assert_array_equal(field.normal(-1.0, -1.0), [0.0, 0.0, 1.0])


def test_height_field_outside_raise():
    field = HeightField(np.zeros((3, 3)), 1.0, outside="raise")
    assert field.height(2.0, 0.0) == 0.0  # the last node is inside
    with pytest.raises(InvalidInputError, match=r"\[2\.5, 1\.0, 0\.0\] is outside"):
        field.heights(np.array([[1.0, 1.0, 0.0], [2.5, 1.0, 0.0]]))


def test_height_field_nan_point_gives_nan():
    field = grid_field()
    with np.errstate(invalid="ignore"):
        heights = field.heights(np.array([[math.nan, 0.002, 0.0], [0.0, 0.002, 0.0]]))
    assert math.isnan(heights[0]) and math.isfinite(heights[1])


def test_from_function_samples_the_function():
    field = HeightField.from_function(lambda x, y: 1e-3 * x + y * y, (-0.01, 0.01), (0.0, 0.005), 3e-3)
    assert field.grid.shape == (3, 8)  # ceil(0.005 / 0.003) + 1, ceil(0.02 / 0.003) + 1
    assert (field.spacing <= 3e-3).all()
    np.testing.assert_allclose(field.origin, [-0.01, 0.0])
    x, y = np.meshgrid(np.linspace(-0.01, 0.01, 8), np.linspace(0.0, 0.005, 3))
    np.testing.assert_allclose(field.grid, 1e-3 * x + y * y, rtol=1e-14)
    assert HeightField.from_function(lambda x, y: 0.5, (0, 1), (0, 1), 0.5).height(0.3, 0.7) == 0.5


def test_random_field_is_seeded():
    first, again, other = bumps(3), bumps(3), bumps(4)
    np.testing.assert_array_equal(first.grid, again.grid)
    assert np.abs(first.grid - other.grid).max() > 1e-4
    assert np.abs(first.grid).max() == pytest.approx(1e-3, rel=1e-12)
    assert abs(first.grid.mean()) < 5e-4 and first.grid.std() > 1e-4


def test_height_field_mesh_lies_on_the_surface():
    field = bumps()
    vertices, triangles = field.mesh((-0.01, 0.0155), (0.0, 0.01), 2.5e-3)
    xs, ys = np.unique(vertices[:, 0]), np.unique(vertices[:, 1])
    assert len(vertices) == len(xs) * len(ys) and len(triangles) == 2 * (len(xs) - 1) * (len(ys) - 1)
    assert triangles.dtype == np.int64 and triangles.min() == 0 and triangles.max() == len(vertices) - 1
    # The field's node lines are in the mesh (1 mm nodes in a 2.5 mm display grid).
    assert np.abs(xs[:, None] - np.arange(-0.01, 0.0155, 1e-3)[None, :]).min(axis=0).max() < 1e-12
    np.testing.assert_allclose(field.clearances(vertices), 0.0, atol=1e-18)
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    assert (np.cross(b - a, c - a)[:, 2] > 0).all()  # counter-clockwise seen from above
    assert vertices[:, 0].min() == -0.01 and vertices[:, 0].max() == 0.0155


def test_height_field_repr():
    assert repr(grid_field()) == (
        "HeightField(<4x5 heights>, spacing=(0.002, 0.003), origin=(-0.004, 0.001), outside='clamp')"
    )


# ----------------------------------------------------------------------------- blocks
def test_block_heights_top_base_and_bevel():
    block = single_block()
    rise = 1e-3 + 5e-4
    points = points_xy(
        [
            [0.01, 0.0],  # top
            [0.0, 0.01],  # on the corner: still the top
            [-0.1, 0.0],  # base
            [0.0205, 0.0],  # far beyond the bevel
            [-1e-4, 0.0],  # halfway down the -x face
            [0.02 + 5e-5, 0.005],  # a quarter down the +x face
            [0.01, 0.01 + 1.5e-4],  # three quarters down the +y face
            [0.02 + 5e-5, 0.01 + 1e-4],  # corner: the farther of the two distances counts
        ]
    )
    expected = [1e-3, 1e-3, -5e-4, -5e-4, 1e-3 - rise / 2, 1e-3 - rise / 4, 1e-3 - 0.75 * rise, 1e-3 - rise / 2]
    np.testing.assert_allclose(block.heights(points), expected, rtol=1e-12)
    assert not block.is_flat


def test_block_normals_on_faces_are_tilted():
    block = single_block()
    rate = 1.5e-3 / 2e-4
    points = points_xy([[0.01, 0.0], [-0.1, 0.0], [-1e-4, 0.0], [0.02 + 1e-4, 0.0], [0.01, -0.01 - 1e-4]])
    tilted = 1.0 / math.hypot(rate, 1.0)
    expected = [
        [0, 0, 1],
        [0, 0, 1],
        [-rate * tilted, 0, tilted],  # rising going +x: the normal leans back
        [rate * tilted, 0, tilted],
        [0, -rate * tilted, tilted],
    ]
    np.testing.assert_allclose(block.normals(points), expected, rtol=1e-12, atol=1e-15)


def test_block_normals_on_the_edges_are_the_top():
    """On a top's edge (face and top tie exactly here) the normal is the top's, +z."""
    block = Blocks([(0.0, 1.0, 0.0, 1.0, 1.0)], bevel=0.5)
    edges = points_xy([[1.0, 0.5], [0.0, 0.5], [0.5, 1.0], [1.0, 0.0]])
    np.testing.assert_array_equal(block.heights(edges), 1.0)
    np.testing.assert_array_equal(block.normals(edges), np.tile([0.0, 0.0, 1.0], (4, 1)))


def test_blocks_normals_match_finite_differences():
    # A platform, a higher block on it, and a lower one overlapping its corner.
    blocks = Blocks(
        [
            (0.0, 0.02, -0.01, 0.01, 1e-3),
            (0.005, 0.01, 0.0, 0.004, 1.8e-3),
            (0.015, 0.03, -0.02, 0.0, 5e-4),
        ]
    )
    rng = np.random.default_rng(SEED)
    # Points near the x edges, on the faces and tops around them.
    edges_x = blocks.blocks[:, :2].ravel()
    near = np.column_stack(
        [
            rng.choice(edges_x, 400) + rng.uniform(-4e-4, 4e-4, 400),
            rng.uniform(-0.022, 0.012, 400),
        ]
    )
    points = points_xy(near)
    heights = blocks.heights(points)
    # Keep off the kinks: where a face meets a top, the base or another face.
    kink = np.zeros(len(points), dtype=bool)
    for offset in (np.array([FD_STEP, 0, 0]), np.array([0, FD_STEP, 0])):
        up, down = blocks.heights(points + offset), blocks.heights(points - offset)
        kink |= np.abs(up + down - 2 * heights) > 1e-12
    points = points[~kink]
    normals = blocks.normals(points)
    assert len(points) > 300 and (normals[:, 2] < 0.5).sum() > 30  # many points on faces
    np.testing.assert_allclose(normals, finite_difference_normals(blocks, points), rtol=0, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-15)


def test_blocks_continuous_across_bevels():
    block = single_block()
    rng = np.random.default_rng(SEED)
    # Points across the +x face, its outer edge and the corner region.
    xy = np.column_stack([rng.uniform(0.0199, 0.0203, 500), rng.uniform(0.0095, 0.0105, 500)])
    points = points_xy(xy)
    rate = 1.5e-3 / 2e-4
    for shift in ([SHIFT, 0, 0], [0, SHIFT, 0]):
        jumps = block.heights(points + shift) - block.heights(points - shift)
        assert np.abs(jumps).max() <= 2 * SHIFT * rate * (1 + 1e-6)


def test_highest_block_wins():
    blocks = Blocks([(0.0, 0.02, 0.0, 0.02, 1e-3), (0.005, 0.01, 0.005, 0.01, 2e-3)], bevel=2e-4)
    assert blocks.height(0.0075, 0.0075) == pytest.approx(2e-3)
    assert blocks.height(0.015, 0.015) == pytest.approx(1e-3)
    # The upper block's face meets the lower top after bevel * (2 - 1) / (2 - 0).
    assert blocks.height(0.01 + 5e-5, 0.0075) == pytest.approx(2e-3 - 1e-3 / 1e-4 * 5e-5)
    assert blocks.height(0.01 + 1e-4, 0.0075) == pytest.approx(1e-3)
    assert blocks.height(0.01 + 1.5e-4, 0.0075) == pytest.approx(1e-3)


def test_staircase():
    stairs = Blocks.staircase(1e-3, 0.02, 3, start_x=0.01, width=0.04, base_height=-1e-3, bevel=1e-4)
    np.testing.assert_allclose(
        stairs.blocks,
        [[0.01, 0.03, -0.02, 0.02, 0.0], [0.03, 0.05, -0.02, 0.02, 1e-3], [0.05, 0.07, -0.02, 0.02, 2e-3]],
    )
    treads = points_xy([[0.0, 0.0], [0.02, 0.01], [0.04, -0.019], [0.06, 0.0], [0.0702, 0.0], [0.04, 0.0202]])
    np.testing.assert_allclose(stairs.heights(treads), [-1e-3, 0.0, 1e-3, 2e-3, -1e-3, -1e-3], atol=1e-15)
    np.testing.assert_array_equal(stairs.normals(treads[:4]), np.tile([0.0, 0.0, 1.0], (4, 1)))
    # A riser rises within the bevel before the step's edge: continuous, monotonic.
    x = np.linspace(0.03 - 2e-4, 0.03 + 1e-4, 301)
    profile = stairs.heights(points_xy(np.column_stack([x, np.zeros_like(x)])))
    assert (np.diff(profile) >= 0).all() and profile[0] == pytest.approx(0.0) and profile[-1] == pytest.approx(1e-3)
    single = Blocks.staircase(5e-4, 0.01, 1, start_x=0.0, width=0.03)
    assert single.blocks.shape == (1, 5) and single.height(0.005, 0.0) == pytest.approx(5e-4)


def test_blocks_mesh_has_the_edges_and_lies_on_the_surface():
    block = single_block()
    vertices, triangles = block.mesh((-0.005, 0.025), (-0.015, 0.015), 1e-3)
    xs = np.unique(vertices[:, 0])
    for line in (-2e-4, 0.0, 0.02, 0.0202):
        assert np.abs(xs - line).min() < 1e-15
    assert len(triangles) == 2 * (len(xs) - 1) * (len(np.unique(vertices[:, 1])) - 1)
    np.testing.assert_allclose(block.clearances(vertices), 0.0, atol=1e-18)
    assert np.isclose(vertices[:, 2], 1e-3).any() and np.isclose(vertices[:, 2], -5e-4).any()


def test_blocks_repr():
    assert repr(single_block()) == "Blocks([[0.0, 0.02, -0.01, 0.01, 0.001]], base_height=-0.0005, bevel=0.0002)"


# ----------------------------------------------------------------------------- all terrains
TERRAINS = {
    "flat": lambda: FlatGround(1e-3),
    "slope": lambda: Slope(0.2, 0.1, 1e-3),
    "field": bumps,
    "blocks": lambda: Blocks.staircase(1e-3, 0.01, 4, -0.02, 0.03),
}


@pytest.mark.parametrize("name", TERRAINS)
def test_clearances_and_surface_points_agree(name):
    terrain = TERRAINS[name]()
    points = np.random.default_rng(SEED).uniform([-0.03, -0.02, -0.01], [0.03, 0.02, 0.01], (50, 3))
    surface = terrain.surface_points(points)
    np.testing.assert_array_equal(surface[:, :2], points[:, :2])
    np.testing.assert_allclose(terrain.clearances(surface), 0.0, atol=1e-18)
    np.testing.assert_allclose(terrain.clearances(points), points[:, 2] - terrain.heights(points), atol=1e-18)
    np.testing.assert_allclose([terrain.height(x, y) for x, y, _ in points], terrain.heights(points), atol=1e-18)
    np.testing.assert_allclose([terrain.normal(x, y) for x, y, _ in points], terrain.normals(points), atol=1e-15)
    assert terrain.heights(points[:0]).shape == (0,) and terrain.normals(points[:0]).shape == (0, 3)


@pytest.mark.parametrize("name", ["field", "blocks", "slope"])
def test_feet_touch_down_on_uneven_ground(stick_insect, name):
    """The passive insect dropped onto uneven ground lands on it, not in it."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    terrain = {
        "field": HeightField.random(5e-4, 0.02, (-0.05, 0.05), (-0.05, 0.05), 1e-3, seed=SEED),
        "blocks": Blocks([(0.0, 0.03, 0.0, 0.03, 1e-3)]),  # under the left front and middle feet
        "slope": Slope(0.03, 0.02),
    }[name]
    integrator = RigidIntegrator(robot, ground=terrain)
    q = q0.copy()
    q[2] += 0.004
    v, tau = np.zeros(robot.nv), np.zeros(robot.nv)
    state, terms, lowest = ContactState.airborne(robot.n_feet), None, np.inf
    for _ in range(300):
        result = integrator.step(q, v, tau, state, 1e-4, terms=terms)
        q, v, state, terms = result.q, result.v, result.state, result.terms
        lowest = min(lowest, float(terrain.clearances(terms.foot_positions).min()))
    assert state.in_contact.sum() >= 3
    assert lowest > -1e-7
    np.testing.assert_allclose(terrain.clearances(state.anchors[state.in_contact]), 0.0, atol=1e-12)
    if name == "blocks":
        np.testing.assert_allclose(state.anchors[:2, 2], 1e-3)  # L1 and L2 stand on the block


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "make, error, value",
    [
        (lambda: HeightField(np.zeros(4), 1.0), InvalidInputError, "(4,)"),
        (lambda: HeightField(np.zeros((1, 4)), 1.0), InvalidInputError, "(1, 4)"),
        (lambda: HeightField([[0.0, 1.0], [math.nan, 0.0]], 1.0), NonFiniteError, "[[1, 0]]"),
        (lambda: HeightField([[0, 1], [2]], 1.0), InvalidInputError, "[[0, 1], [2]]"),
        (lambda: HeightField(np.zeros((2, 2)), -1e-3), InvalidInputError, "-0.001"),
        (lambda: HeightField(np.zeros((2, 2)), (1.0, 2.0, 3.0)), InvalidInputError, "(1.0, 2.0, 3.0)"),
        (lambda: HeightField(np.zeros((2, 2)), 1.0, origin=(math.inf, 0.0)), InvalidInputError, "(inf, 0.0)"),
        (lambda: HeightField(np.zeros((2, 2)), 1.0, outside="wrap"), InvalidInputError, "'wrap'"),
        (lambda: HeightField.from_function(np.add, (0, 1), (1, 1), 0.1), InvalidInputError, "(1, 1)"),
        (lambda: HeightField.from_function(lambda x, y: x[:3], (0, 1), (0, 1), 0.1), InvalidInputError, "(3, 11)"),
        (lambda: HeightField.random(-1.0, 0.01, (0, 1), (0, 1), 0.1, 0), InvalidInputError, "-1.0"),
        (lambda: HeightField.random(1e-3, 0.0, (0, 1), (0, 1), 0.1, 0), InvalidInputError, "0.0"),
        (lambda: Blocks([(0, 1, 0, 1)]), InvalidInputError, "(1, 4)"),
        (lambda: Blocks([]), InvalidInputError, "(0,)"),
        (lambda: Blocks([(1, 0, 0, 1, 1)]), InvalidInputError, "[1.0, 0.0, 0.0, 1.0, 1.0]"),
        (lambda: Blocks([(0, 1, 0, 1, 0.5)], base_height=0.5), InvalidInputError, "0.5"),
        (lambda: Blocks([(0, 1, 0, 1, math.nan)]), NonFiniteError, "nan"),
        (lambda: Blocks([(0, 1, 0, 1, 1)], base_height=math.inf), InvalidInputError, "inf"),
        (lambda: Blocks([(0, 1, 0, 1, 1)], bevel=0.0), InvalidInputError, "0.0"),
        (lambda: Blocks.staircase(1e-3, 0.01, 0, 0.0, 0.03), InvalidInputError, "0"),
        (lambda: Blocks.staircase(1e-3, 0.01, 2.5, 0.0, 0.03), InvalidInputError, "2.5"),
        (lambda: Blocks.staircase(-1e-3, 0.01, 2, 0.0, 0.03), InvalidInputError, "-0.001"),
        (lambda: Slope(math.pi / 2), InvalidInputError, str(math.pi / 2)),
        (lambda: Slope(0.1, height=math.nan), InvalidInputError, "nan"),
        (lambda: FlatGround().mesh((0.0, 1.0), (0.0, 1.0), 0.0), InvalidInputError, "0.0"),
        (lambda: FlatGround().mesh((1.0, 0.0), (0.0, 1.0), 0.1), InvalidInputError, "(1.0, 0.0)"),
        (lambda: FlatGround().mesh((0.0,), (0.0, 1.0), 0.1), InvalidInputError, "(0.0,)"),
    ],
)
def test_bad_input_names_the_value(make, error, value):
    with pytest.raises(error) as raised:
        make()
    assert value in str(raised.value)
