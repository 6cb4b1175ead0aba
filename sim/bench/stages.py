"""``stickinsect bench`` rows for the pattern generator (CPG): one oscillator step."""

from __future__ import annotations

from stickinsect.sim.bench.timing import BenchRow


def bench_cpg(calls: int) -> list[BenchRow]:
    """One pattern-generator step (RK4 of the six oscillators)."""
    from stickinsect.control.cpg import bench_step

    return [BenchRow("cpg", "PatternGenerator.step", bench_step(max(calls, 1000)), "target <= 10")]
