"""The body: parameters, URDF, Pinocchio model, kinematics and dynamics terms.

``insect.load()`` returns the stick insect (:class:`StickInsect`), ``insect.load_quadruped()``
an example-robot-data quadruped through the same :class:`LeggedRobot` machinery.
"""

from __future__ import annotations

from pathlib import Path

from stickinsect.insect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
    SolverError,
    StickInsectError,
    TheoremWarning,
    UnreachableTargetError,
)
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, InsectParameters, Segment
from stickinsect.insect.resources import QUADRUPEDS, example_robot_urdf, stick_insect_urdf
from stickinsect.insect.robot import LeggedRobot, ModelTerms, zyx_euler_angles, zyx_euler_rates
from stickinsect.insect.stick_insect import StickInsect, configuration_from_pose

__all__ = [
    "DEFAULT_PARAMETERS",
    "LEG_NAMES",
    "InsectParameters",
    "InvalidInputError",
    "LeggedRobot",
    "ModelFileError",
    "ModelTerms",
    "NonFiniteError",
    "Segment",
    "SingularJacobianError",
    "SolverError",
    "StickInsect",
    "StickInsectError",
    "TheoremWarning",
    "UnreachableTargetError",
    "configuration_from_pose",
    "load",
    "load_quadruped",
    "stick_insect_urdf",
    "zyx_euler_angles",
    "zyx_euler_rates",
]


def load(
    parameters: InsectParameters = DEFAULT_PARAMETERS, urdf_path: str | Path | None = None
) -> StickInsect:
    """The stick insect, loaded from ``urdf/stick_insect.urdf`` into Pinocchio."""
    return StickInsect(parameters, urdf_path)


def load_quadruped(name: str = "solo12") -> LeggedRobot:
    """An example-robot-data quadruped (``"solo12"`` or ``"anymal"``) with its four feet."""
    path = example_robot_urdf(name)
    feet = QUADRUPEDS[name][1]
    return LeggedRobot(path, feet, leg_names=("FL", "FR", "HL", "HR"))
