"""The ground the feet stand on: the terrain interface, the thesis's flat plane and a slope.

The thesis walks on flat ground (4.2.1). :class:`Terrain` is the interface the contact
bookkeeping uses: a terrain gives its height ``z = h(x, y)`` and its unit upward normal
``n = (-dh/dx, -dh/dy, 1) / sqrt(1 + |grad h|^2)`` at a point. A foot's *clearance* is its
height above the terrain, positive in the air, negative when it has sunk.

Terrains:

* :class:`FlatGround` - the horizontal plane of the thesis.
* :class:`Slope` - a tilted plane.
* :class:`~stickinsect.sim.physics.heightfield.HeightField` - heights sampled on a regular
  grid, bilinearly interpolated (:mod:`.heightfield`).
* :class:`~stickinsect.sim.physics.blocks.Blocks` - axis-aligned blocks and steps on a flat
  base, with bevelled faces (:mod:`.blocks`).

Every terrain's height is continuous in (x, y): touchdown is located by a per-step
quadratic in the clearance (:mod:`.touchdown`), which needs a foot moving sideways to
see the ground rise gradually, never jump. The uneven terrains evaluate all points at once
with numpy (some 10 microseconds for the six feet); :meth:`Terrain.mesh` gives a triangle
mesh of the surface for display.

C++ twins: ``sim/core/src/sim/physics/ground.hpp``, ``sim/core/src/sim/physics/plane_terrain.hpp``.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError

#: Lines of a display mesh closer than this (m) to a regular grid line are dropped.
_MESH_MERGE = 1e-9


class Terrain(ABC):
    """A ground surface ``z = height(x, y)`` in the inertial frame."""

    @abstractmethod
    def height(self, x: float, y: float) -> float:
        """Ground height (m) below the point (x, y)."""

    @abstractmethod
    def normal(self, x: float, y: float) -> np.ndarray:
        """Unit upward normal of the ground at (x, y), shape (3,)."""

    def heights(self, points: np.ndarray) -> np.ndarray:
        """Ground heights below each of ``points`` (shape (N, 3)), shape (N,)."""
        return np.array([self.height(p[0], p[1]) for p in points])

    def normals(self, points: np.ndarray) -> np.ndarray:
        """Unit normals below each of ``points`` (shape (N, 3)), shape (N, 3)."""
        return np.array([self.normal(p[0], p[1]) for p in points])

    def clearances(self, points: np.ndarray) -> np.ndarray:
        """Height of each point above the ground (negative below it), shape (N,)."""
        points = np.asarray(points, dtype=float)
        return points[:, 2] - self.heights(points)

    def surface_points(self, points: np.ndarray) -> np.ndarray:
        """The ground points vertically below (or above) ``points``, shape (N, 3)."""
        points = np.array(points, dtype=float)
        points[:, 2] = self.heights(points)
        return points

    @property
    def is_flat(self) -> bool:
        """True if the normal is +z everywhere (the contact code then skips normals)."""
        return False

    def mesh(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """A triangle mesh of the surface over a rectangle, for display.

        The vertices are the surface points above a grid that spans the ranges exactly,
        with lines at most ``resolution`` apart (terrains add their own break lines: grid
        nodes, block edges; planes need only the corners). Each grid cell gives two
        triangles, counter-clockwise seen from above (their normals point up).

        Parameters
        ----------
        x_range, y_range : (float, float)
            ``(min, max)`` of the rectangle (m), ``min < max``.
        resolution : float
            Largest distance (m) between neighbouring grid lines, > 0.

        Returns
        -------
        vertices : numpy.ndarray
            (V, 3) surface points, V = nx * ny, row-major in (y, x): vertex ``j nx + i``
            lies above ``(x_i, y_j)``.
        triangles : numpy.ndarray
            (T, 3) int64 vertex indices, T = 2 (nx - 1) (ny - 1).

        Raises
        ------
        InvalidInputError
            If a range is not finite and increasing, or ``resolution`` is not positive.
        """
        x_range = checked_range("x_range", x_range)
        y_range = checked_range("y_range", y_range)
        resolution = checked_positive("resolution", resolution)
        xs, ys = self._mesh_lines(x_range, y_range, resolution)
        grid_x, grid_y = np.meshgrid(xs, ys)
        vertices = np.column_stack([grid_x.ravel(), grid_y.ravel(), np.zeros(grid_x.size)])
        vertices[:, 2] = self.heights(vertices)
        return vertices, grid_triangles(len(xs), len(ys))

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Grid lines (xs, ys) of :meth:`mesh`: a regular grid at most ``resolution`` apart."""
        return grid_axis(*x_range, resolution), grid_axis(*y_range, resolution)


class VectorisedTerrain(Terrain):
    """A terrain written as the vectorised :meth:`heights` and :meth:`normals`.

    The per-point :meth:`height` and :meth:`normal` evaluate them at one point.
    """

    @abstractmethod
    def heights(self, points: np.ndarray) -> np.ndarray:
        """Ground heights below each of ``points`` (shape (N, 3)), shape (N,)."""

    @abstractmethod
    def normals(self, points: np.ndarray) -> np.ndarray:
        """Unit normals below each of ``points`` (shape (N, 3)), shape (N, 3)."""

    def height(self, x: float, y: float) -> float:
        return float(self.heights(np.array([[x, y, 0.0]]))[0])

    def normal(self, x: float, y: float) -> np.ndarray:
        return self.normals(np.array([[x, y, 0.0]]))[0]


