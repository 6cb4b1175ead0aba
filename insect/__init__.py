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


def load(parameters: InsectParameters = DEFAULT_PARAMETERS, urdf_path: str | Path | None = None) -> StickInsect:
    """The stick insect, loaded from ``urdf/stick_insect.urdf`` into Pinocchio.

    The 24-DOF model of Table 3.1 on a free-flyer root: ``q`` is the body's position in the
    inertial frame (m), its orientation as a quaternion and the 18 joint angles (rad, three
    per leg, legs L1 L2 L3 R1 R2 R3), so nq = 25 and nv = 24 (the body's linear and angular
    velocity in the body frame, then the joint rates); SI units throughout (``docs/model.md``).

    Parameters
    ----------
    parameters : InsectParameters
        The parameters (SI units) the URDF was generated from; they also give the closed-form
        inverse kinematics (Appendix A) and the nominal stance (4.4). Default: Table 3.1.
    urdf_path : str or Path, optional
        Another URDF of the same insect; default: the packaged ``urdf/stick_insect.urdf``.

    Returns
    -------
    StickInsect
        The model, with Pinocchio's terms (M, the nonlinear effects, G, the feet's Jacobians)
        and the thesis's cartesian coordinates (3.2.1).

    Raises
    ------
    ModelFileError
        If the URDF is missing or Pinocchio cannot parse it.
    """
    return StickInsect(parameters, urdf_path)


def load_quadruped(name: str = "solo12") -> LeggedRobot:
    """An example-robot-data quadruped (``"solo12"`` or ``"anymal"``) with its four feet.

    The same cartesian-coordinate machinery as the insect's (3.2.1) on a robot with four point
    feet on 3-joint legs, legs in the order FL, FR, HL, HR; SI units, inertial frame z up.

    Parameters
    ----------
    name : str
        ``"solo12"`` or ``"anymal"``: a URDF shipped by the example-robot-data package.

    Raises
    ------
    ModelFileError
        If the robot is unknown or example-robot-data's files cannot be found.
    """
    path = example_robot_urdf(name)
    feet = QUADRUPEDS[name][1]
    return LeggedRobot(path, feet, leg_names=("FL", "FR", "HL", "HR"))
