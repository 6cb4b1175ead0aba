"""A terrain of axis-aligned blocks and steps on a flat base, with bevelled faces (issue 7).

C++ twin: ``sim/core/src/sim/physics/blocks.hpp``.
"""

from __future__ import annotations

import numpy as np

from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.sim.physics.ground import (
    VectorisedTerrain,
    checked_finite,
    checked_positive,
    float_array,
    grid_axis,
    merged_lines,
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
        table = float_array("blocks", blocks)
        if table.ndim != 2 or table.shape[0] < 1 or table.shape[1] != 5:
            raise InvalidInputError(
                f"blocks must be (M, 5) rows (x_min, x_max, y_min, y_max, top_height), M >= 1, got shape {table.shape}"
            )
        if not np.isfinite(table).all():
            raise NonFiniteError(f"blocks must be finite, got {table.tolist()}")
        base_height = checked_finite("base_height", base_height)
        for row in table:
            x_min, x_max, y_min, y_max, top = row
            if not (x_min < x_max and y_min < y_max and top > base_height):
                raise InvalidInputError(
                    f"block {row.tolist()} needs x_min < x_max, y_min < y_max and a top above the base {base_height}"
                )
        bevel = checked_positive("bevel", bevel)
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
        step_height = checked_positive("step_height", step_height)
        step_depth = checked_positive("step_depth", step_depth)
        width = checked_positive("width", width)
        if isinstance(n_steps, bool) or not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
            raise InvalidInputError(f"n_steps must be an integer >= 1, got {n_steps!r}")
        start_x = checked_finite("start_x", start_x)
        base_height = checked_finite("base_height", base_height)
        k = np.arange(n_steps)
        blocks = np.column_stack(
            [
                start_x + k * step_depth,
                start_x + (k + 1) * step_depth,
                np.full(n_steps, -width / 2),
                np.full(n_steps, width / 2),
                base_height + (k + 1) * step_height,
            ]
        )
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

    def _mesh_lines(
        self, x_range: tuple[float, float], y_range: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """The regular grid plus each block's edges and the outer edges of its bevels."""
        x_min, x_max, y_min, y_max = self.blocks[:, :4].T
        x_edges = np.concatenate([x_min - self.bevel, x_min, x_max, x_max + self.bevel])
        y_edges = np.concatenate([y_min - self.bevel, y_min, y_max, y_max + self.bevel])
        return (
            merged_lines(grid_axis(*x_range, resolution), x_edges),
            merged_lines(grid_axis(*y_range, resolution), y_edges),
        )

    def __repr__(self) -> str:
        return f"Blocks({self.blocks.tolist()}, base_height={self.base_height}, bevel={self.bevel})"
