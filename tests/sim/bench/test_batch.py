"""The ``batch`` stage of ``stickinsect bench`` (sim/bench/batch.py): a row for one world alone
and one per (worlds, threads), each with its throughput and its speed-up in the note. Speed is
printed, never asserted: the test checks the rows, on small batches."""

from __future__ import annotations

import math

from stickinsect.sim import bench
from stickinsect.sim.bench import batch as batch_module


def test_the_stage_has_a_row_per_batch_and_thread_count(monkeypatch):
    monkeypatch.setattr(batch_module, "WORLDS", (1, 3))
    rows = bench.run(["batch"], calls=1000)
    cases = [row.case for row in rows]
    assert cases == [
        "one world alone (Simulation.run)",
        "1 worlds, 1 thread: one step",
        "1 worlds, 2 threads: one step",
        "3 worlds, 1 thread: one step",
        "3 worlds, 2 threads: one step",
    ]
    assert all(math.isfinite(row.microseconds) and row.microseconds > 0 for row in rows)
    assert "1.00x 1 thread" in rows[1].note and "x alone's" in rows[4].note and "per CPU s" in rows[0].note
