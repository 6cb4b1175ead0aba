"""The stick insect: :class:`LeggedRobot` on ``urdf/stick_insect.urdf`` plus its own kinematics."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import numpy.typing as npt

from stickinsect.insect.kinematics import leg_inverse_kinematics, rotation_zyx
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, InsectParameters
from stickinsect.insect.resources import stick_insect_urdf
from stickinsect.insect.robot import LeggedRobot


def configuration_from_pose(
    position: npt.ArrayLike, yaw: float, pitch: float, roll: float, joint_angles: npt.ArrayLike
) -> np.ndarray:
    """A Pinocchio configuration from the thesis's coordinates q1..q24.

    ``position`` is (q1, q2, q3), the angles are the ZYX Euler angles (q4, q5, q6) of
    (A.1), and ``joint_angles`` the 18 leg angles in leg order, three per leg.
    """
    import pinocchio as pin

    quaternion = pin.Quaternion(rotation_zyx(yaw, pitch, roll))
    quaternion.normalize()
    return np.concatenate([np.asarray(position, float), quaternion.coeffs(), np.asarray(joint_angles, float).ravel()])


class StickInsect(LeggedRobot):
    """The 24-DOF stick insect of Marvin (1992), Table 3.1.

    Parameters
    ----------
    parameters : InsectParameters, optional
        The parameters the URDF was generated from (used for the closed-form inverse
        kinematics and the nominal stance); default (None): ``DEFAULT_PARAMETERS``, Table 3.1.
    urdf_path : Path, optional
        Defaults to the packaged ``urdf/stick_insect.urdf``.
    """

    def __init__(
        self,
        parameters: InsectParameters | None = None,
        urdf_path: str | Path | None = None,
        singular_tolerance: float = 1e-5,
    ) -> None:
        super().__init__(
            urdf_path if urdf_path is not None else stick_insect_urdf(),
            foot_frames=[f"{name}_foot" for name in LEG_NAMES],
            leg_names=LEG_NAMES,
            singular_tolerance=singular_tolerance,
        )
        self.parameters = DEFAULT_PARAMETERS if parameters is None else parameters

    def inverse_kinematics(
        self, leg: int | str, foot_position_body: npt.ArrayLike, check_limits: bool = True
    ) -> np.ndarray:
        """Joint angles of one leg for a foot position in body coordinates (see
        :func:`insect.kinematics.leg_inverse_kinematics`)."""
        return leg_inverse_kinematics(self.parameters, leg, foot_position_body, check_limits)

    def configuration_for_feet(self, foot_positions_body: npt.ArrayLike, body_height: float) -> np.ndarray:
        """A level configuration with the body at ``body_height`` and feet where asked."""
        feet = np.asarray(foot_positions_body, dtype=float).reshape(len(LEG_NAMES), 3)
        angles = [self.inverse_kinematics(leg, feet[leg]) for leg in range(len(LEG_NAMES))]
        return configuration_from_pose([0.0, 0.0, body_height], 0.0, 0.0, 0.0, angles)

    def initial_configuration(self) -> np.ndarray:
        """The thesis's initial condition (4.4): body level at H_B, every foot W out from
        its attachment point, level with it in the walking direction, on the ground."""
        feet = [self.parameters.nominal_foot_position(leg) for leg in range(len(LEG_NAMES))]
        return self.configuration_for_feet(feet, self.parameters.body_height)
