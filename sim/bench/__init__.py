"""``stickinsect bench``: speed measured and printed as tables, never asserted.

One module per stage; :data:`STAGES` names each stage's function, which takes the number
of calls and returns :class:`~stickinsect.sim.bench.timing.BenchRow` rows. :data:`RATIOS`
names the functions that, once every stage of a run has its rows, derive rows from all of
them (the MuJoCo peer's ratio to whichever loop rows the run has).
"""

from stickinsect.sim.bench.stages import RATIOS, STAGES, format_table, run
from stickinsect.sim.bench.timing import BenchRow

__all__ = ["RATIOS", "STAGES", "BenchRow", "format_table", "run"]
