"""Checked inputs and applied forces of the physics."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from stickinsect.sim.physics.inputs import body_wrench_force


def test_body_wrench_force_is_the_transposed_frame_jacobian(stick_insect, rng):
    """A force and torque on the body origin, in the world frame, map to v-space as
    J_origin^T [F; T] with Pinocchio's LOCAL_WORLD_ALIGNED Jacobian of the root joint."""
    robot, _ = stick_insect, stick_insect.initial_configuration()
    q = pin.randomConfiguration(robot.model, -np.ones(robot.nq), np.ones(robot.nq))
    force, torque = rng.normal(size=3), rng.normal(size=3)
    pin.computeJointJacobians(robot.model, robot.data, q)
    J = pin.getJointJacobian(robot.model, robot.data, 1, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    expected = J.T @ np.concatenate([force, torque])
    np.testing.assert_allclose(body_wrench_force(robot, q, force, torque), expected, atol=1e-12)
