"""The body: parameters, URDF, Pinocchio model, kinematics and dynamics terms.

``insect.load()`` returns the stick insect (:class:`StickInsect`), ``insect.load_quadruped()``
an example-robot-data quadruped through the same :class:`LeggedRobot` machinery.
"""

from stickinsect.errors import (
    InvalidInputError,
    ModelFileError,
    NonFiniteError,
    SingularJacobianError,
    SolverError,
    StickInsectError,
    TheoremWarning,
    UnreachableTargetError,
)
from stickinsect.insect.loading import load, load_quadruped
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, InsectParameters, Segment
from stickinsect.insect.resources import stick_insect_urdf
from stickinsect.insect.robot import LeggedRobot, ModelTerms, zyx_euler_angles, zyx_euler_rates
from stickinsect.insect.stick_insect import StickInsect, configuration_from_pose

if not __name__.startswith("stickinsect."):  # Python started in the checkout's root
    from stickinsect.insect.checkout import bare_import_error

    raise bare_import_error(__name__)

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
