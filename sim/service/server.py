"""The number-crunching server of 4.3.2, on a WebSocket instead of libipc.

The thesis split the work between a graphics client (an IRIS workstation) and a
numerical server (a SPARCstation) that exchanged the records of Tables 4.1 and 4.2 and
the five commands of Table 4.3. :class:`SimulationServer` keeps that split: one
:class:`~sim.simulation.Simulation`, driven by JSON text messages over a WebSocket
(``websockets``' threading API), and pushing the state to the client while it runs.

========  ===================================================================
EXIT      reply, then shut the server down (the process exits with 0)
RESET     :meth:`Simulation.reset`: the thesis's initial condition (4.4)
SIM       start :meth:`Simulation.run` in a worker thread; UPDATE messages every
          ``time_interval`` simulated seconds, DONE when the run ends
STOP      :meth:`Simulation.stop`; the reply follows the run's DONE
STATE     read the state; pose the insect (``state``); change parameters
========  ===================================================================

The state is the thesis's 24 coordinates: body x, y, z (m), yaw, pitch, roll (ZYX Euler
angles of (A.1), rad), then the 18 joint angles (rad) leg by leg (L1 L2 L3 R1 R2 R3).
``docs/server.md`` is the protocol's reference. The server serves one client at a time.
"""

from __future__ import annotations

import json
import math
import sys
import threading
from concurrent.futures import Future
from pathlib import Path
from typing import Any, Callable

import numpy as np

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, StickInsectError
from stickinsect.insect.schema import Setting
from stickinsect.insect.stick_insect import configuration_from_pose
from stickinsect.sim.config import field_settings

COMMANDS = ("EXIT", "RESET", "SIM", "STOP", "STATE")
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
#: Simulated seconds between UPDATE messages unless a SIM or STATE sets ``time_interval``.
DEFAULT_TIME_INTERVAL = 0.05
#: The ``time_interval`` of SIM and STATE, a setting of the server itself.
TIME_INTERVAL = Setting(float, "simulated seconds between UPDATE messages", unit="s", minimum=0.0,
                        exclusive_minimum=True)
#: The ``duration`` of a SIM (the configuration's ``duration`` when it is not given).
DURATION = Setting(float, "simulated seconds a SIM runs for", unit="s", minimum=0.0, exclusive_minimum=True)
#: Seconds a new client waits for the previous one's connection to be cleaned up.
CLIENT_GRACE = 1.0
#: Size of the state vector: body position, ZYX angles, 18 joint angles.
STATE_SIZE = 24
#: Message fields that set parameters, by their Table 4.1 names, and the configuration
#: field each one sets (``None``: a setting of the server itself).
TABLE_FIELDS: dict[str, str | None] = {
    "time_step": "dt",
    "time_interval": None,
    "r": "r",
    "leg_kp": "leg_kp",
    "leg_kd": "leg_kd",
    "method": "method",
    "dynamics": "dynamics",
}
_ENVELOPE = ("tag", "command")
_FIELDS: dict[str, tuple[str, ...]] = {
    "EXIT": _ENVELOPE,
    "RESET": _ENVELOPE,
    "STOP": _ENVELOPE,
    "STATE": _ENVELOPE + ("state", "parameters") + tuple(TABLE_FIELDS),
    "SIM": _ENVELOPE + ("state", "parameters", "duration") + tuple(TABLE_FIELDS),
}


class ProtocolError(StickInsectError):
    """A message breaks the protocol: not JSON, not an object, an unknown command or
    field, a value of the wrong JSON type, or a command in the wrong order."""


