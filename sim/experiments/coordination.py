"""``stickinsect coordination``: three experiments that compare gait generators (issue 14 item 6).

Each experiment walks every gait generator it is given (names of the registry
:data:`stickinsect.control.gait.interface.GAIT_GENERATORS`, e.g. ``cpg``, ``rules``, ``hybrid``) under the
same configuration and condenses each walk into a row of plain numbers; ``docs/coordination.md``
shows the tables and figures (:mod:`stickinsect.sim.experiments.coordination_figures`).

1. **Gait versus speed** (:func:`gait_speed_rows`): walks at speed ratios r = t_swing / t_stance
   (2.9) from 0.1 to 1. Each gives the gait descriptors of :mod:`stickinsect.sim.gait_events`
   over its second half (step period, duty factor, ipsilateral and contralateral phase lags, in
   cycles) beside the CPG's designed values (duty factor ``1 / (1 + r)``; lags
   ``(r + (1 - r)/8) / (1 + r)`` (2.10) and 1/2 (2.11)), and the *emergent* speed ratio
   ``1 / duty - 1``: the mean swing over the mean stance time, the r the walk actually has. A walk
   lasts ``max(min_duration, 2 cycles T)`` (by default 3 s and 1.5 cycles) with
   ``T = (1 + r) t_swing / r`` the nominal step period, so its second half holds ``cycles``
   nominal cycles.
2. **Recovery after a block** (:func:`recovery_rows`): a foot held on the ground (``block_leg``,
   by default L2 for 0.3 s from t = 3 s) mid-walk. The *steady* lag of each leg pair is the
   circular mean of its lags (:func:`stickinsect.sim.gait_events.phase_lags`) over the cycles that
   start in the ``steady_cycles`` nominal cycles before the block and end before it holds. A
   cycle of a pair (from the posterior or right leg's lift-off to its next) is *off* when its lag
   differs from the pair's steady lag by more than ``tolerance`` (0.05 cycles), circularly. The
   *recovery time* is the end of the last off cycle of any pair, less the end of the block (0 if
   no cycle was off); the walk has *recovered* when every pair then has at least
   :data:`CONFIRM_CYCLES` cycles on, and the recovery time is NaN when it has not by the run's
   end. Excursions are the largest deviations of the body height and of roll and pitch, from the
   block's start to the run's end, from their means over the steady window; the same deviations
   within the steady window are given beside them for scale.
3. **Obstacles** (:func:`step_heights`, :func:`bump_trials`) at r = 1/3, for each *variant* (a gait
   generator with configuration changes, e.g. the hybrid without its stumble and search responses,
   :data:`RESPONSES_OFF`): the largest single step (``steps:height=H,n=1``) it climbs, by
   bisection of H, and the share of walks over random bumps (``bumps:amplitude=A,seed=S``, one
   terrain per seed) it completes. A step is *climbed* when the walk does not fall and every foot
   has stood on the step's top by the end (the walk lasts until the hind feet, walking at the path
   speed, would be a stride past the riser, plus one nominal cycle); a bumps walk is *completed*
   when it does not fall and covers at least :data:`MIN_PROGRESS` of the path's distance.
   Bisection assumes that a generator that climbs H climbs every lower step; the table shows
   every height tried, so a break of that assumption is visible.

Walks are independent and deterministic, so they are spread over processes
(Ray tasks, :func:`~stickinsect.sim.experiments.ray_runner.map_tasks`) with the same results as in one.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from stickinsect.control.gait import GAIT_GENERATORS
from stickinsect.control.gait.analysis import circular_mean_fraction
from stickinsect.control.gait.theory import CONTRALATERAL_EDGES, IPSILATERAL_EDGES, ipsilateral_difference
from stickinsect.errors import InvalidInputError
from stickinsect.insect.parameters import LEG_NAMES
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.ray_runner import RunOptions, map_tasks
from stickinsect.sim.experiments.walks import nearest_fraction_label
from stickinsect.sim.gait_events import GaitEvents, gait_events, phase_lags
from stickinsect.sim.physics.terrain_spec import terrain_from_spec
from stickinsect.sim.simulation import Simulation, SimulationResult, simulate

#: Speed ratios of the gait-versus-speed experiment: the thesis's 1/10, 1/3, 1/2 and on to the tripod.
SPEED_RATIOS = (0.1, 0.2, 1.0 / 3.0, 0.5, 0.75, 1.0)
#: Cycles an off lag must be followed by, in every pair, to count as recovered.
CONFIRM_CYCLES = 2
#: Share of the path's distance ``L r / t_swing`` x duration a bumps walk must cover.
MIN_PROGRESS = 0.5
#: The configuration changes that switch off the hybrid's stumble response (no extra lift, no
#: retreat) and the search at a swing's end (speed 0), the settings of ``control/gait/hybrid.py``.
RESPONSES_OFF: tuple[tuple[str, Any], ...] = (
    ("hybrid_stumble_lift", 0.0),
    ("hybrid_stumble_max_lift", 0.0),
    ("hybrid_stumble_retreat", 0.0),
    ("gait_search_speed", 0.0),
)


def default_gaits() -> tuple[str, ...]:
    """Every registered gait generator's name, in registration order (``cpg`` first)."""
    return tuple(GAIT_GENERATORS)


