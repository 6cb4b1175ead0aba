"""The core's QP force distribution against the reference (control.forces.qp.QPForceDistributor,
backend "osqp"): the same closed form when no constraint binds, the same OSQP (C library 1.0.0,
the osqp wheel's) with the same settings, updates and warm starts when one does.

What agrees how closely, and why:

- P and q: built in numpy's (OpenBLAS's) summation orders, so equal bit for bit on this machine
  (test_scaled_problem_is_numpys; held to an ulp where other kernels may round otherwise).
- OSQP from the same state (test_osqp_sequences_match_the_reference): the same C code on the same
  data, updates and warm starts: equal iterates, so equal iteration counts, statuses, multipliers
  and answers (measured: bit for bit; 1e-12 asserted on the forces).
- The closed form P x = -q: P is a rank-6 Gram matrix plus the 1e-5 regularisation, condition
  number ~1e6-1e7; LAPACK's Cholesky (the reference) and Eigen's (the core) each miss the exact
  solution by ~cond(P) 1e-16 relative (measured against exact rational solves: both ~1e-11, neither
  better), so they agree only to that: ``bound(P) = 10 cond(P) eps`` of the largest force.
- OSQP warm-started from a closed form (mixed sequences, compare()): the warm starts differ by those
  1e-11, and where OSQP's polishing fails the ADMM answer is determined only to its tolerances; the
  objective is flat (curvature 1e-5) along the internal forces, so eps_abs 1e-7 leaves them open
  to ~1e-2 of the forces: there the reference's answer itself moves that much under a perturbation
  in the last bit. Held: the objective value (1e-6), the constraints, the forces to 0.1.
"""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.control.forces.qp import USABLE_STATUSES, QPForceDistributor, QPSettings
from stickinsect.errors import InvalidInputError, NonFiniteError, SolverError
from stickinsect.sim.core import _core
from stickinsect.sim.core.walk import core_qp_settings

N = 6
FORCE_RTOL = 1e-9  # of the largest force, where no condition number is at hand (reset test)
WORST: dict = {}  # the worst agreement seen, relative to the largest force


@pytest.fixture(scope="module", autouse=True)
def report_worst_agreement():
    """Prints the worst agreement this module's tests saw, at its end (visible with -s)."""
    yield
    print("\nworst agreement:", {k: f"{v:.1e}" for k, v in WORST.items()})


def bound(ref, feet, in_contact, wrench):
    """10 cond(P) eps: what two backward-stable solves of the reference's P may differ by."""
    if not np.asarray(in_contact).any():
        return 1e-15
    P, _, _ = ref._scaled_problem(
        *(np.asarray(a, dtype=t) for a, t in ((feet, float), (in_contact, bool), (wrench, float)))
    )
    return max(10.0 * np.linalg.cond(P) * np.finfo(float).eps, 1e-12)


def pair(settings: QPSettings, n_feet: int = N):
    return QPForceDistributor(n_feet, settings), _core.QpDistributor(n_feet, core_qp_settings(settings))


def random_feet(rng, n=N):
    feet = np.column_stack([rng.uniform(-0.04, 0.04, n), rng.uniform(-0.03, 0.03, n), rng.uniform(-0.015, -0.005, n)])
    return feet


def random_rotation(rng, angle):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    theta = rng.uniform(-angle, angle)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K


def supporting_wrench(rng, weight=1.0, spread=0.05):
    """About the weight upwards with small lateral forces and torques: nothing binds, mostly."""
    force = np.array([rng.normal(0, spread), rng.normal(0, spread), weight * rng.uniform(0.8, 1.2)])
    torque = rng.normal(0, spread * 0.01 * weight, 3)
    return np.concatenate([force, torque])


def demanding_wrench(rng, weight=1.0):
    """Large lateral force or torque, or downward pull: normal, friction or load bounds bind."""
    force = np.array([rng.normal(0, weight), rng.normal(0, weight), weight * rng.uniform(-0.5, 2.0)])
    torque = rng.normal(0, 0.03 * weight, 3)
    return np.concatenate([force, torque])


