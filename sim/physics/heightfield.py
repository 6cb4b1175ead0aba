"""A terrain of heights sampled on a regular grid, bilinearly interpolated (uneven ground, issue 7),
and the reading of a height field's ``.npy`` file.

C++ twin: ``sim/core/src/sim/physics/heightfield.hpp``.
"""

from __future__ import annotations

import math
import os
import stat
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

import numpy as np

from stickinsect.errors import InvalidInputError, ModelFileError, NonFiniteError
from stickinsect.sim.physics.ground import (
    VectorisedTerrain,
    checked_positive,
    checked_range,
    float_array,
    grid_axis,
    merged_lines,
)

#: Plane waves summed by :meth:`HeightField.random`.
_RANDOM_WAVES = 8

#: The most nodes a height field has: 2000 x 2000, 2 m square at 1 mm. A field keeps about
#: 48 bytes a node (its heights and the four coefficients of each padded cell), so at most
#: about 200 MB.
MAX_HEIGHTFIELD_NODES = 4_000_000
#: The largest height-field file (bytes): the most nodes as float64, plus the header
#: (numpy's readers refuse headers above 10 kB).
MAX_HEIGHTFIELD_FILE_BYTES = MAX_HEIGHTFIELD_NODES * 8 + 16384
#: The first bytes of every ``.npy`` file (``numpy.lib.format``); a ``.npz`` is a zip (``PK``).
_NPY_MAGIC = b"\x93NUMPY"
_EXPECTED = "a .npy file of a 2-D array of numbers (numpy.save(path, heights))"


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
        If ``heights`` is not 2-D with at least 2x2 nodes (and at most
        :data:`MAX_HEIGHTFIELD_NODES`), a spacing is not positive,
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
        grid = float_array("heights", heights)
        if grid.ndim != 2 or min(grid.shape) < 2:
            raise InvalidInputError(f"heights must be a 2-D (ny, nx) array of at least 2x2, got shape {grid.shape}")
        check_node_count(grid.shape)  # before the coefficients, four times the heights
        bad = ~np.isfinite(grid)
        if bad.any():
            raise NonFiniteError(f"heights hold non-finite values at (row, column) {np.argwhere(bad)[:5].tolist()}")
        steps = float_array("spacing", spacing)
        if steps.shape not in ((), (2,)) or not (np.isfinite(steps).all() and (steps > 0).all()):
            raise InvalidInputError(f"spacing must be finite and > 0, got {spacing!r}")
        corner = float_array("origin", origin)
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
        **kwargs: Any,
    ) -> HeightField:
        """The field of ``z = f(x, y)`` sampled over a rectangle.

        The nodes span the ranges exactly, at most ``spacing`` apart (the spacing is
        shrunk to fit a whole number of cells). ``f`` gets the (ny, nx) node coordinate
        arrays and returns the heights (anything broadcastable to them).
        ``kwargs`` (``outside``) go to the constructor.
        """
        spacing = checked_positive("spacing", spacing)
        x_range, y_range = checked_range("x_range", x_range), checked_range("y_range", y_range)
        check_node_count(tuple(math.ceil((hi - lo) / spacing - 1e-9) + 1 for lo, hi in (y_range, x_range)))
        xs, ys = grid_axis(*x_range, spacing), grid_axis(*y_range, spacing)
        grid_x, grid_y = np.meshgrid(xs, ys)
        values = float_array("f(x, y)", f(grid_x, grid_y))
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
        **kwargs: Any,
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
        amplitude = checked_positive("amplitude", amplitude)
        wavelength = checked_positive("wavelength", wavelength)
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

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """The regular grid plus the field's node lines in the rectangle."""
        ny, nx = self.grid.shape
        nodes_x = self.origin[0] + self.spacing[0] * np.arange(nx)
        nodes_y = self.origin[1] + self.spacing[1] * np.arange(ny)
        return (
            merged_lines(grid_axis(*x_range, resolution), nodes_x),
            merged_lines(grid_axis(*y_range, resolution), nodes_y),
        )

    def __repr__(self) -> str:
        return (
            f"HeightField(<{self.grid.shape[0]}x{self.grid.shape[1]} heights>, spacing={tuple(self.spacing.tolist())}, "
            f"origin={tuple(self.origin.tolist())}, outside={self.outside!r})"
        )