def _check_gaits(gaits: Iterable[str]) -> tuple[str, ...]:
    gaits = tuple(gaits)
    for gait in gaits:
        if gait not in GAIT_GENERATORS:
            raise InvalidInputError(f"unknown gait generator {gait!r}; registered: {', '.join(GAIT_GENERATORS)}")
    if not gaits:
        raise InvalidInputError("at least one gait generator is needed, got none")
    return gaits


def _check_positive(value: float, name: str, unit: str = "") -> float:
    if not (math.isfinite(value) and value > 0.0):
        raise InvalidInputError(f"{name} must be finite and > 0{' ' + unit if unit else ''}, got {value!r}")
    return float(value)


def nominal_cycle(config: SimulationConfig) -> float:
    """The nominal step period ``T = t_swing + t_stance = (1 + r) t_swing / r`` (s, 2.9)."""
    controller = config.controller
    return (1.0 + controller.r) * controller.t_swing / controller.r


def _events(result: SimulationResult) -> GaitEvents:
    """The run's lift-offs and touchdowns, hops shorter than L/2 dropped (as the summary's)."""
    return gait_events(
        result.time, result.in_contact, result.foot_positions, min_travel=0.5 * result.config.controller.stride_length
    )


# ----------------------------------------------------------------------------------- 1. gait versus speed
@dataclass(frozen=True)
class GaitSpeedRow:
    """One walk of the gait-versus-speed experiment (module docstring, 1); lags in cycles.

    ``speed_ratio`` is the mean forward speed over the path speed ``L r / t_swing`` (4.1), over
    the second half; every descriptor is NaN when the second half has none of what it averages.
    """

    gait: str
    r: float
    duration: float
    fell: bool
    fall_reason: str | None
    speed_ratio: float
    step_period_s: float
    duty_factor: float
    emergent_r: float
    ipsilateral_phase_lag: float
    contralateral_phase_lag: float
    designed_step_period_s: float
    designed_duty_factor: float
    designed_ipsilateral_phase_lag: float
    designed_contralateral_phase_lag: float = 0.5


def speed_duration(config: SimulationConfig, cycles: float = 1.5, min_duration: float = 3.0) -> float:
    """A walk's length (s): its second half holds ``cycles`` nominal cycles, and at least ``min_duration``."""
    return max(min_duration, 2.0 * cycles * nominal_cycle(config))


def gait_speed_row(result: SimulationResult) -> GaitSpeedRow:
    """A walk condensed into its :class:`GaitSpeedRow`."""
    config, metrics = result.config, result.metrics
    r = config.controller.r
    duty = metrics["duty_factor"]
    return GaitSpeedRow(
        gait=config.controller.gait,
        r=r,
        duration=metrics["duration_s"],
        fell=result.fell,
        fall_reason=result.fall_reason,
        speed_ratio=metrics["mean_forward_speed"] / metrics["path_speed"],
        step_period_s=metrics["step_period_s"],
        duty_factor=duty,
        emergent_r=1.0 / duty - 1.0 if math.isfinite(duty) and duty > 0.0 else math.nan,
        ipsilateral_phase_lag=metrics["ipsilateral_phase_lag"],
        contralateral_phase_lag=metrics["contralateral_phase_lag"],
        designed_step_period_s=nominal_cycle(config),
        designed_duty_factor=1.0 / (1.0 + r),
        designed_ipsilateral_phase_lag=ipsilateral_difference(r) / (1.0 + r),
    )


def _speed_walk(config: SimulationConfig) -> GaitSpeedRow:
    return gait_speed_row(simulate(config))


