"""``stickinsect bench`` rows for batched worlds (:class:`~stickinsect.sim.batch.Batch`):
throughput of N worlds on 1 and 2 threads against one world run alone.

Beside the wall-clock rate each note gives the steps per CPU second (all the process's
threads' user and system time): on a machine other work loads, the wall rate says how much
of the cores the batch got, the CPU rate whether a world costs what it costs alone.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from functools import partial
from typing import TypeVar

from stickinsect.sim.bench.timing import BenchRow, cpu_seconds

#: Worlds per batch, and the threads each batch is timed on (this machine has 2 cores).
WORLDS = (1, 2, 8, 64)
THREADS = (1, 2)

#: What a timed run steps (a simulation or a batch).
Subject = TypeVar("Subject")


def _best_rates(make: Callable[[], Subject], run: Callable[[Subject], int], repeats: int) -> tuple[float, float]:
    """(steps per wall second, steps per CPU second) of the repeat with the best wall rate;
    ``make`` builds what ``run`` steps (not timed), ``run`` returns the steps it took."""
    best = (0.0, 0.0)
    for _ in range(repeats):
        subject = make()
        cpu, start = cpu_seconds(), time.perf_counter()
        steps = run(subject)
        wall, cpu = time.perf_counter() - start, cpu_seconds() - cpu
        best = max(best, (steps / wall, steps / max(cpu, 1e-9)))
    return best


def bench_batch(calls: int) -> list[BenchRow]:
    """N = 1, 2, 8, 64 worlds (exact + svd, different start phases, each ``calls`` x 50 us
    long: 0.1 s at 2000) on 1 and 2 threads: steps per second of the batch, its speed-up over
    1 thread (target >= 1.8x on 2 cores), and its steps per CPU second against one world run
    alone with Simulation.run (target: 1, each world as fast as alone)."""
    from stickinsect.sim.batch import Batch
    from stickinsect.sim.config import SimulationConfig
    from stickinsect.sim.simulation import Simulation

    duration = max(0.05, calls * 5e-5)
    config = SimulationConfig(duration=duration)
    alone, alone_cpu = _best_rates(lambda: Simulation(config), lambda s: s.run().steps, repeats=3)
    rows = [
        BenchRow(
            "batch", "one world alone (Simulation.run)", 1e6 / alone, f"{alone:.0f} steps/s, {alone_cpu:.0f} per CPU s"
        )
    ]
    for n in WORLDS:
        configs = [config.replace(seed=k) for k in range(n)]
        timed = [
            _best_rates(
                partial(Batch, configs, threads=threads), lambda b: sum(r.steps for r in b.results()), repeats=2
            )
            for threads in THREADS
        ]
        single = timed[0][0]  # THREADS[0] is 1 thread
        for threads, (rate, cpu_rate) in zip(THREADS, timed, strict=True):
            note = (
                f"{rate:.0f} steps/s, {rate / single:.2f}x 1 thread; "
                f"{cpu_rate:.0f} per CPU s, {cpu_rate / alone_cpu:.2f}x alone's"
            )
            rows.append(
                BenchRow("batch", f"{n} worlds, {threads} thread{'s' * (threads > 1)}: one step", 1e6 / rate, note)
            )
    return rows
