"""The messages of the simulation server's protocol (4.3.2, Tables 4.1-4.3): the
commands and fields a request may carry, their checks, and strict JSON.

A configuration field in ``parameters`` is checked by its schema
(:meth:`~stickinsect.insect.schema.Setting.coerce`, tuples as JSON lists); a value of the
wrong JSON type is a :class:`ProtocolError`, one out of its range an
:class:`~stickinsect.insect.errors.InvalidInputError` that names the field, the value and
the limit. ``docs/server.md`` is the reference.
"""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, StickInsectError
from stickinsect.insect.schema import Setting
from stickinsect.insect.stick_insect import configuration_from_pose
from stickinsect.sim.config import field_settings

COMMANDS = ("EXIT", "RESET", "SIM", "STOP", "STATE")
#: Simulated seconds between UPDATE messages unless a SIM or STATE sets ``time_interval``.
DEFAULT_TIME_INTERVAL = 0.05
#: The ``time_interval`` of SIM and STATE, a setting of the server itself.
TIME_INTERVAL = Setting(float, "simulated seconds between UPDATE messages", unit="s", minimum=0.0,
                        exclusive_minimum=True)
#: The ``duration`` of a SIM (the configuration's ``duration`` when it is not given).
DURATION = Setting(float, "simulated seconds a SIM runs for", unit="s", minimum=0.0, exclusive_minimum=True)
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
def describe(value: Any) -> str:
    """A value as it appeared in the message, for error messages."""
    try:
        text = json.dumps(value)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def number(value: Any, name: str) -> float:
    """A finite JSON number as a float (booleans are not numbers)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProtocolError(f"{name} must be a number, got {describe(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise NonFiniteError(f"{name} must be finite, got {number}")
    return number


def seconds(value: Any, name: str, setting: Setting) -> float:
    """A ``time_interval`` or ``duration``: a JSON number, checked by its :class:`Setting`."""
    return setting.check(name, number(value, name))


#: The JSON types a configuration field of each schema kind accepts (a whole number is
#: also a float, a list is a tuple); any other type is a :class:`ProtocolError`.
_JSON_TYPES: dict[type, tuple[tuple[type, ...], str]] = {
    bool: ((bool,), "true or false"),
    int: ((int,), "a whole number"),
    float: ((int, float), "a number"),
    str: ((str,), "a string"),
    tuple: ((list,), "a list of numbers"),
}


def parameter(name: str, value: Any) -> Any:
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
        raise ProtocolError(f"parameter {name} must be {expected}, got {describe(value)}")
    try:
        return setting.coerce(name, value)
    except OverflowError:  # a whole number too large for a float
        raise NonFiniteError(f"{name} must be finite, got {describe(value)}") from None


def state_vector(value: Any) -> np.ndarray:
    """The 24 thesis coordinates of a message's ``state``."""
    if not isinstance(value, list):
        raise ProtocolError(f"state must be a list of {STATE_SIZE} numbers, got {describe(value)}")
    if len(value) != STATE_SIZE:
        raise InvalidInputError(
            f"state must hold {STATE_SIZE} numbers (x, y, z, yaw, pitch, roll, 18 joint angles), got {len(value)}"
        )
    return np.array([number(item, f"state[{k}]") for k, item in enumerate(value)])


def configuration_from_state(state) -> np.ndarray:
    """Pinocchio's configuration (25,) of the 24 thesis coordinates."""
    state = np.asarray(state, dtype=float)
    return configuration_from_pose(state[0:3], state[3], state[4], state[5], state[6:])


def state_from_configuration(robot, q) -> np.ndarray:
    """The 24 thesis coordinates of a configuration: position, ZYX angles, joints."""
    q = np.asarray(q, dtype=float)
    return np.concatenate([q[0:3], robot.body_euler_angles(q), q[7:]])


def jsonable(value: Any) -> Any:
    """Plain JSON values: numpy to Python, non-finite floats to null."""
    if isinstance(value, dict):
        return {str(key): jsonable(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [jsonable(item) for item in value]
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def encode(message: dict[str, Any]) -> str:
    """A message as strict JSON text (no NaN or Infinity, which browsers reject)."""
    return json.dumps(jsonable(message), allow_nan=False)


def decode(text: str | bytes) -> dict[str, Any]:
    """A request's JSON object."""
    if not isinstance(text, str):
        raise ProtocolError("messages must be JSON text frames, got a binary frame")
    try:
        message = json.loads(text)
    except json.JSONDecodeError as error:
        raise ProtocolError(f"message is not JSON: {error}") from None
    if not isinstance(message, dict):
        raise ProtocolError(f"a message must be a JSON object, got {describe(message)}")
    return message


def check_request(message: dict[str, Any]) -> None:
    """A request has an integer tag, a known command and only the fields it takes."""
    tag = message.get("tag")
    if isinstance(tag, bool) or not isinstance(tag, int):
        raise ProtocolError(f"tag must be a whole number (the command's sequence number), got {describe(tag)}")
    command = message.get("command")
    if command not in COMMANDS:
        raise ProtocolError(f"command must be one of {list(COMMANDS)}, got {describe(command)}")
    unknown = sorted(set(message) - set(_FIELDS[command]))
    if unknown:
        raise ProtocolError(f"{command} does not take the field(s) {unknown}; it takes {list(_FIELDS[command])}")


def requested_changes(message: dict[str, Any]) -> tuple[dict[str, Any], float | None]:
    """The configuration changes and the ``time_interval`` a SIM or STATE asks for."""
    parameters = message.get("parameters", {})
    if not isinstance(parameters, dict):
        raise ProtocolError(f"parameters must be an object of name: value, got {describe(parameters)}")
    changes = {name: parameter(name, value) for name, value in parameters.items()}
    time_interval = None
    for field, name in TABLE_FIELDS.items():
        if field not in message:
            continue
        if name is None:
            time_interval = seconds(message[field], field, TIME_INTERVAL)
            continue
        if name in changes:
            raise ProtocolError(f"{field} and parameters.{name} both given; give one")
        changes[name] = parameter(name, message[field])
    return changes, time_interval


__all__ = [
    "COMMANDS",
    "DEFAULT_TIME_INTERVAL",
    "DURATION",
    "ProtocolError",
    "STATE_SIZE",
    "TABLE_FIELDS",
    "TIME_INTERVAL",
    "check_request",
    "configuration_from_state",
    "decode",
    "describe",
    "encode",
    "number",
    "parameter",
    "seconds",
    "requested_changes",
    "state_from_configuration",
    "state_vector",
]