class FlatGround(Terrain):
    """The horizontal plane ``z = height`` (the thesis's ground, default z = 0).

    Raises
    ------
    InvalidInputError
        If ``height`` is not finite.
    """

    def __init__(self, height: float = 0.0) -> None:
        if not math.isfinite(height):
            raise InvalidInputError(f"ground height must be finite, got {height}")
        self._height = float(height)
        self._normal = np.array([0.0, 0.0, 1.0])

    def height(self, x: float, y: float) -> float:
        return self._height

    def normal(self, x: float, y: float) -> np.ndarray:
        return self._normal.copy()

    def heights(self, points: np.ndarray) -> np.ndarray:
        return np.full(len(points), self._height)

    def normals(self, points: np.ndarray) -> np.ndarray:
        normals = np.empty((len(points), 3))
        normals[:] = self._normal
        return normals

    def clearances(self, points: np.ndarray) -> np.ndarray:
        return np.asarray(points, dtype=float)[:, 2] - self._height

    @property
    def is_flat(self) -> bool:
        return True

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """A plane needs only the corners: two triangles."""
        return np.array(x_range), np.array(y_range)

    def __repr__(self) -> str:
        return f"FlatGround(height={self._height})"


class Slope(VectorisedTerrain):
    """The tilted plane ``z = height + x tan(angle_x) + y tan(angle_y)``.

    Its normal is the same everywhere:
    ``n = (-tan(angle_x), -tan(angle_y), 1) / sqrt(1 + tan^2(angle_x) + tan^2(angle_y))``.

    Parameters
    ----------
    angle_x : float
        Inclination (rad) along +x: the ground rises going +x when positive.
    angle_y : float
        Inclination (rad) along +y.
    height : float
        Height (m) at the origin.

    Raises
    ------
    InvalidInputError
        If an angle is not in (-pi/2, pi/2) or ``height`` is not finite.
    """

    def __init__(self, angle_x: float, angle_y: float = 0.0, height: float = 0.0) -> None:
        for name, angle in (("angle_x", angle_x), ("angle_y", angle_y)):
            if not abs(checked_finite(name, angle)) < math.pi / 2:
                raise InvalidInputError(f"slope {name} must be in (-pi/2, pi/2) rad, got {angle}")
        self.angle_x, self.angle_y = float(angle_x), float(angle_y)
        self.height0 = checked_finite("slope height", height)
        self._gradient = np.array([math.tan(angle_x), math.tan(angle_y)])
        self._normal = np.append(-self._gradient, 1.0) / math.sqrt(1.0 + self._gradient @ self._gradient)

    def heights(self, points: np.ndarray) -> np.ndarray:
        return self.height0 + np.asarray(points, dtype=float)[:, :2] @ self._gradient

    def normals(self, points: np.ndarray) -> np.ndarray:
        normals = np.empty((len(points), 3))
        normals[:] = self._normal
        return normals

    @property
    def is_flat(self) -> bool:
        return not self._gradient.any()

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """A plane needs only the corners: two triangles."""
        return np.array(x_range), np.array(y_range)

    def __repr__(self) -> str:
        return f"Slope(angle_x={self.angle_x}, angle_y={self.angle_y}, height={self.height0})"


def float_array(name: str, value: npt.ArrayLike) -> np.ndarray:
    """``value`` as a float array (a copy), if it is an array of numbers."""
    try:
        return np.array(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"{name} must be an array of numbers, got {value!r} ({error})") from None


def checked_finite(name: str, value: float) -> float:
    """``value`` as a float, if it is a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not math.isfinite(number):
        raise InvalidInputError(f"{name} must be a finite number, got {value!r}")
    return number


def checked_positive(name: str, value: float) -> float:
    """``value`` as a float, if it is a finite number > 0."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and number > 0):
        raise InvalidInputError(f"{name} must be a finite number > 0, got {value!r}")
    return number


def checked_range(name: str, value: tuple[float, float]) -> tuple[float, float]:
    """``value`` as ``(lo, hi)`` floats, if they are finite with ``lo < hi``."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        lo = hi = math.nan
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InvalidInputError(f"{name} must be (min, max), finite with min < max, got {value!r}")
    return lo, hi


def grid_axis(lo: float, hi: float, step: float) -> np.ndarray:
    """Lines from ``lo`` to ``hi`` inclusive, equally spaced and at most ``step`` apart."""
    cells = max(1, math.ceil((hi - lo) / step - 1e-9))
    return np.linspace(lo, hi, cells + 1)


def merged_lines(regular: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """``regular`` lines plus the ``extra`` ones strictly inside them and not on one of them."""
    extra = extra[(extra > regular[0]) & (extra < regular[-1])]
    extra = extra[np.abs(extra[:, None] - regular[None, :]).min(axis=1, initial=np.inf) > _MESH_MERGE]
    return np.union1d(regular, extra)


def grid_triangles(nx: int, ny: int) -> np.ndarray:
    """Two counter-clockwise triangles per cell of an (ny, nx) vertex grid, (T, 3) int64."""
    corner = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel()
    a, b, c, d = corner, corner + 1, corner + nx + 1, corner + nx
    return np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])]).astype(np.int64)
