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
    import stickinsect.insect as insect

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
    """One gait-generator step of the registered ``"cpg"`` (RK4 of the six oscillators)."""
    from stickinsect.control import GAIT_GENERATORS, ControllerConfig

    generator = GAIT_GENERATORS["cpg"](ControllerConfig(), 6)
    step = time_call(lambda: generator.step(1e-3), max(calls, 1000))
    return [BenchRow("cpg", "PatternGenerator.step", step, "target <= 10")]


def bench_loop(calls: int) -> list[BenchRow]:
    """Whole simulation loop: steps per second and real-time factor for {svd, qp} x
    {exact, thesis}, issue 7's worlds (friction, compliant feet, a height field), and the
    cost of recording to Rerun (exact + svd, to a temporary file)."""
    import tempfile
    from pathlib import Path

    from stickinsect.sim.viz.recording import RerunRecorder
    from stickinsect.sim.config import SimulationConfig
    from stickinsect.sim.simulation import Simulation

    duration = max(0.2, calls * 1e-4)  # 2000 calls -> 0.2 s = 2000 steps
    rows = []
    rates = {}
    for dynamics in ("exact", "thesis"):
        for method in ("svd", "qp"):
            config = SimulationConfig(duration=duration, dynamics=dynamics).replace(method=method)
            best = max(Simulation(config).run().metrics["steps_per_second"] for _ in range(3))
            rates[dynamics, method] = best
            rows.append(BenchRow("loop", f"{dynamics} + {method}: one step", 1e6 / best,
                                 f"{best:.0f} steps/s, real-time factor {best * config.dt:.2f}"))
    # Issue 7's worlds: finite friction on rigid feet, compliant feet, a height field.
    worlds = {
        "beyond_thesis (qp, mu 0.5)": SimulationConfig.beyond_thesis(duration=duration),
        "compliant + svd": SimulationConfig(duration=duration, contact_model="compliant"),
        "exact + svd on bumps": SimulationConfig(duration=duration, terrain="bumps:amplitude=5e-4"),
    }
    for name, config in worlds.items():
        best = max(Simulation(config).run().metrics["steps_per_second"] for _ in range(3))
        rows.append(BenchRow("loop", f"{name}: one step", 1e6 / best,
                             f"{best:.0f} steps/s, {100 * (best / rates['exact', 'svd'] - 1):+.0f} % vs exact + svd"))
    with tempfile.TemporaryDirectory() as directory:
        simulation = Simulation(SimulationConfig(duration=duration))
        recorded = []
        for _ in range(3):
            simulation.reset()
            recorder = RerunRecorder(simulation.robot, simulation.config.to_dict(), save_path=Path(directory) / "bench.rrd")
            simulation.recorder = recorder
            result = simulation.run()
            recorder.close()
            recorded.append(result.steps / result.wall_time_s)
    with_recording = max(recorded)
    slowdown = rates["exact", "svd"] / with_recording - 1.0
    rows.append(BenchRow("loop", "exact + svd, recorded to .rrd: one step", 1e6 / with_recording,
                         f"{with_recording:.0f} steps/s, {100 * slowdown:+.1f} % vs unrecorded (target <= 10 %)"))
    return rows


#: Stage name -> "module:function"; the function takes the number of calls and returns
#: rows. Imported only when run, so a stage's heavy imports cost the others nothing.
STAGES: dict[str, str] = {
    "model": "stickinsect.sim.bench.stages:bench_model",
    "cpg": "stickinsect.sim.bench.stages:bench_cpg",
    "control": "stickinsect.sim.bench.control:bench_control",
    "dynamics": "stickinsect.sim.bench.dynamics:bench_dynamics",
    "recording": "stickinsect.sim.viz.recording:bench_recording",
    "loop": "stickinsect.sim.bench.stages:bench_loop",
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