def gait_speed_configs(
    base: SimulationConfig,
    gaits: Iterable[str],
    ratios: Iterable[float] = SPEED_RATIOS,
    cycles: float = 1.5,
    min_duration: float = 3.0,
) -> list[SimulationConfig]:
    """The walks of :func:`gait_speed_rows`, gait-major then r."""
    configs = []
    for gait in _check_gaits(gaits):
        for r in ratios:
            config = base.replace(gait=gait, r=float(r))
            configs.append(config.replace(duration=speed_duration(config, cycles, min_duration)))
    return configs


def gait_speed_rows(
    base: SimulationConfig,
    gaits: Iterable[str],
    ratios: Iterable[float] = SPEED_RATIOS,
    cycles: float = 1.5,
    min_duration: float = 3.0,
    processes: int = 2,
) -> list[GaitSpeedRow]:
    """Experiment 1 (module docstring): one row per gait and r, from ``base`` with those set.

    Raises
    ------
    InvalidInputError
        An unregistered gait, an r outside (0, 1], or ``cycles`` / ``min_duration`` not > 0.
    """
    _check_positive(cycles, "cycles")
    _check_positive(min_duration, "min_duration", "s")
    configs = gait_speed_configs(base, gaits, ratios, cycles, min_duration)
    return map_tasks(_speed_walk, configs, RunOptions(workers=processes))


def _number(value: float | None, scale: float = 1.0, digits: int = 3) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value * scale:.{digits}f}"


