"""Timing for the benches: one row of a bench table, and the best-of-repeats clock.

Speed is measured, printed as a table, never asserted in a test. :func:`time_call` times
a function over many calls with :func:`time.perf_counter`, best of several repeats, so a
busy machine inflates the figures less.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class BenchRow:
    """One row of a bench table: a stage, a case, its microseconds per call and a note."""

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


__all__ = ["BenchRow", "time_call"]