def scaled_objective(P, q, F):
    """The QP's objective 0.5 x' P x + q' x as a function of the forces f (N), x = f / F scaled."""

    def objective(f):
        x = f.ravel() / F
        return 0.5 * x @ P @ x + q @ x

    return objective


def compare(ref, core, feet, in_contact, wrench, frame=None, *, with_solver=False):
    frame_arg = np.eye(3) if frame is None else frame
    rtol = bound(ref, feet, in_contact, wrench)
    if with_solver:
        s = ref.settings
        f, c, w = (np.asarray(a, dtype=float if a is not in_contact else bool) for a in (feet, in_contact, wrench))
        P, q, scale = ref._scaled_problem(f, c, w)
        lower, upper = ref._bounds(c, scale)
        x, status, iterations = ref._solve_osqp(P, q, frame_arg, lower, upper)
        ref.solves += 1
        expected = ref._result(x, f, c, w, frame_arg, scale, status, iterations)
        got = core.distribute_with_solver(feet, in_contact, wrench, frame_arg)
        assert s.backend == "osqp"
    else:
        expected = ref.distribute(feet, in_contact, wrench, frame)
        got = core.distribute(feet, in_contact, wrench, frame_arg)
    assert got["status"] in USABLE_STATUSES and expected.status in USABLE_STATUSES
    assert got["method"] == "qp" and got["legs_dropped"] == 0 and not got["dropped_mask"].any()
    assert got["dropped_mask"].shape == (feet.shape[0],)
    force_scale = ref.settings.force_scale or max(
        np.abs(np.asarray(wrench)[:3]).max(), np.abs(np.asarray(wrench)[3:]).max() / ref.settings.length_scale, 1e-300
    )
    check_constraints(ref.settings, got["forces"], in_contact, frame_arg, 1e-5 * force_scale)
    closed = expected.iterations == 0
    assert (got["iterations"] == 0) == closed  # the same choice of closed form or OSQP
    polished = not closed and ref._ext.info.status_polish == 1 and core.polish_status == 1
    scale = max(np.abs(expected.forces).max(), 1e-300)
    wrench_size = (
        np.abs(np.asarray(wrench)[:3]).max() + np.abs(np.asarray(wrench)[3:]).max() / ref.settings.length_scale
    )
    if polished:
        # OSQP's polish solves the KKT system on the active set its ADMM answer suggests; where
        # the two ADMM answers differ (below) the active sets can too: recorded, held like ADMM's.
        WORST["polished"] = max(WORST.get("polished", 0.0), np.abs(got["forces"] - expected.forces).max() / scale)
    if closed:
        assert got["status"] == expected.status
        # The optimum itself, to what the conditioning of P allows.
        key = "closed form"
        WORST[key] = max(WORST.get(key, 0.0), np.abs(got["forces"] - expected.forces).max() / scale)
        np.testing.assert_allclose(got["forces"], expected.forces, rtol=0, atol=rtol * scale)
        np.testing.assert_allclose(got["residual"], expected.residual, rtol=1e-9, atol=rtol * wrench_size)
        np.testing.assert_allclose(
            core.previous, ref._previous, rtol=0, atol=rtol * max(np.abs(ref._previous).max(), 1.0)
        )
    else:
        # An ADMM answer (polished or not): each meets OSQP's tolerances
        # only, and the objective is flat (curvature eps = 1e-5) along the internal forces, so
        # eps_abs 1e-7 leaves those directions undetermined to ~1e-7 / 1e-5 = 1e-2 of the forces
        # (the reference's own uncertainty; different warm-start histories also change the
        # iteration counts). What the QP determines is held tight: its objective value.
        P, q, F = ref._scaled_problem(np.asarray(feet, float), np.asarray(in_contact, bool), np.asarray(wrench, float))
        objective = scaled_objective(P, q, F)
        difference = abs(objective(got["forces"]) - objective(expected.forces))
        WORST["ADMM objective"] = max(WORST.get("ADMM objective", 0.0), difference)
        WORST["ADMM forces"] = max(WORST.get("ADMM forces", 0.0), np.abs(got["forces"] - expected.forces).max() / scale)
        assert difference <= 1e-6 * max(1.0, abs(objective(expected.forces)))
        np.testing.assert_allclose(got["forces"], expected.forces, rtol=0, atol=0.1 * scale)
    if ref._previous_dual is None:
        assert core.previous_dual is None
    elif closed:
        dual_scale = max(np.abs(ref._previous_dual).max(), 1.0)
        # OSQP's multipliers are determined to its tolerances only: 1e-4 of the largest.
        WORST["dual"] = max(WORST.get("dual", 0.0), np.abs(core.previous_dual - ref._previous_dual).max() / dual_scale)
        np.testing.assert_allclose(core.previous_dual, ref._previous_dual, rtol=0, atol=1e-4 * dual_scale)
    assert core.solves == ref.solves and core.inaccurate_solves <= core.solves
    return expected, got


