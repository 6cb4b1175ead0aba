"""Independent walks spread over worker processes, results in order."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from typing import TypeVar

Job = TypeVar("Job")
Result = TypeVar("Result")


def map_in_processes(function: Callable[[Job], Result], jobs: Iterable[Job], processes: int = 2) -> list[Result]:
    """``[function(job) for job in jobs]``, over ``processes`` worker processes.

    Every walk is deterministic, so the results equal those of a single process, bit for
    bit; ``processes <= 1`` runs them here. ``function`` and the jobs must pickle (a
    module-level function, frozen dataclasses).
    """
    jobs = list(jobs)
    if processes <= 1:
        return [function(job) for job in jobs]
    with ProcessPoolExecutor(max_workers=processes) as pool:
        return list(pool.map(function, jobs))


__all__ = ["map_in_processes"]