# --------------------------------------------------------------------------- values
def _describe(value: Any) -> str:
    """A value as it appeared in the message, for error messages."""
    try:
        text = json.dumps(value)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _number(value: Any, name: str) -> float:
    """A finite JSON number as a float (booleans are not numbers)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProtocolError(f"{name} must be a number, got {_describe(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise NonFiniteError(f"{name} must be finite, got {number}")
    return number


def _seconds(value: Any, name: str, setting: Setting) -> float:
    """A ``time_interval`` or ``duration``: a JSON number, checked by its :class:`Setting`."""
    return setting.check(name, _number(value, name))


#: The JSON types a configuration field of each schema kind accepts (a whole number is
#: also a float, a list is a tuple); any other type is a :class:`ProtocolError`.
_JSON_TYPES: dict[type, tuple[tuple[type, ...], str]] = {
    bool: ((bool,), "true or false"),
    int: ((int,), "a whole number"),
    float: ((int, float), "a number"),
    str: ((str,), "a string"),
    tuple: ((list,), "a list of numbers"),
}


def _parameter(name: str, value: Any) -> Any:
    """A configuration field's value from JSON, checked by the field's schema
    (:meth:`~stickinsect.insect.schema.Setting.coerce`)."""
    known = field_settings()
    if name not in known:
        raise ProtocolError(f"unknown parameter {name!r}; parameters are {sorted(known)}")
    setting = known[name]
    if value is None and not setting.nullable:
        raise ProtocolError(f"parameter {name} cannot be null")
    types, expected = _JSON_TYPES[setting.kind]
    wrong_bool = isinstance(value, bool) and setting.kind is not bool
    if value is not None and (wrong_bool or not isinstance(value, types)):
        raise ProtocolError(f"parameter {name} must be {expected}, got {_describe(value)}")
    try:
        return setting.coerce(name, value)
    except OverflowError:  # a whole number too large for a float
        raise NonFiniteError(f"{name} must be finite, got {_describe(value)}") from None


def _state_vector(value: Any) -> np.ndarray:
    """The 24 thesis coordinates of a message's ``state``."""
    if not isinstance(value, list):
        raise ProtocolError(f"state must be a list of {STATE_SIZE} numbers, got {_describe(value)}")
    if len(value) != STATE_SIZE:
        raise InvalidInputError(
            f"state must hold {STATE_SIZE} numbers (x, y, z, yaw, pitch, roll, 18 joint angles), got {len(value)}"
        )
    return np.array([_number(item, f"state[{k}]") for k, item in enumerate(value)])


def configuration_from_state(state) -> np.ndarray:
    """Pinocchio's configuration (25,) of the 24 thesis coordinates."""
    state = np.asarray(state, dtype=float)
    return configuration_from_pose(state[0:3], state[3], state[4], state[5], state[6:])


def state_from_configuration(robot, q) -> np.ndarray:
    """The 24 thesis coordinates of a configuration: position, ZYX angles, joints."""
    q = np.asarray(q, dtype=float)
    return np.concatenate([q[0:3], robot.body_euler_angles(q), q[7:]])