def check_constraints(settings, forces, in_contact, frame, tol):
    """The physics: no pull, inside the friction pyramid and the load bound, none on feet in the
    air; to ``tol`` in N (OSQP meets its constraints to eps_abs in units of the force scale)."""
    assert not forces[~np.asarray(in_contact, bool)].any()
    normals = forces @ frame[:, 2]
    assert (normals >= -1e-15 * max(np.abs(forces).max(), 1e-300)).all()
    if settings.max_normal_force is not None:
        assert (normals <= settings.max_normal_force + tol).all()
    if settings.mu is not None:
        assert (np.abs(forces @ frame[:, :2]) <= settings.mu * normals[:, None] + tol).all()


SETTINGS = [
    QPSettings(),
    QPSettings(mu=0.6),
    QPSettings(max_normal_force=0.35),
    QPSettings(mu=0.4, max_normal_force=0.3, wrench_weights=(1.0, 2.0, 1.0, 0.5, 0.5, 3.0), force_regularisation=1e-4),
    QPSettings(mu=0.8, force_scale=1.0),
]


@pytest.mark.parametrize("settings", SETTINGS, ids=lambda s: f"mu={s.mu},fmax={s.max_normal_force}")
def test_closed_form_matches_the_reference(settings, rng):
    ref, core = pair(settings)
    closed = 0
    for _ in range(40):
        feet = random_feet(rng)
        in_contact = rng.random(N) < 0.8
        in_contact[rng.integers(N)] = True
        expected, got = compare(ref, core, feet, in_contact, supporting_wrench(rng, spread=0.01))
        closed += expected.iterations == 0
    assert closed >= 5  # the closed form did answer (nothing binding), so this test tests it


@pytest.mark.parametrize("settings", SETTINGS, ids=lambda s: f"mu={s.mu},fmax={s.max_normal_force}")
def test_binding_constraints_match_the_reference(settings, rng):
    """Sequences on one distributor: OSQP updated and warm-started (from the closed form too)."""
    ref, core = pair(settings)
    solved = 0
    feet = random_feet(rng)
    for step in range(60):
        feet = feet + rng.normal(0, 1e-3, feet.shape)  # a walk-like drift of the feet
        in_contact = rng.random(N) < 0.7
        in_contact[rng.integers(N)] = True
        wrench = demanding_wrench(rng) if step % 3 else supporting_wrench(rng)
        expected, _ = compare(ref, core, feet, in_contact, wrench)
        solved += expected.iterations > 0
    assert solved >= 20 and ref.solves == solved


