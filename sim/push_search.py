"""``stickinsect push-test``: the largest push the insect survives, by bisection.

A push is a horizontal force on the body's centre for ``push_duration`` seconds
(:class:`sim.simulation.SimulationConfig`). For a given walk, direction and duration,
the bisection assumes survival is monotone in the force (a walk that survives a push
survives every smaller one); the table gives the bracket it ended with. Each trial is a
deterministic run from the same initial condition to ``settle`` seconds after the push.
"""

from __future__ import annotations

import argparse
import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from insect import load
from insect.errors import InvalidInputError
from sim.simulation import SimulationConfig, simulate


@dataclass(frozen=True)
class PushResult:
    """The outcome of one bisection.

    Attributes
    ----------
    method : str
        Force distribution of the walk.
    survived, fell : float
        Largest force (N) survived and smallest force that felled it (inf if even the
        upper bound was survived).
    impulse : float
        ``survived * push_duration`` (N s).
    weight : float
        The insect's weight (N), for scale.
    trials : int
    fall_reason : str or None
        Why the walk fell at ``fell``.
    """

    method: str
    survived: float
    fell: float
    impulse: float
    weight: float
    trials: int
    fall_reason: str | None


def _falls(config: SimulationConfig, force: float) -> str | None:
    result = simulate(config.replace(push_force=force))
    return result.fall_reason if result.fell else None


def largest_push(config: SimulationConfig, upper: float, iterations: int = 8, settle: float = 2.0) -> PushResult:
    """Bisect the push force (N) in [0, ``upper``] for the walk of ``config``.

    Raises
    ------
    InvalidInputError
        ``upper`` not positive, ``iterations`` < 1, or the walk falls without a push.
    """
    if not (math.isfinite(upper) and upper > 0.0):
        raise InvalidInputError(f"upper push force must be a finite number > 0 N, got {upper!r}")
    if iterations < 1:
        raise InvalidInputError(f"iterations must be >= 1, got {iterations!r}")
    config = config.replace(duration=config.push_time + config.push_duration + settle)
    robot = load()
    weight = robot.total_mass * robot.gravity_magnitude
    if (reason := _falls(config.replace(push_force=0.0), 0.0)) is not None:
        raise InvalidInputError(f"the walk falls without a push ({reason}); nothing to bisect")
    trials = 1
    reason = _falls(config, upper)
    trials += 1
    if reason is None:
        return PushResult(config.controller.method, upper, math.inf, upper * config.push_duration, weight, trials, None)
    low, high, high_reason = 0.0, upper, reason
    for _ in range(iterations):
        middle = 0.5 * (low + high)
        reason = _falls(config, middle)
        trials += 1
        if reason is None:
            low = middle
        else:
            high, high_reason = middle, reason
    return PushResult(config.controller.method, low, high, low * config.push_duration, weight, trials, high_reason)


def _search(arguments: tuple[SimulationConfig, float, int, float]) -> PushResult:
    return largest_push(*arguments)


def push_table(results: list[PushResult], config: SimulationConfig) -> str:
    """A markdown table of the bisections."""
    lines = [
        f"Push: {config.push_duration * 1e3:g} ms at t = {config.push_time:g} s, "
        f"{math.degrees(config.push_angle):g} deg from the walking direction; r = {config.controller.r:.3g}, "
        f"{config.dynamics} dynamics, {config.contact_model} feet, friction {config.friction}.",
        "",
        "| method | survives (mN) | falls at (mN) | impulse survived (uN s) | x weight | trials | falls because |",
        "| --- | ---: | ---: | ---: | ---: | ---: | --- |",
    ]
    for result in results:
        falls = "-" if math.isinf(result.fell) else f"{result.fell * 1e3:.2f}"
        lines.append(
            f"| {result.method} | {result.survived * 1e3:.2f} | {falls} | {result.impulse * 1e6:.1f} | "
            f"{result.survived / result.weight:.2f} | {result.trials} | {result.fall_reason or '-'} |"
        )
    return "\n".join(lines)


def _command(arguments: argparse.Namespace) -> int:
    from sim.cli import _config_from_arguments

    config = _config_from_arguments(arguments)
    methods = arguments.methods.split(",")
    jobs = [(config.replace(method=method), arguments.upper, arguments.iterations, arguments.settle) for method in methods]
    with ProcessPoolExecutor(max_workers=max(1, min(arguments.processes, len(jobs)))) as pool:
        results = list(pool.map(_search, jobs))
    table = push_table(results, config)
    print(table)
    if arguments.output:
        arguments.output.write_text(table + "\n", encoding="utf-8")
    return 0


def add_command(subparsers) -> None:
    """The ``push-test`` subcommand (every run option, plus the search's own)."""
    from pathlib import Path

    from sim.cli import _add_config_options

    parser = subparsers.add_parser("push-test", help="bisect the largest push the walk survives, per method")
    _add_config_options(parser)
    parser.add_argument("--methods", default="svd,qp", help="comma-separated force distributions (default svd,qp)")
    parser.add_argument("--upper", type=float, default=0.2, help="largest push force tried (N, default 0.2)")
    parser.add_argument("--iterations", type=int, default=8, help="bisection steps (default 8)")
    parser.add_argument("--settle", type=float, default=2.0, help="seconds simulated after the push (default 2)")
    parser.add_argument("--processes", type=int, default=2, help="searches in parallel (default 2)")
    parser.add_argument("--output", type=Path, default=None, help="write the markdown table here")
    parser.set_defaults(handler=_command)
