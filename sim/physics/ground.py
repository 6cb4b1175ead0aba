"""The ground the feet stand on: a terrain interface, the thesis's flat plane and uneven ground.

The thesis walks on flat ground (4.2.1). :class:`Terrain` is the interface the contact
bookkeeping uses: a terrain gives its height ``z = h(x, y)`` and its unit upward normal
``n = (-dh/dx, -dh/dy, 1) / sqrt(1 + |grad h|^2)`` at a point. A foot's *clearance* is its
height above the terrain, positive in the air, negative when it has sunk.

Terrains:

* :class:`FlatGround` - the horizontal plane of the thesis.
* :class:`Slope` - a tilted plane.
* :class:`HeightField` - heights sampled on a regular grid, bilinearly interpolated.
* :class:`Blocks` - axis-aligned blocks and steps on a flat base, with bevelled faces.

Every terrain's height is continuous in (x, y): touchdown is located by a per-step
quadratic in the clearance (``stickinsect.sim.physics.integrators``), which needs a foot moving sideways to
see the ground rise gradually, never jump. The uneven terrains evaluate all points at once
with numpy (some 10 microseconds for the six feet); :meth:`Terrain.mesh` gives a triangle
mesh of the surface for display.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import Callable

import numpy as np

from stickinsect.insect.errors import InvalidInputError, NonFiniteError

#: Lines of a display mesh closer than this (m) to a regular grid line are dropped.
_MESH_MERGE = 1e-9
#: Plane waves summed by :meth:`HeightField.random`.
_RANDOM_WAVES = 8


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
        x_range = _checked_range("x_range", x_range)
        y_range = _checked_range("y_range", y_range)
        resolution = _checked_positive("resolution", resolution)
        xs, ys = self._mesh_lines(x_range, y_range, resolution)
        grid_x, grid_y = np.meshgrid(xs, ys)
        vertices = np.column_stack([grid_x.ravel(), grid_y.ravel(), np.zeros(grid_x.size)])
        vertices[:, 2] = self.heights(vertices)
        return vertices, _grid_triangles(len(xs), len(ys))

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Grid lines (xs, ys) of :meth:`mesh`: a regular grid at most ``resolution`` apart."""
        return _grid_axis(*x_range, resolution), _grid_axis(*y_range, resolution)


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

    def _mesh_lines(self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float):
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
            if not abs(_checked_finite(name, angle)) < math.pi / 2:
                raise InvalidInputError(f"slope {name} must be in (-pi/2, pi/2) rad, got {angle}")
        self.angle_x, self.angle_y = float(angle_x), float(angle_y)
        self.height0 = _checked_finite("slope height", height)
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

    def _mesh_lines(self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float):
        """A plane needs only the corners: two triangles."""
        return np.array(x_range), np.array(y_range)

    def __repr__(self) -> str:
        return f"Slope(angle_x={self.angle_x}, angle_y={self.angle_y}, height={self.height0})"