def test_scaled_problem_is_numpys(rng):
    """P and q as the reference builds them with numpy (OpenBLAS's dgemm and dgemv orders): to the
    last bit on this machine's kernels (recorded), held to an ulp or two (another CPU's kernels
    may order the sums otherwise)."""
    for n_feet in (1, 2, 3, 4, 5, 6, 8):
        for step in range(20):
            settings = QPSettings(wrench_weights=tuple(rng.uniform(0.5, 2.0, 6)), force_scale=None if step % 2 else 3.0)
            ref, core = pair(settings, n_feet)
            feet, in_contact = random_feet(rng, n_feet), rng.random(n_feet) < 0.7
            wrench = demanding_wrench(rng) if step % 3 else np.zeros(6)
            P, q, scale = ref._scaled_problem(feet, in_contact, wrench)
            core_P, core_q, core_scale = core.scaled_problem(feet, in_contact, wrench)
            assert core_scale == scale
            WORST["P, q bits differing"] = WORST.get("P, q bits differing", 0) + int(
                (core_P != P).sum() + (core_q != q).sum()
            )
            np.testing.assert_allclose(core_P, P, rtol=1e-15, atol=1e-300)
            np.testing.assert_allclose(core_q, q, rtol=1e-15, atol=1e-15 * np.abs(q).max())


def reference_solver(ref, feet, in_contact, wrench, frame):
    """The reference's OSQP path alone (distribute without the closed form)."""
    P, q, scale = ref._scaled_problem(feet, in_contact, wrench)
    lower, upper = ref._bounds(in_contact, scale)
    x, status, iterations = ref._solve_osqp(P, q, frame, lower, upper)
    ref.solves += 1
    if status not in USABLE_STATUSES:
        raise SolverError(status)
    return ref._result(x, feet, in_contact, wrench, frame, scale, status, iterations)


@pytest.mark.parametrize("settings", SETTINGS, ids=lambda s: f"mu={s.mu},fmax={s.max_normal_force}")
def test_osqp_sequences_match_the_reference(settings, rng):
    """OSQP alone (no closed form in between), from the same start: the same solver with the same
    settings, updates of P, q, bounds and A, and warm starts gives the same iterates, so the same
    iteration counts, statuses and answers, polished or not, to 1e-12 of the largest force
    (measured: equal bit for bit, or an ulp from the final clipping of negative normal forces)."""
    ref, core = pair(settings)
    feet = random_feet(rng)
    frame = np.eye(3)
    for step in range(50):
        if step % 10 == 5:
            frame = random_rotation(rng, 0.2)  # a new A
        feet = feet + rng.normal(0, 1e-3, feet.shape)
        in_contact = rng.random(N) < 0.7
        in_contact[rng.integers(N)] = True
        wrench = demanding_wrench(rng) if step % 3 else supporting_wrench(rng)
        P, q, _ = ref._scaled_problem(feet, in_contact, wrench)
        core_P, core_q, _ = core.scaled_problem(feet, in_contact, wrench)
        if (core_P != P).any() or (core_q != q).any():  # then ADMM answers part (see compare)
            pytest.skip("this CPU's BLAS kernels round P or q otherwise than the core")
        expected = reference_solver(ref, feet, in_contact, wrench, frame)
        got = core.distribute_with_solver(feet, in_contact, wrench, frame)
        assert got["iterations"] == expected.iterations and got["status"] == expected.status
        scale = max(np.abs(expected.forces).max(), 1e-300)
        WORST["OSQP sequences"] = max(
            WORST.get("OSQP sequences", 0.0), np.abs(got["forces"] - expected.forces).max() / scale
        )
        np.testing.assert_allclose(got["forces"], expected.forces, rtol=0, atol=1e-12 * scale)
        np.testing.assert_array_equal(core.previous, ref._previous)  # the scaled answer, before any clipping
        np.testing.assert_array_equal(core.previous_dual, ref._previous_dual)
        check_constraints(settings, got["forces"], in_contact, frame, 1e-5 * max(np.abs(wrench[:3]).max(), 1.0))
    assert core.solves == ref.solves == 50 and core.inaccurate_solves == ref.inaccurate_solves


