"""The figures of ``docs/coordination.md``, drawn from the rows and walks of
:mod:`stickinsect.sim.experiments.coordination` (pyplot-free matplotlib figures,
:func:`stickinsect.control.figures.new_figure`).

* :func:`gait_speed_figure`: duty factor, emergent r and both phase lags against r, one marker
  series per gait, the CPG's designed values (2.10, 2.11) as lines.
* :func:`recovery_figure`: per blocked walk, each leg pair's lag deviation from its steady lag
  (cycles) over time with the tolerance band and the block shaded, and the body's height and
  attitude below it.
* :func:`obstacle_figure`: the largest step climbed per variant, and the share of bumps walks
  completed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from stickinsect.control.figures import new_figure
from stickinsect.control.gait.theory import ipsilateral_difference
from stickinsect.insect.parameters import LEG_NAMES
from stickinsect.sim.experiments.coordination import (
    BumpTrial,
    GaitSpeedRow,
    RecoveryRow,
    StepHeightResult,
    block_window,
    lag_deviations,
)
from stickinsect.sim.simulation import SimulationResult

if TYPE_CHECKING:  # annotations only: matplotlib is imported when a figure is drawn
    from matplotlib.figure import Figure

_MARKERS = "osD^v<>"


def gait_speed_figure(rows: Sequence[GaitSpeedRow]) -> Figure:
    """Duty factor, emergent r, ipsilateral and contralateral lag (cycles) against r (2 x 2); the
    walks that fell are left out (their second half is partly the fall)."""
    figure = new_figure((9.0, 6.5))
    axes = figure.subplots(2, 2, sharex=True)
    r = np.linspace(0.1, 1.0, 91)
    designed = {
        (0, 0): ("duty factor", 1.0 / (1.0 + r), "duty_factor"),
        (0, 1): ("emergent r = 1/duty - 1", r, "emergent_r"),
        (1, 0): (
            "ipsilateral lag (cycles)",
            np.array([ipsilateral_difference(x) for x in r]) / (1.0 + r),
            "ipsilateral_phase_lag",
        ),
        (1, 1): ("contralateral lag (cycles)", np.full_like(r, 0.5), "contralateral_phase_lag"),
    }
    gaits = list(dict.fromkeys(row.gait for row in rows))
    for (i, j), (label, curve, field) in designed.items():
        ax = axes[i, j]
        ax.plot(r, curve, "k-", lw=1.0, label="CPG designed")
        for k, gait in enumerate(gaits):
            group = [row for row in rows if row.gait == gait]
            values = [math.nan if row.fell else getattr(row, field) for row in group]  # a fall's half is no gait
            ax.plot(
                [row.r for row in group],
                values,
                _MARKERS[k % len(_MARKERS)],
                ls="--",
                lw=0.7,
                label=gait,
                mfc="none" if k else None,
            )
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("commanded r = t_swing / t_stance")
    axes[0, 0].legend(fontsize=8)
    figure.suptitle("Gait versus speed: measured over each walk's second half (walks that fell not drawn)")
    return figure


def recovery_figure(
    walks: Sequence[tuple[RecoveryRow, SimulationResult]], tolerance: float = 0.05, steady_cycles: float = 2.0
) -> Figure:
    """Per walk (a column): the pairs' lag deviations (top), the body height and attitude (bottom)."""
    columns = len(walks)
    figure = new_figure((4.2 * columns, 6.0))
    axes = figure.subplots(2, columns, sharex=True, squeeze=False)
    for c, (row, result) in enumerate(walks):
        start, end = block_window(result)
        top, bottom = axes[0, c], axes[1, c]
        for deviation in lag_deviations(result, steady_cycles):
            i, j = deviation.course.pair
            top.plot(
                deviation.course.end,
                deviation.error,
                ".-",
                lw=0.7,
                ms=3,
                label=f"{LEG_NAMES[j - 1]} after {LEG_NAMES[i - 1]}",
            )
        top.axhspan(-tolerance, tolerance, color="0.85", zorder=0)
        recovery = row.recovery_s
        title = f"{row.gait}: " + (f"back in {recovery:.2f} s" if math.isfinite(recovery) else "not recovered")
        top.set_title(title + (" (fell)" if row.fell else ""), fontsize=10)
        top.set_ylim(-0.5, 0.5)
        top.set_ylabel("lag - steady lag (cycles)")
        height = result.q[:, 2] * 1e3
        bottom.plot(result.time, height - height[0], "k-", lw=0.8, label="height - start (mm)")
        bottom.plot(result.time, np.degrees(result.euler_zyx[:, 2]), lw=0.8, label="roll (deg)")
        bottom.plot(result.time, np.degrees(result.euler_zyx[:, 1]), lw=0.8, label="pitch (deg)")
        bottom.set_xlabel("time (s); lags at the end of their cycle")
        for ax in (top, bottom):
            ax.axvspan(start, end, color="tab:red", alpha=0.15, zorder=0)
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=6, ncol=2)
    axes[1, 0].legend(fontsize=7)
    figure.suptitle(f"Recovery after blocking {walks[0][0].block_leg} (shaded); grey band: +-{tolerance:g} cycles")
    return figure


def obstacle_figure(
    steps: Sequence[StepHeightResult], bumps: Sequence[BumpTrial], amplitude: float | None = None
) -> Figure:
    """The largest step climbed per variant (bars; a cross at the lowest failed), and the bumps walks completed."""
    figure = new_figure((10.0, 3.8))
    left, right = figure.subplots(1, 2)
    labels = [step.label for step in steps]
    x = np.arange(len(labels))
    left.bar(x, [1e3 * (step.climbed or 0.0) for step in steps], color="tab:green", label="climbed")
    failed = [(k, 1e3 * step.failed) for k, step in enumerate(steps) if step.failed is not None]
    if failed:
        left.plot(*zip(*failed, strict=True), "rx", ms=9, label="lowest not climbed")
    left.set_xticks(x, labels, rotation=15, fontsize=8)
    left.set_ylabel("step height (mm)")
    left.set_title("Largest single step climbed", fontsize=10)
    left.legend(fontsize=8)
    bump_labels = list(dict.fromkeys(trial.label for trial in bumps))
    rates = [np.mean([trial.completed for trial in bumps if trial.label == label]) for label in bump_labels]
    right.bar(np.arange(len(bump_labels)), rates, color="tab:blue")
    right.set_xticks(np.arange(len(bump_labels)), bump_labels, rotation=15, fontsize=8)
    right.set_ylim(0, 1.05)
    right.set_ylabel("walks completed (share of seeds)")
    right.set_title("Random bumps" + (f", amplitude {amplitude * 1e3:g} mm" if amplitude else ""), fontsize=10)
    for ax in (left, right):
        ax.grid(alpha=0.3, axis="y")
    return figure


def save(figure: Figure, path: str | Path) -> Path:
    """Write ``figure`` as a PNG (90 dpi, as the other figures of ``docs/figures``); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=90)
    return path


__all__ = ["gait_speed_figure", "obstacle_figure", "recovery_figure", "save"]
