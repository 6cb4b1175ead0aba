"""The thesis's walking figures (Figs. 4.8-4.20) redrawn from our own runs.

Each function takes a :class:`stickinsect.sim.results.SimulationResult` and returns a matplotlib
``Figure`` (pyplot-free, see :func:`control.figures.new_figure`):

- :func:`horizontal_foot_motion_figure`: Figs. 4.8-4.10, each foot's forward position
  relative to its attachment point, actual (solid) and desired (dotted);
- :func:`foot_path_figure`: Fig. 4.11, one foot's path in the body's X-Z plane;
- :func:`phase_plane_figure`: Figs. 4.12-4.17, one leg's forward foot position against
  its ipsilateral or contralateral neighbour's, actual and desired;
- :func:`body_movement_figure`: Figs. 4.18-4.20, body height and the ZYX Euler angles.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from stickinsect.control.figures import new_figure
from stickinsect.errors import InvalidInputError
from stickinsect.insect.parameters import LEG_NAMES
from stickinsect.sim.derived import forward_positions as forward_of
from stickinsect.sim.viz.pairs import PHASE_PLANE_PAIRS, pair_indices

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from stickinsect.sim.simulation import SimulationResult

_MM = 1e3


def forward_positions(result: SimulationResult) -> tuple[np.ndarray, np.ndarray]:
    """(actual, desired) forward foot positions relative to the attachment points, (T, 6) m."""
    attachment = result.attachment_points[:, 0]
    return forward_of(result.foot_positions_body, attachment), forward_of(
        result.desired_foot_positions_body, attachment
    )


def _window(result: SimulationResult, last: float | None) -> np.ndarray:
    """Mask of the samples in the last ``last`` seconds (all when None)."""
    if last is None:
        return np.ones(result.time.size, dtype=bool)
    return result.time >= result.time[-1] - last


def horizontal_foot_motion_figure(result: SimulationResult, last: float | None = None) -> Figure:
    """Figs. 4.8-4.10: forward foot positions (mm) against time, one panel a leg."""
    actual, desired = forward_positions(result)
    keep = _window(result, last)
    fig = new_figure((7.0, 8.0))
    axes = fig.subplots(6, 1, sharex=True)
    for leg, ax in enumerate(axes):
        ax.plot(result.time[keep], actual[keep, leg] * _MM, "-", color="k", lw=1.0, label="actual")
        ax.plot(result.time[keep], desired[keep, leg] * _MM, ":", color="tab:red", lw=1.2, label="desired")
        ax.set_ylabel(f"{LEG_NAMES[leg]} (mm)")
    axes[0].legend(loc="upper right", fontsize="small", ncol=2)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Horizontal foot motions, r = {result.config.controller.r:.3g}")
    return fig


def foot_path_figure(result: SimulationResult, leg: int = 0, last: float | None = None) -> Figure:
    """Fig. 4.11: one foot's path in the body's X-Z plane (mm), relative to its attachment."""
    if not 0 <= leg < len(LEG_NAMES):
        raise InvalidInputError(f"leg must be in 0..5, got {leg}")
    attachment = result.attachment_points[leg, 0]
    keep = _window(result, last)
    fig = new_figure((5.0, 3.0))
    ax = fig.add_subplot()
    for positions, style, label in (
        (result.foot_positions_body, "-", "actual"),
        (result.desired_foot_positions_body, ":", "desired"),
    ):
        ax.plot(
            (positions[keep, leg, 0] - attachment) * _MM,
            positions[keep, leg, 2] * _MM,
            style,
            color="k" if label == "actual" else "tab:red",
            label=label,
        )
    ax.set_xlabel("forward (mm)")
    ax.set_ylabel("vertical (mm)")
    ax.set_title(f"Foot path of {LEG_NAMES[leg]}, r = {result.config.controller.r:.3g}")
    ax.legend(fontsize="small")
    return fig


def phase_plane_figure(result: SimulationResult, kind: str = "ipsilateral", last: float | None = None) -> Figure:
    """Figs. 4.12-4.17: forward position of each leg against its neighbour's (mm)."""
    if kind not in PHASE_PLANE_PAIRS:
        raise InvalidInputError(f"kind must be one of {sorted(PHASE_PLANE_PAIRS)}, got {kind!r}")
    pairs = pair_indices(kind, LEG_NAMES)
    actual, desired = forward_positions(result)
    keep = _window(result, last)
    fig = new_figure((3.0 * len(pairs), 3.2))
    axes = np.atleast_1d(fig.subplots(1, len(pairs)))
    for ax, (i, j) in zip(axes, pairs, strict=True):
        ax.plot(actual[keep, i] * _MM, actual[keep, j] * _MM, "-", color="k", lw=0.8, label="actual")
        ax.plot(desired[keep, i] * _MM, desired[keep, j] * _MM, ":", color="tab:red", lw=1.2, label="desired")
        ax.set_xlabel(f"{LEG_NAMES[i]} (mm)")
        ax.set_ylabel(f"{LEG_NAMES[j]} (mm)")
        ax.set_aspect("equal")
    axes[0].legend(fontsize="small")
    fig.suptitle(f"{kind.capitalize()} phase planes, r = {result.config.controller.r:.3g}")
    return fig


def body_movement_figure(result: SimulationResult, last: float | None = None) -> Figure:
    """Figs. 4.18-4.20: body height (mm) and yaw, pitch, roll (deg) against time."""
    keep = _window(result, last)
    fig = new_figure((7.0, 6.0))
    axes = fig.subplots(4, 1, sharex=True)
    t = result.time[keep]
    axes[0].plot(t, result.body_height[keep] * _MM, color="k")
    axes[0].axhline(result.desired_body_height * _MM, color="tab:red", ls=":")
    axes[0].set_ylabel("height (mm)")
    for ax, column, name in zip(axes[1:], range(3), ("yaw q4", "pitch q5", "roll q6"), strict=True):
        ax.plot(t, np.degrees(result.euler_zyx[keep, column]), color="k")
        ax.axhline(0.0, color="tab:red", ls=":")
        ax.set_ylabel(f"{name} (deg)")
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Body movement, r = {result.config.controller.r:.3g}")
    return fig
