"""Static stability: the support polygon and the centre of mass's margin inside it.

A walker standing still on point feet is statically stable when the ground projection
``c`` of its centre of mass lies inside the support polygon ``P``, the convex hull of
the ground projections of the feet on the ground. The *static stability margin*
(McGhee and Frank, 1968) measures how far inside:

    s(c, P) = + dist(c, boundary P)   if c lies in P,
              - dist(c, P)            if it does not,

so that ``s > 0`` inside, ``s = 0`` on the boundary and ``s < 0`` outside, continuous
in ``c`` and in the feet. For a convex polygon with counter-clockwise vertices
``p_1 .. p_K`` (K >= 3), edges ``e_i = p_{i+1} - p_i`` and ::

    d_i = (e_i x (c - p_i)) / |e_i|         (signed distance to the edge's line, > 0 left)

the point is inside exactly when every ``d_i >= 0``, and then ``s = min_i d_i``; outside,
``s = -min_i dist(c, [p_i, p_{i+1}])``, with the distance to a segment ::

    dist(c, [a, b]) = |c - a - t (b - a)|,  t = clip(((c - a) . (b - a)) / |b - a|^2, 0, 1).

The degenerate supports follow the same rule with an empty interior: two feet (or any
collinear set) give the segment between the extreme ones, ``s = -dist(c, segment)``; one
foot gives ``s = -|c - p|``; no foot ``s = -inf``.

Everything here is plain numpy on (x, y) coordinates in metres.

C++ twin: ``sim/core/src/control/stability.hpp``.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError, NonFiniteError


# ---------------------------------------------------------------------- checks
def _points(points_xy: npt.ArrayLike, name: str) -> np.ndarray:
    """``points_xy`` as a finite float array of shape (N, 2)."""
    points = np.asarray(points_xy, dtype=float)
    if points.ndim == 1 and points.size == 0:
        points = points.reshape(0, 2)
    if points.ndim != 2 or points.shape[1] != 2:
        raise InvalidInputError(f"{name} must have shape (N, 2), got {points.shape}")
    if not np.isfinite(points).all():
        raise NonFiniteError(f"{name} holds non-finite values: {points.tolist()}")
    return points


def _point(com_xy: npt.ArrayLike, name: str = "com_xy") -> np.ndarray:
    point = np.asarray(com_xy, dtype=float)
    if point.shape != (2,):
        raise InvalidInputError(f"{name} must have shape (2,), got {point.shape}")
    if not np.isfinite(point).all():
        raise NonFiniteError(f"{name} holds non-finite values: {point.tolist()}")
    return point


# ---------------------------------------------------------------------- the polygon
def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """z of ``(a - o) x (b - o)``: > 0 when o -> a -> b turns counter-clockwise."""
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


def support_polygon(points_xy: npt.ArrayLike) -> np.ndarray:
    """The convex hull of points in the plane, counter-clockwise (Andrew's monotone chain).

    The points are sorted by (x, y); the lower hull is built left to right and the upper
    hull right to left, each keeping only strict left turns (``cross > 0``), so collinear
    and repeated points are left out.

    Parameters
    ----------
    points_xy : array_like, shape (N, 2)
        The feet's ground projections (m).

    Returns
    -------
    ndarray, shape (K, 2)
        The hull's vertices, counter-clockwise, starting at the smallest (x, y). K = 0 for
        no points, 1 when all points coincide, 2 when they are collinear (the two extreme
        points), else the polygon's corners (K >= 3).

    Raises
    ------
    InvalidInputError
        If the array is not (N, 2).
    NonFiniteError
        If it holds NaN or infinity.
    """
    points = _points(points_xy, "points_xy")
    # Sorted by x, then y, repeats dropped (np.unique(axis=0) does the same 5x slower).
    order = np.lexsort((points[:, 1], points[:, 0]))
    ordered = [tuple(p) for p in points[order].tolist()]
    unique = [p for k, p in enumerate(ordered) if k == 0 or p != ordered[k - 1]]
    if len(unique) <= 2:
        return np.array(unique, dtype=float).reshape(-1, 2)

    def half(sequence: list[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for p in sequence:
            while len(chain) >= 2 and _cross(chain[-2], chain[-1], p) <= 0.0:
                chain.pop()
            chain.append(p)
        return chain

    lower = half(unique)
    upper = half(unique[::-1])
    hull = lower[:-1] + upper[:-1]
    return np.array(hull, dtype=float).reshape(-1, 2)


def _segment_distance(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """dist(c, [a, b]) (see the module notes)."""
    edge = b - a
    length2 = float(edge @ edge)
    t = 0.0 if length2 == 0.0 else min(1.0, max(0.0, float((c - a) @ edge) / length2))
    return float(np.hypot(*(c - a - t * edge)))


def _margin_of_hull(c: np.ndarray, hull: np.ndarray) -> float:
    """s(c, P) for the counter-clockwise hull of :func:`support_polygon`."""
    k = hull.shape[0]
    if k == 0:
        return -math.inf
    if k == 1:
        return -float(np.hypot(*(c - hull[0])))
    if k == 2:
        return -_segment_distance(c, hull[0], hull[1])
    following = np.roll(hull, -1, axis=0)
    edges = following - hull
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    offsets = c - hull
    signed = (edges[:, 0] * offsets[:, 1] - edges[:, 1] * offsets[:, 0]) / lengths  # d_i
    if (signed >= 0.0).all():
        return float(signed.min())
    return -min(_segment_distance(c, hull[i], following[i]) for i in range(k))


def stability_margin(com_xy: npt.ArrayLike, support_points_xy: npt.ArrayLike) -> float:
    """The static stability margin ``s(c, P)`` (m) of the module notes.

    Parameters
    ----------
    com_xy : array_like, shape (2,)
        Ground projection ``c`` of the centre of mass (m).
    support_points_xy : array_like, shape (N, 2)
        Ground projections of the feet on the ground (m); N may be 0.

    Returns
    -------
    float
        Distance from ``c`` to the boundary of the support polygon, positive inside and
        negative outside; ``-dist`` to the segment or the point for two (or collinear) or
        one support; ``-inf`` for none.

    Raises
    ------
    InvalidInputError
        If a shape is wrong.
    NonFiniteError
        If an input holds NaN or infinity.
    """
    c = _point(com_xy)
    return _margin_of_hull(c, support_polygon(_points(support_points_xy, "support_points_xy")))


def stability_margins(com_xy: npt.ArrayLike, feet: npt.ArrayLike, in_contact: npt.ArrayLike) -> np.ndarray:
    """``s(c_t, P_t)`` at every sample of a run's histories.

    Parameters
    ----------
    com_xy : array_like, shape (T, 2)
        Ground projection of the centre of mass at each sample (m).
    feet : array_like, shape (T, N, 3) or (T, N, 2)
        Feet in the inertial frame (m); only x and y are used.
    in_contact : array_like of bool, shape (T, N)
        Which feet are on the ground at each sample: the support of ``P_t``.

    Returns
    -------
    ndarray, shape (T,)
        The margins (m), ``-inf`` where no foot is down.

    Raises
    ------
    InvalidInputError
        If the shapes do not match.
    NonFiniteError
        If the centre of mass or a foot holds NaN or infinity.
    """
    com = np.asarray(com_xy, dtype=float)
    feet = np.asarray(feet, dtype=float)
    contact = np.asarray(in_contact)
    if com.ndim != 2 or com.shape[1] != 2:
        raise InvalidInputError(f"com_xy must have shape (T, 2), got {com.shape}")
    samples = com.shape[0]
    if feet.ndim != 3 or feet.shape[0] != samples or feet.shape[2] not in (2, 3):
        raise InvalidInputError(f"feet must have shape ({samples}, N, 3) to match com_xy, got {feet.shape}")
    if contact.shape != feet.shape[:2]:
        raise InvalidInputError(f"in_contact must have shape {feet.shape[:2]} to match feet, got {contact.shape}")
    if contact.dtype != bool:
        raise InvalidInputError(f"in_contact must be boolean, got dtype {contact.dtype}")
    if not np.isfinite(com).all():
        bad = np.flatnonzero(~np.isfinite(com).all(axis=1))
        raise NonFiniteError(f"com_xy holds non-finite values at samples {bad.tolist()}")
    if not np.isfinite(feet).all():
        bad = np.flatnonzero(~np.isfinite(feet).all(axis=(1, 2)))
        raise NonFiniteError(f"feet hold non-finite values at samples {bad.tolist()}")
    ground = feet[:, :, :2]
    return np.array(
        [_margin_of_hull(com[t], support_polygon(ground[t][contact[t]])) for t in range(samples)], dtype=float
    )


__all__ = ["stability_margin", "stability_margins", "support_polygon"]
