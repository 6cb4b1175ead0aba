"""A Python client of the simulation server (:mod:`stickinsect.sim.service.server`, ``docs/server.md``).

:class:`SimulationClient` sends the commands of Table 4.3 and returns the server's
replies (Table 4.2) as :class:`Reply` objects. A background thread reads every message:
replies go to the call waiting for their tag, UPDATE and DONE messages to a queue that
:meth:`~SimulationClient.updates` drains and :meth:`~SimulationClient.wait_done` waits on.

>>> with SimulationClient("ws://127.0.0.1:8765") as client:    # doctest: +SKIP
...     client.reset()
...     client.sim(0.5, r=0.5, time_interval=0.1)
...     done = client.wait_done()
...     print(done["time"], done["metrics"]["mean_forward_speed"])
"""

from __future__ import annotations

import collections
import contextlib
import json
import os
import threading
from collections.abc import Iterable
from concurrent.futures import Future
from concurrent.futures import TimeoutError as FutureTimeout
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import StickInsectError

#: Fields that :meth:`SimulationClient.state` sends at the message's top level (Table 4.1
#: names that are not configuration fields); every other keyword goes in ``parameters``.
_MESSAGE_FIELDS = ("time_step", "time_interval")


class ServerError(StickInsectError):
    """The server answered ``ok: false``.

    Attributes
    ----------
    error_type : str
        The server's exception class, e.g. ``"InvalidInputError"`` or ``"ProtocolError"``.
    message : str
        The server's message (names the bad value and its limit).
    reply : dict
        The whole reply.
    """

    def __init__(self, error_type: str, message: str, reply: dict[str, Any]) -> None:
        self.error_type = error_type
        self.message = message
        self.reply = reply
        super().__init__(f"{error_type}: {message}")

    @classmethod
    def from_reply(cls, reply: dict[str, Any]) -> ServerError:
        """The error a failed reply carries (its ``error.type`` and ``error.message``)."""
        error = reply.get("error")
        if not isinstance(error, dict):
            error = {}
        return cls(str(error.get("type", "UnknownError")), str(error.get("message", "")), reply)


def _state_array(values: Iterable[float | None]) -> np.ndarray:
    """A reply's state as floats (null, a non-finite number on the wire, as NaN)."""
    return np.array([np.nan if value is None else value for value in values], dtype=float)


@dataclass(frozen=True, eq=False)
class Reply:
    """A server's reply to a command (Table 4.2).

    Attributes
    ----------
    tag : int
        The request's sequence number, echoed.
    command : str
        The request's command, echoed.
    time : float
        Simulated time (s).
    state : ndarray (24,)
        Body x, y, z (m), yaw, pitch, roll (rad), then the 18 joint angles (rad).
    running : bool
        Whether a SIM is in progress.
    raw : dict
        The whole message (``parameters``, ``time_interval``, ...).
    """

    tag: int
    command: str
    time: float
    state: np.ndarray
    running: bool
    raw: dict

    @classmethod
    def from_message(cls, message: dict[str, Any]) -> Reply:
        """The reply of a decoded server message; ``state`` as a float array (SI units, the server's state vector)."""
        return cls(
            tag=int(message["tag"]),
            command=str(message["command"]),
            time=float(message["time"]),
            state=_state_array(message["state"]),
            running=bool(message["running"]),
            raw=message,
        )


