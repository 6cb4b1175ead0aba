"""Figures of chapter 2 drawn from the oscillators: phase planes (Figs. 2.3, 2.4), gaits (2.5).

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot (no global
state, no GUI backend, nothing shown); save it with ``fig.savefig(...)``. Matplotlib is
imported only here and only when a figure is made, so the controller never imports it.

The horizontal foot position implied by a period-2 phase (the forward component of (4.1)),
with stroke length L (normalised to 1 by default)::

    x = L (1/2 - theta)                stance, 0 <= theta < 1
    x = -L/2 cos(pi (theta - 1))       swing,  1 <= theta < 2   ("cosine", as in (4.1))
    x = -L/2 + L (theta - 1)           swing                    ("linear", the constant
                                                                 swing speed of 2.2.1)

With the linear profile the phase-plane diagram is made of straight segments of slopes 1,
-r and -1/r (2.2.1); the cosine profile bends the swing segments.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from stickinsect.control.footpath import stance_plane_path
from stickinsect.control.gait.cpg import PatternGenerator
from stickinsect.control.gait.theory import steady_state_phases
from stickinsect.errors import InvalidInputError
from stickinsect.insect.extras import require
from stickinsect.insect.parameters import CONTRALATERAL_PAIRS, IPSILATERAL_PAIRS, LEG_NAMES

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = [
    "FOOT_MOTIONS",
    "THESIS_RATIOS",
    "new_figure",
    "foot_position",
    "simulate_oscillators",
    "phase_plane_figure",
    "phase_plane_grid",
    "gait_figure",
    "gait_grid",
]

#: The speeds of Figs. 2.3-2.5 (and 4.8-4.17) plus the tripod limit r = 1.
THESIS_RATIOS: tuple[float, ...] = (0.1, 0.33, 0.5, 1.0)

#: The pairs of the phase planes: the first ipsilateral and contralateral neighbours (1, 2), (1, 4).
_PAIRS = {"ipsilateral": IPSILATERAL_PAIRS[0][::-1], "contralateral": CONTRALATERAL_PAIRS[0][::-1]}
#: Horizontal foot motions in swing (see the module notes).
FOOT_MOTIONS = ("cosine", "linear")


def foot_position(theta: npt.ArrayLike, L: float = 1.0, foot_motion: str = "cosine") -> np.ndarray:
    """Horizontal (forward) foot position for period-2 phases ``theta`` (see module doc).

    ``"cosine"`` is the forward part of the foot path (4.1)
    (:func:`stickinsect.control.footpath.stance_plane_path`); ``"linear"`` swings at constant speed.
    """
    if foot_motion not in FOOT_MOTIONS:
        raise InvalidInputError(f"foot_motion must be one of {FOOT_MOTIONS}, got {foot_motion!r}")
    th = np.mod(np.asarray(theta, dtype=float), 2.0)
    if foot_motion == "cosine":
        return stance_plane_path(th, L, 0.0)[0]
    return np.where(th < 1.0, L * (0.5 - th), -0.5 * L + L * (th - 1.0))


def simulate_oscillators(
    r: float,
    n_cycles: float = 8.0,
    steps_per_cycle: int = 200,
    theta0: npt.ArrayLike | None = None,
    **generator_kwargs: Any,
) -> tuple[np.ndarray, np.ndarray]:
    """Run the pattern generator alone for ``n_cycles`` uncoupled cycle times.

    Returns times (s) and period-2 phases, shapes (n+1,) and (n+1, 6).
    """
    pg = PatternGenerator(r=r, theta0=theta0, **generator_kwargs)
    dt = pg.cycle_time / int(steps_per_cycle)
    return pg.record(n_cycles * pg.cycle_time, dt)


def new_figure(figsize: tuple[float, float]) -> Figure:
    """A pyplot-free figure on the Agg canvas (no global state, no GUI backend).

    Raises
    ------
    MissingExtraError
        matplotlib is not installed (the ``figures`` extra).
    """
    require("matplotlib")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _draw_phase_plane(
    ax: Any,
    r: float,
    pair: tuple[int, int],
    n_cycles: float,
    steps_per_cycle: int,
    theta0: npt.ArrayLike | None,
    foot_motion: str,
    L: float,
    generator_kwargs: dict[str, Any],
) -> None:
    i, j = pair
    if not (1 <= i <= 6 and 1 <= j <= 6 and i != j):
        raise InvalidInputError(f"pair must be two different legs in 1..6, got {pair}")
    _, theta = simulate_oscillators(r, n_cycles, steps_per_cycle, theta0=theta0, **generator_kwargs)
    s = np.linspace(0.0, 1.0, 2001)
    ideal = steady_state_phases(r, s)
    x_ideal = foot_position(ideal[:, i - 1], L, foot_motion)
    y_ideal = foot_position(ideal[:, j - 1], L, foot_motion)
    x = foot_position(theta[:, i - 1], L, foot_motion)
    y = foot_position(theta[:, j - 1], L, foot_motion)
    ax.plot(x, y, "-", color="k", lw=1.0, label="actual", gid="actual")
    ax.plot(x_ideal, y_ideal, ":", color="tab:red", lw=1.5, label="desired", gid="desired")
    ax.set_xlabel(f"leg {i} ({LEG_NAMES[i - 1]}) position")
    ax.set_ylabel(f"leg {j} ({LEG_NAMES[j - 1]}) position")
    ax.set_title(f"r = {r:g}")
    ax.set_aspect("equal")
    lim = 0.6 * L
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)


def phase_plane_figure(
    r: float,
    kind: str = "ipsilateral",
    pair: tuple[int, int] | None = None,
    n_cycles: float = 8.0,
    theta0: npt.ArrayLike | None = None,
    foot_motion: str = "cosine",
    L: float = 1.0,
    steps_per_cycle: int = 200,
    **generator_kwargs: Any,
) -> Figure:
    """Phase-plane diagram (2.2.1) of two legs from a simulated oscillator run (Figs. 2.3, 2.4).

    Parameters
    ----------
    r : float
        Swing-to-stance ratio.
    kind : {"ipsilateral", "contralateral"}
        Default pair: legs (1, 2) or (1, 4); ignored if ``pair`` is given.
    pair : (i, j), optional
        Leg i on the horizontal axis, leg j on the vertical, thesis numbering.
    n_cycles : float
        Simulated duration in uncoupled cycle times, from ``theta0``.
    foot_motion : {"cosine", "linear"}
        Swing part of the foot path (module doc).
    steps_per_cycle : int
        RK4 steps per uncoupled cycle (also the sampling of the solid curve).

    Returns
    -------
    matplotlib.figure.Figure
        One axes: solid the simulated run (gid "actual"), dotted the ideal cycle ("desired").
    """
    if pair is None:
        if kind not in _PAIRS:
            raise InvalidInputError(f"kind must be 'ipsilateral' or 'contralateral', got {kind!r}")
        pair = _PAIRS[kind]
    fig = new_figure((4.0, 4.0))
    ax = fig.add_subplot()
    _draw_phase_plane(ax, r, pair, n_cycles, steps_per_cycle, theta0, foot_motion, L, generator_kwargs)
    return fig


def phase_plane_grid(
    kind: str = "ipsilateral",
    ratios: Sequence[float] = THESIS_RATIOS,
    n_cycles: float = 8.0,
    theta0: npt.ArrayLike | None = None,
    foot_motion: str = "cosine",
    **generator_kwargs: Any,
) -> Figure:
    """Phase-plane diagrams at several r side by side: Fig. 2.3 (ipsilateral) or 2.4."""
    if kind not in _PAIRS:
        raise InvalidInputError(f"kind must be 'ipsilateral' or 'contralateral', got {kind!r}")
    fig = new_figure((3.2 * len(ratios), 3.4))
    axes = fig.subplots(1, len(ratios), squeeze=False)[0]
    for ax, r in zip(axes, ratios, strict=True):
        _draw_phase_plane(ax, r, _PAIRS[kind], n_cycles, 200, theta0, foot_motion, 1.0, generator_kwargs)
    fig.suptitle(f"{kind.capitalize()} phase-plane diagrams (solid: oscillators, dotted: desired)")
    return fig


def _draw_gait(
    ax_pos: Any,
    ax_bar: Any,
    r: float,
    n_cycles: float,
    theta0: npt.ArrayLike | None,
    foot_motion: str,
    generator_kwargs: dict[str, Any],
) -> None:
    times, theta = simulate_oscillators(r, n_cycles, theta0=theta0, **generator_kwargs)
    if ax_pos is not None:
        for leg in range(6):
            ax_pos.plot(
                times,
                foot_position(theta[:, leg], 1.0, foot_motion) + 1.5 * (5 - leg),
                "-",
                lw=1.0,
                color="k",
                gid=f"position {LEG_NAMES[leg]}",
            )
        ax_pos.set_yticks([1.5 * (5 - leg) for leg in range(6)], LEG_NAMES)
        ax_pos.set_title(f"foot positions, r = {r:g}")
    swing = np.mod(theta, 2.0) >= 1.0
    for leg in range(6):
        row = 5 - leg
        # black bars = swing (foot in the air), as in the usual gait diagram
        edges = np.flatnonzero(np.diff(np.concatenate(([0], swing[:, leg].astype(int), [0]))))
        spans = [
            (times[a], times[min(b, len(times) - 1)] - times[a]) for a, b in zip(edges[::2], edges[1::2], strict=True)
        ]
        ax_bar.broken_barh(spans, (row - 0.4, 0.8), color="k", gid=f"swing {LEG_NAMES[leg]}")
    ax_bar.set_yticks(range(6), LEG_NAMES[::-1])
    ax_bar.set_ylim(-0.6, 5.6)
    ax_bar.set_xlim(times[0], times[-1])
    ax_bar.set_xlabel("time (s)")
    ax_bar.set_title(f"gait, r = {r:g} (black: swing)")


def gait_figure(
    r: float,
    n_cycles: float = 6.0,
    theta0: npt.ArrayLike | None = None,
    foot_motion: str = "cosine",
    show_positions: bool = True,
    **generator_kwargs: Any,
) -> Figure:
    """Generated gait at r from a simulated oscillator run (Fig. 2.5).

    Top: each foot's horizontal position against time; bottom: the gait diagram, a black
    bar while a leg swings.
    """
    fig = new_figure((7.0, 6.0 if show_positions else 2.8))
    if show_positions:
        ax_pos, ax_bar = fig.subplots(2, 1, sharex=True, height_ratios=(2, 1))
    else:
        ax_pos, ax_bar = None, fig.add_subplot()
    _draw_gait(ax_pos, ax_bar, r, n_cycles, theta0, foot_motion, generator_kwargs)
    return fig


def gait_grid(
    ratios: Sequence[float] = THESIS_RATIOS,
    n_cycles: float = 6.0,
    theta0: npt.ArrayLike | None = None,
    **generator_kwargs: Any,
) -> Figure:
    """Gait diagrams at several speeds, one row each (Fig. 2.5)."""
    fig = new_figure((7.0, 2.0 * len(ratios)))
    axes = fig.subplots(len(ratios), 1, squeeze=False)[:, 0]
    for ax, r in zip(axes, ratios, strict=True):
        _draw_gait(None, ax, r, n_cycles, theta0, "cosine", generator_kwargs)
    fig.suptitle("Generated gaits for several speeds")
    return fig
