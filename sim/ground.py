"""The ground the feet stand on: a small terrain interface and the flat plane of the thesis.

The thesis walks on flat ground (4.2.1). :class:`Terrain` is the interface the contact
bookkeeping uses, so that height fields and slopes can be added later: a terrain gives
its height ``z = h(x, y)`` and its unit upward normal at a point. A foot's *clearance*
is its height above the terrain, positive in the air, negative when it has sunk.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

from insect.errors import InvalidInputError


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

    def __repr__(self) -> str:
        return f"FlatGround(height={self._height})"
