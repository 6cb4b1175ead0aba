"""Loading the robots: the stick insect (:func:`load`) and example-robot-data's quadrupeds
(:func:`load_quadruped`); :mod:`stickinsect.insect` re-exports both."""

from pathlib import Path

from stickinsect.insect.parameters import InsectParameters
from stickinsect.insect.resources import QUADRUPEDS, example_robot_urdf
from stickinsect.insect.robot import LeggedRobot
from stickinsect.insect.stick_insect import StickInsect


def load(parameters: InsectParameters | None = None, urdf_path: str | Path | None = None) -> StickInsect:
    """The stick insect, loaded from ``urdf/stick_insect.urdf`` into Pinocchio.

    The 24-DOF model of Table 3.1 on a free-flyer root: ``q`` is the body's position in the
    inertial frame (m), its orientation as a quaternion and the 18 joint angles (rad, three
    per leg, legs L1 L2 L3 R1 R2 R3), so nq = 25 and nv = 24 (the body's linear and angular
    velocity in the body frame, then the joint rates); SI units throughout (``docs/model.md``).

    Parameters
    ----------
    parameters : InsectParameters, optional
        The parameters (SI units) the URDF was generated from; they also give the closed-form
        inverse kinematics (Appendix A) and the nominal stance (4.4). Default (None):
        :data:`~stickinsect.insect.parameters.DEFAULT_PARAMETERS`, Table 3.1.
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


__all__ = ["load", "load_quadruped"]