def test_tilted_and_changing_ground_frames(rng):
    """A changes with the ground frame (OSQP's A update); an unchanged frame keeps it."""
    ref, core = pair(QPSettings(mu=0.5, max_normal_force=0.4))
    frame = random_rotation(rng, 0.3)
    for step in range(40):
        if step % 4 == 0:
            frame = random_rotation(rng, 0.3)
        feet = random_feet(rng)
        in_contact = np.ones(N, dtype=bool)
        in_contact[rng.integers(N)] = step % 2 == 0
        force = frame @ np.array([0.0, 0.0, 1.0])  # about the weight along the ground normal
        wrench = np.concatenate([force + rng.normal(0, 0.4, 3), rng.normal(0, 0.01, 3)])
        compare(ref, core, feet, in_contact, wrench, frame)


def test_identity_frame_given_or_default(rng):
    ref, core = pair(QPSettings(mu=0.5))
    feet, in_contact, wrench = random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng)
    compare(ref, core, feet, in_contact, wrench, None)
    compare(ref, core, feet, in_contact, wrench, np.eye(3))


def test_no_foot_in_contact(rng):
    ref, core = pair(QPSettings(mu=0.5))
    compare(ref, core, random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng))
    expected, got = compare(ref, core, random_feet(rng), np.zeros(N, dtype=bool), demanding_wrench(rng))
    assert not got["forces"].any() and got["residual"] > 0
    compare(ref, core, random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng))  # from the zero warm start


def test_zero_wrench_uses_unit_force_scale(rng):
    ref, core = pair(QPSettings())
    expected, got = compare(ref, core, random_feet(rng), np.ones(N, dtype=bool), np.zeros(6))
    assert not got["forces"].any()


def test_other_foot_counts(rng):
    for n_feet in (1, 2, 4):
        ref, core = pair(QPSettings(mu=0.7), n_feet)
        for _ in range(10):
            in_contact = np.ones(n_feet, dtype=bool)
            compare(ref, core, random_feet(rng, n_feet), in_contact, demanding_wrench(rng))


def test_solver_path_matches_the_reference_and_the_closed_form(rng):
    """OSQP on problems the closed form answers: the same as the reference's OSQP, and the closed
    form's optimum to OSQP's accuracy (polished: the same active set, solved exactly)."""
    settings = QPSettings(mu=0.9)
    ref, core = pair(settings)
    closed_ref, closed_core = pair(settings)
    for _ in range(20):
        feet = random_feet(rng)
        in_contact = np.ones(N, dtype=bool)
        wrench = supporting_wrench(rng, spread=0.01)
        try:
            closed, _ = compare(closed_ref, closed_core, feet, in_contact, wrench)
        except SolverError:  # a binding case on which the reference's OSQP does not converge
            with pytest.raises(Exception, match="QP not solved"):
                closed_core.distribute(feet, in_contact, wrench, np.eye(3))
            continue
        if closed.iterations != 0:
            continue
        try:
            _, solved = compare(ref, core, feet, in_contact, wrench, with_solver=True)
        except SolverError:  # the reference's OSQP itself may not converge on these flat problems
            with pytest.raises(Exception, match="QP not solved"):
                core.distribute_with_solver(feet, in_contact, wrench, np.eye(3))
            ref._previous[:] = 0.0
            ref._previous_dual = None
            continue
        assert solved["iterations"] > 0
        P, q, F = ref._scaled_problem(feet, in_contact, wrench)
        objective = scaled_objective(P, q, F)
        assert objective(solved["forces"]) >= objective(closed.forces) - 1e-12  # the closed form is the optimum
        assert objective(solved["forces"]) - objective(closed.forces) <= 1e-6
        np.testing.assert_allclose(solved["forces"], closed.forces, rtol=0, atol=0.1 * np.abs(closed.forces).max())


