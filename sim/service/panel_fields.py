"""What the control panel shows, as data: the 24 degrees of freedom of its Legs panel and
the numeric fields of its Control Settings, with their ranges from the model and from the
configuration schema (the widgets are :mod:`stickinsect.sim.service.panel`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from stickinsect.errors import InvalidInputError
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, SEGMENT_NAMES, InsectParameters
from stickinsect.schema import Setting
from stickinsect.sim.config import SimulationConfig, field_setting
from stickinsect.sim.service.protocol import DEFAULT_TIME_INTERVAL, DURATION, TABLE_FIELDS, TIME_INTERVAL


# --------------------------------------------------------------------------- Legs
@dataclass(frozen=True)
class DegreeOfFreedom:
    """One coordinate of the 24-number state, as a Legs slider shows it.

    Attributes
    ----------
    index : int
        Position in the state vector (0..23).
    label : str
        Slider label, e.g. ``"body z"`` or ``"L2 femur"``.
    unit : str
        ``"mm"`` for the body's position, ``"deg"`` for every angle.
    lower, upper : float
        Slider range in SI units (m or rad).
    """

    index: int
    label: str
    unit: str
    lower: float
    upper: float

    @property
    def scale(self) -> float:
        """Slider units per SI unit: 1000 (mm per m) or 180/pi (deg per rad)."""
        return 1.0e3 if self.unit == "mm" else math.degrees(1.0)


#: Slider ranges of the body's six coordinates (SI): a walk of 10 s at full speed covers
#: 0.48 m; the legs (12.3 + 11.6 mm) cannot lift the body higher than 24 mm; pitch and
#: roll stop short of the ZYX angles' singularity at +-90 deg.
BODY_RANGES: tuple[tuple[str, str, float, float], ...] = (
    ("body x", "mm", -0.5, 0.5),
    ("body y", "mm", -0.5, 0.5),
    ("body z", "mm", 0.0, 0.025),
    ("yaw", "deg", -math.pi, math.pi),
    ("pitch", "deg", -math.radians(60.0), math.radians(60.0)),
    ("roll", "deg", -math.radians(60.0), math.radians(60.0)),
)


def degrees_of_freedom(parameters: InsectParameters = DEFAULT_PARAMETERS) -> tuple[DegreeOfFreedom, ...]:
    """The 24 degrees of freedom in state order, the joints' ranges from their limits.

    Parameters
    ----------
    parameters : InsectParameters
        Source of the joint limits (``joint_lower``, ``joint_upper``), the same for
        every leg, as in the URDF.

    Returns
    -------
    tuple of DegreeOfFreedom
        Body x, y, z, yaw, pitch, roll, then coxa, femur and tibia joints of L1, L2,
        L3, R1, R2, R3.
    """
    body = [DegreeOfFreedom(k, label, unit, lower, upper) for k, (label, unit, lower, upper) in enumerate(BODY_RANGES)]
    joints = [
        DegreeOfFreedom(
            len(BODY_RANGES) + 3 * leg + joint,
            f"{leg_name} {segment}",
            "deg",
            parameters.joint_lower[joint],
            parameters.joint_upper[joint],
        )
        for leg, leg_name in enumerate(LEG_NAMES)
        for joint, segment in enumerate(SEGMENT_NAMES)
    ]
    return tuple(body + joints)


# --------------------------------------------------------------- Control Settings
@dataclass(frozen=True)
class PanelSetting:
    """One numeric field of the Control Settings panel, read from the configuration
    schema or the server's constants.

    Attributes
    ----------
    name : str
        The client's keyword (``SimulationClient.sim`` / ``state``): a Table 4.1 name
        (``time_step``, ``time_interval``) or a configuration field, or ``duration``.
    label : str
        Field label, with the unit.
    default : float
        Initial value.
    schema : stickinsect.schema.Setting
        The field's declaration: its range, unit and help; a value it refuses is shown
        in the status line and never sent.
    live : bool
        Sent with STATE as soon as it changes (a controller parameter, which acts from
        the next step, even during a run); otherwise sent with the next SIM.
    """

    name: str
    label: str
    default: float
    schema: Setting
    live: bool

    def check(self, value: float) -> None:
        """Raise :class:`InvalidInputError` (naming the value and the limit) unless the
        schema allows ``value``."""
        self.schema.check(self.name, value)


def default_settings() -> tuple[PanelSetting, ...]:
    """The numeric settings: the configuration's fields by their server names
    (:data:`~stickinsect.sim.service.protocol.TABLE_FIELDS`), with the defaults of
    :class:`SimulationConfig`; the update interval with the server's
    :data:`~stickinsect.sim.service.protocol.TIME_INTERVAL`; the duration of a SIM."""
    defaults = SimulationConfig().to_dict()

    def field(name: str, live: bool) -> PanelSetting:
        config_name = TABLE_FIELDS[name]
        if config_name is None:  # a setting of the server itself, which the callers below do not pass
            raise InvalidInputError(f"{name!r} sets no configuration field")
        schema = field_setting(config_name)
        return PanelSetting(name, _label(name, schema), defaults[config_name], schema, live)

    return (
        field("r", live=True),
        field("leg_kp", live=True),
        field("leg_kd", live=True),
        field("time_step", live=False),
        PanelSetting(
            "time_interval", _label("update every", TIME_INTERVAL), DEFAULT_TIME_INTERVAL, TIME_INTERVAL, live=False
        ),
        PanelSetting("duration", _label("duration", DURATION), defaults["duration"], DURATION, live=False),
    )


def _label(name: str, schema: Setting) -> str:
    text = name.replace("_", " ")
    return f"{text} ({schema.unit})" if schema.unit else text


__all__ = ["BODY_RANGES", "DegreeOfFreedom", "PanelSetting", "default_settings", "degrees_of_freedom"]
