"""Static stability (control.stability): the support polygon and the margin of the centre of mass."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from stickinsect.control.stability import stability_margin, stability_margins, support_polygon
from stickinsect.errors import InvalidInputError, NonFiniteError

SQUARE = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
SEED = 19920901


def signed_area(polygon: np.ndarray) -> float:
    """Shoelace formula: > 0 for counter-clockwise vertices."""
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(x @ np.roll(y, -1) - y @ np.roll(x, -1))


def rotation(angle: float) -> np.ndarray:
    return np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])


def segment_distance(c, a, b) -> float:
    """Distance from c to the segment [a, b]: to its line when the foot of the
    perpendicular falls on it, else to the nearer end."""
    e, w = b - a, c - a
    if 0.0 <= e @ w <= e @ e:
        return abs(e[0] * w[1] - e[1] * w[0]) / math.hypot(*e)
    return min(math.hypot(*(c - a)), math.hypot(*(c - b)))


def brute_force_margin(c: np.ndarray, points: np.ndarray) -> float:
    """The margin from the hull's edges found by enumeration: (i, j) is an edge when every
    point lies on or left of the line i -> j; inside when c is left of every edge; the
    distance to the boundary is the distance to the nearest edge (sampled)."""
    edges = []
    for i, j in itertools.permutations(range(len(points)), 2):
        e = points[j] - points[i]
        offsets = points - points[i]
        if np.all(e[0] * offsets[:, 1] - e[1] * offsets[:, 0] >= -1e-12):
            edges.append((i, j))
    inside = all(
        (points[j] - points[i])[0] * (c - points[i])[1] - (points[j] - points[i])[1] * (c - points[i])[0] >= 0.0
        for i, j in edges
    )
    distance = min(segment_distance(c, points[i], points[j]) for i, j in edges)
    return distance if inside else -distance


# ---------------------------------------------------------------------- the polygon
def test_hull_of_a_square_with_interior_and_edge_points_is_its_corners_counter_clockwise():
    points = np.vstack([SQUARE, [[1.0, 1.0], [1.0, 0.0], [0.5, 1.5], [2.0, 2.0]]])
    hull = support_polygon(points)
    np.testing.assert_array_equal(hull, SQUARE)  # starts at the smallest (x, y), CCW
    assert signed_area(hull) == pytest.approx(4.0)


def test_hull_matches_qhull_on_random_points(rng):
    for n in (3, 4, 5, 6, 20):
        for _ in range(20):
            points = rng.normal(size=(n, 2))
            hull = support_polygon(points)
            reference = points[ConvexHull(points).vertices]
            assert signed_area(hull) > 0.0
            assert {tuple(p) for p in hull} == {tuple(p) for p in reference}
            assert signed_area(hull) == pytest.approx(ConvexHull(points).volume, rel=1e-12)


@pytest.mark.parametrize(
    ("points", "expected"),
    [
        ([], np.zeros((0, 2))),
        ([[1.0, 2.0]], [[1.0, 2.0]]),
        ([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]], [[1.0, 2.0]]),
        ([[3.0, 1.0], [1.0, 2.0]], [[1.0, 2.0], [3.0, 1.0]]),
        ([[0.0, 0.0], [2.0, 2.0], [1.0, 1.0], [3.0, 3.0]], [[0.0, 0.0], [3.0, 3.0]]),
        ([[0.0, 5.0], [0.0, 1.0], [0.0, 3.0]], [[0.0, 1.0], [0.0, 5.0]]),
    ],
    ids=["none", "one", "one repeated", "two", "collinear", "collinear vertical"],
)
def test_hull_of_degenerate_point_sets(points, expected):
    np.testing.assert_array_equal(support_polygon(points), np.asarray(expected, dtype=float).reshape(-1, 2))


# ---------------------------------------------------------------------- the margin
@pytest.mark.parametrize(
    ("com", "expected"),
    [
        ([1.0, 1.0], 1.0),  # centre of the 2 x 2 square
        ([0.5, 1.0], 0.5),  # nearer the left edge
        ([1.5, 1.9], 0.1),
        ([2.0, 1.0], 0.0),  # on an edge
        ([0.0, 0.0], 0.0),  # on a corner
        ([3.0, 1.0], -1.0),  # right of the square: distance to the edge
        ([3.0, 3.0], -math.sqrt(2.0)),  # beyond a corner: distance to the corner
        ([0.5, -2.0], -2.0),  # below: the nearest point is on the bottom edge
    ],
)
def test_margin_in_a_square(com, expected):
    assert stability_margin(com, SQUARE) == pytest.approx(expected, abs=1e-15)


def test_margin_in_a_triangle_is_the_inradius_at_the_incentre():
    # Right triangle with legs 3 and 4: inradius (a + b - c) / 2 = 1, incentre (1, 1).
    triangle = [[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]]
    assert stability_margin([1.0, 1.0], triangle) == pytest.approx(1.0, abs=1e-15)
    # Equilateral triangle of side 1: the centroid is 1 / (2 sqrt 3) from each side.
    equilateral = [[0.0, 0.0], [1.0, 0.0], [0.5, math.sqrt(3.0) / 2.0]]
    assert stability_margin([0.5, math.sqrt(3.0) / 6.0], equilateral) == pytest.approx(1.0 / (2.0 * math.sqrt(3.0)))
    # Outside beyond the hypotenuse 3x + 4y = 12: distance (3x + 4y - 12) / 5.
    assert stability_margin([4.0, 3.0], triangle) == pytest.approx(-(12.0 + 12.0 - 12.0) / 5.0)


@pytest.mark.parametrize(
    ("com", "points", "expected"),
    [
        ([0.0, 1.0], [[-1.0, 0.0], [1.0, 0.0]], -1.0),  # two feet: distance to the segment
        ([3.0, 4.0], [[-1.0, 0.0], [0.0, 0.0]], -5.0),  # beyond its end: to the end point
        ([0.5, 0.0], [[0.0, 0.0], [1.0, 0.0]], 0.0),  # on the segment
        ([0.0, 1.0], [[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0]], -1.0),  # collinear feet
        ([3.0, 4.0], [[0.0, 0.0]], -5.0),  # one foot
        ([0.0, 0.0], [[0.0, 0.0]], 0.0),
    ],
)
def test_margin_with_degenerate_supports_is_minus_the_distance(com, points, expected):
    assert stability_margin(com, points) == pytest.approx(expected, abs=1e-15)


def test_margin_without_support_is_minus_infinity():
    assert stability_margin([0.0, 0.0], np.zeros((0, 2))) == -math.inf
    assert stability_margin([0.0, 0.0], []) == -math.inf


def test_margin_is_continuous_as_a_triangle_flattens_into_a_segment():
    segment = stability_margin([0.5, 0.5], [[0.0, 0.0], [1.0, 0.0]])
    thin = stability_margin([0.5, 0.5], [[0.0, 0.0], [1.0, 0.0], [0.5, 1e-9]])
    assert thin == pytest.approx(segment, abs=1e-8)


def test_margin_is_invariant_under_permutations_rotations_and_translations(rng):
    for n in (1, 2, 3, 4, 6):
        for _ in range(10):
            points = rng.normal(size=(n, 2)) * 0.02
            com = rng.normal(size=2) * 0.01
            margin = stability_margin(com, points)
            assert stability_margin(com, points[rng.permutation(n)]) == margin
            R, shift = rotation(rng.uniform(0.0, 2.0 * math.pi)), rng.normal(size=2)
            moved = stability_margin(R @ com + shift, points @ R.T + shift)
            assert moved == pytest.approx(margin, abs=1e-14)


def test_margin_matches_a_brute_force_computation_on_random_point_sets():
    rng = np.random.default_rng(SEED)
    for n in (3, 4, 5, 6):
        for _ in range(15):
            points = rng.uniform(-1.0, 1.0, size=(n, 2))
            com = rng.uniform(-1.2, 1.2, size=2)
            assert stability_margin(com, points) == pytest.approx(brute_force_margin(com, points), abs=1e-14)


# ---------------------------------------------------------------------- histories
def test_margins_of_a_history_equal_the_margin_of_each_sample(rng):
    samples, n = 50, 6
    feet = rng.normal(size=(samples, n, 3)) * 0.02
    contact = rng.random((samples, n)) < 0.6
    contact[0] = False  # a sample with no foot down
    com = rng.normal(size=(samples, 2)) * 0.01
    margins = stability_margins(com, feet, contact)
    assert margins.shape == (samples,)
    assert margins[0] == -math.inf
    expected = [stability_margin(com[t], feet[t, contact[t], :2]) for t in range(samples)]
    np.testing.assert_array_equal(margins, expected)
    # The height of the feet plays no part.
    flat = feet.copy()
    flat[:, :, 2] = 0.0
    np.testing.assert_array_equal(stability_margins(com, flat, contact), margins)


# ---------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "error", "words"),
    [
        (lambda: support_polygon([[0.0, math.nan]]), NonFiniteError, "points_xy"),
        (lambda: support_polygon([[0.0, math.inf], [1.0, 0.0]]), NonFiniteError, "inf"),
        (lambda: support_polygon([[0.0, 1.0, 2.0]]), InvalidInputError, "(N, 2)"),
        (lambda: stability_margin([0.0, math.nan], SQUARE), NonFiniteError, "com_xy"),
        (lambda: stability_margin([0.0, 0.0, 0.0], SQUARE), InvalidInputError, "com_xy must have shape (2,)"),
        (lambda: stability_margin([0.0, 0.0], [[math.nan, 0.0]]), NonFiniteError, "support_points_xy"),
        (lambda: stability_margin([0.0, 0.0], [1.0, 2.0, 3.0]), InvalidInputError, "support_points_xy"),
        (
            lambda: stability_margins(np.zeros((3, 2)), np.zeros((4, 6, 3)), np.ones((4, 6), bool)),
            InvalidInputError,
            "feet must have shape (3, N, 3)",
        ),
        (
            lambda: stability_margins(np.zeros((3, 2)), np.zeros((3, 6, 3)), np.ones((3, 5), bool)),
            InvalidInputError,
            "in_contact must have shape (3, 6)",
        ),
        (
            lambda: stability_margins(np.zeros((3, 2)), np.zeros((3, 6, 3)), np.ones((3, 6))),
            InvalidInputError,
            "boolean",
        ),
        (
            lambda: stability_margins(np.zeros(3), np.zeros((3, 6, 3)), np.ones((3, 6), bool)),
            InvalidInputError,
            "com_xy must have shape (T, 2)",
        ),
        (
            lambda: stability_margins(
                np.array([[0.0, 0.0], [math.nan, 0.0]]), np.zeros((2, 6, 3)), np.ones((2, 6), bool)
            ),
            NonFiniteError,
            "samples [1]",
        ),
        (
            lambda: stability_margins(np.zeros((2, 2)), np.full((2, 6, 3), math.nan), np.ones((2, 6), bool)),
            NonFiniteError,
            "feet",
        ),
    ],
)
def test_bad_input_raises_and_names_the_value(call, error, words):
    with pytest.raises(error) as raised:
        call()
    assert words in str(raised.value)
