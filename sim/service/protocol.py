"""The messages of the simulation server's protocol (4.3.2, Tables 4.1-4.3): the
commands and fields a request may carry, their checks, and strict JSON.

A configuration field in ``parameters`` is checked by its schema
(:meth:`~stickinsect.schema.Setting.coerce`, tuples as JSON lists); a value of the
wrong JSON type is a :class:`ProtocolError`, one out of its range an
:class:`~stickinsect.errors.InvalidInputError` that names the field, the value and
the limit. ``docs/server.md`` is the reference.
"""

from __future__ import annotations

import json
import math
import re
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import (
    InvalidInputError,
    NonFiniteError,
    SingularJacobianError,
    SolverError,
    StickInsectError,
    UnreachableTargetError,
)
from stickinsect.insect.stick_insect import configuration_from_pose
from stickinsect.schema import Setting
from stickinsect.sim.config import field_settings
from stickinsect.sim.output_files import strict_json
from stickinsect.sim.service.data_files import DataDirectory, served_terrain

if TYPE_CHECKING:  # annotations only
    from stickinsect.insect.robot import LeggedRobot

COMMANDS = ("EXIT", "RESET", "SIM", "STOP", "STATE")

#: Simulated seconds between UPDATE messages unless a SIM or STATE sets ``time_interval``.
DEFAULT_TIME_INTERVAL = 0.05
#: The ``time_interval`` of SIM and STATE, a setting of the server itself; it must also be
#: at least the run's ``dt`` (:meth:`~stickinsect.sim.config.SimulationConfig.check_interval`).
TIME_INTERVAL = Setting(
    float,
    "simulated seconds between UPDATE messages (at least dt)",
    unit="s",
    minimum=0.0,
    exclusive_minimum=True,
    maximum=field_settings()["duration"].maximum,
)
#: The longest SIM the server runs (s): the run's history is held in memory, about
#: 40 kB per simulated second, so an hour is about 140 MB. The configuration's own
#: ``duration`` maximum, when it declares one, is the limit instead.
MAX_DURATION = field_settings()["duration"].maximum or 3600.0
#: The ``duration`` of a SIM (the configuration's ``duration`` when it is not given).
DURATION = Setting(
    float, "simulated seconds a SIM runs for", unit="s", minimum=0.0, exclusive_minimum=True, maximum=MAX_DURATION
)
#: The longest request, in characters; a longer one is a :class:`ProtocolError`.
#: (``websockets`` closes the connection, code 1009, on a frame over :data:`MAX_FRAME_BYTES`.)
MAX_MESSAGE_CHARS = 65536
#: The largest frame ``websockets`` reads at all (its default, 1 MiB).
MAX_FRAME_BYTES = 2**20
#: The deepest nesting of objects and lists a request may have (the deepest valid one is
#: ``{"parameters": {"qp_wrench_weights": [...]}}``, 3).
MAX_NESTING = 8
#: Tags are whole numbers of magnitude below 2**53 (exact in a JavaScript number).
MAX_TAG = 2**53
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
    """A message breaks the protocol: not JSON, too long or too deeply nested, not an
    object, an unknown command or field, a value of the wrong JSON type, or a command in
    the wrong order."""


#: The ``error.type`` a client can receive, most specific first (``docs/server.md``);
#: any other exception is reported as ``InternalError`` with a message that hides it.
ERROR_TYPES: tuple[type[Exception], ...] = (
    ProtocolError,
    NonFiniteError,
    InvalidInputError,
    SingularJacobianError,
    UnreachableTargetError,
    SolverError,
)
#: The ``error.type`` of any exception not in :data:`ERROR_TYPES` (its message hidden).
INTERNAL_ERROR = "InternalError"


def error_fields(error: Exception) -> dict[str, str]:
    """The ``error`` object of a reply or DONE: the nearest documented type and its message."""
    for kind in ERROR_TYPES:
        if isinstance(error, kind):
            return {"type": kind.__name__, "message": str(error)}
    return {"type": INTERNAL_ERROR, "message": "the server failed on this request (its log has the details)"}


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
    (:meth:`~stickinsect.schema.Setting.coerce`)."""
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


def configuration_from_state(state: npt.ArrayLike) -> np.ndarray:
    """Pinocchio's configuration (25,) of the 24 thesis coordinates."""
    state = np.asarray(state, dtype=float)
    return configuration_from_pose(state[0:3], state[3], state[4], state[5], state[6:])


def state_from_configuration(robot: LeggedRobot, q: npt.ArrayLike) -> np.ndarray:
    """The 24 thesis coordinates of a configuration: position, ZYX angles, joints.

    A configuration that is not finite (a run that ended "state not finite") gives NaN angles,
    which the replies carry as nulls, rather than an error: the server must still answer.
    """
    q = np.asarray(q, dtype=float)
    euler = robot.body_euler_angles(q) if np.isfinite(q).all() else np.full(3, np.nan)
    return np.concatenate([q[0:3], euler, q[7:]])


