"""Force distribution (4.7): the SVD reference against the QP, and the torques of (4.11)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import stickinsect.insect as insect
from stickinsect.control.forces import (
    QPForceDistributor,
    QPSettings,
    distribute_qp,
    distribute_qp_detailed,
    distribute_svd,
    distribute_svd_detailed,
    torques_from_forces,
    wrench_of_forces,
    wrench_residual,
)
from stickinsect.errors import InvalidInputError, NonFiniteError, SolverError
from stickinsect.sim.physics.reference import pinocchio_contacts

ROBOT = insect.load()
TERMS = ROBOT.compute_terms(ROBOT.initial_configuration(), np.zeros(ROBOT.nv))
NOMINAL_FEET = TERMS.foot_positions_body
WEIGHT = ROBOT.total_mass * ROBOT.gravity_magnitude
GRAVITY_WRENCH = TERMS.gravity[:6].copy()
EPS = QPSettings().force_regularisation
#: QP vs SVD where the SVD answer needs no leg dropped: |f_qp - f_svd| <= AGREEMENT * |w|.
#: The QP's regularisation eps = 1e-5 biases the minimum-norm answer by about eps / sigma^2
#: of the scaled (4.7) (measured <= 3e-5 of the weight); OSQP's tolerance is 1e-7.
AGREEMENT = 2e-4
HYPOTHESIS = settings(max_examples=40, derandomize=True, deadline=None)


@st.composite
def stances(draw, min_feet=1):
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    feet = NOMINAL_FEET + rng.uniform([-6e-3, -3e-3, -2e-3], [6e-3, 3e-3, 2e-3], size=(6, 3))
    contact = rng.random(6) < 0.6
    while contact.sum() < min_feet:
        contact[rng.integers(6)] = True
    wrench = np.concatenate(
        [
            WEIGHT * np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.5, 1.5)]),
            WEIGHT * rng.uniform(-5e-3, 5e-3, 3),
        ]
    )
    return feet, contact, wrench


def _scale(wrench):
    return max(np.abs(wrench[:3]).max(), np.abs(wrench[3:]).max() / 0.02)


def test_wrench_of_forces_is_4_7():
    rng = np.random.default_rng(0)
    forces = rng.normal(size=(6, 3))
    assert np.allclose(
        wrench_of_forces(NOMINAL_FEET, forces), np.concatenate([forces.sum(0), np.cross(NOMINAL_FEET, forces).sum(0)])
    )


def test_svd_is_exact_minimum_norm_with_all_feet():
    forces = distribute_svd(NOMINAL_FEET, np.ones(6, bool), GRAVITY_WRENCH)
    assert np.allclose(wrench_of_forces(NOMINAL_FEET, forces), GRAVITY_WRENCH, atol=1e-15)
    reference = np.linalg.pinv(
        np.vstack([np.hstack([np.eye(3)] * 6), np.hstack([np.cross(np.eye(3), p).T * -1 for p in NOMINAL_FEET])])
    )
    assert np.allclose(forces.ravel(), reference @ GRAVITY_WRENCH, atol=1e-12 * WEIGHT)


@pytest.mark.parametrize("contact", [[1, 1, 1, 1, 1, 1], [1, 0, 1, 0, 1, 0], [0, 1, 1, 1, 0, 1], [1, 1, 0, 0, 1, 1]])
def test_qp_equals_svd_where_svd_is_nonnegative(contact):
    contact = np.array(contact, bool)
    svd = distribute_svd_detailed(NOMINAL_FEET, contact, GRAVITY_WRENCH)
    assert svd.legs_dropped == 0
    for backend in ("osqp", "qpsolvers"):
        qp = QPForceDistributor(6, QPSettings(backend=backend)).distribute(NOMINAL_FEET, contact, GRAVITY_WRENCH)
        assert np.abs(qp.forces - svd.forces).max() <= AGREEMENT * WEIGHT


@HYPOTHESIS
@given(stances(min_feet=3))
def test_qp_equals_svd_on_random_stances_where_svd_drops_nothing(case):
    feet, contact, wrench = case
    svd = distribute_svd_detailed(feet, contact, wrench)
    if svd.legs_dropped or svd.forces[contact, 2].min() < 0.02 * WEIGHT or svd.residual > 1e-9 * WEIGHT:
        return  # a normal force near zero or an unmet wrench: not the case this test is about
    qp = distribute_qp_detailed(feet, contact, wrench)
    assert np.abs(qp.forces - svd.forces).max() <= AGREEMENT * _scale(wrench)


@HYPOTHESIS
@given(stances())
def test_qp_never_pulls_and_is_never_worse_than_svd_with_dropping(case):
    feet, contact, wrench = case
    svd = distribute_svd_detailed(feet, contact, wrench)
    qp = distribute_qp_detailed(feet, contact, wrench)
    assert (qp.forces[:, 2] >= 0.0).all()
    assert (svd.forces[:, 2] >= 0.0).all()
    assert not qp.forces[~contact].any() and not svd.forces[~contact].any()
    # The SVD-with-dropping answer is feasible for the QP, so the QP's objective is no
    # larger: res_qp^2 <= res_svd^2 + eps |f_svd|^2 (scaled), plus the solver tolerance.
    scale = _scale(wrench)
    slack = np.sqrt(EPS) * np.linalg.norm(svd.forces) + 1e-5 * scale
    assert qp.residual <= svd.residual + slack


@HYPOTHESIS
@given(stances(), st.floats(0.2, 1.5))
def test_qp_forces_lie_in_the_friction_pyramid(case, mu):
    feet, contact, wrench = case
    forces = distribute_qp(feet, contact, wrench, mu=mu)
    tolerance = 1e-5 * _scale(wrench)
    assert (forces[:, 2] >= 0.0).all()
    assert (np.abs(forces[:, 0]) <= mu * forces[:, 2] + tolerance).all()
    assert (np.abs(forces[:, 1]) <= mu * forces[:, 2] + tolerance).all()


def test_max_normal_force_and_tilted_ground():
    contact = np.ones(6, bool)
    limit = 0.18 * WEIGHT
    capped = distribute_qp_detailed(NOMINAL_FEET, contact, GRAVITY_WRENCH, max_normal_force=limit)
    assert capped.forces[:, 2].max() <= limit * (1 + 1e-6)
    rotation = pin.rpy.rpyToMatrix(0.1, -0.05, 0.0)  # ^B R_I of a rolled, pitched body
    tilted = distribute_qp_detailed(NOMINAL_FEET, contact, GRAVITY_WRENCH, mu=0.5, ground_frame=rotation)
    normals = tilted.forces @ rotation[:, 2]
    assert (normals >= -1e-15).all()


def test_the_thesis_one_side_example():
    """All legs on one side down (4.2.3). With the three left feet exactly in a line the
    roll moment about that line cannot be produced at all and least squares needs no pull;
    with the middle foot 1 mm further out (as the feet are during a walk) the minimum-norm
    answer pulls on L2 with 16.5 body weights: the SVD drops L2, the QP keeps every foot,
    never pulls, and meets the wrench exactly as well (docs/control.md)."""
    contact = np.array([1, 1, 1, 0, 0, 0], bool)
    feet = NOMINAL_FEET.copy()
    feet[1, 1] += 1e-3
    svd = distribute_svd_detailed(feet, contact, GRAVITY_WRENCH)
    qp = distribute_qp_detailed(feet, contact, GRAVITY_WRENCH)
    assert svd.legs_dropped == 1 and svd.dropped_mask.tolist() == [False, True, False, False, False, False]
    assert (qp.forces[:, 2] >= 0).all() and qp.status == "solved"
    assert qp.residual == pytest.approx(svd.residual, rel=1e-3)
    assert svd.residual > 0.5 * WEIGHT  # the wrench cannot be met by pushing feet alone


def _constraint_acceleration(q, tau, contact):
    model = ROBOT.model
    data = model.createData()
    models, datas = pinocchio_contacts(ROBOT, contact)
    pin.initConstraintDynamics(model, data, models, datas)
    a = pin.constraintDynamics(model, data, q, np.zeros(model.nv), tau, models, datas)
    return a, data.lambda_c.reshape(-1, 3).copy()


@pytest.mark.parametrize("contact", [[1, 1, 1, 1, 1, 1], [1, 0, 1, 0, 1, 0], [0, 1, 0, 1, 0, 1], [1, 1, 0, 0, 1, 1]])
@pytest.mark.parametrize("method", ["svd", "qp"])
def test_torques_from_forces_hold_the_insect_still(contact, method):
    """tau = -J_l^T f + G_l (4.11) with f balancing the gravity wrench: Pinocchio's contact
    dynamics give zero acceleration and contact forces equal to the planned ones (ground on
    foot, world axes = body axes for the level body)."""
    contact = np.array(contact, bool)
    q = ROBOT.initial_configuration()
    distribute = distribute_svd if method == "svd" else distribute_qp
    forces = distribute(NOMINAL_FEET, contact, GRAVITY_WRENCH)
    legs = ROBOT.leg_velocity_indices
    tau = np.zeros(ROBOT.nv)
    tau[legs] = torques_from_forces(TERMS.leg_jacobians_body, forces) + TERMS.gravity[legs]
    # The same torques from the world-axes Jacobians: -sum_i J_i^T (R f_i), leg columns.
    world = -sum(TERMS.foot_jacobians[k].T @ (TERMS.body_rotation @ forces[k]) for k in range(6))
    assert np.allclose(tau[6:], world[6:] + TERMS.gravity[6:], atol=1e-18)
    a, lam = _constraint_acceleration(q, tau, contact)
    # m/s^2 and rad/s^2. The QP's torque error (~1e-5 of weight x 20 mm, from its
    # regularisation) acts on a roll inertia of ~1.5e-8 kg m^2: up to ~0.1 rad/s^2.
    tolerance = 1e-8 if method == "svd" else 0.2
    assert np.abs(a).max() < tolerance
    assert np.abs(lam - forces[contact]).max() < AGREEMENT * WEIGHT


#: Left feet only, the middle one 1 mm further out (the one-side example above): the
#: least-squares answer pulls, so the normal-force constraints bind and the QP iterates.
LEFT_SIDE = np.array([1, 1, 1, 0, 0, 0], bool)
LEFT_SIDE_FEET = NOMINAL_FEET.copy()
LEFT_SIDE_FEET[1, 1] += 1e-3


def test_solver_failure_is_an_error():
    """A QP with binding constraints that OSQP cannot finish in 1 iteration is an error."""
    distributor = QPForceDistributor(6, QPSettings(max_iter=1, polishing=False))
    with pytest.raises(SolverError, match="not solved"):
        distributor.distribute(LEFT_SIDE_FEET, LEFT_SIDE, GRAVITY_WRENCH)


def test_closed_form_answer_is_osqps_optimum_when_no_constraint_binds():
    """Where the unconstrained minimiser is feasible, it is returned without iterating, and
    it equals what OSQP converges to on the same problem."""
    distributor = QPForceDistributor(6, QPSettings(eps_abs=1e-10, eps_rel=1e-10, max_iter=100000))
    contact = np.ones(6, bool)
    closed = distributor.distribute(NOMINAL_FEET, contact, GRAVITY_WRENCH)
    assert closed.iterations == 0
    P, q, force_scale = distributor._scaled_problem(NOMINAL_FEET, contact, GRAVITY_WRENCH)
    lower, upper = distributor._bounds(contact, force_scale)
    x, status, iterations = distributor._solve_osqp(P, q, np.eye(3), lower, upper)
    assert status == "solved" and iterations > 0
    np.testing.assert_allclose(closed.forces, x.reshape(6, 3) * force_scale, atol=1e-7 * WEIGHT)


def test_bad_input():
    with pytest.raises(InvalidInputError):
        distribute_svd(NOMINAL_FEET[:5], np.ones(6, bool), GRAVITY_WRENCH)
    with pytest.raises(InvalidInputError):
        distribute_qp(NOMINAL_FEET, np.ones(6, bool), GRAVITY_WRENCH[:5])
    bad = GRAVITY_WRENCH.copy()
    bad[2] = np.nan
    with pytest.raises(NonFiniteError):
        distribute_svd(NOMINAL_FEET, np.ones(6, bool), bad)
    assert not distribute_svd(NOMINAL_FEET, np.zeros(6, bool), GRAVITY_WRENCH).any()
    assert not distribute_qp(NOMINAL_FEET, np.zeros(6, bool), GRAVITY_WRENCH).any()
    assert wrench_residual(NOMINAL_FEET, np.zeros((6, 3)), GRAVITY_WRENCH) > 0
