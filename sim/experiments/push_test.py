"""``stickinsect push-test``: which pushes the walking insect survives.

A push is a horizontal force on the body's centre for ``push_duration`` seconds
(:class:`~stickinsect.sim.config.SimulationConfig`). Whether a walk survives one is not monotone
in the force: near the limit the outcome depends on the gait's phase at the push and
even on round-off (two walks at r = 1/3 and r = 0.3333333333 can end differently), so a
bisection would report an accident. Instead every force of a grid is tried at several
push times spread over a gait cycle, and the table gives, per method and force, how many
of those walks survive; the *robust limit* is the largest force up to which every push
of the grid, at every phase, was survived. Each trial is a deterministic run from the
same initial condition to ``settle`` seconds after the push, run as Ray tasks
(:func:`~stickinsect.sim.experiments.ray_runner.run_cases`, which keeps each finished trial
in the results file).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.ray_runner import RunOptions, run_cases
from stickinsect.sim.experiments.walks import METHODS
from stickinsect.sim.simulation import SimulationResult

#: Push forces tried by default (N): 2.7 to 32 times the insect's weight (9.4 mN).
DEFAULT_FORCES = (0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3)
#: Push times tried per force (s), spread over most of a gait cycle at r = 1/3.
DEFAULT_PUSH_TIMES = (1.0, 1.25, 1.5)


@dataclass(frozen=True)
class PushTrial:
    """One pushed walk: its method, force (N), push time (s) and outcome."""

    method: str
    force: float
    push_time: float
    fell: bool
    fall_reason: str | None


def trial_config(config: SimulationConfig, force: float, push_time: float, settle: float) -> SimulationConfig:
    """``config`` pushed with ``force`` (N) at ``push_time`` (s), run to ``settle`` s after the push."""
    return config.replace(push_force=force, push_time=push_time, duration=push_time + config.push_duration + settle)


def trial_fields(result: SimulationResult) -> dict[str, Any]:
    """The :class:`PushTrial` of a pushed walk, as the results file's row."""
    config = result.config
    return dataclasses.asdict(
        PushTrial(config.controller.method, config.push_force, config.push_time, result.fell, result.fall_reason)
    )


def push_trials(
    config: SimulationConfig,
    methods: Sequence[str] = METHODS,
    forces: Sequence[float] = DEFAULT_FORCES,
    push_times: Sequence[float] = DEFAULT_PUSH_TIMES,
    settle: float = 1.0,
    options: RunOptions = RunOptions(),
) -> list[PushTrial]:
    """Every (method, force, push time) walk of ``config``, in that order, on Ray
    (``options``: :class:`~stickinsect.sim.experiments.ray_runner.RunOptions`).

    Raises
    ------
    InvalidInputError
        A force not finite and positive, a negative push time, or ``settle`` <= 0.
    """
    for force in forces:
        if not (math.isfinite(force) and force > 0.0):
            raise InvalidInputError(f"push forces must be finite and > 0 N, got {force!r}")
    for push_time in push_times:
        if not (math.isfinite(push_time) and push_time >= 0.0):
            raise InvalidInputError(f"push times must be finite and >= 0 s, got {push_time!r}")
    if not (math.isfinite(settle) and settle > 0.0):
        raise InvalidInputError(f"settle must be a finite time > 0 s, got {settle!r}")
    configs = [
        trial_config(config.replace(method=method), float(force), float(push_time), settle)
        for method in methods
        for force in forces
        for push_time in push_times
    ]
    return [PushTrial(**outcome.record["row"]) for outcome in run_cases(configs, trial_fields, options)]


def robust_limit(trials: list[PushTrial], method: str) -> float:
    """The largest force (N) up to which every trial of ``method`` survived (0 if none)."""
    limit = 0.0
    for force in sorted({trial.force for trial in trials if trial.method == method}):
        if any(trial.fell for trial in trials if trial.method == method and trial.force == force):
            break
        limit = force
    return limit


def push_table(trials: list[PushTrial], config: SimulationConfig, weight: float) -> str:
    """A markdown table: survivals per force and method, and each method's robust limit."""
    methods = list(dict.fromkeys(trial.method for trial in trials))
    forces = sorted({trial.force for trial in trials})
    times = sorted({trial.push_time for trial in trials})
    lines = [
        f"Push: {config.push_duration * 1e3:g} ms, {math.degrees(config.push_angle):g} deg from the walking "
        f"direction, at t = {', '.join(f'{t:g}' for t in times)} s; r = {config.controller.r:.4g}, "
        f"{config.dynamics} dynamics, {config.contact_model} feet, friction {config.friction}. Walks that survive, of "
        f"{len(times)}:",
        "",
        "| force (mN) | x weight | " + " | ".join(methods) + " |",
        "| ---: | ---: | " + " | ".join("---:" for _ in methods) + " |",
    ]
    for force in forces:
        cells = []
        for method in methods:
            group = [trial for trial in trials if trial.method == method and trial.force == force]
            cells.append(f"{sum(not trial.fell for trial in group)}/{len(group)}")
        lines.append(f"| {force * 1e3:g} | {force / weight:.1f} | " + " | ".join(cells) + " |")
    lines.append(
        "| robust limit (mN) | | " + " | ".join(f"{robust_limit(trials, method) * 1e3:g}" for method in methods) + " |"
    )
    reasons = sorted(
        {trial.fall_reason.split(":")[0] for trial in trials if trial.fell and trial.fall_reason is not None}
    )
    if reasons:
        lines += ["", "Falls: " + "; ".join(reasons) + "."]
    return "\n".join(lines)
