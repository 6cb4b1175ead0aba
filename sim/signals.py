"""SIGINT and SIGTERM as a STOP: the handlers ``stickinsect run`` and ``serve`` install while they run,
and until then (from the first line of the command line's ``main``) a quiet exit with the
signal's exit code."""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import FrameType

#: The signals that end a command the way STOP ends a run.
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class SignalStop:
    """The first stop signal received while installed (:func:`stop_on_signals`).

    Attributes
    ----------
    signal_number : int or None
        The signal's number, None while none came.
    """

    def __init__(self) -> None:
        self.signal_number: int | None = None

    @property
    def received(self) -> bool:
        """True once a stop signal came."""
        return self.signal_number is not None

    @property
    def name(self) -> str | None:
        """The signal's name (``"SIGINT"``, ``"SIGTERM"``), or None."""
        return None if self.signal_number is None else signal.Signals(self.signal_number).name

    @property
    def exit_code(self) -> int:
        """The shell's convention for a process ended by the signal: 128 + its number
        (130 for SIGINT, 143 for SIGTERM)."""
        if self.signal_number is None:
            raise RuntimeError("no stop signal was received")
        return 128 + self.signal_number


@contextmanager
def exit_on_signals(at_once: bool = False) -> Iterator[None]:
    """Within the block, SIGINT and SIGTERM end the process at once with the shell's exit
    code for them (130, 143) and no traceback: ``SystemExit`` is raised wherever the main
    thread is (reading a file, building the simulation). The command line installs it first;
    a command's :func:`stop_on_signals` overrides it while there is a walk to stop. The
    previous handlers are restored when the block ends; outside the main thread it installs
    nothing.

    Parameters
    ----------
    at_once : bool
        End the process without raising (``os._exit`` after flushing the standard streams),
        for a block that has nothing to clean up and where an exception can be turned into
        another: an extension module's initialisation reports any exception as its
        ImportError (numpy's does, with a traceback), so the start-up's imports use this.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def leave(signal_number: int, frame: FrameType | None) -> None:
        if at_once:
            for stream in (sys.stdout, sys.stderr):
                stream.flush()
            os._exit(128 + signal_number)
        raise SystemExit(128 + signal_number)

    previous = {number: signal.signal(number, leave) for number in STOP_SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


@contextmanager
def stop_on_signals(on_stop: Callable[[str], None]) -> Iterator[SignalStop]:
    """Within the block, SIGINT and SIGTERM call ``on_stop(signal_name)`` (which must
    only set flags, e.g. :meth:`Simulation.stop`) instead of raising or killing the
    process; the previous handlers are restored when the block ends. Outside the main
    thread (where Python cannot handle signals) it installs nothing.

    Yields
    ------
    SignalStop
        The first signal received, for the command's exit code.
    """
    stop = SignalStop()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handle(signal_number: int, frame: FrameType | None) -> None:
        if stop.signal_number is None:
            stop.signal_number = signal_number
        on_stop(signal.Signals(signal_number).name)

    previous = {number: signal.signal(number, handle) for number in STOP_SIGNALS}
    try:
        yield stop
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


__all__ = ["STOP_SIGNALS", "SignalStop", "exit_on_signals", "stop_on_signals"]
