"""``stickinsect results``: the thesis's walks (4.4) rerun, as a markdown table and figures.

:func:`run_walks` runs every combination of speed ratio, force-distribution method and
dynamics mode from the thesis's initial condition, as Ray tasks
(:func:`~stickinsect.sim.experiments.ray_runner.run_cases`); :func:`results_markdown`
tabulates the summaries next to what the thesis reports; :func:`write_figures` redraws
Figs. 4.8-4.20 from the runs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from stickinsect.control import DISTRIBUTORS
from stickinsect.control.gait.analysis import duty_factor
from stickinsect.control.gait.theory import ipsilateral_difference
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


def run_walks(
    cases: list[WalkCase], options: RunOptions = RunOptions(), keep: Callable[[WalkCase], bool] | None = None
) -> list[CaseOutcome]:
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


#: What :func:`results_markdown` says under its table about the gait columns.
GAIT_NOTE = """\
The gait columns are the summary's descriptors (`sim/gait_events.py`), from the feet's
lift-offs and touchdowns (contact flags, sampled every 5 ms) over the run's second half,
measured / designed: *step period* the mean time between a foot's lift-offs, designed
`(1 + r) t_swing / r`; *duty factor* the mean stance fraction of a step, designed
`1 / (1 + r)`; *ipsi lag* the circular mean, over (L2, L1), (L3, L2), (R2, R1), (R3, R2),
of the fraction of the posterior foot's step after its lift-off at which the anterior
foot lifts off, designed `(r + (1 - r)/8) / (1 + r)` (2.10: a back-to-front wave);
*contra lag* the same for (R1, L1), (R2, L2), (R3, L3), right foot first, designed 1/2
(2.11). Lags are in cycles, in [0, 1); `-`: too few events.
"""


def _measured_designed(value: float, designed: float, digits: int = 3) -> str:
    return f"{_number(value, digits=digits)} / {designed:.{digits}f}"


def results_markdown(summaries: list[dict[str, Any]]) -> str:
    """A markdown table of walk summaries (speeds in mm/s, heights in mm, angles in deg),
    with the gait descriptors against the designed pattern's and :data:`GAIT_NOTE`."""
    header = (
        "| r | method | dynamics | walks | duration (s) | speed (mm/s) | path speed (mm/s) | speed error | "
        "height rms (mm) | max roll (deg) | max pitch (deg) | max yaw (deg) | min legs down | SVD drops | steps/s | "
        "step period (s) | duty factor | ipsi lag | contra lag |\n"
        "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
        "---: | ---: | ---: | ---: |"
    )
    rows = [header]
    for s in summaries:
        config = s["config"]
        speed, path = s["mean_forward_speed"], s["path_speed"]
        error = (speed - path) / path if math.isfinite(speed) else float("nan")
        walks = "no: " + s["fall_reason"] if s["fell"] else "yes"
        r = config["r"]
        rows.append(
            f"| {nearest_fraction_label(config['r'])} | {config['method']} | {config['dynamics']} | {walks} | "
            f"{s['duration_s']:.2f} | {_number(speed, 1e3)} | {_number(path, 1e3)} | {_number(error, 100, 1)} % | "
            f"{_number(s['height_rms_error'], 1e3, 3)} | {_number(s['max_abs_roll'], 180 / math.pi)} | "
            f"{_number(s['max_abs_pitch'], 180 / math.pi)} | {_number(s['max_abs_yaw'], 180 / math.pi)} | "
            f"{s['min_legs_down']} | {s['legs_dropped']} | {s['steps_per_second']:.0f} | "
            f"{_measured_designed(s['step_period_s'], (1 + r) * config['t_swing'] / r)} | "
            f"{_measured_designed(s['duty_factor'], float(duty_factor(r)))} | "
            f"{_measured_designed(s['ipsilateral_phase_lag'], ipsilateral_difference(r) / (1 + r))} | "
            f"{_measured_designed(s['contralateral_phase_lag'], 0.5)} |"
        )
    return "\n".join(rows) + "\n\n" + GAIT_NOTE.rstrip()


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
