"""The mechanical energy of the robot, the quantity the integrators' energy tests follow."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from stickinsect.insect.robot import LeggedRobot


def mechanical_energy(robot: LeggedRobot, q: np.ndarray, v: np.ndarray) -> float:
    """Kinetic plus gravitational potential energy (J), ``1/2 v^T M v + sum m g z_c``."""
    model, data = robot.model, robot.data
    kinetic = pin.computeKineticEnergy(model, data, q, v)
    potential = pin.computePotentialEnergy(model, data, q)
    return float(kinetic + potential)