def encode(message: dict[str, Any]) -> str:
    """A message as strict JSON text (no NaN or Infinity, which browsers reject)."""
    return strict_json(message)


_STRINGS = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)
_NOT_BRACKETS = re.compile(r"[^\[\]{}]+")


def nesting_depth(text: str) -> int:
    """How deeply the objects and lists of JSON text nest (brackets inside strings do not
    count), found without parsing it."""
    depth = deepest = 0
    for bracket in _NOT_BRACKETS.sub("", _STRINGS.sub('""', text)):
        depth += 1 if bracket in "[{" else -1
        deepest = max(deepest, depth)
    return deepest


def non_finite_path(value: Any, path: str = "") -> tuple[str, float] | None:
    """Where a decoded message holds NaN or an infinity (``NaN``, ``Infinity``, ``1e999``
    in its text), and the value; None if it holds none."""
    if isinstance(value, float) and not math.isfinite(value):
        return path, value
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    for key, item in items:
        found = non_finite_path(item, f"{path}.{key}".lstrip(".") if isinstance(key, str) else f"{path}[{key}]")
        if found is not None:
            return found
    return None


def describe_text(text: str) -> str:
    """Raw text for an error message, cut to 80 characters."""
    return text if len(text) <= 80 else text[:77] + "..."


def decode(text: str | bytes) -> dict[str, Any]:
    """A request's JSON object (integers of at most 4,300 digits), at most
    :data:`MAX_MESSAGE_CHARS` long and :data:`MAX_NESTING` deep. ``NaN`` and infinities
    are read, so that the reply can echo the tag, and refused by :func:`check_request`."""
    if not isinstance(text, str):
        raise ProtocolError("messages must be JSON text frames, got a binary frame")
    if len(text) > MAX_MESSAGE_CHARS:
        raise ProtocolError(f"message is {len(text)} characters long; the limit is {MAX_MESSAGE_CHARS}")
    depth = nesting_depth(text)
    if depth > MAX_NESTING:
        raise ProtocolError(f"message nests {depth} objects or lists deep; the limit is {MAX_NESTING}")
    try:
        message = json.loads(text)
    except ValueError as error:  # not JSON, or an integer over Python's 4,300 digits
        raise ProtocolError(f"message is not JSON: {describe_text(str(error))}") from None
    if not isinstance(message, dict):
        raise ProtocolError(f"a message must be a JSON object, got {describe(message)}")
    return message


def check_request(message: dict[str, Any]) -> None:
    """A request has an integer tag, a known command, only the fields it takes, and only
    finite numbers (strict JSON)."""
    tag = message.get("tag")
    if isinstance(tag, bool) or not isinstance(tag, int) or abs(tag) >= MAX_TAG:
        raise ProtocolError(
            f"tag must be a whole number of magnitude below 2**53 (the command's sequence number), got {describe(tag)}"
        )
    command = message.get("command")
    if command not in COMMANDS:
        raise ProtocolError(f"command must be one of {list(COMMANDS)}, got {describe(command)}")
    unknown = sorted(set(message) - set(_FIELDS[command]))
    if unknown:
        raise ProtocolError(f"{command} does not take the field(s) {unknown}; it takes {list(_FIELDS[command])}")
    found = non_finite_path(message)
    if found is not None:
        raise ProtocolError(f"{found[0]} must be finite, got {found[1]} (strict JSON has no NaN or Infinity)")


def requested_changes(
    message: dict[str, Any], data_directory: DataDirectory | None = None
) -> tuple[dict[str, Any], float | None]:
    """The configuration changes and the ``time_interval`` a SIM or STATE asks for; a
    ``heightfield`` terrain's file is resolved in ``data_directory``
    (:func:`~stickinsect.sim.service.data_files.served_terrain`)."""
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
    if "terrain" in changes:
        changes["terrain"] = served_terrain(changes["terrain"], data_directory)
    return changes, time_interval


__all__ = [
    "COMMANDS",
    "DEFAULT_TIME_INTERVAL",
    "DURATION",
    "ERROR_TYPES",
    "INTERNAL_ERROR",
    "MAX_DURATION",
    "MAX_FRAME_BYTES",
    "MAX_MESSAGE_CHARS",
    "MAX_NESTING",
    "MAX_TAG",
    "ProtocolError",
    "STATE_SIZE",
    "TABLE_FIELDS",
    "TIME_INTERVAL",
    "check_request",
    "configuration_from_state",
    "decode",
    "describe",
    "describe_text",
    "encode",
    "error_fields",
    "number",
    "parameter",
    "seconds",
    "requested_changes",
    "state_from_configuration",
    "state_vector",
    "nesting_depth",
    "non_finite_path",
]