def _jsonable(value: Any) -> Any:
    """Plain JSON values: numpy to Python, non-finite floats to null."""
    if isinstance(value, dict):
        return {str(key): _jsonable(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(item) for item in value]
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def encode(message: dict[str, Any]) -> str:
    """A message as strict JSON text (no NaN or Infinity, which browsers reject)."""
    return json.dumps(_jsonable(message), allow_nan=False)


def _decode(text: str | bytes) -> dict[str, Any]:
    """A request's JSON object."""
    if not isinstance(text, str):
        raise ProtocolError("messages must be JSON text frames, got a binary frame")
    try:
        message = json.loads(text)
    except json.JSONDecodeError as error:
        raise ProtocolError(f"message is not JSON: {error}") from None
    if not isinstance(message, dict):
        raise ProtocolError(f"a message must be a JSON object, got {_describe(message)}")
    return message


def _check(message: dict[str, Any]) -> None:
    """A request has an integer tag, a known command and only the fields it takes."""
    tag = message.get("tag")
    if isinstance(tag, bool) or not isinstance(tag, int):
        raise ProtocolError(f"tag must be a whole number (the command's sequence number), got {_describe(tag)}")
    command = message.get("command")
    if command not in COMMANDS:
        raise ProtocolError(f"command must be one of {list(COMMANDS)}, got {_describe(command)}")
    unknown = sorted(set(message) - set(_FIELDS[command]))
    if unknown:
        raise ProtocolError(f"{command} does not take the field(s) {unknown}; it takes {list(_FIELDS[command])}")


def _settings(message: dict[str, Any]) -> tuple[dict[str, Any], float | None]:
    """The configuration changes and the ``time_interval`` a SIM or STATE asks for."""
    parameters = message.get("parameters", {})
    if not isinstance(parameters, dict):
        raise ProtocolError(f"parameters must be an object of name: value, got {_describe(parameters)}")
    changes = {name: _parameter(name, value) for name, value in parameters.items()}
    time_interval = None
    for field, name in TABLE_FIELDS.items():
        if field not in message:
            continue
        if name is None:
            time_interval = _seconds(message[field], field, TIME_INTERVAL)
            continue
        if name in changes:
            raise ProtocolError(f"{field} and parameters.{name} both given; give one")
        changes[name] = _parameter(name, message[field])
    return changes, time_interval


# --------------------------------------------------------------------------- the server
class SimulationServer:
    """One simulation served to one WebSocket client at a time.

    Parameters
    ----------
    simulation : Simulation, optional
        Defaults to ``Simulation()`` (the default configuration, insect at 4.4).
    time_interval : float
        Simulated seconds between UPDATE messages until a SIM or STATE changes it.
    grace : float
        Seconds a connecting client waits for the previous client's clean-up (its run
        stopped) before it is refused.

    Notes
    -----
    :meth:`handle` is the ``websockets.sync.server.serve`` handler. A SIM runs
    :meth:`Simulation.run` on a worker thread; everything that touches the simulation
    while it runs (parameter changes) is queued and executed by the worker between two
    steps, in its ``callback``, so the simulation is only ever used by one thread.
    """

    def __init__(self, simulation=None, time_interval: float = DEFAULT_TIME_INTERVAL, grace: float = CLIENT_GRACE) -> None:
        if simulation is None:
            from stickinsect.sim.simulation import Simulation

            simulation = Simulation()
        self.simulation = simulation
        self.time_interval = _seconds(time_interval, "time_interval", TIME_INTERVAL)
        self.grace = float(grace)
        #: Called (with no arguments) after the reply to EXIT has been sent.
        self.on_exit: Callable[[], None] | None = None
        self._lock = threading.Lock()  # guards the fields below and the idle simulation
        self._send_lock = threading.Lock()
        self._client_slot = threading.Lock()
        self._connection = None
        self._worker: threading.Thread | None = None
        self._running = False
        self._stop_requested = False
        self._pending: list[tuple[Callable[[], Any], Future]] = []
        self._latest = self._current()

    # ------------------------------------------------------------------ state
    @property
    def running(self) -> bool:
        """Whether a SIM is in progress."""
        return self._running

    def _current(self) -> tuple[float, np.ndarray]:
        """(time, thesis state) of the simulation, from the thread that owns it: any
        thread under the lock while idle, the worker during a run."""
        simulation = self.simulation
        return float(simulation.time), state_from_configuration(simulation.robot, simulation.q)

    def _snapshot(self) -> tuple[float, np.ndarray, bool]:
        """(time, state, running) now; while running, the last recorded sample's."""
        with self._lock:
            time, state = self._latest if self._running else self._current()
            return time, state, self._running

    def _call(self, function: Callable[[], Any]) -> Any:
        """``function()`` on the simulation: now if idle, else between two steps of the run."""
        with self._lock:
            if not self._running:
                return function()
            future: Future = Future()
            self._pending.append((function, future))
        return future.result()

    def _drain(self) -> None:
        """Execute the queued calls (the lock is held)."""
        pending, self._pending = self._pending, []
        for function, future in pending:
            try:
                future.set_result(function())
            except Exception as error:  # handed to the waiting request, which replies with it
                future.set_exception(error)

    def _apply(self, changes: dict[str, Any], time_interval: float | None) -> None:
        if changes:
            self.simulation.set_parameters(**changes)
        if time_interval is not None:
            self.time_interval = time_interval

    # ------------------------------------------------------------------ messages
    def _reply(self, tag: Any, command: Any, **fields: Any) -> dict[str, Any]:
        time, state, running = self._snapshot()
        reply = {"tag": tag, "command": command, "ok": True, "time": time, "state": state, "running": running}
        reply.update(fields)
        return reply

    def _error_reply(self, tag: Any, command: Any, error: Exception) -> dict[str, Any]:
        return self._reply(tag, command, ok=False, error={"type": type(error).__name__, "message": str(error)})

    def _parameters(self) -> dict[str, Any]:
        return {"parameters": self.simulation.config.to_dict(), "time_interval": self.time_interval}

    def handle_message(self, text: str | bytes) -> tuple[dict[str, Any], Callable[[], None] | None]:
        """The reply to one request, and what to do once it has been sent (or None).

        Every fault becomes an error reply (``ok: false``); the simulation is left as it
        was.
        """
        tag = command = None
        try:
            message = _decode(text)
            tag, command = message.get("tag"), message.get("command")  # echoed even when wrong
            _check(message)
            handler = getattr(self, f"_command_{command.lower()}")
            fields, after = handler(message)
            return self._reply(tag, command, **fields), after
        except StickInsectError as error:
            return self._error_reply(tag, command, error), None
        except Exception as error:  # a bug must not take the server down
            print(f"stickinsect serve: internal error on {_describe(text)}: {error!r}", file=sys.stderr, flush=True)
            return self._error_reply(tag, command, error), None

    def _command_exit(self, message: dict[str, Any]):
        self._end_run()
        return self._parameters(), self.on_exit

    def _command_reset(self, message: dict[str, Any]):
        self._require_idle("RESET")
        with self._lock:
            self.simulation.reset()
        self._record_pose()
        return self._parameters(), None

    def _command_stop(self, message: dict[str, Any]):
        if not self._running:
            raise ProtocolError("STOP without a run in progress; send SIM first")
        self._end_run()
        return self._parameters(), None

    def _command_state(self, message: dict[str, Any]):
        changes, time_interval = _settings(message)
        if "state" in message:
            self._require_idle("STATE with a state")
            self._pose(_state_vector(message["state"]), changes, time_interval)
        else:
            self._call(lambda: self._apply(changes, time_interval))
        return self._parameters(), None

    def _command_sim(self, message: dict[str, Any]):
        tag = message["tag"]
        self._require_idle("SIM")
        changes, time_interval = _settings(message)
        duration = _seconds(message["duration"], "duration", DURATION) if "duration" in message else None
        if "state" in message:
            self._pose(_state_vector(message["state"]), changes, time_interval)
        else:
            with self._lock:
                self._apply(changes, time_interval)
        duration = self.simulation.config.duration if duration is None else duration
        with self._lock:
            self._latest = self._current()
            self._running = True
            self._stop_requested = False
        return {"duration": duration, **self._parameters()}, lambda: self._start_run(tag, duration)

    def _require_idle(self, what: str) -> None:
        if self._running:
            raise ProtocolError(f"{what} while a run is in progress; send STOP first")

    def _pose(self, state: np.ndarray, changes: dict[str, Any], time_interval: float | None) -> None:
        """Pose the insect and apply the changes, all or nothing (idle only)."""
        simulation = self.simulation
        q = configuration_from_state(state)
        with self._lock:
            simulation.robot.compute_terms(q, np.zeros(simulation.robot.nv))  # a singular leg fails here
            self._apply(changes, time_interval)
            simulation.set_state(q)
        self._record_pose()

    def _record_pose(self) -> None:
        """Show a new pose (RESET, STATE) in the Rerun viewer, if one is attached."""
        recorder = self.simulation.recorder
        if recorder is not None:
            recorder.append(time=self.simulation.time, q=self.simulation.q)
            recorder.flush()

    # ------------------------------------------------------------------ the run
    def _start_run(self, tag: int, duration: float) -> None:
        if self._worker is not None:  # the previous run's worker, finishing its DONE
            self._worker.join()
        self._worker = threading.Thread(target=self._run, args=(tag, duration), name="stickinsect-sim", daemon=True)
        self._worker.start()

    def _run(self, tag: int, duration: float) -> None:
        """The worker: run, then push DONE."""
        simulation = self.simulation
        interval, tolerance = self.time_interval, 0.5 * simulation.config.dt
        next_update = simulation.time + interval

        def between_steps(simulation) -> None:
            nonlocal next_update
            with self._lock:
                if self._stop_requested:
                    simulation.stop()
                self._latest = self._current()
                self._drain()
                time, state = self._latest
            if time >= next_update - tolerance:
                self._push({"tag": tag, "command": "UPDATE", "time": time, "state": state, "running": True})
                while next_update <= time + tolerance:
                    next_update += interval

        done: dict[str, Any] = {"tag": tag, "command": "DONE", "ok": True}
        try:
            result = simulation.run(duration, callback=between_steps)
            done.update(fell=result.fell, fall_reason=result.fall_reason, metrics=result.metrics)
        except Exception as error:  # reported to the client in DONE
            done.update(ok=False, fell=False, fall_reason=None, error={"type": type(error).__name__, "message": str(error)})
        with self._lock:
            self._running = False
            done.update(stopped=self._stop_requested, running=False)
            self._drain()
            time, state = self._current()
        self._push({**done, "time": time, "state": state})

    def _end_run(self) -> None:
        """Stop the run in progress, if any, and wait for its end (DONE has been sent)."""
        with self._lock:
            self._stop_requested = True
            if self._worker is None:  # a SIM whose acknowledgement could not be sent
                self._running = False
        self.simulation.stop()
        worker = self._worker
        if worker is not None:
            worker.join()
            self._worker = None

    # ------------------------------------------------------------------ the connection
    def _send(self, connection, message: dict[str, Any]) -> None:
        with self._send_lock:
            connection.send(encode(message))

    def _push(self, message: dict[str, Any]) -> None:
        """Send a message the client did not ask for; dropped if it has gone."""
        from websockets.exceptions import ConnectionClosed

        connection = self._connection
        if connection is None:
            return
        try:
            self._send(connection, message)
        except ConnectionClosed:
            pass

    def handle(self, connection) -> None:
        """Serve one WebSocket connection (the ``websockets.sync.server.serve`` handler).

        A second client, while one is connected, gets an error reply (ProtocolError,
        tag null) and the connection is closed. When the client goes, its run is stopped;
        the simulation keeps its state for the next client.
        """
        from websockets.exceptions import ConnectionClosed
        from websockets.frames import CloseCode

        if not self._client_slot.acquire(timeout=self.grace):
            error = ProtocolError("another client is connected; this server serves one client at a time")
            try:
                self._send(connection, self._error_reply(None, None, error))
                connection.close(CloseCode.TRY_AGAIN_LATER, "one client at a time")
            except ConnectionClosed:
                pass
            return
        try:
            self._connection = connection
            for text in connection:
                reply, after = self.handle_message(text)
                self._send(connection, reply)
                if after is not None:
                    after()
                if reply["command"] == "EXIT" and reply["ok"]:
                    break
        except ConnectionClosed:
            pass
        finally:
            self._end_run()
            self._connection = None
            self._client_slot.release()


# --------------------------------------------------------------------------- serving
def _url(host: str, port: int) -> str:
    return f"ws://[{host}]:{port}" if ":" in host else f"ws://{host}:{port}"


def serve(
    host: str = DEFAULT_HOST,
    port: int = DEFAULT_PORT,
    *,
    save_path: str | Path | None = None,
    connect_url: str | None = None,
    time_interval: float = DEFAULT_TIME_INTERVAL,
) -> int:
    """Serve a simulation until EXIT (or Ctrl-C); returns the exit code, 0.

    Prints ``serving ws://HOST:PORT`` (the actual port when ``port`` is 0) as the first
    line on standard output once the server accepts connections.

    Parameters
    ----------
    host, port : str, int
        Where to listen; loopback only by default (see ``docs/server.md``, security).
    save_path : str or Path, optional
        Record every run to this ``.rrd`` file.
    connect_url : str, optional
        Stream every run to a Rerun viewer over gRPC, e.g.
        ``rerun+http://HOST:9876/proxy``.
    time_interval : float
        Initial simulated seconds between UPDATE messages.

    Raises
    ------
    InvalidInputError
        The address cannot be listened on (in use, unknown host, bad port).
    """
    from websockets.sync.server import serve as websocket_serve

    if not 0 <= port <= 65535:
        raise InvalidInputError(f"port must lie in 0..65535, got {port}")
    simulation_server = SimulationServer(time_interval=time_interval)
    simulation = simulation_server.simulation
    if save_path is not None or connect_url is not None:
        from stickinsect.sim.viz.recording import RerunRecorder

        simulation.recorder = RerunRecorder(
            simulation.robot, simulation.config.to_dict(), save_path=save_path, connect_url=connect_url,
            terrain=simulation.ground,
        )
    try:
        try:
            websocket_server = websocket_serve(simulation_server.handle, host, port)
        except OSError as error:
            raise InvalidInputError(f"cannot listen on {host}:{port}: {error}") from None
        with websocket_server:
            simulation_server.on_exit = lambda: threading.Thread(target=websocket_server.shutdown).start()
            print(f"serving {_url(host, websocket_server.socket.getsockname()[1])}", flush=True)
            try:
                websocket_server.serve_forever()
            except KeyboardInterrupt:
                pass
    finally:
        simulation_server._end_run()
        if simulation.recorder is not None:
            simulation.recorder.close()
    return 0


__all__ = [
    "COMMANDS",
    "DEFAULT_HOST",
    "DEFAULT_PORT",
    "DEFAULT_TIME_INTERVAL",
    "DURATION",
    "ProtocolError",
    "STATE_SIZE",
    "SimulationServer",
    "TABLE_FIELDS",
    "TIME_INTERVAL",
    "configuration_from_state",
    "encode",
    "serve",
    "state_from_configuration",
]

