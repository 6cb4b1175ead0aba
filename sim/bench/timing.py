"""Timing for the benches: one row of a bench table, and the best-of-repeats clock.

Speed is measured, printed as a table, never asserted in a test. :func:`time_call` times
a function over many calls with :func:`time.perf_counter`, best of several repeats, so a
busy machine inflates the figures less.
"""

from __future__ import annotations

import resource
import time
from collections.abc import Callable
from dataclasses import dataclass

from stickinsect.insect.extras import EXTRAS, install_hint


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


def missing_extra(package: str) -> str:
    """The note of a row skipped because the optional ``package`` (a key of
    :data:`~stickinsect.insect.extras.EXTRAS`) is not installed, naming the extra that installs
    it: ``skipped: mujoco is not installed (pip install 'stickinsect[bench]')``."""
    return f"skipped: {package} is not installed ({install_hint(EXTRAS[package][0])})"


def cpu_seconds() -> float:
    """The process's CPU time so far (s): every thread's user and system time. Beside a wall
    rate on a machine other work loads, a rate per CPU second says what the work itself costs."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


__all__ = ["BenchRow", "cpu_seconds", "missing_extra", "time_call"]