def test_reset_is_a_fresh_distributor(rng):
    settings = QPSettings(mu=0.5, max_normal_force=0.4)
    ref, core = pair(settings)
    for _ in range(5):
        compare(ref, core, random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng))
    core.reset()
    assert not core.previous.any() and core.previous_dual is None
    fresh = QPForceDistributor(N, settings)
    for _ in range(5):
        feet, wrench = random_feet(rng), demanding_wrench(rng)
        expected = fresh.distribute(feet, np.ones(N, dtype=bool), wrench)
        got = core.distribute(feet, np.ones(N, dtype=bool), wrench, np.eye(3))
        np.testing.assert_allclose(
            got["forces"], expected.forces, rtol=0, atol=FORCE_RTOL * np.abs(expected.forces).max()
        )
        assert (got["iterations"] == 0) == (expected.iterations == 0)


def test_inaccurate_and_failed_solves(rng):
    """max_iter 1: OSQP stops unsolved; the same SolverError message, the warm start dropped."""
    settings = QPSettings(mu=0.5, max_iter=1)
    ref, core = pair(settings)
    feet, in_contact, wrench = random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng)
    with pytest.raises(SolverError) as expected:
        ref.distribute(feet, in_contact, wrench)
    with pytest.raises(Exception) as got:
        core.distribute(feet, in_contact, wrench, np.eye(3))
    assert str(got.value) == str(expected.value)
    assert "maximum iterations reached" in str(got.value)
    assert core.solves == ref.solves == 1
    assert not core.previous.any() and core.previous_dual is None


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mu": -1.0},
        {"mu": float("nan")},
        {"max_normal_force": 0.0},
        {"wrench_weights": (0.0,) * 6},
        {"wrench_weights": (1.0, 1.0, -1.0, 1.0, 1.0, 1.0)},
        {"force_regularisation": 0.0},
        {"length_scale": -0.02},
        {"force_scale": float("inf")},
        {"backend": "cvxopt"},
        {"max_iter": 0},
    ],
)
def test_settings_errors_match(kwargs):
    with pytest.raises(InvalidInputError) as expected:
        QPSettings(**kwargs)
    settings = _core.QpSettings()
    for name, value in kwargs.items():
        setattr(settings, name, value)
    with pytest.raises(Exception) as got:
        _core.QpDistributor(N, settings)
    assert str(got.value) == str(expected.value)


def test_settings_repr_and_qpsolvers_backend():
    for settings in SETTINGS:
        assert repr(core_qp_settings(settings)) == repr(settings)
    settings = _core.QpSettings()
    settings.backend = "qpsolvers"
    with pytest.raises(Exception, match="only the 'osqp' backend"):
        _core.QpDistributor(N, settings)
    with pytest.raises(Exception, match=str(InvalidInputError("n_feet must be >= 1, got 0"))):
        _core.QpDistributor(0, _core.QpSettings())


def test_input_errors_match(rng):
    ref, core = pair(QPSettings())
    feet, in_contact, wrench = random_feet(rng), np.ones(N, dtype=bool), demanding_wrench(rng)
    bad_feet = feet.copy()
    bad_feet[2, 1] = np.nan
    bad_wrench = wrench.copy()
    bad_wrench[4] = -np.inf
    tilted = random_rotation(rng, 0.5)
    cases = [
        (bad_feet, in_contact, wrench, np.eye(3), NonFiniteError),
        (feet, in_contact, bad_wrench, np.eye(3), NonFiniteError),
        (feet[:4], in_contact[:4], wrench, np.eye(3), InvalidInputError),
        (feet, in_contact[:5], wrench, np.eye(3), InvalidInputError),
        (feet, in_contact, wrench, 1.01 * tilted, InvalidInputError),
        (feet, in_contact, wrench, np.full((3, 3), np.nan), InvalidInputError),
    ]
    for f, c, w, frame, error in cases:
        with pytest.raises(error) as expected:
            ref.distribute(f, c, w, frame)
        with pytest.raises(Exception) as got:
            core.distribute(f, c, w, frame)
        assert str(got.value) == str(expected.value)
