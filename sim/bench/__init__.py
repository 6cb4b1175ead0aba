"""``stickinsect bench``: speed measured and printed as tables, never asserted.

One module per stage; :data:`STAGES` names each stage's function, which takes the number
of calls and returns :class:`~stickinsect.sim.bench.timing.BenchRow` rows.
"""

from __future__ import annotations

import importlib
from typing import Callable

from stickinsect.sim.bench.timing import BenchRow

#: Stage name -> "module:function"; the function takes the number of calls and returns
#: rows. Imported only when run, so a stage's heavy imports cost the others nothing.
STAGES: dict[str, str] = {
    "model": "stickinsect.sim.bench.model:bench_model",
    "cpg": "stickinsect.sim.bench.cpg:bench_cpg",
    "control": "stickinsect.sim.bench.control:bench_control",
    "dynamics": "stickinsect.sim.bench.dynamics:bench_dynamics",
    "recording": "stickinsect.sim.bench.recording:bench_recording",
    "loop": "stickinsect.sim.bench.loop:bench_loop",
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
    """The rows of the named stages (all by default), each timed over ``calls`` calls."""
    rows: list[BenchRow] = []
    for name in stages or list(STAGES):
        rows.extend(_stage_function(name)(calls))
    return rows


__all__ = ["STAGES", "BenchRow", "format_table", "run"]
