"""How ``stickinsect serve`` ends: SIGINT and SIGTERM shut it down the way EXIT does, and
closing its recording cannot hang the process.

Shut down "the way EXIT does" means the run in progress is stopped (its DONE sent), the
connections are closed and the recording is closed. The exit code is then the shell's
convention for the signal, 128 + its number (130 for SIGINT, 143 for SIGTERM).
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Callable, Iterator

#: The signals that shut the server down.
SHUTDOWN_SIGNALS = (signal.SIGINT, signal.SIGTERM)
#: Seconds the recording may take to close (a Rerun viewer that is not there) before the
#: server ends without waiting for it.
RECORDER_CLOSE_TIMEOUT = 10.0


@contextlib.contextmanager
def shutdown_on_signals(shutdown: Callable[[], None]) -> Iterator[list[int]]:
    """Within the block, SIGINT and SIGTERM call ``shutdown()`` (on a new thread, as it
    may block) instead of ending the process; yields the signals received so far.

    Outside the main thread (where signals cannot be handled) it changes nothing.
    """
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def on_signal(signum: int, frame) -> None:
        received.append(signum)
        threading.Thread(target=shutdown, name="stickinsect-shutdown", daemon=True).start()

    previous = {signum: signal.signal(signum, on_signal) for signum in SHUTDOWN_SIGNALS}
    try:
        yield received
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def exit_code(received: list[int]) -> int:
    """0, or 128 + the first shutdown signal's number."""
    return 128 + received[0] if received else 0


def close_within(close: Callable[[], None], timeout: float = RECORDER_CLOSE_TIMEOUT, what: str = "the recording") -> None:
    """Call ``close()``, waiting at most ``timeout`` seconds; after that, warn and go on
    (``close`` goes on in a daemon thread). An exception it raises is raised here."""
    failure: list[BaseException] = []

    def closing() -> None:
        try:
            close()
        except BaseException as error:  # handed to the caller below
            failure.append(error)

    thread = threading.Thread(target=closing, name="stickinsect-close", daemon=True)
    thread.start()
    thread.join(timeout)
    if thread.is_alive():
        print(f"stickinsect serve: warning: {what} did not close within {timeout:g} s; it may be incomplete",
              file=sys.stderr, flush=True)
    elif failure:
        raise failure[0]


__all__ = ["RECORDER_CLOSE_TIMEOUT", "SHUTDOWN_SIGNALS", "close_within", "exit_code", "shutdown_on_signals"]