class SimulationClient:
    """A connection to a simulation server.

    Parameters
    ----------
    url : str
        The server's WebSocket URL, as printed by ``stickinsect serve``.
    timeout : float
        Seconds to wait for the connection and for each reply (:class:`TimeoutError`).
    token : str, optional
        The server's token, sent as ``Authorization: Bearer TOKEN``; default the
        environment variable ``STICKINSECT_TOKEN``, if set.

    Raises
    ------
    OSError
        The server cannot be reached, or refused the handshake (``ConnectionRefusedError``:
        a missing or wrong token, an Origin it does not allow).

    Notes
    -----
    A call whose reply has ``ok: false`` raises :class:`ServerError`; a call on a closed
    connection raises :class:`ConnectionError` (or the :class:`ServerError` the server
    sent before closing it, e.g. when it refuses a second client).
    """

    def __init__(self, url: str = "ws://127.0.0.1:8765", timeout: float = 10.0, token: str | None = None) -> None:
        from stickinsect.insect.extras import require

        require("websockets")  # the server extra's
        from websockets.exceptions import InvalidStatus
        from websockets.sync.client import connect

        from stickinsect.sim.service.access import TOKEN_ENVIRONMENT

        self.url = url
        self.timeout = float(timeout)
        token = token or os.environ.get(TOKEN_ENVIRONMENT)
        headers = {"Authorization": f"Bearer {token}"} if token else None
        # Entered as a context manager, as websockets >= 17.1 asks, on every version.
        self._exit_stack = contextlib.ExitStack()
        try:
            self._connection = self._exit_stack.enter_context(
                connect(url, open_timeout=self.timeout, additional_headers=headers)
            )
        except InvalidStatus as error:
            status = error.response.status_code
            reason = error.response.body.decode(errors="replace").strip()
            raise ConnectionRefusedError(f"{url} refused the connection: HTTP {status}, {reason}") from None
        self._lock = threading.Condition()
        self._tag = 0
        self._pending: dict[int | None, Future] = {}  # by tag (None: a reply without one)
        self._events: collections.deque[dict[str, Any]] = collections.deque()
        self._done: dict[int | None, dict[str, Any]] = {}
        self._sim_tag: int | None = None
        self._closed_error: StickInsectError | ConnectionError | None = None
        self._reader = threading.Thread(target=self._read, name="stickinsect-client", daemon=True)
        self._reader.start()

    # ------------------------------------------------------------------ Table 4.3
    def reset(self) -> Reply:
        """RESET: the insect back to the thesis's initial condition (4.4)."""
        return self._request("RESET")

    def sim(
        self,
        duration: float | None = None,
        *,
        time_step: float | None = None,
        time_interval: float | None = None,
        r: float | None = None,
        leg_kp: float | None = None,
        leg_kd: float | None = None,
        method: str | None = None,
    ) -> Reply:
        """SIM: start a run of ``duration`` simulated seconds (default: the server's).

        Returns once the server has accepted it; the run goes on on the server, which
        pushes UPDATE messages every ``time_interval`` s and a DONE message at its end
        (:meth:`updates`, :meth:`wait_done`). Settings left ``None`` keep their values.
        """
        fields = {
            "duration": duration,
            "time_step": time_step,
            "time_interval": time_interval,
            "r": r,
            "leg_kp": leg_kp,
            "leg_kd": leg_kd,
            "method": method,
        }
        return self._request("SIM", **{name: value for name, value in fields.items() if value is not None})

    def stop(self) -> Reply:
        """STOP: end the run; the reply comes after the run's DONE message."""
        return self._request("STOP")

    def state(self, state: npt.ArrayLike | None = None, **parameters: Any) -> Reply:
        """STATE: read the state; with ``state`` (24 numbers) pose the insect; with
        keywords (any SimulationConfig/ControllerConfig field, tuples as lists, ``time_step``,
        ``time_interval``) change settings. Parameters may change during a run."""
        fields: dict[str, Any] = {name: parameters.pop(name) for name in _MESSAGE_FIELDS if name in parameters}
        if parameters:
            fields["parameters"] = parameters
        if state is not None:
            fields["state"] = np.asarray(state, dtype=float).tolist()
        return self._request("STATE", **fields)

    def exit(self) -> Reply:
        """EXIT: the server replies, then shuts down."""
        return self._request("EXIT")

    # ------------------------------------------------------------------ pushed messages
    def updates(self) -> list[dict[str, Any]]:
        """The UPDATE and DONE messages received since the last call, oldest first."""
        with self._lock:
            messages = list(self._events)
            self._events.clear()
        return messages

    def wait_done(self, timeout: float = 60.0) -> dict[str, Any]:
        """Block until the DONE message of the latest SIM, and return it.

        Raises
        ------
        ServerError
            The run failed (DONE with ``ok: false``), or no SIM was sent.
        TimeoutError
            No DONE within ``timeout`` seconds.
        ConnectionError
            The connection closed first.
        """
        with self._lock:
            tag = self._sim_tag
            if tag is None:
                raise ServerError("ProtocolError", "wait_done() before any SIM", {})
            arrived = self._lock.wait_for(lambda: tag in self._done or self._closed_error is not None, timeout)
            if not arrived:
                raise TimeoutError(f"no DONE for the SIM of tag {tag} within {timeout} s")
            if tag not in self._done and self._closed_error is not None:  # the wait ended on it
                raise self._closed_error
            done = self._done[tag]
        if done.get("ok") is False:
            raise ServerError.from_reply(done)
        return done

    # ------------------------------------------------------------------ connection
    def close(self) -> None:
        """Close the connection (a run in progress is stopped by the server)."""
        self._exit_stack.close()
        self._reader.join(self.timeout)

    def __enter__(self) -> SimulationClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _request(self, command: str, **fields: Any) -> Reply:
        """Send a command and wait for the reply with its tag."""
        from websockets.exceptions import ConnectionClosed

        future: Future = Future()
        with self._lock:
            if self._closed_error is not None:
                raise self._closed_error
            self._tag += 1
            tag = self._tag
            self._pending[tag] = future
            if command == "SIM":
                self._sim_tag = tag
        try:
            self._connection.send(json.dumps({"tag": tag, "command": command, **fields}))
        except ConnectionClosed:
            pass  # the reader fails the pending call with the reason
        try:
            reply = future.result(self.timeout)
        except FutureTimeout:
            raise TimeoutError(f"no reply to {command} (tag {tag}) within {self.timeout} s") from None
        finally:
            with self._lock:
                self._pending.pop(tag, None)
        if reply.get("ok") is not True:
            raise ServerError.from_reply(reply)
        return Reply.from_message(reply)

    def _read(self) -> None:
        """The reader thread: route every message until the connection closes."""
        from websockets.exceptions import ConnectionClosed

        refusal: ServerError | None = None
        try:
            for text in self._connection:
                message = json.loads(text)
                if message.get("tag") is None and message.get("ok") is False:
                    refusal = ServerError.from_reply(message)  # sent before the server closes
                self._route(message)
        except ConnectionClosed:
            pass
        finally:
            with self._lock:
                self._closed_error = refusal or ConnectionError(f"the connection to {self.url} is closed")
                pending = list(self._pending.values())
                self._lock.notify_all()
            for future in pending:
                if not future.done():
                    future.set_exception(self._closed_error)

    def _route(self, message: dict[str, Any]) -> None:
        command = message.get("command")
        with self._lock:
            if command in ("UPDATE", "DONE"):
                self._events.append(message)
                if command == "DONE":
                    self._done[message.get("tag")] = message
                    self._lock.notify_all()
                return
            future = self._pending.get(message.get("tag"))
        if future is not None and not future.done():
            future.set_result(message)


__all__ = ["Reply", "ServerError", "SimulationClient"]
