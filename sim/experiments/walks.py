"""``stickinsect results``: the thesis's walks (4.4) rerun, as a markdown table and figures.

:func:`run_walks` runs every combination of speed ratio, force-distribution method and
dynamics mode from the thesis's initial condition, as Ray tasks
(:func:`~stickinsect.sim.experiments.ray_runner.run_cases`); :func:`results_markdown`
tabulates the summaries next to what the thesis reports; :func:`write_figures` redraws
Figs. 4.8-4.20 from the runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Callable, Iterable

from stickinsect.control import DISTRIBUTORS
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.ray_runner import CaseOutcome, RunOptions, run_cases
from stickinsect.sim.physics import DYNAMICS_MODES as DYNAMICS
from stickinsect.sim.simulation import SimulationResult

#: The thesis's three speeds (4.4).
THESIS_RATIOS = (0.1, 1.0 / 3.0, 0.5)
#: The force distributions compared: the registered ones (the thesis's SVD (4.7) and the
#: QP are built in).
METHODS = tuple(DISTRIBUTORS)


@dataclass(frozen=True)
class WalkCase:
    """One walk from the thesis's initial condition (4.4): speed ratio r = t_swing /
    t_stance (2.9), force distribution, dynamics mode and duration (s); every other field
    the default :class:`SimulationConfig`'s."""

    r: float
    method: str
    dynamics: str
    duration: float

    def config(self) -> SimulationConfig:
        """The case's configuration."""
        return SimulationConfig(duration=self.duration, dynamics=self.dynamics).replace(r=self.r, method=self.method)


def walk_cases(
    ratios: Iterable[float] = THESIS_RATIOS,
    methods: Iterable[str] = METHODS,
    dynamics: Iterable[str] = DYNAMICS,
    duration: float = 10.0,
) -> list[WalkCase]:
    """Every combination, dynamics-major, then r, then method."""
    return [WalkCase(r, m, d, duration) for d in dynamics for r in ratios for m in methods]


def run_walks(cases: list[WalkCase], options: RunOptions = RunOptions(),
              keep: Callable[[WalkCase], bool] | None = None) -> list[CaseOutcome]:
    """Every case's outcome (its summary, and its whole run where ``keep(case)``), in
    order, through :func:`~stickinsect.sim.experiments.ray_runner.run_cases`."""
    kept = {case.config() for case in cases if keep is not None and keep(case)}
    return run_cases([case.config() for case in cases], options=options, keep=kept.__contains__)


def nearest_fraction_label(r: float) -> str:
    """r as the nearest fraction with a denominator up to 20 (``"1/3"`` for 0.3333), or
    ``"1"`` for a whole number."""
    fraction = Fraction(r).limit_denominator(20)
    return f"{fraction.numerator}/{fraction.denominator}" if fraction.denominator > 1 else f"{r:g}"


def _number(value: float, scale: float = 1.0, digits: int = 2) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value * scale:.{digits}f}"


def results_markdown(summaries: list[dict[str, Any]]) -> str:
    """A markdown table of walk summaries (speeds in mm/s, heights in mm, angles in deg)."""
    header = (
        "| r | method | dynamics | walks | duration (s) | speed (mm/s) | path speed (mm/s) | speed error | "
        "height rms (mm) | max roll (deg) | max pitch (deg) | max yaw (deg) | min legs down | SVD drops | steps/s |\n"
        "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    )
    rows = [header]
    for s in summaries:
        config = s["config"]
        speed, path = s["mean_forward_speed"], s["path_speed"]
        error = (speed - path) / path if math.isfinite(speed) else float("nan")
        walks = "no: " + s["fall_reason"] if s["fell"] else "yes"
        rows.append(
            f"| {nearest_fraction_label(config['r'])} | {config['method']} | {config['dynamics']} | {walks} | "
            f"{s['duration_s']:.2f} | {_number(speed, 1e3)} | {_number(path, 1e3)} | {_number(error, 100, 1)} % | "
            f"{_number(s['height_rms_error'], 1e3, 3)} | {_number(s['max_abs_roll'], 180 / math.pi)} | "
            f"{_number(s['max_abs_pitch'], 180 / math.pi)} | {_number(s['max_abs_yaw'], 180 / math.pi)} | "
            f"{s['min_legs_down']} | {s['legs_dropped']} | {s['steps_per_second']:.0f} |"
        )
    return "\n".join(rows)


def write_figures(result: SimulationResult, directory: Path, stem: str) -> list[Path]:
    """Figs. 4.8-4.20 of one run as PNG files ``<stem>_<figure>.png``; returns the paths."""
    from stickinsect.sim.viz import figures

    directory.mkdir(parents=True, exist_ok=True)
    last = min(6.0, float(result.time[-1]))
    drawings = {
        "horizontal_foot_motion": figures.horizontal_foot_motion_figure(result, last=last),
        "foot_path": figures.foot_path_figure(result, leg=0, last=last),
        "ipsilateral_phase_plane": figures.phase_plane_figure(result, "ipsilateral", last=last),
        "contralateral_phase_plane": figures.phase_plane_figure(result, "contralateral", last=last),
        "body_movement": figures.body_movement_figure(result),
    }
    paths = []
    for name, figure in drawings.items():
        path = directory / f"{stem}_{name}.png"
        figure.savefig(path, dpi=90)
        paths.append(path)
    return paths
