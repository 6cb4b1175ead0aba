"""``stickinsect bench``: microseconds per call of every stage of a simulation step.

Speed is measured here, printed as a table, never asserted in a test. Each entry times
a function over many calls with :func:`time.perf_counter` (best of several repeats, so
a busy machine inflates the figures less).
"""

from __future__ import annotations

import importlib
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np


@dataclass(frozen=True)
class BenchRow:
    stage: str
    case: str
    microseconds: float
    note: str = ""


def time_call(function: Callable[[], object], calls: int, repeats: int = 5) -> float:
    """Best-of-``repeats`` mean time of ``function()`` in microseconds."""
    function()  # warm caches and lazy imports
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            function()
        best = min(best, (time.perf_counter() - start) / calls)
    return best * 1e6


def bench_model(calls: int) -> list[BenchRow]:
    """The model terms one step needs: M, nonlinear effects, gravity, feet, J, Jdot v, J_ii^-1."""
    import insect

    robot = insect.load()
    q = robot.initial_configuration()
    v = np.random.default_rng(0).normal(scale=0.05, size=robot.nv)
    terms = robot.compute_terms(q, v)
    rows = [
        BenchRow("model", "compute_terms (M, nle, G, feet, J, Jdot v)", time_call(lambda: robot.compute_terms(q, v), calls)),
        BenchRow("model", "leg Jacobian inverses + singularity check", time_call(lambda: robot.leg_jacobian_inverses(terms), calls)),
    ]
    total = rows[0].microseconds + rows[1].microseconds
    rows.append(BenchRow("model", "total per step", total, "target <= 40"))
    return rows


def bench_cpg(calls: int) -> list[BenchRow]:
    """One pattern-generator step (RK4 of the six oscillators)."""
    from control.cpg import bench_step

    return [BenchRow("cpg", "PatternGenerator.step", bench_step(max(calls, 1000)), "target <= 10")]


#: Stage name -> "module:function"; the function takes the number of calls and returns
#: rows. Imported only when run, so a stage's heavy imports cost the others nothing.
STAGES: dict[str, str] = {
    "model": "sim.bench:bench_model",
    "cpg": "sim.bench:bench_cpg",
    "control": "sim.bench_control:bench_control",
    "dynamics": "sim.bench_dynamics:bench_dynamics",
    "recording": "sim.recording:bench_recording",
}


def _stage_function(name: str) -> Callable[[int], list[BenchRow]]:
    module_name, function_name = STAGES[name].split(":")
    return getattr(importlib.import_module(module_name), function_name)


def format_table(rows: list[BenchRow]) -> str:
    """A markdown table of the rows."""
    lines = ["| stage | case | us per call | note |", "| --- | --- | ---: | --- |"]
    lines += [f"| {r.stage} | {r.case} | {r.microseconds:.1f} | {r.note} |" for r in rows]
    return "\n".join(lines)


def run(stages: list[str] | None = None, calls: int = 2000) -> list[BenchRow]:
    rows: list[BenchRow] = []
    for name in stages or list(STAGES):
        rows.extend(_stage_function(name)(calls))
    return rows