def gait_speed_markdown(rows: Sequence[GaitSpeedRow]) -> str:
    """The rows as a markdown table, measured / designed (the CPG's pattern, 2.10, 2.11); a walk
    that fell shows its fall instead of the descriptors of a second half that is partly the fall."""
    lines = [
        "| gait | r | walks | speed / path | step period (s) | duty factor | emergent r | ipsi lag | contra lag |",
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for row in rows:
        label = f"| {row.gait} | {nearest_fraction_label(row.r)} |"
        if row.fell:
            lines.append(f"{label} no: {row.fall_reason} (at {row.duration:.2f} s) | | | | | | |")
            continue
        lines.append(
            f"{label} yes | {_number(row.speed_ratio)} "
            f"| {_number(row.step_period_s, digits=2)} / {row.designed_step_period_s:.2f} "
            f"| {_number(row.duty_factor)} / {row.designed_duty_factor:.3f} | {_number(row.emergent_r)} / {row.r:.3f} "
            f"| {_number(row.ipsilateral_phase_lag)} / {row.designed_ipsilateral_phase_lag:.3f} "
            f"| {_number(row.contralateral_phase_lag)} / {row.designed_contralateral_phase_lag:.3f} |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------------------------- 2. recovery after a block
@dataclass(frozen=True)
class LagCourse:
    """The cycles of one leg pair (i, j) (thesis numbering, i posterior or right): each cycle's
    start (leg i's lift-off, s), end (its next lift-off, s) and lag (cycles, [0, 1))."""

    pair: tuple[int, int]
    start: np.ndarray
    end: np.ndarray
    lag: np.ndarray


def lag_courses(
    events: GaitEvents, pairs: Sequence[tuple[int, int]] = IPSILATERAL_EDGES + CONTRALATERAL_EDGES
) -> list[LagCourse]:
    """Each pair's cycles and lags over the whole run (:func:`~stickinsect.sim.gait_events.phase_lags`)."""
    courses = []
    for pair in pairs:
        start, lag = phase_lags(events, [pair])
        lifts = events.liftoffs[pair[0] - 1]
        end = lifts[np.searchsorted(lifts, start, side="right")] if start.size else start
        courses.append(LagCourse(pair, start, end, lag))
    return courses


def lag_error(lag: np.ndarray, steady: float) -> np.ndarray:
    """``lag - steady`` wrapped to [-1/2, 1/2) cycles: the circular deviation."""
    return np.mod(np.asarray(lag, dtype=float) - steady + 0.5, 1.0) - 0.5


@dataclass(frozen=True)
class RecoveryRow:
    """One blocked walk (module docstring, 2). Times in s, lags in cycles, lengths in m, angles
    in rad. ``steady_*_lag`` are the group's circular means over the steady window;
    ``steady_spread`` the largest deviation of a pair's lag from its steady lag within that
    window (a generator whose lags wander by more than the tolerance even there has no steady
    pattern at that tolerance); ``max_lag_error`` the largest after the block's start;
    ``recovery_s`` NaN: not recovered by the end of the run."""

    gait: str
    r: float
    block_leg: str | None
    held_from_s: float | None
    held_until_s: float | None
    fell: bool
    fall_reason: str | None
    fall_time_s: float | None
    steady_ipsilateral_lag: float
    steady_contralateral_lag: float
    steady_spread: float
    max_lag_error: float
    recovery_s: float
    off_cycles: int
    height_excursion: float
    height_excursion_steady: float
    roll_excursion: float
    roll_excursion_steady: float
    pitch_excursion: float
    pitch_excursion_steady: float


@dataclass(frozen=True)
class RecoveryCase:
    """A blocked walk: its configuration, the analysis's window and tolerance, and, when
    ``before_liftoff`` is given, the block moved to start that long (s) before the blocked leg's
    first lift-off from ``block_time`` on in the same walk without the block."""

    config: SimulationConfig
    steady_cycles: float = 2.0
    tolerance: float = 0.05
    before_liftoff: float | None = None


def recovery_config(
    base: SimulationConfig,
    gait: str,
    leg: str = "L2",
    block_time: float = 3.0,
    block_duration: float = 0.3,
    after_cycles: float = 6.0,
) -> SimulationConfig:
    """``base`` with ``gait``, the block, and a duration of ``after_cycles`` nominal cycles past the block.

    Raises
    ------
    InvalidInputError
        An unregistered gait or leg name, a bad block, or ``after_cycles`` not > 0.
    """
    _check_gaits([gait])
    _check_positive(after_cycles, "after_cycles")
    config = base.replace(gait=gait, block_leg=leg, block_time=block_time, block_duration=block_duration)
    return config.replace(duration=block_time + block_duration + after_cycles * nominal_cycle(config))


def block_before_liftoff(config: SimulationConfig, before: float) -> SimulationConfig:
    """``config`` with its block moved to ``before`` seconds ahead of the blocked leg's first
    lift-off at or after ``block_time`` in the same walk without the block (walked to one
    nominal cycle past ``block_time``; the blocked walk is that walk up to the block), and the
    duration moved with it. A block in mid-stance holds a foot that was not going to lift: this
    one holds it over its lift-off.

    Raises
    ------
    InvalidInputError
        ``before`` negative, or the leg does not lift off in that cycle.
    """
    if not (math.isfinite(before) and before >= 0.0):
        raise InvalidInputError(f"before_liftoff must be finite and >= 0 s, got {before!r}")
    cycle = nominal_cycle(config)
    free = simulate(config.replace(block_leg=None, duration=config.block_time + 1.5 * cycle))
    lifts = _events(free).liftoffs[LEG_NAMES.index(config.block_leg)]
    lifts = lifts[lifts >= config.block_time]
    if not lifts.size:
        raise InvalidInputError(
            f"leg {config.block_leg} does not lift off within 1.5 cycles of "
            f"{config.block_time:g} s in the walk without the block"
        )
    start = max(0.0, float(lifts[0]) - before)
    return config.replace(block_time=start, duration=config.duration + start - config.block_time)


def _excursions(result: SimulationResult, steady: np.ndarray, after: np.ndarray) -> list[float]:
    """For height, roll and pitch: the largest |deviation| from the steady window's mean, after
    the block's start and within the steady window."""
    values = []
    for series in (result.q[:, 2], result.euler_zyx[:, 2], result.euler_zyx[:, 1]):
        mean = float(series[steady].mean()) if steady.any() else math.nan
        for window in (after, steady):
            values.append(float(np.abs(series[window] - mean).max()) if window.any() else math.nan)
    return values


def block_window(result: SimulationResult) -> tuple[float, float]:
    """When the block held its foot (s): the summary's ``block_held_from_s`` to ``block_held_until_s``,
    or the configured window if it never held (the foot never touched down in it).

    Raises
    ------
    InvalidInputError
        The walk has no block.
    """
    config = result.config
    if config.block_leg is None:
        raise InvalidInputError("a recovery is measured on a walk with a block (block_leg), got none")
    if result.block_held_from_s is None:
        return config.block_time, config.block_time + config.block_duration
    return result.block_held_from_s, result.block_held_until_s


@dataclass(frozen=True)
class LagDeviation:
    """A pair's :class:`LagCourse` against its steady lag (cycles; NaN: no cycle in the steady
    window): ``steady`` marks the cycles of the steady window, ``error`` each cycle's circular
    deviation from the steady lag."""

    course: LagCourse
    steady_lag: float
    steady: np.ndarray
    error: np.ndarray


def lag_deviations(result: SimulationResult, steady_cycles: float = 2.0) -> list[LagDeviation]:
    """Each pair's lags against its steady lag, the circular mean over the cycles that start
    ``steady_cycles`` nominal cycles before the block or later and end before it holds (module
    docstring, 2).

    Raises
    ------
    InvalidInputError
        The walk has no block, or ``steady_cycles`` is not > 0.
    """
    _check_positive(steady_cycles, "steady_cycles")
    held_from, _ = block_window(result)
    steady_from = result.config.block_time - steady_cycles * nominal_cycle(result.config)
    deviations = []
    for course in lag_courses(_events(result)):
        steady = (course.start >= steady_from) & (course.end <= held_from)
        lag = circular_mean_fraction(course.lag[steady]) if steady.any() else math.nan
        deviations.append(LagDeviation(course, lag, steady, lag_error(course.lag, lag)))
    return deviations


def recovery_row(result: SimulationResult, steady_cycles: float = 2.0, tolerance: float = 0.05) -> RecoveryRow:
    """A blocked walk condensed into its :class:`RecoveryRow` (module docstring, 2).

    Raises
    ------
    InvalidInputError
        The walk has no block, or ``steady_cycles`` / ``tolerance`` not > 0.
    """
    _check_positive(tolerance, "tolerance", "cycles")
    config = result.config
    held_from, held_until = block_window(result)
    deviations = lag_deviations(result, steady_cycles)
    spread = worst = 0.0
    back, off = held_until, 0
    for deviation in deviations:
        error = np.abs(deviation.error)
        if deviation.steady.any():
            spread = max(spread, float(error[deviation.steady].max()))
        later = deviation.course.end > held_from
        is_off = later & ~(error <= tolerance)  # NaN (no steady lag) counts as off
        worst = max(worst, float(np.nanmax(error[later], initial=0.0)))
        off += int(is_off.sum())
        if is_off.any():
            back = max(back, float(deviation.course.end[is_off].max()))
    confirmed = all(np.count_nonzero(d.course.start >= back) >= CONFIRM_CYCLES for d in deviations)
    time = result.time
    steady_window = (time >= config.block_time - steady_cycles * nominal_cycle(config)) & (time < held_from)
    excursions = _excursions(result, steady_window, time >= held_from)
    steady_lags = {deviation.course.pair: deviation.steady_lag for deviation in deviations}
    group = lambda edges: circular_mean_fraction(np.array([steady_lags[e] for e in edges]))  # noqa: E731
    return RecoveryRow(
        gait=config.controller.gait,
        r=config.controller.r,
        block_leg=config.block_leg,
        held_from_s=result.block_held_from_s,
        held_until_s=result.block_held_until_s,
        fell=result.fell,
        fall_reason=result.fall_reason,
        fall_time_s=float(time[-1]) if result.fell else None,
        steady_ipsilateral_lag=group(IPSILATERAL_EDGES),
        steady_contralateral_lag=group(CONTRALATERAL_EDGES),
        steady_spread=spread,
        max_lag_error=worst,
        recovery_s=max(0.0, back - held_until) if confirmed and not result.fell else math.nan,
        off_cycles=off,
        height_excursion=excursions[0],
        height_excursion_steady=excursions[1],
        roll_excursion=excursions[2],
        roll_excursion_steady=excursions[3],
        pitch_excursion=excursions[4],
        pitch_excursion_steady=excursions[5],
    )


def _recovery_walk(case: RecoveryCase) -> tuple[RecoveryRow, SimulationResult]:
    config = case.config
    if case.before_liftoff is not None:
        config = block_before_liftoff(config, case.before_liftoff)
    result = simulate(config)
    return recovery_row(result, case.steady_cycles, case.tolerance), result


def recovery_walks(
    base: SimulationConfig,
    gaits: Iterable[str],
    leg: str = "L2",
    block_time: float = 3.0,
    block_duration: float = 0.3,
    after_cycles: float = 6.0,
    steady_cycles: float = 2.0,
    tolerance: float = 0.05,
    before_liftoff: float | None = None,
    processes: int = 2,
) -> list[tuple[RecoveryRow, SimulationResult]]:
    """Experiment 2 (module docstring): each gait's blocked walk, its row and its result (for the
    figures); with ``before_liftoff`` (s) the block starts that long before the leg's lift-off
    (:func:`block_before_liftoff`).

    Raises
    ------
    InvalidInputError
        As :func:`recovery_config`, or ``steady_cycles`` longer than the walk before the block.
    """
    cases = [
        RecoveryCase(
            recovery_config(base, gait, leg, block_time, block_duration, after_cycles),
            steady_cycles,
            tolerance,
            before_liftoff,
        )
        for gait in _check_gaits(gaits)
    ]
    for case in cases:
        if steady_cycles * nominal_cycle(case.config) > block_time:
            raise InvalidInputError(
                f"the steady window ({steady_cycles:g} cycles of {nominal_cycle(case.config):g} s) must end at the "
                f"block's start ({block_time:g} s) and begin after the walk's, got a longer window"
            )
    return map_tasks(_recovery_walk, cases, RunOptions(workers=processes))


def recovery_rows(*args: Any, **kwargs: Any) -> list[RecoveryRow]:
    """:func:`recovery_walks`' rows alone (same arguments)."""
    return [row for row, _ in recovery_walks(*args, **kwargs)]


def recovery_markdown(rows: Sequence[RecoveryRow]) -> str:
    """The rows as a markdown table (times in s, lags in cycles, height in mm, angles in deg)."""
    lines = [
        "| gait | r | block held (s) | walks | steady ipsi / contra lag | steady spread | max lag error "
        "| recovery (s) | off cycles | height excursion (mm) | roll excursion (deg) | pitch excursion (deg) |",
        "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    deg = 180.0 / math.pi
    for row in rows:
        held = "-" if row.held_from_s is None else f"{row.held_from_s:.3f}-{row.held_until_s:.3f}"
        walks = "yes" if not row.fell else f"no at {row.fall_time_s:.2f} s: {row.fall_reason}"
        recovery = _number(row.recovery_s, digits=2) if math.isfinite(row.recovery_s) else "not recovered"
        lines.append(
            f"| {row.gait} | {nearest_fraction_label(row.r)} | {row.block_leg} {held} | {walks} "
            f"| {_number(row.steady_ipsilateral_lag)} / {_number(row.steady_contralateral_lag)} "
            f"| {_number(row.steady_spread)} | {_number(row.max_lag_error)} | {recovery} | {row.off_cycles} "
            f"| {_number(row.height_excursion, 1e3)} ({_number(row.height_excursion_steady, 1e3)}) "
            f"| {_number(row.roll_excursion, deg, 2)} ({_number(row.roll_excursion_steady, deg, 2)}) "
            f"| {_number(row.pitch_excursion, deg, 2)} ({_number(row.pitch_excursion_steady, deg, 2)}) |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------------------------- 3. obstacles
@dataclass(frozen=True)
class Variant:
    """A gait generator under test, with configuration changes (e.g. :data:`RESPONSES_OFF`)."""

    label: str
    gait: str
    changes: tuple[tuple[str, Any], ...] = ()

    def config(self, base: SimulationConfig) -> SimulationConfig:
        """``base`` with this variant's gait and changes."""
        return base.replace(gait=self.gait, **dict(self.changes))


def default_variants(gaits: Iterable[str]) -> tuple[Variant, ...]:
    """Each gait as it is, and ``hybrid`` also without its stumble and search responses."""
    variants = []
    for gait in _check_gaits(gaits):
        variants.append(Variant(gait, gait))
        if gait == "hybrid":
            variants.append(Variant("hybrid, no stumble/search", gait, RESPONSES_OFF))
    return tuple(variants)


def step_spec(height: float, start: float = 0.025, depth: float = 0.3) -> str:
    """The terrain spec of one step up of ``height`` (m) at x = ``start``, ``depth`` deep (a plateau)."""
    return f"steps:height={height!r},depth={depth!r},n=1,start={start!r}"


def step_duration(config: SimulationConfig, start: float = 0.025) -> float:
    """How long a step walk lasts (s): until the hind feet, from where the configuration starts
    them, would be a stride L past the riser at the path speed ``L r / t_swing``, plus one
    nominal cycle."""
    from stickinsect.insect import load

    robot = load()
    q = robot.initial_configuration()
    hindmost = float(robot.foot_positions(q)[:, 0].min())
    controller = config.controller
    speed = controller.stride_length * controller.r / controller.t_swing
    return (start - hindmost + controller.stride_length) / speed + nominal_cycle(config)


def stood_on_top(result: SimulationResult, height: float) -> np.ndarray:
    """Which feet stood, at some sample, on ground at least 99 % of ``height`` high (bool, per foot)."""
    ground = terrain_from_spec(result.config.terrain)
    stood = np.zeros(result.in_contact.shape[1], dtype=bool)
    for foot in range(stood.size):
        down = result.in_contact[:, foot]
        if down.any():
            stood[foot] = bool((ground.heights(result.foot_positions[down, foot]) >= 0.99 * height).any())
    return stood


@dataclass(frozen=True)
class StepTrial:
    """One step walk: the variant's label, the step's height (m), whether it climbed (module
    docstring, 3), how many feet stood on its top, and the fall, if any."""

    label: str
    height: float
    climbed: bool
    feet_on_top: int
    fell: bool
    fall_reason: str | None


class _StopOnTop:
    """A run's callback (:meth:`Simulation.run`) that stops the walk once every foot has stood on
    ground at least 99 % of ``height`` high, as :func:`stood_on_top` counts: the rest of the walk
    cannot change whether the step was climbed, unless it falls, which the walk's end would show."""

    def __init__(self, height: float, terrain: str) -> None:
        self.height, self.ground = height, terrain_from_spec(terrain)
        self.stood: np.ndarray | None = None  # per foot, sized at the first call

    def __call__(self, simulation: Simulation) -> None:
        down = simulation.contact.in_contact
        if self.stood is None:
            self.stood = np.zeros(down.size, dtype=bool)
        stood = self.stood
        if down.any():
            feet = simulation.robot.foot_positions(simulation.q)[down]
            stood[down] |= self.ground.heights(feet) >= 0.99 * self.height
        if stood.all():
            simulation.stop("every foot on the step")


def step_trial(variant: Variant, base: SimulationConfig, height: float, start: float = 0.025) -> StepTrial:
    """Walk ``variant`` at the step of ``height`` (m), until every foot has stood on its top or
    the walk's duration (:func:`step_duration`) is over."""
    config = variant.config(base).replace(terrain=step_spec(height, start))
    config = config.replace(duration=step_duration(config, start))
    result = Simulation(config).run(callback=_StopOnTop(height, config.terrain))
    on_top = stood_on_top(result, height)
    return StepTrial(
        variant.label,
        height,
        bool(on_top.all() and not result.fell),
        int(on_top.sum()),
        result.fell,
        result.fall_reason,
    )


@dataclass(frozen=True)
class StepHeightResult:
    """A variant's bisection: the highest step climbed and the lowest not climbed (m; None when
    no such trial), and every trial, in the order walked."""

    label: str
    gait: str
    climbed: float | None
    failed: float | None
    trials: tuple[StepTrial, ...]


@dataclass(frozen=True)
class _Bisection:
    variant: Variant
    base: SimulationConfig
    low: float
    high: float
    iterations: int
    start: float


def _bisect(job: _Bisection) -> StepHeightResult:
    trials = [step_trial(job.variant, job.base, job.high, job.start)]
    climbed, failed = (job.high, None) if trials[0].climbed else (None, job.high)
    low, high = job.low, job.high
    if not trials[0].climbed:
        for _ in range(job.iterations):
            middle = round(0.5 * (low + high), 6)  # whole micrometres: readable terrain specs
            trials.append(step_trial(job.variant, job.base, middle, job.start))
            if trials[-1].climbed:
                low, climbed = middle, middle
            else:
                high, failed = middle, middle
    return StepHeightResult(job.variant.label, job.variant.gait, climbed, failed, tuple(trials))


def step_heights(
    base: SimulationConfig,
    variants: Sequence[Variant],
    low: float = 0.0,
    high: float = 8e-3,
    iterations: int = 2,
    start: float = 0.025,
    processes: int = 2,
) -> list[StepHeightResult]:
    """Experiment 3a (module docstring): each variant's largest step, bisected in
    ``(low, high]`` (m) with ``iterations`` halvings after a first trial at ``high``.

    Raises
    ------
    InvalidInputError
        ``high`` not above ``low`` >= 0, or a negative number of iterations.
    """
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 <= low < high):
        raise InvalidInputError(f"step heights must satisfy 0 <= low < high (m), got low {low!r}, high {high!r}")
    if iterations < 0:
        raise InvalidInputError(f"iterations must be >= 0, got {iterations!r}")
    jobs = [_Bisection(variant, base, float(low), float(high), int(iterations), float(start)) for variant in variants]
    return map_tasks(_bisect, jobs, RunOptions(workers=processes))


def step_markdown(results: Sequence[StepHeightResult]) -> str:
    """The largest step per variant, and every height tried (mm: climbed, or x with the feet on top)."""
    lines = [
        "| variant | largest step climbed (mm) | lowest not climbed (mm) | trials (mm: climbed / x feet on top) |",
        "| --- | ---: | ---: | --- |",
    ]
    for result in results:
        tried = ", ".join(
            f"{trial.height * 1e3:.2f}: "
            + ("yes" if trial.climbed else f"x {trial.feet_on_top}/6" + (" fell" if trial.fell else ""))
            for trial in sorted(result.trials, key=lambda trial: trial.height)
        )
        lines.append(
            f"| {result.label} | {_number(result.climbed, 1e3, 2)} | {_number(result.failed, 1e3, 2)} | {tried} |"
        )
    return "\n".join(lines)


@dataclass(frozen=True)
class BumpTrial:
    """One walk over bumps: the variant's label, the terrain's seed, the share of the path's
    distance covered, whether it completed (module docstring, 3) and the fall, if any."""

    label: str
    seed: int
    progress: float
    completed: bool
    fell: bool
    fall_reason: str | None


def bumps_spec(amplitude: float, seed: int, wavelength: float = 0.02) -> str:
    """The terrain spec of random bumps of ``amplitude`` (m) from ``seed``."""
    return f"bumps:amplitude={amplitude!r},wavelength={wavelength!r},seed={seed}"


def _bump_walk(job: tuple[Variant, SimulationConfig]) -> BumpTrial:
    variant, config = job
    result = simulate(config)
    controller = config.controller
    distance = controller.stride_length * controller.r / controller.t_swing * config.duration
    progress = float(result.q[-1, 0] - result.q[0, 0]) / distance
    seed = int(config.terrain.rsplit("seed=", 1)[1])
    return BumpTrial(
        variant.label,
        seed,
        progress,
        bool(not result.fell and progress >= MIN_PROGRESS),
        result.fell,
        result.fall_reason,
    )


def bump_trials(
    base: SimulationConfig,
    variants: Sequence[Variant],
    amplitude: float = 2.5e-3,
    seeds: Iterable[int] = (0, 1, 2),
    duration: float = 3.0,
    wavelength: float = 0.02,
    processes: int = 2,
) -> list[BumpTrial]:
    """Experiment 3b (module docstring): each variant over the bumps of every seed, variant-major.

    Raises
    ------
    InvalidInputError
        A bad amplitude, seed or duration (the terrain and the configuration check them).
    """
    jobs = [
        (variant, variant.config(base).replace(terrain=bumps_spec(amplitude, seed, wavelength), duration=duration))
        for variant in variants
        for seed in seeds
    ]
    return map_tasks(_bump_walk, jobs, RunOptions(workers=processes))


def bumps_markdown(trials: Sequence[BumpTrial]) -> str:
    """Walks completed per variant over the seeds, with each walk's progress (share of the path)."""
    lines = ["| variant | completed | progress per seed | falls |", "| --- | ---: | --- | --- |"]
    for label in dict.fromkeys(trial.label for trial in trials):
        group = [trial for trial in trials if trial.label == label]
        falls = sorted(
            {trial.fall_reason.split(":")[0] for trial in group if trial.fell and trial.fall_reason is not None}
        )
        lines.append(
            f"| {label} | {sum(trial.completed for trial in group)}/{len(group)} | "
            + ", ".join(f"{trial.seed}: {trial.progress:.2f}" for trial in group)
            + f" | {'; '.join(falls) if falls else '-'} |"
        )
    return "\n".join(lines)


__all__ = [
    "block_before_liftoff",
    "block_window",
    "bump_trials",
    "bumps_markdown",
    "bumps_spec",
    "BumpTrial",
    "CONFIRM_CYCLES",
    "default_gaits",
    "default_variants",
    "gait_speed_configs",
    "gait_speed_markdown",
    "gait_speed_row",
    "gait_speed_rows",
    "GaitSpeedRow",
    "lag_courses",
    "lag_deviations",
    "lag_error",
    "LagCourse",
    "LagDeviation",
    "MIN_PROGRESS",
    "nominal_cycle",
    "recovery_config",
    "recovery_markdown",
    "recovery_row",
    "recovery_rows",
    "recovery_walks",
    "RecoveryCase",
    "RecoveryRow",
    "RESPONSES_OFF",
    "speed_duration",
    "SPEED_RATIOS",
    "step_duration",
    "step_heights",
    "step_markdown",
    "step_spec",
    "step_trial",
    "StepHeightResult",
    "StepTrial",
    "stood_on_top",
    "Variant",
]
