"""The core's model terms equal the reference's (insect.robot.ModelTerms) bit for bit: both
call the same Pinocchio algorithms in the same order."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.sim.core import _core


@pytest.fixture(scope="module")
def core_robot(stick_insect):
    return _core.Robot(
        str(stick_insect.urdf_path), list(stick_insect.foot_frame_names), stick_insect.singular_tolerance
    )


def _state(robot, rng):
    q = robot.initial_configuration()
    q[7:] += rng.uniform(-0.2, 0.2, robot.nv - 6)
    q[:3] += rng.uniform(-1e-3, 1e-3, 3)
    quaternion = rng.normal(size=4)
    q[3:7] = quaternion / np.linalg.norm(quaternion)
    return q, rng.normal(size=robot.nv)


def test_terms_equal_the_reference(stick_insect, core_robot, rng):
    for _ in range(5):
        q, v = _state(stick_insect, rng)
        reference = stick_insect.compute_terms(q, v)
        core = core_robot.compute_terms(q, v)
        for name in (
            "M",
            "nonlinear_effects",
            "gravity",
            "body_rotation",
            "body_position",
            "foot_positions",
            "foot_drift",
            "centre_of_mass",
        ):
            np.testing.assert_array_equal(core[name], getattr(reference, name), err_msg=name)
        np.testing.assert_array_equal(core["foot_jacobians"], reference.foot_jacobians.reshape(-1, stick_insect.nv))
        np.testing.assert_array_equal(np.array(core["leg_jacobians"]), reference.leg_jacobians)
        # Products (J v, (p - p_B) R): Eigen's and numpy's sums may round differently in the last place.
        for name in ("foot_velocities", "foot_positions_body"):
            np.testing.assert_allclose(core[name], getattr(reference, name), rtol=1e-14, atol=1e-16, err_msg=name)


def test_robot_constants(stick_insect, core_robot):
    assert core_robot.nq == stick_insect.nq and core_robot.nv == stick_insect.nv
    assert core_robot.n_feet == stick_insect.n_feet
    assert core_robot.total_mass == stick_insect.total_mass
    assert core_robot.body_mass == stick_insect.body_mass
    np.testing.assert_array_equal(core_robot.attachment_points, stick_insect.attachment_points)


def test_integrate_keeps_the_quaternion_unit(stick_insect, core_robot, rng):
    import pinocchio as pin

    q, v = _state(stick_insect, rng)
    np.testing.assert_array_equal(core_robot.integrate(q, 1e-4 * v), pin.integrate(stick_insect.model, q, 1e-4 * v))


def test_missing_foot_frame_is_refused(stick_insect):
    with pytest.raises(ValueError, match="nowhere"):
        _core.Robot(str(stick_insect.urdf_path), ["nowhere"])
