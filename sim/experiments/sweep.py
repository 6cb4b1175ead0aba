"""``stickinsect sweep``: walks over a range of speeds, with their static stability.

The thesis (4.4) reports that its controller walks at r = 1/10, 1/3 and 1/2 but not
faster. :func:`sweep` walks every combination of speed ratio r, force-distribution
method and dynamics mode from the thesis's initial condition (as Ray tasks,
:func:`~stickinsect.sim.experiments.ray_runner.run_cases`, each finished case kept in the results
file) and condenses each run, where it ran, into a :class:`SweepRow`: whether it walks, how well
it keeps the path speed and the attitude, and the static stability margin
(:mod:`stickinsect.control.stability`) of the whole insect's centre of mass over its support
polygon. :func:`sweep_markdown` and :func:`sweep_plot` tabulate
and draw the rows (``stickinsect sweep`` is :mod:`stickinsect.sim.cli.commands.sweep`).
``docs/sweep.md`` explains the columns.

Every quantity is taken over the second half of the run (``t >= t_end / 2``, the steady
state, as :func:`stickinsect.sim.simulation.run_metrics`); for a run that falls, the second half of
the part before the fall.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from stickinsect.control import stability_margins
from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig, field_setting
from stickinsect.sim.experiments.ray_runner import RunOptions, run_cases
from stickinsect.sim.experiments.walks import METHODS, WalkCase, nearest_fraction_label
from stickinsect.sim.metrics import second_half
from stickinsect.sim.simulation import SimulationResult

if TYPE_CHECKING:  # pragma: no cover
    from stickinsect.insect import StickInsect

#: The default speeds of ``stickinsect sweep``: the thesis's up to 1/2, and beyond to the tripod.
DEFAULT_RATIOS = (0.1, 0.2, 1.0 / 3.0, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
#: Fields a sweep sets itself, so ``config_changes`` may not.
SWEPT_FIELDS = ("r", "method", "dynamics", "duration")
#: Summary metrics shown when the run's metrics have them (``None`` otherwise).
OPTIONAL_METRICS = ("slip_events", "force_residual", "max_joint_torque")
_MM = 1e3
_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class SweepCase(WalkCase):
    """A :class:`~stickinsect.sim.experiments.walks.WalkCase` with further configuration changes.

    Attributes
    ----------
    changes : tuple of (name, value)
        Passed to :meth:`SimulationConfig.replace` after r, method and dynamics (kept as
        a tuple so that the case stays hashable).
    """

    changes: tuple[tuple[str, Any], ...] = ()

    def config(self) -> SimulationConfig:
        return super().config().replace(**dict(self.changes))


@dataclass(frozen=True)
class SweepRow:
    """One walk of a sweep, condensed.

    Attributes
    ----------
    r, method, dynamics :
        The case.
    walks : bool
        The run covered its duration without falling.
    fall_reason : str or None
        Why it fell (:class:`~stickinsect.sim.simulation.SimulationResult`'s ``fall_reason``).
    fall_time : float or None
        Time (s) of the step at which the run stopped, when it fell.
    speed_error : float
        ``v / v_path - 1``: mean forward speed over the path speed ``L r / t_swing``
        (NaN if the second half has fewer than two samples).
    max_roll, max_pitch : float
        Largest ``|roll|``, ``|pitch|`` (rad).
    min_stability_margin, mean_stability_margin : float
        Smallest and mean static stability margin ``s`` (m, :mod:`control.stability`) of
        the whole insect's centre of mass over the feet in contact, at the recorded
        samples. The mean is over the samples with at least one foot down; the minimum
        is ``-inf`` if a sample has none.
    outside_fraction : float
        Share of the samples with ``s < 0``: the centre of mass's projection outside
        the support polygon (statically unstable).
    min_legs_down : int
        Fewest feet on the ground at any step (the run's ``min_legs_down``).
    legs_dropped : int
        Legs the SVD dropped for a negative normal force, over the whole run.
    slip_events, force_residual, max_joint_torque : float or None
        The summary metrics of those names, None when the run's metrics lack them:
        grounded feet that started to slide (whole run), the force distribution's wrench
        residual, the largest ``|tau|`` of any leg joint (N m, second half).
    """

    r: float
    method: str
    dynamics: str
    walks: bool
    fall_reason: str | None
    fall_time: float | None
    speed_error: float
    max_roll: float
    max_pitch: float
    min_stability_margin: float
    mean_stability_margin: float
    outside_fraction: float
    min_legs_down: int
    legs_dropped: int
    slip_events: float | None = None
    force_residual: float | None = None
    max_joint_torque: float | None = None


# ---------------------------------------------------------------------- margins
@lru_cache(maxsize=1)
def _robot() -> StickInsect:
    """The stick insect, loaded once per process."""
    import stickinsect.insect as insect

    return insect.load()


def centre_of_mass_history(q: np.ndarray, robot: StickInsect | None = None) -> np.ndarray:
    """The whole robot's centre of mass (T, 3) at each configuration of ``q`` (T, nq).

    ``pinocchio.centerOfMass(model, data, q)`` per sample: the mass-weighted mean of
    every link's centre of mass, ``c = sum_i m_i c_i / sum_i m_i``, inertial frame.
    """
    import pinocchio as pin

    robot = _robot() if robot is None else robot
    return np.array([np.array(pin.centerOfMass(robot.model, robot.data, q_t)) for q_t in q]).reshape(-1, 3)


def run_stability_margins(result: SimulationResult, robot: StickInsect | None = None) -> np.ndarray:
    """The static stability margin (m) at every recorded sample of a run, shape (T,).

    ``control.stability.stability_margins`` of the centre of mass's ground projection
    (:func:`centre_of_mass_history`) over the inertial feet ``result.foot_positions``
    that ``result.in_contact`` marks as on the ground.
    """
    com = centre_of_mass_history(result.q, robot)
    return stability_margins(com[:, :2], result.foot_positions, result.in_contact)


def _optional(metrics: dict[str, Any], name: str) -> float | None:
    value = metrics.get(name)
    return None if value is None else float(value)


def sweep_row(result: SimulationResult, robot: StickInsect | None = None) -> SweepRow:
    """A run condensed into a :class:`SweepRow` (see its attributes for each quantity)."""
    metrics = result.metrics
    config = result.config
    half = second_half(result.time)
    margins = run_stability_margins(result, robot)[half]
    supported = margins[np.isfinite(margins)]
    speed, path = metrics["mean_forward_speed"], metrics["path_speed"]
    return SweepRow(
        r=float(config.controller.r),
        method=config.controller.method,
        dynamics=config.dynamics,
        walks=not result.fell,
        fall_reason=result.fall_reason,
        fall_time=float(result.time[0] + result.steps * config.dt) if result.fell and result.time.size else None,
        speed_error=float(speed / path - 1.0) if math.isfinite(speed) and path > 0.0 else math.nan,
        max_roll=float(metrics["max_abs_roll"]),
        max_pitch=float(metrics["max_abs_pitch"]),
        min_stability_margin=float(margins.min()) if margins.size else math.nan,
        mean_stability_margin=float(supported.mean()) if supported.size else math.nan,
        outside_fraction=float(np.mean(margins < 0.0)) if margins.size else math.nan,
        min_legs_down=int(metrics["min_legs_down"]),
        legs_dropped=int(metrics["legs_dropped"]),
        **{name: _optional(metrics, name) for name in OPTIONAL_METRICS},
    )


def sweep_row_fields(result: SimulationResult) -> dict[str, Any]:
    """:func:`sweep_row` as the results file's row (a dict of the fields), made in the Ray task."""
    return dataclasses.asdict(sweep_row(result))


# ---------------------------------------------------------------------- the sweep
def sweep_cases(
    ratios: Iterable[float],
    methods: Iterable[str] = METHODS,
    dynamics: Iterable[str] = ("exact",),
    duration: float = 20.0,
    **config_changes: Any,
) -> list[SweepCase]:
    """The cases of a sweep, dynamics-major, then r, then method, each checked.

    Raises
    ------
    InvalidInputError
        If no ratio is given, a ratio lies outside (0, 1], ``config_changes`` names a
        swept field (r, method, dynamics, duration) or no field of the configuration,
        or any resulting configuration is invalid.
    """
    ratios, methods, dynamics = list(ratios), list(methods), list(dynamics)
    for name, values in (("ratios", ratios), ("methods", methods), ("dynamics", dynamics)):
        if not values:
            raise InvalidInputError(f"a sweep needs at least one of {name}, got none")
    swept = sorted(set(config_changes) & set(SWEPT_FIELDS))
    if swept:
        raise InvalidInputError(f"{swept} are swept; set them with the sweep's own arguments, not as changes")
    for name in sorted(config_changes):
        field_setting(name)  # an unknown name: UnknownFieldError with the closest names
    changes = tuple(sorted(config_changes.items()))
    cases = [
        SweepCase(float(r), method, mode, float(duration), changes)
        for mode in dynamics
        for r in ratios
        for method in methods
    ]
    for case in cases:
        case.config()  # raises on an invalid method, dynamics, duration or change
    return cases


def sweep(
    ratios: Iterable[float],
    methods: Iterable[str] = METHODS,
    dynamics: Iterable[str] = ("exact",),
    duration: float = 20.0,
    options: RunOptions = RunOptions(),
    **config_changes: Any,
) -> list[SweepRow]:
    """Walk every (r, method, dynamics) for ``duration`` s and condense each run.

    Parameters
    ----------
    ratios : iterable of float
        Speed ratios r = t_swing / t_stance, each in (0, 1].
    methods : iterable of registered distribution names (default: all of them)
    dynamics : iterable of {"exact", "thesis"}
    duration : float
        Simulated seconds per walk.
    options : RunOptions
        Where the walks run and where their results are kept
        (:class:`~stickinsect.sim.experiments.ray_runner.RunOptions`: Ray workers or cluster,
        results file, resume).
    **config_changes
        Any other field of :class:`SimulationConfig` or its controller (``qp_friction``,
        ``dt``, ...), applied to every walk.

    Returns
    -------
    list of SweepRow
        In the order of :func:`sweep_cases`. Each run is deterministic, so a row equals
        that of ``sweep_row(simulate(case.config()))``, whether it ran now or was read back
        from the results file.

    Raises
    ------
    SweepStopped
        SIGINT or SIGTERM ended the sweep (:func:`~stickinsect.sim.experiments.ray_runner.run_cases`).
    """
    cases = sweep_cases(ratios, methods, dynamics, duration, **config_changes)
    outcomes = run_cases([case.config() for case in cases], sweep_row_fields, options)
    return [SweepRow(**outcome.record["row"]) for outcome in outcomes]


# ---------------------------------------------------------------------- output
def ratio_label(r: float) -> str:
    """r as a fraction ``"1/3"`` where it is one with a denominator up to 20, else ``"0.123"``."""
    label = nearest_fraction_label(r)
    fraction = Fraction(r).limit_denominator(20)
    return label if abs(float(fraction) - r) <= 1e-9 else f"{r:g}"


def _format(value: float | None, scale: float = 1.0, digits: int = 2) -> str:
    if value is None or math.isnan(value):
        return "-"
    if math.isinf(value):
        return "-inf" if value < 0 else "inf"
    return f"{value * scale:.{digits}f}"


def _walks_label(row: SweepRow) -> str:
    if row.walks:
        return "yes"
    return f"falls at {row.fall_time:.2f} s: {row.fall_reason}"


def sweep_markdown(rows: list[SweepRow]) -> str:
    """A markdown table of the rows (speed error in %, angles in deg, margins in mm).

    Columns: r, method, dynamics, walks (or "falls at t s: reason"), speed error, max
    roll, max pitch, min and mean stability margin, share of samples with the centre of
    mass outside the support polygon, min legs down, SVD drops, slips, force residual,
    max joint torque in uN m ("-" where the run's metrics lack them).
    """
    lines = [
        "| r | method | dynamics | walks | speed error (%) | max roll (deg) | max pitch (deg) | "
        "min margin (mm) | mean margin (mm) | CoM outside (%) | min legs down | SVD drops | slips | "
        "force residual | max joint torque (uN m) |",
        "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for row in rows:
        slips = "-" if row.slip_events is None else f"{row.slip_events:g}"
        residual = "-" if row.force_residual is None else f"{row.force_residual:.3g}"
        lines.append(
            f"| {ratio_label(row.r)} | {row.method} | {row.dynamics} | {_walks_label(row)} | "
            f"{_format(row.speed_error, 100.0, 1)} | {_format(row.max_roll, _DEG)} | {_format(row.max_pitch, _DEG)} | "
            f"{_format(row.min_stability_margin, _MM)} | {_format(row.mean_stability_margin, _MM)} | "
            f"{_format(row.outside_fraction, 100.0, 1)} | {row.min_legs_down} | {row.legs_dropped} | "
            f"{slips} | {residual} | {_format(row.max_joint_torque, 1e6, 1)} |"
        )
    return "\n".join(lines)


def sweep_plot(rows: list[SweepRow], path: str | Path) -> Path:
    """Speed error, attitude error and min margin against r, one line per method and
    dynamics; filled circles where the insect walks, crosses where it falls. PNG at ``path``.

    The attitude error is ``max(max |roll|, max |pitch|)``; a margin of ``-inf`` (no foot
    down) is left out of its panel.
    """
    from stickinsect.control.figures import new_figure

    fig = new_figure((7.0, 8.0))
    axes = fig.subplots(3, 1, sharex=True)
    panels = (
        ("speed error (%)", lambda row: 100.0 * row.speed_error),
        ("max |roll|, |pitch| (deg)", lambda row: _DEG * max(row.max_roll, row.max_pitch)),
        ("min stability margin (mm)", lambda row: _MM * row.min_stability_margin),
    )
    groups: dict[tuple[str, str], list[SweepRow]] = {}
    for row in rows:
        groups.setdefault((row.method, row.dynamics), []).append(row)
    for index, ((method, mode), group) in enumerate(groups.items()):
        group = sorted(group, key=lambda row: row.r)
        r = np.array([row.r for row in group])
        walks = np.array([row.walks for row in group], dtype=bool)
        color, style = f"C{index}", "-" if method == "svd" else "--"  # qp dashed: visible over svd
        for ax, (label, value) in zip(axes, panels, strict=True):
            y = np.array([value(row) for row in group], dtype=float)
            y[~np.isfinite(y)] = np.nan
            ax.plot(r, y, style, color=color, lw=1.0, label=f"{method}, {mode}", gid=f"{method}_{mode}")
            ax.plot(r[walks], y[walks], "o", color=color, ms=5)
            ax.plot(r[~walks], y[~walks], "x", color=color, ms=8, mew=2)
            ax.set_ylabel(label)
    axes[2].axhline(0.0, color="k", lw=0.5)
    axes[2].set_xlabel("r = t_swing / t_stance")
    axes[0].legend(title="o walks, x falls", fontsize="small")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    return path


def write_sweep(rows: list[SweepRow], markdown_path: str | Path | None, plot_path: str | Path | None) -> None:
    """Write :func:`sweep_markdown` and :func:`sweep_plot` (either path may be None: skipped)."""
    if markdown_path is not None:
        Path(markdown_path).write_text(sweep_markdown(rows) + "\n", encoding="utf-8")
    if plot_path is not None:
        sweep_plot(rows, plot_path)


__all__ = [
    "DEFAULT_RATIOS",
    "SweepCase",
    "SweepRow",
    "centre_of_mass_history",
    "ratio_label",
    "run_stability_margins",
    "second_half",
    "sweep",
    "sweep_cases",
    "sweep_markdown",
    "sweep_plot",
    "sweep_row",
    "sweep_row_fields",
    "write_sweep",
]
