"""What ``stickinsect run`` says while a walk runs: which backend runs it and, off a terminal,
how far it is with an estimate of the time left.

On a terminal the simulation's own tqdm bar shows the progress and the time left
(:meth:`~stickinsect.sim.simulation.Simulation.run` with ``progress=True``). Into a log or a
pipe, where a bar is no use, :class:`RunProgress` prints a line every
:data:`PROGRESS_INTERVAL` seconds of wall time instead. Either way a walk that runs on the
Python backend says so when it starts, with why and how much slower (:func:`backend_note`).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, TextIO

if TYPE_CHECKING:  # annotations only
    from stickinsect.sim.simulation import Simulation

#: How many times faster the compiled core walks than the Python reference: the README's
#: "Speed" table (``stickinsect bench --calls 3000``, loop rows: 15x to 22x by case, 17.3x
#: for exact + svd, 3187 against 55089 steps/s).
CORE_SPEEDUP = 17
#: Wall seconds between two progress lines off a terminal.
PROGRESS_INTERVAL = 10.0


def backend_note(reason: str | None) -> str:
    """The backend that ran a walk from why it was not the core (``backend_reason``, None
    when the core ran), and then how much slower: ``"core backend"``, or ``"python backend
    (backend 'python' asked for; about 17x slower than the core)"``."""
    if reason is None:
        return "core backend"
    return f"python backend ({reason}; about {CORE_SPEEDUP}x slower than the core)"


def _clock(seconds: float) -> str:
    """Seconds as ``"42 s"`` or ``"3 min 05 s"``."""
    minutes, rest = divmod(int(round(seconds)), 60)
    return f"{minutes} min {rest:02d} s" if minutes else f"{rest} s"


class RunProgress:
    """A callback of :meth:`~stickinsect.sim.simulation.Simulation.run` (called at every
    recorded sample): at the first sample a line naming a backend other than the core
    (:func:`backend_note`); off a terminal, every ``interval`` wall seconds, a line with the
    simulated time, the share done and the time left at the rate so far.

    Parameters
    ----------
    duration : float
        The walk's simulated seconds.
    stream : text stream
        Where the lines go (standard error).
    interval : float, optional
        Wall seconds between progress lines (default :data:`PROGRESS_INTERVAL`).
    clock : callable
        The wall clock (s), :func:`time.monotonic`.
    """

    def __init__(
        self,
        duration: float,
        stream: TextIO | None = None,
        interval: float | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.duration = duration
        self.stream = sys.stderr if stream is None else stream
        self.lines = not self.stream.isatty()  # on a terminal the tqdm bar shows progress
        self.interval = PROGRESS_INTERVAL if interval is None else interval
        self.clock = clock
        self.start: float | None = None
        self.next_line = 0.0

    def __call__(self, simulation: Simulation) -> None:
        now = self.clock()
        if self.start is None:  # the first sample: the backend is known
            self.start, self.next_line = now, now + self.interval
            if simulation.backend_reason is not None:
                self._write(f"stickinsect run: on the {backend_note(simulation.backend_reason)}")
            return
        if self.lines and now >= self.next_line:
            self.next_line = now + self.interval
            self._write(self.line(simulation.time, now - self.start))

    def line(self, simulated: float, elapsed: float) -> str:
        """``"stickinsect run: 2.50 of 10.00 s simulated (25 %), 30 s elapsed, about 1 min 30 s left"``."""
        done = min(max(simulated / self.duration, 0.0), 1.0)
        estimate = f"about {_clock(elapsed * (1.0 - done) / done)} left" if done > 0.0 else "time left not yet known"
        return (
            f"stickinsect run: {simulated:.2f} of {self.duration:.2f} s simulated ({100 * done:.0f} %), "
            f"{_clock(elapsed)} elapsed, {estimate}"
        )

    def _write(self, text: str) -> None:
        from tqdm import tqdm

        tqdm.write(text, file=self.stream)  # above the progress bar, if one is drawn


__all__ = ["CORE_SPEEDUP", "PROGRESS_INTERVAL", "RunProgress", "backend_note"]
