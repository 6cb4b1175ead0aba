"""``stickinsect bench`` rows for the gait generator: one step of the registered ``"cpg"``."""

from __future__ import annotations

from stickinsect.sim.bench.timing import BenchRow, time_call


def bench_cpg(calls: int) -> list[BenchRow]:
    """One gait-generator step of the registered ``"cpg"`` (RK4 of the six oscillators)."""
    from stickinsect.control import GAIT_GENERATORS, ControllerConfig

    generator = GAIT_GENERATORS["cpg"](ControllerConfig(), 6)
    step = time_call(lambda: generator.step(1e-3), max(calls, 1000))
    return [BenchRow("cpg", "PatternGenerator.step", step, "target <= 10")]
