"""``stickinsect bench`` rows for batched worlds (:class:`~stickinsect.sim.batch.Batch`):
throughput of N worlds on 1 and 2 threads against one world run alone."""

from __future__ import annotations

import time

from stickinsect.sim.bench.timing import BenchRow

#: Worlds per batch, and the threads each batch is timed on (this machine has 2 cores).
WORLDS = (1, 2, 8, 64)
THREADS = (1, 2)


def _best_throughput(configs, threads: int, repeats: int = 2) -> float:
    """The best steps per second (all worlds' steps over the wall time) of ``repeats`` batches."""
    from stickinsect.sim.batch import Batch

    best = 0.0
    for _ in range(repeats):
        batch = Batch(configs, threads=threads)  # set-up (the robot, the walks) is not timed
        start = time.perf_counter()
        results = batch.results()
        wall = time.perf_counter() - start
        best = max(best, sum(r.steps for r in results) / wall)
    return best


def bench_batch(calls: int) -> list[BenchRow]:
    """N = 1, 2, 8, 64 worlds (exact + svd, each ``calls`` x 50 us long: 0.1 s at 2000) on 1
    and 2 threads: steps per second of the batch, its speed-up over 1 thread (target >= 1.8x
    on 2 cores) and each thread's rate against one world run alone with Simulation.run."""
    from stickinsect.sim.config import SimulationConfig
    from stickinsect.sim.simulation import Simulation

    duration = max(0.05, calls * 5e-5)
    config = SimulationConfig(duration=duration)
    alone = max(Simulation(config).run().metrics["steps_per_second"] for _ in range(3))
    rows = [BenchRow("batch", "one world alone (Simulation.run)", 1e6 / alone, f"{alone:.0f} steps/s")]
    for n in WORLDS:
        configs = [config.replace(seed=k) for k in range(n)]  # different start phases: different walks
        single = None
        for threads in THREADS:
            rate = _best_throughput(configs, threads)
            single = rate if threads == 1 else single
            note = (f"{rate:.0f} steps/s, {rate / single:.2f}x 1 thread, "
                    f"{rate / min(threads, n) / alone:.2f}x alone per busy thread")
            rows.append(BenchRow("batch", f"{n} worlds, {threads} thread{'s' * (threads > 1)}: one step",
                                 1e6 / rate, note))
    return rows
