"""``stickinsect bench`` rows for the whole loop: steps per second of whole runs."""

from __future__ import annotations

from stickinsect.sim.bench.timing import BenchRow
from stickinsect.sim.physics import DYNAMICS_MODES


def bench_loop(calls: int) -> list[BenchRow]:
    """Whole simulation loop: steps per second and real-time factor for {svd, qp} x
    {exact, thesis}, issue 7's worlds (friction, compliant feet, a height field), and the
    cost of recording to Rerun (exact + svd, to a temporary file)."""
    import tempfile
    from pathlib import Path

    from stickinsect.sim.viz import RerunRecorder
    from stickinsect.sim.config import SimulationConfig
    from stickinsect.sim.simulation import Simulation

    duration = max(0.2, calls * 1e-4)  # 2000 calls -> 0.2 s = 2000 steps
    rows = []
    rates = {}
    for dynamics in DYNAMICS_MODES:
        for method in ("svd", "qp"):  # the built-in distributions; a registered one has no bench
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
