"""Trails: the recent past of a moving point as line strips, sent in chunks.

A foot trace in the 3D view and a phase-plane trail (Figs 4.12-4.17) are both the last
``window`` seconds of a point's path, thinned to ``vertex_rate`` vertices per second and
updated at ``row_rate`` rows per second.
"""

from __future__ import annotations

import math

import numpy as np


class TrailState:
    """What a trail needs from earlier flushes: its last vertices and bins."""

    def __init__(self) -> None:
        self.vertex_times = np.empty(0)
        self.vertex_values: np.ndarray | None = None
        self.last_vertex_bin = -(2**62)
        self.last_row_bin = -(2**62)


def trail_rows(
    times: np.ndarray, values: np.ndarray, state: TrailState, vertex_rate: float, row_rate: float, window: float
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Rows of a trail: (row sample indices, list of (n_i, ...) vertex arrays).

    A sample is a trail vertex when it is the first in its ``1/vertex_rate`` bin of time,
    and starts a row when it is the first in its ``1/row_rate`` bin. A row's trail holds
    the vertices in ``(t - window, t]`` and ends at the row's own sample. ``state`` carries
    the vertices over to the next call, so a run sent in chunks gives the same rows as the
    whole run sent at once.
    """
    vertex_bins = np.floor(times * vertex_rate + 1e-9).astype(np.int64)
    row_bins = np.floor(times * row_rate + 1e-9).astype(np.int64)
    is_vertex = np.diff(vertex_bins, prepend=state.last_vertex_bin) != 0
    is_row = np.diff(row_bins, prepend=state.last_row_bin) != 0
    if state.vertex_values is None:
        state.vertex_values = np.empty((0,) + values.shape[1:])
    all_times = np.concatenate([state.vertex_times, times[is_vertex]])
    all_values = np.concatenate([state.vertex_values, values[is_vertex]])
    n_history = len(state.vertex_times)
    vertex_count = n_history + np.cumsum(is_vertex)
    rows = np.flatnonzero(is_row)
    trails = []
    for i in rows:
        hi = vertex_count[i]
        lo = np.searchsorted(all_times[:hi], times[i] - window, side="right") if math.isfinite(window) else 0
        trail = all_values[lo:hi]
        if not is_vertex[i]:
            trail = np.concatenate([trail, values[i : i + 1]])
        trails.append(trail)
    keep = all_times > times[-1] - window if math.isfinite(window) else slice(None)
    state.vertex_times = all_times[keep]
    state.vertex_values = all_values[keep]
    state.last_vertex_bin = int(vertex_bins[-1])
    state.last_row_bin = int(row_bins[-1])
    return rows, trails


__all__ = ["TrailState", "trail_rows"]