class HeightField(VectorisedTerrain):
    """Heights sampled on a regular grid, bilinearly interpolated.

    The array is indexed ``heights[j, i]`` (rows along y, columns along x, shape
    ``(ny, nx)``, as ``numpy.meshgrid`` gives by default): node ``(i, j)`` lies at
    ``(x_i, y_j) = origin + (i dx, j dy)``. In the cell ``[x_i, x_i+1] x [y_j, y_j+1]``,
    with ``u = (x - x_i)/dx`` and ``w = (y - y_j)/dy`` in [0, 1],

        ``h = h00 (1-u)(1-w) + h10 u (1-w) + h01 (1-u) w + h11 u w``

    (``h10 = heights[j, i+1]``, ``h01 = heights[j+1, i]``), which is continuous across cell
    edges. The normal is the bilinear patch's, from ``dh/dx = ((h10 - h00)(1-w) +
    (h11 - h01) w) / dx`` and ``dh/dy = ((h01 - h00)(1-u) + (h11 - h10) u) / dy``; on a
    cell edge it is the one of the cell on the +x/+y side (the slope has a kink there).

    Outside the grid, ``outside="clamp"`` moves the point to the nearest point of the
    grid: the edge heights continue horizontally outwards (the height stays continuous,
    the gradient across the edge is zero); ``outside="raise"`` raises InvalidInputError.

    Parameters
    ----------
    heights : array_like
        (ny, nx) heights (m), ``ny, nx >= 2``, finite.
    spacing : float or (float, float)
        Node spacing (m), ``dx = dy`` or ``(dx, dy)``, > 0.
    origin : (float, float)
        Position (m) of node ``heights[0, 0]``.
    outside : {"clamp", "raise"}
        What a point outside the grid gets.

    Raises
    ------
    InvalidInputError
        If ``heights`` is not 2-D with at least 2x2 nodes, a spacing is not positive,
        ``origin`` is not two finite numbers, or ``outside`` is unknown.
    NonFiniteError
        If ``heights`` holds NaN or infinity.
    """

    OUTSIDE = ("clamp", "raise")

    def __init__(
        self,
        heights: np.ndarray,
        spacing: float | tuple[float, float],
        origin: tuple[float, float] = (0.0, 0.0),
        outside: str = "clamp",
    ) -> None:
        grid = _float_array("heights", heights)
        if grid.ndim != 2 or min(grid.shape) < 2:
            raise InvalidInputError(f"heights must be a 2-D (ny, nx) array of at least 2x2, got shape {grid.shape}")
        bad = ~np.isfinite(grid)
        if bad.any():
            raise NonFiniteError(f"heights hold non-finite values at (row, column) {np.argwhere(bad)[:5].tolist()}")
        steps = _float_array("spacing", spacing)
        if steps.shape not in ((), (2,)) or not (np.isfinite(steps).all() and (steps > 0).all()):
            raise InvalidInputError(f"spacing must be finite and > 0, got {spacing!r}")
        corner = _float_array("origin", origin)
        if corner.shape != (2,) or not np.isfinite(corner).all():
            raise InvalidInputError(f"origin must be two finite numbers (x, y), got {origin!r}")
        if outside not in self.OUTSIDE:
            raise InvalidInputError(f"outside must be one of {self.OUTSIDE}, got {outside!r}")
        steps = np.broadcast_to(steps, (2,)).copy()
        grid.setflags(write=False)
        self.grid, self.spacing, self.origin, self.outside = grid, steps, corner, outside
        ny, nx = grid.shape
        # Clamping is interpolation on the grid padded by one ring of edge copies, with the
        # points moved into the ring: there the height is constant outwards. In the padded
        # grid's units ("g = (x - origin) / spacing + 1") the real nodes are 1 .. n, and any
        # point of [0.5, n + 0.5] is in a real or a ring cell.
        self._offset = corner / steps - 1.0
        self._lowest, self._highest = np.array([0.5, 0.5]), np.array([nx + 0.5, ny + 0.5])
        self._stride = np.array([1, nx + 1])  # padded cell (i, j) -> j (nx + 1) + i
        self._minus_inverse = -1.0 / steps[:, None]
        # h = a + b u + c w + d u w in each padded cell: rows (a, b, c, d), columns the cells.
        padded = np.pad(grid, 1, mode="edge")
        h00, h10, h01, h11 = padded[:-1, :-1], padded[:-1, 1:], padded[1:, :-1], padded[1:, 1:]
        self._coefficients = np.stack([h00, h10 - h00, h01 - h00, h11 - h10 - h01 + h00]).reshape(4, -1)

    @classmethod
    def from_function(
        cls,
        f: Callable[[np.ndarray, np.ndarray], np.ndarray],
        x_range: tuple[float, float],
        y_range: tuple[float, float],
        spacing: float,
        **kwargs,
    ) -> HeightField:
        """The field of ``z = f(x, y)`` sampled over a rectangle.

        The nodes span the ranges exactly, at most ``spacing`` apart (the spacing is
        shrunk to fit a whole number of cells). ``f`` gets the (ny, nx) node coordinate
        arrays and returns the heights (anything broadcastable to them).
        ``kwargs`` (``outside``) go to the constructor.
        """
        spacing = _checked_positive("spacing", spacing)
        xs = _grid_axis(*_checked_range("x_range", x_range), spacing)
        ys = _grid_axis(*_checked_range("y_range", y_range), spacing)
        grid_x, grid_y = np.meshgrid(xs, ys)
        values = _float_array("f(x, y)", f(grid_x, grid_y))
        try:
            heights = np.broadcast_to(values, grid_x.shape)
        except ValueError:
            raise InvalidInputError(f"f(x, y) gave shape {values.shape}, not the grid's {grid_x.shape}") from None
        steps = ((xs[-1] - xs[0]) / (len(xs) - 1), (ys[-1] - ys[0]) / (len(ys) - 1))
        return cls(heights, steps, origin=(xs[0], ys[0]), **kwargs)

    @classmethod
    def random(
        cls,
        amplitude: float,
        wavelength: float,
        x_range: tuple[float, float],
        y_range: tuple[float, float],
        spacing: float,
        seed: int,
        **kwargs,
    ) -> HeightField:
        """Smooth random bumps: a sum of plane waves, the same for the same ``seed``.

        ``h(x, y) = s sum_k cos(kx_k x + ky_k y + phi_k)`` over 8 waves drawn from
        ``numpy.random.default_rng(seed)``: directions and phases uniform, wavelengths
        log-uniform in ``[wavelength / sqrt 2, wavelength sqrt 2]``; ``s`` scales the
        largest ``|h|`` on the nodes to ``amplitude``. Sampled as :meth:`from_function`.

        Raises
        ------
        InvalidInputError
            If ``amplitude`` or ``wavelength`` is not positive (and as
            :meth:`from_function`).
        """
        amplitude = _checked_positive("amplitude", amplitude)
        wavelength = _checked_positive("wavelength", wavelength)
        rng = np.random.default_rng(seed)
        direction = rng.uniform(0.0, 2 * np.pi, _RANDOM_WAVES)
        lengths = wavelength * np.sqrt(2.0) ** rng.uniform(-1.0, 1.0, _RANDOM_WAVES)
        phase = rng.uniform(0.0, 2 * np.pi, _RANDOM_WAVES)
        wavevectors = (2 * np.pi / lengths)[:, None] * np.column_stack([np.cos(direction), np.sin(direction)])

        def waves(x: np.ndarray, y: np.ndarray) -> np.ndarray:
            total = np.cos(np.multiply.outer(x, wavevectors[:, 0]) + np.multiply.outer(y, wavevectors[:, 1]) + phase)
            total = total.sum(axis=-1)
            return amplitude * total / np.abs(total).max()

        return cls.from_function(waves, x_range, y_range, spacing, **kwargs)

    def _cells(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Coefficients (4, N) of each point's padded cell and its in-cell ``(u, w)`` (N, 2)."""
        points = np.asarray(points, dtype=float)
        units = points[:, :2] / self.spacing - self._offset
        if self.outside == "raise":
            self._check_inside(points, units)
        units = np.minimum(np.maximum(units, self._lowest), self._highest)
        cells = units.astype(np.intp)
        units -= cells
        # mode="clip" only matters for NaN points, whose heights and normals come out NaN.
        return self._coefficients.take(cells @ self._stride, axis=1, mode="clip"), units

    def _check_inside(self, points: np.ndarray, units: np.ndarray) -> None:
        """InvalidInputError naming the first point outside the grid (padded units 1 .. n)."""
        outside = ((units < 1.0) | (units > self._highest - 0.5)).any(axis=1)
        if outside.any():
            far = self.origin + (np.array(self.grid.shape[::-1]) - 1) * self.spacing
            raise InvalidInputError(
                f"point {points[np.argmax(outside)].tolist()} is outside the height field "
                f"[{self.origin[0]}, {far[0]}] x [{self.origin[1]}, {far[1]}] m"
            )

    def heights(self, points: np.ndarray) -> np.ndarray:
        k, units = self._cells(points)
        u, w = units[:, 0], units[:, 1]
        return k[0] + k[1] * u + (k[2] + k[3] * u) * w

    def normals(self, points: np.ndarray) -> np.ndarray:
        k, units = self._cells(points)
        normals = np.empty((len(units), 3))
        normals[:, :2] = ((k[1:3] + k[3] * units.T[::-1]) * self._minus_inverse).T  # -dh/dx, -dh/dy
        normals[:, 2] = 1.0
        normals /= np.sqrt(np.einsum("ij,ij->i", normals, normals))[:, None]
        return normals

    def _mesh_lines(self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float):
        """The regular grid plus the field's node lines in the rectangle."""
        ny, nx = self.grid.shape
        nodes_x = self.origin[0] + self.spacing[0] * np.arange(nx)
        nodes_y = self.origin[1] + self.spacing[1] * np.arange(ny)
        return (
            _merged_lines(_grid_axis(*x_range, resolution), nodes_x),
            _merged_lines(_grid_axis(*y_range, resolution), nodes_y),
        )

    def __repr__(self) -> str:
        return (
            f"HeightField(<{self.grid.shape[0]}x{self.grid.shape[1]} heights>, spacing={tuple(self.spacing.tolist())}, "
            f"origin={tuple(self.origin.tolist())}, outside={self.outside!r})"
        )


class Blocks(VectorisedTerrain):
    """Axis-aligned rectangular blocks (steps, platforms) on a flat base, with bevelled faces.

    Block ``k = (x_min, x_max, y_min, y_max, top)`` stands on the plane ``z = base``. The
    ground is the highest of the base and the blocks' height functions,

        ``h(x, y) = max(base, max_k h_k(x, y))``,
        ``h_k = top_k - (top_k - base) d_k / bevel``,
        ``d_k = max(x_min - x, x - x_max, y_min - y, y - y_max, 0)``,

    so on a block the height is the top of the highest block covering (x, y), and far
    from the blocks it is the base. Vertical faces would make the height jump, which the
    contact code cannot take (a foot moving sideways into a face would suddenly be deep
    below the surface), so each face is bevelled: outside the block's edge the height ramps
    linearly from the top down to the base over ``bevel`` metres. The four faces are planes
    meeting along the diagonals at the corners (a truncated pyramid), and ``h`` is
    continuous. A face rising from a lower block's top ``top_j`` rather than from the base
    meets it sooner, ``bevel (top_k - top_j) / (top_k - base)`` from the edge (staircase
    risers). The normal is that of the face (tilted by ``atan((top_k - base) / bevel)``
    about the edge), +z on tops and on the base.

    Parameters
    ----------
    blocks : array_like
        (M, 5) rows ``(x_min, x_max, y_min, y_max, top_height)`` (m), M >= 1, with
        ``x_min < x_max``, ``y_min < y_max`` and ``top_height > base_height``.
    base_height : float
        Height (m) of the ground around the blocks.
    bevel : float
        Width (m) of the ramp outside each edge, > 0.

    Raises
    ------
    InvalidInputError
        If ``blocks`` is not (M, 5) with M >= 1, a block is empty or not above the base,
        ``base_height`` is not finite or ``bevel`` is not positive.
    NonFiniteError
        If ``blocks`` holds NaN or infinity.
    """

    def __init__(self, blocks: np.ndarray, base_height: float = 0.0, bevel: float = 2e-4) -> None:
        table = _float_array("blocks", blocks)
        if table.ndim != 2 or table.shape[0] < 1 or table.shape[1] != 5:
            raise InvalidInputError(
                f"blocks must be (M, 5) rows (x_min, x_max, y_min, y_max, top_height), M >= 1, got shape {table.shape}"
            )
        if not np.isfinite(table).all():
            raise NonFiniteError(f"blocks must be finite, got {table.tolist()}")
        base_height = _checked_finite("base_height", base_height)
        for row in table:
            x_min, x_max, y_min, y_max, top = row
            if not (x_min < x_max and y_min < y_max and top > base_height):
                raise InvalidInputError(
                    f"block {row.tolist()} needs x_min < x_max, y_min < y_max and a top above the base {base_height}"
                )
        bevel = _checked_positive("bevel", bevel)
        table.setflags(write=False)
        self.blocks, self.base_height, self.bevel = table, float(base_height), bevel
        # Row k of the levels: h_k = min over the columns of reach - rate |p - centre|, i.e.
        # top - rate (|x - cx| - half_x), top - rate (|y - cy| - half_y) and top itself;
        # row 0 is the base (rate 0), so that h = max over the rows.
        x_min, x_max, y_min, y_max, top = table.T
        rate = (top - self.base_height) / bevel
        half_x, half_y, zero = (x_max - x_min) / 2, (y_max - y_min) / 2, np.zeros_like(top)
        self._centre = np.vstack([np.zeros(3), np.column_stack([x_min + half_x, y_min + half_y, zero])])
        self._rate = np.vstack([np.zeros(3), np.column_stack([rate, rate, zero])])
        reach = np.column_stack([top + rate * half_x, top + rate * half_y, top])
        self._reach = np.vstack([np.full(3, self.base_height), reach])

    @classmethod
    def staircase(
        cls,
        step_height: float,
        step_depth: float,
        n_steps: int,
        start_x: float,
        width: float,
        base_height: float = 0.0,
        bevel: float = 2e-4,
    ) -> Blocks:
        """Steps up along +x, ``|y| <= width / 2``.

        Step ``k = 0 .. n_steps-1`` is the block ``start_x + k step_depth <= x <=
        start_x + (k + 1) step_depth`` with top ``base_height + (k + 1) step_height``;
        beyond the last step the ground drops back to the base (bevelled like every face).
        ``n_steps = 1`` is a single step.

        Raises
        ------
        InvalidInputError
            If ``step_height``, ``step_depth`` or ``width`` is not positive, ``n_steps``
            is not an integer >= 1 or ``start_x`` is not finite.
        """
        step_height = _checked_positive("step_height", step_height)
        step_depth = _checked_positive("step_depth", step_depth)
        width = _checked_positive("width", width)
        if isinstance(n_steps, bool) or not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
            raise InvalidInputError(f"n_steps must be an integer >= 1, got {n_steps!r}")
        start_x = _checked_finite("start_x", start_x)
        base_height = _checked_finite("base_height", base_height)
        k = np.arange(n_steps)
        blocks = np.column_stack([
            start_x + k * step_depth,
            start_x + (k + 1) * step_depth,
            np.full(n_steps, -width / 2),
            np.full(n_steps, width / 2),
            base_height + (k + 1) * step_height,
        ])
        return cls(blocks, base_height=base_height, bevel=bevel)

    def _levels(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Offsets ``p - centre`` and levels ``reach - rate |p - centre|``, both (N, M + 1, 3)."""
        offsets = np.asarray(points, dtype=float)[:, None, :] - self._centre
        return offsets, self._reach - self._rate * np.abs(offsets)

    def heights(self, points: np.ndarray) -> np.ndarray:
        return self._levels(points)[1].min(axis=2).max(axis=1)

    def normals(self, points: np.ndarray) -> np.ndarray:
        """Normals of the highest level: a face's tilt, or +z on a top or the base.

        Ties go to the base, then to the first block, and to a top over a face.
        """
        offsets, levels = self._levels(points)
        rows = np.arange(len(levels))
        k = levels.min(axis=2).argmax(axis=1)
        axis = 2 - levels[rows, k, ::-1].argmin(axis=1)  # 0, 1: on a face beyond x or y
        minus_slope = self._rate[k, axis] * np.sign(offsets[rows, k, axis])
        normals = np.zeros((len(levels), 3))
        normals[rows, axis] = minus_slope
        normals[:, 2] = 1.0
        normals /= np.sqrt(1.0 + minus_slope * minus_slope)[:, None]
        return normals

    def _mesh_lines(self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float):
        """The regular grid plus each block's edges and the outer edges of its bevels."""
        x_min, x_max, y_min, y_max = self.blocks[:, :4].T
        x_edges = np.concatenate([x_min - self.bevel, x_min, x_max, x_max + self.bevel])
        y_edges = np.concatenate([y_min - self.bevel, y_min, y_max, y_max + self.bevel])
        return (
            _merged_lines(_grid_axis(*x_range, resolution), x_edges),
            _merged_lines(_grid_axis(*y_range, resolution), y_edges),
        )

    def __repr__(self) -> str:
        return f"Blocks({self.blocks.tolist()}, base_height={self.base_height}, bevel={self.bevel})"


def _float_array(name: str, value) -> np.ndarray:
    """``value`` as a float array (a copy), if it is an array of numbers."""
    try:
        return np.array(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"{name} must be an array of numbers, got {value!r} ({error})") from None


def _checked_finite(name: str, value: float) -> float:
    """``value`` as a float, if it is a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not math.isfinite(number):
        raise InvalidInputError(f"{name} must be a finite number, got {value!r}")
    return number


def _checked_positive(name: str, value: float) -> float:
    """``value`` as a float, if it is a finite number > 0."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and number > 0):
        raise InvalidInputError(f"{name} must be a finite number > 0, got {value!r}")
    return number


def _checked_range(name: str, value: tuple[float, float]) -> tuple[float, float]:
    """``value`` as ``(lo, hi)`` floats, if they are finite with ``lo < hi``."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        lo = hi = math.nan
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InvalidInputError(f"{name} must be (min, max), finite with min < max, got {value!r}")
    return lo, hi


def _grid_axis(lo: float, hi: float, step: float) -> np.ndarray:
    """Lines from ``lo`` to ``hi`` inclusive, equally spaced and at most ``step`` apart."""
    cells = max(1, math.ceil((hi - lo) / step - 1e-9))
    return np.linspace(lo, hi, cells + 1)


def _merged_lines(regular: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """``regular`` lines plus the ``extra`` ones strictly inside them and not on one of them."""
    extra = extra[(extra > regular[0]) & (extra < regular[-1])]
    extra = extra[np.abs(extra[:, None] - regular[None, :]).min(axis=1, initial=np.inf) > _MESH_MERGE]
    return np.union1d(regular, extra)


def _grid_triangles(nx: int, ny: int) -> np.ndarray:
    """Two counter-clockwise triangles per cell of an (ny, nx) vertex grid, (T, 3) int64."""
    corner = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel()
    a, b, c, d = corner, corner + 1, corner + nx + 1, corner + nx
    return np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])]).astype(np.int64)
