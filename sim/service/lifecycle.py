"""How ``stickinsect serve`` ends: closing its recording cannot hang the process.

SIGINT and SIGTERM shut the server down the way EXIT does (:func:`stickinsect.sim.signals.stop_on_signals`
with a shutdown on a new thread, as it may block).

Shut down "the way EXIT does" means the run in progress is stopped (its DONE sent), the
connections are closed and the recording is closed. The exit code is then the shell's
convention for the signal, 128 + its number (130 for SIGINT, 143 for SIGTERM).
"""

from __future__ import annotations

import sys
from collections.abc import Callable

from stickinsect.sim.viz.viewer import finished_within

#: Seconds the recording may take to close (a Rerun viewer that is not there) before the
#: server ends without waiting for it.
RECORDER_CLOSE_TIMEOUT = 10.0


def close_within(
    close: Callable[[], None], timeout: float = RECORDER_CLOSE_TIMEOUT, what: str = "the recording"
) -> None:
    """Call ``close()``, waiting at most ``timeout`` seconds; after that, warn and go on
    (``close`` goes on in a daemon thread). An exception it raises is raised here."""
    if not finished_within(close, timeout):
        print(
            f"stickinsect serve: warning: {what} did not close within {timeout:g} s; it may be incomplete",
            file=sys.stderr,
            flush=True,
        )


__all__ = ["RECORDER_CLOSE_TIMEOUT", "close_within"]