def check_node_count(shape: tuple[int, ...]) -> None:
    """InvalidInputError if a grid of ``shape`` has more than :data:`MAX_HEIGHTFIELD_NODES` nodes."""
    nodes = math.prod(shape)
    if nodes > MAX_HEIGHTFIELD_NODES:
        raise InvalidInputError(
            f"a height field of shape {tuple(shape)} has {nodes:,} nodes, above the {MAX_HEIGHTFIELD_NODES:,} allowed"
        )


def load_height_file(path: str | Path) -> np.ndarray:
    """The heights a ``.npy`` file holds, checked before its data is read
    (:func:`check_height_file`).

    Raises
    ------
    ModelFileError, InvalidInputError
        As :func:`check_height_file`, or the data is cut short.
    """
    with _checked_height_file(path) as (file, what):
        try:
            return np.load(file, allow_pickle=False)
        except (OSError, ValueError, EOFError) as error:  # data cut short
            raise ModelFileError(f"{what} cannot be read: {error}") from None


def check_height_file(path: str | Path) -> None:
    """Check, reading its header only, that ``path`` is a height field's ``.npy`` file.

    The file is opened without blocking (a FIFO would wait for a writer for ever) and
    accepted only if it is a regular file of at most :data:`MAX_HEIGHTFIELD_FILE_BYTES` whose
    header names a 2-D array of numbers of at most :data:`MAX_HEIGHTFIELD_NODES` nodes.

    Raises
    ------
    ModelFileError
        The path is empty, cannot be opened, is not a regular file, is not a ``.npy`` file
        (a text file, a ``.npz`` archive), or its header is cut short.
    InvalidInputError
        The file or its array is larger than allowed, or the array is not 2-D numbers.
    """
    with _checked_height_file(path):
        pass


@contextmanager
def _checked_height_file(path: str | Path) -> Iterator[tuple[IO[bytes], str]]:
    """The open file at ``path`` (at its start) once :func:`check_height_file`'s checks pass,
    and its name for messages."""
    name = str(path)
    what = f"terrain height field {name!r}"
    if not name:
        raise ModelFileError("terrain height field path is empty; give path=FILE.npy")
    try:
        descriptor = os.open(name, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except (OSError, ValueError) as error:  # ValueError: a NUL byte in the path
        reason = error.strerror if isinstance(error, OSError) else "the path holds a NUL byte"
        raise ModelFileError(f"{what} cannot be read: {reason}") from None
    status = os.fstat(descriptor)
    if not stat.S_ISREG(status.st_mode):
        os.close(descriptor)
        kind = "a directory" if stat.S_ISDIR(status.st_mode) else "not a regular file (a FIFO, socket or device)"
        raise ModelFileError(f"{what} is {kind}; expected {_EXPECTED}")
    with os.fdopen(descriptor, "rb") as file:
        if status.st_size > MAX_HEIGHTFIELD_FILE_BYTES:
            raise InvalidInputError(
                f"{what} is {status.st_size:,} bytes, above the {MAX_HEIGHTFIELD_FILE_BYTES:,} a height field may have"
            )
        _check_header(file, what)
        file.seek(0)
        yield file, what


def _check_header(file: IO[bytes], what: str) -> None:
    """Check the ``.npy`` header at the start of ``file``: a 2-D array of numbers, not too large."""
    start = file.read(len(_NPY_MAGIC))
    if start != _NPY_MAGIC:
        if not start:
            raise ModelFileError(f"{what} is an empty file; expected {_EXPECTED}")
        found = "a .npz archive" if start.startswith(b"PK") else "not a .npy file"
        raise ModelFileError(f"{what} is {found}; expected {_EXPECTED}")
    file.seek(0)
    try:
        version = np.lib.format.read_magic(file)
        read_header = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
        shape, _, dtype = read_header(file)
    except (OSError, ValueError, EOFError) as error:  # a header cut short or garbled
        raise ModelFileError(f"{what} has no readable .npy header ({error}); expected {_EXPECTED}") from None
    if dtype.kind not in "biuf" or len(shape) != 2:
        raise InvalidInputError(f"{what} holds a {dtype} array of shape {shape}; expected {_EXPECTED}")
    try:
        check_node_count(shape)
    except InvalidInputError as error:
        raise InvalidInputError(f"{what}: {error}") from None
