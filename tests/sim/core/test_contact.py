"""The core's rigid contact dynamics, friction and impacts (sim/core/src/sim/physics/: cartesian,
unilateral, friction, rigid, impacts) against the Python reference (sim/physics/rigid.py,
cartesian.py, unilateral.py, friction.py, impacts.py) and against Pinocchio's own KKT
contact dynamics and impulse dynamics.

Tolerance. Every float result is compared with ``close``: elementwise ``rtol=1e-12`` plus
``atol=1e-12 * max|reference|``. The two sides run the same algorithm in the same order, but
numpy's products and LAPACK's Cholesky/LU (scipy's dpotrf/dpotrs, numpy's dgesv) sum in a
different order than Eigen's, so results differ by round-off amplified by the conditioning of
``M`` and the Delassus matrix (measured: <= ~1e-13 of the largest entry). An entry that is
the small difference of large terms (a near-zero acceleration component) carries that
absolute error, so a purely elementwise relative test would measure noise, not agreement; the
absolute part is 1e-12 of the array's scale. Boolean results (contact sets, released,
sliding, slipped) must be identical.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from reference import standing_configuration
from stickinsect.errors import InvalidInputError, NonFiniteError, SingularJacobianError, SolverError
from stickinsect.sim.core import _core
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import friction as py_friction
from stickinsect.sim.physics import unilateral as py_unilateral
from stickinsect.sim.physics.cartesian import CartesianSystem, cartesian_acceleration
from stickinsect.sim.physics.impacts import impact, project_velocity, velocity_jump
from stickinsect.sim.physics.reference import pinocchio_contacts
from stickinsect.sim.physics.rigid import contact_dynamics, exact_solve

RTOL = 1e-12
SETTINGS = pin.ProximalSettings(1e-14, 0.0, 1)  # mu = 0: the exact KKT solution
WORST: dict[str, float] = {}  # worst normwise relative disagreement per quantity (printed at the end)


def close(got, reference, name="", floor=0.0):
    """``got == reference`` to RTOL elementwise plus RTOL of the scale: max|reference|, or
    ``floor`` if larger (for quantities that are round-off around zero, in their unit)."""
    got, reference = np.asarray(got, dtype=float), np.asarray(reference, dtype=float)
    assert got.shape == reference.shape, name
    scale = max(float(np.abs(reference).max()) if reference.size else 0.0, floor)
    if reference.size:
        error = float(np.abs(got - reference).max()) / max(scale, 1e-300)
        WORST[name] = max(WORST.get(name, 0.0), error)
    np.testing.assert_allclose(got, reference, rtol=RTOL, atol=RTOL * scale, err_msg=name)


def same_mask(got, reference, name=""):
    np.testing.assert_array_equal(np.asarray(got, dtype=bool), np.asarray(reference, dtype=bool), err_msg=name)


@pytest.fixture(scope="module", autouse=True)
def report_worst():
    yield
    if WORST:
        print("\nworst relative disagreement core vs reference:")
        for name, error in sorted(WORST.items()):
            print(f"  {name:40s} {error:.2e}")


def make_core(robot, structured_mass=True):
    core_robot = _core.Robot(str(robot.urdf_path), list(robot.foot_frame_names), robot.singular_tolerance)
    return _core.ContactCore(core_robot, list(robot.leg_names), structured_mass)


@pytest.fixture(scope="module")
def core(stick_insect):
    return make_core(stick_insect)


# ---------------------------------------------------------------------------- states and grounds
def slope_normals(n, angle):
    """The normal of a slope rising ``angle`` along +x, at every foot."""
    return np.tile([-math.sin(angle), 0.0, math.cos(angle)], (n, 1))


def bumpy_normals(n, rng):
    """A different unit normal under each foot (a heightfield), within ~15 deg of +z."""
    normals = np.array([0.0, 0.0, 1.0]) + rng.normal(scale=0.15, size=(n, 3))
    return normals / np.linalg.norm(normals, axis=1)[:, None]


NORMALS = ("default", "flat", "slope", "bumpy")


def ground(kind, n, rng):
    if kind == "default":
        return None
    if kind == "flat":
        return np.tile([0.0, 0.0, 1.0], (n, 1))
    if kind == "slope":
        return slope_normals(n, math.atan(0.3))
    return bumpy_normals(n, rng)


def random_state(robot, rng, mask, spread=0.05, speed=0.1, push=0.003):
    """A state near standing and a torque near the static hold of ``mask``: a mix of feet
    that stay, pull (released), slide or stick."""
    q0 = standing_configuration(robot)
    q = pin.integrate(robot.model, q0, rng.normal(scale=spread, size=robot.nv))
    v = rng.normal(scale=speed, size=robot.nv)
    terms = robot.compute_terms(q, v)
    tau = holding_torque(robot, terms, q0[robot.leg_configuration_indices.ravel()], mask, 0.0, 0.0)
    tau = (
        tau + np.r_[np.zeros(6), rng.normal(scale=robot.total_mass * robot.gravity_magnitude * push, size=robot.nv - 6)]
    )
    return q, v, terms, tau


def random_slip(n, mask, rng, normals):
    """A sliding set within ``mask`` and unit tangential slip directions (NaN rows elsewhere)."""
    sliding = mask & (rng.random(n) < 0.4)
    normals = np.tile([0.0, 0.0, 1.0], (n, 1)) if normals is None else normals
    directions = py_friction.unit_tangential(rng.normal(size=(n, 3)), normals)
    directions[~sliding] = np.nan
    return sliding, directions


def all_masks(n):
    return [np.array([(bits >> k) & 1 == 1 for k in range(n)]) for bits in range(2**n)]


def compare_dynamics(got, ref, label, weight):
    for name in ("a", "cartesian_acceleration"):
        close(got[name], getattr(ref, name), f"{label} {name}")
    # Forces in x: the unbalanced force of the thesis scheme is zero up to round-off where the
    # model is consistent (no contact), so its scale is the weight m g, the problem's force unit.
    for name in ("forces", "unbalanced_force"):
        close(got[name], getattr(ref, name), f"{label} {name}", floor=weight)
    for name in ("in_contact", "released"):
        same_mask(got[name], getattr(ref, name), f"{label} {name}")
    if ref.sliding is None:
        assert got["sliding"] is None and got["slip_directions"] is None and got["slipped"] is None
    else:
        same_mask(got["sliding"], ref.sliding, f"{label} sliding")
        same_mask(got["slipped"], ref.slipped, f"{label} slipped")
        close(got["slip_directions"], ref.slip_directions, f"{label} slip_directions")


def compare_impact(got, ref, label):
    close(got["v"], ref.v, f"{label} v")
    close(got["impulses"], ref.impulses, f"{label} impulses")
    same_mask(got["in_contact"], ref.in_contact, f"{label} in_contact")
    same_mask(got["released"], ref.released, f"{label} released")
    if ref.sliding is None:
        assert got["sliding"] is None
    else:
        same_mask(got["sliding"], ref.sliding, f"{label} sliding")
        same_mask(got["slipped"], ref.slipped, f"{label} slipped")
        close(got["slip_directions"], ref.slip_directions, f"{label} slip_directions")


# ---------------------------------------------------------------------------- the cartesian system
def test_cartesian_system_equals_the_reference(stick_insect, core, rng):
    """J^-1, Lambda, M^-1, J v, xddot (3.5, 3.6) and the Delassus factors of every contact set."""
    robot = stick_insect
    for _ in range(4):
        mask = rng.random(6) < 0.5
        q, v, terms, tau = random_state(robot, rng, mask)
        core.set_state(q, v)
        core.reset(True)
        system = CartesianSystem(robot, terms, with_inertia=True)
        close(core.J_inverse(), system.J_inverse, "J_inverse")
        close(core.J_inverse() @ core.cartesian_velocity(v), v, "J^-1 J v = v")
        close(core.Lambda(), system.Lambda, "Lambda")
        rhs = tau - terms.nonlinear_effects
        close(core.solve_mass(rhs), system.solve_mass(rhs), "solve_mass")
        close(core.cartesian_velocity(v), system.cartesian_velocity(v), "cartesian_velocity")
        drift = terms.foot_drift.reshape(-1)
        for mask in all_masks(6):
            rows = system.layout.contact_rows(mask)
            close(core.cartesian_acceleration(tau, mask), cartesian_acceleration(system, tau, drift, rows), "xddot")
            if not rows.size:
                continue
            factor = core.contact_factor(mask)
            rows_ref, J_c, M_inverse_J_cT, L = system.contact_factor(mask)
            np.testing.assert_array_equal(factor["rows"], rows_ref)
            np.testing.assert_array_equal(factor["J_c"], J_c)
            close(factor["M_inverse_J_cT"], M_inverse_J_cT, "M^-1 J_c^T")
            close(factor["delassus"], J_c @ M_inverse_J_cT, "Delassus")
            close(factor["factor"], np.tril(L), "Delassus Cholesky factor")
            a0 = system.solve_mass(rhs)
            for got, ref, name in zip(
                core.exact_solve(a0, mask), exact_solve(system, a0, drift, mask), ("a", "xddot", "forces"), strict=True
            ):
                close(got, ref, f"exact_solve {name}")
        core.reset(False)
        with pytest.raises(InvalidInputError, match="thesis"):
            core.Lambda()  # the reference's Lambda is None without inertia


# ---------------------------------------------------------------------------- contact dynamics
@pytest.mark.parametrize("normals_kind", NORMALS)
def test_exact_and_thesis_dynamics_on_every_contact_set(stick_insect, core, rng, normals_kind):
    """Both modes, unilateral and bilateral, no friction: all 64 contact sets of 0..6 feet."""
    robot = stick_insect
    for _ in range(3):
        q, v, terms, tau = random_state(robot, rng, rng.random(6) < 0.7)
        normals = ground(normals_kind, 6, rng)
        core.set_state(q, v)
        for mask in all_masks(6):
            for dynamics, unilateral in (("exact", True), ("exact", False), ("thesis", True)):
                ref = contact_dynamics(robot, terms, tau, mask, dynamics, unilateral=unilateral, normals=normals)
                got = core.contact_dynamics(tau, mask, dynamics, unilateral=unilateral, normals=normals)
                compare_dynamics(got, ref, f"{dynamics} unilateral={unilateral}", core.weight)


@pytest.mark.parametrize("normals_kind", NORMALS)
@pytest.mark.parametrize("mu", [0.0, 0.05, 0.3, 1.0])
def test_exact_dynamics_with_friction(stick_insect, core, rng, normals_kind, mu):
    """Finite mu: sticking, sliding and the slip directions of feet that start to slide,
    from rest and with feet already sliding, unilateral and bilateral."""
    robot = stick_insect
    slid = 0
    for trial in range(40):
        mask = rng.random(6) < 0.75
        q, v, terms, tau = random_state(robot, rng, mask, push=0.005)
        normals = ground(normals_kind, 6, rng)
        core.set_state(q, v)
        for unilateral in (True, False):
            sliding, directions = (None, None) if trial % 2 else random_slip(6, mask, rng, normals)
            options = dict(
                unilateral=unilateral, normals=normals, friction=mu, sliding=sliding, slip_directions=directions
            )
            ref = contact_dynamics(robot, terms, tau, mask, "exact", **options)
            got = core.contact_dynamics(tau, mask, "exact", **options)
            compare_dynamics(got, ref, f"friction unilateral={unilateral}", core.weight)
            slid += int(ref.slipped.sum())
    assert slid > 0, "the states should make some foot start to slide"


def test_friction_physics(stick_insect, core, rng):
    """The core's own solution is physical: equations of motion, sliding forces on the cone's
    edge against the slip, sticking forces inside it, no pulling foot (3.1, 3.4, 3.6, 3.7)."""
    robot, mu = stick_insect, 0.2
    checked = 0
    for _ in range(30):
        mask = np.ones(6, dtype=bool)
        q, v, terms, tau = random_state(robot, rng, mask, speed=0.0, push=0.005)
        core.set_state(q, v)
        got = core.contact_dynamics(tau, mask, friction=mu)
        J = terms.foot_jacobians.reshape(-1, robot.nv)
        residual = terms.M @ got["a"] + terms.nonlinear_effects - tau - J.T @ got["forces"].reshape(-1)
        assert np.abs(residual).max() < 1e-9 * np.abs(terms.M @ got["a"]).max()
        f = got["forces"]
        held, sliding = got["in_contact"], got["sliding"]
        assert (f[held, 2] >= -1e-9 * core.weight).all()
        tangential = np.linalg.norm(f[:, :2], axis=1)
        np.testing.assert_allclose(tangential[sliding], mu * f[sliding, 2], rtol=1e-9, atol=1e-15)
        assert (tangential[held & ~sliding] <= mu * f[held & ~sliding, 2] * (1 + 1e-8) + 1e-15).all()
        feet = got["cartesian_acceleration"][6:].reshape(-1, 3)
        assert np.abs(feet[held & ~sliding]).max(initial=0.0) == 0.0  # sticking feet: exactly constant x
        assert np.abs(feet[sliding, 2]).max(initial=0.0) < 1e-9 * np.abs(feet).max()
        # The slip directions are unit tangents. (That d opposes the slip acceleration is NOT
        # checked: the reference's 8-step fixed point for d does not always converge, and the
        # core reproduces the reference, see test_exact_dynamics_with_friction.)
        d = got["slip_directions"]
        np.testing.assert_allclose(np.linalg.norm(d[sliding], axis=1), 1.0, rtol=1e-12)
        np.testing.assert_allclose(d[sliding, 2], 0.0, atol=1e-15)
        assert np.all(d[~sliding] == 0.0)
        checked += int(sliding.sum())
    assert checked > 0


# ---------------------------------------------------------------------------- impacts
@pytest.mark.parametrize("normals_kind", NORMALS)
def test_impacts_on_every_contact_set(stick_insect, core, rng, normals_kind):
    """(3.8): thesis and exact impacts, unilateral and bilateral, for all 64 held sets."""
    robot = stick_insect
    for _ in range(2):
        q, v, terms, _ = random_state(robot, rng, np.ones(6, dtype=bool), speed=0.3)
        normals = ground(normals_kind, 6, rng)
        core.set_state(q, v)
        for mask in all_masks(6):
            for dynamics, unilateral in (("exact", True), ("exact", False), ("thesis", True)):
                ref = impact(robot, q, v, mask, dynamics, terms=terms, unilateral=unilateral, normals=normals)
                got = core.impact(mask, dynamics, unilateral=unilateral, normals=normals)
                compare_impact(got, ref, f"impact {dynamics} unilateral={unilateral}")


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.5])
def test_impacts_with_friction(stick_insect, core, rng, mu):
    """Frictional impacts as the integrator calls them (bilateral, may_slip = the touching
    feet, feet already sliding) and unilateral ones."""
    robot = stick_insect
    slid = 0
    for trial in range(30):
        q, v, terms, _ = random_state(robot, rng, np.ones(6, dtype=bool), speed=0.3)
        normals = ground(NORMALS[trial % 4], 6, rng)
        mask = rng.random(6) < 0.7
        touching = mask & (rng.random(6) < 0.5)
        sliding, directions = random_slip(6, mask & ~touching, rng, normals)
        core.set_state(q, v)
        for unilateral, may_slip in ((False, touching), (True, None)):
            options = dict(
                unilateral=unilateral,
                normals=normals,
                friction=mu,
                sliding=sliding,
                slip_directions=directions,
                may_slip=may_slip,
            )
            ref = impact(robot, q, v, mask, "exact", terms=terms, **options)
            got = core.impact(mask, "exact", **options)
            compare_impact(got, ref, f"impact friction unilateral={unilateral}")
            slid += int(ref.slipped.sum())
    assert slid > 0


def test_velocity_jump_and_projection(stick_insect, core, rng):
    """velocity_jump with and without a target, and project_velocity in both modes, with and
    without sliding feet (only their normal velocity set), NaN targets on free feet."""
    robot = stick_insect
    for trial in range(6):
        q, v, terms, tau = random_state(robot, rng, np.ones(6, dtype=bool))
        normals = ground(NORMALS[trial % 4], 6, rng)
        core.set_state(q, v)
        for dynamics in ("exact", "thesis"):
            system = CartesianSystem(robot, terms, with_inertia=dynamics == "exact")
            core.reset(dynamics == "exact")
            v_new = v + 1e-4 * rng.normal(size=robot.nv)
            for mask in all_masks(6)[::3]:
                target = rng.normal(scale=1e-3, size=(6, 3))
                target[~mask] = np.nan
                sliding = mask & (rng.random(6) < 0.5)
                for slide in (None, sliding):
                    ref = project_velocity(system, v_new, mask, target, dynamics, sliding=slide, normals=normals)
                    got = core.project_velocity(v_new, mask, target, dynamics, sliding=slide, normals=normals)
                    close(got, ref, f"project_velocity {dynamics}")
                if dynamics == "exact" and mask.any():
                    rows = system.layout.contact_rows(mask)
                    for goal in (None, target.reshape(-1)[rows]):
                        for got, ref, name in zip(
                            core.velocity_jump(v_new, mask, goal),
                            velocity_jump(system, v_new, mask, goal),
                            ("v+", "p"),
                            strict=True,
                        ):
                            close(got, ref, f"velocity_jump {name}")
                    # the projection hits its targets: J_c v+ = target (sticking feet)
                    got = core.project_velocity(v_new, mask, target, dynamics)
                    np.testing.assert_allclose((terms.foot_jacobians @ got)[mask], target[mask], rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------- friction pieces
def test_friction_building_blocks(stick_insect, core, rng):
    robot = stick_insect
    q, v, terms, tau = random_state(robot, rng, np.ones(6, dtype=bool))
    core.set_state(q, v)
    core.reset(True)
    system = CartesianSystem(robot, terms, with_inertia=True)
    a0 = system.solve_mass(tau - terms.nonlinear_effects)
    drift = terms.foot_drift.reshape(-1)
    for _ in range(20):
        normals = bumpy_normals(6, rng)
        vectors = rng.normal(size=(6, 3))
        normals[0], vectors[0] = (0.0, 0.0, 1.0), (0.0, 0.0, -2.5)  # no tangential part: a zero row
        held = rng.random(6) < 0.7
        close(_core.tangential_parts(vectors, normals), py_friction.tangential_parts(vectors, normals), "tangential")
        close(_core.unit_tangential(vectors, normals), py_friction.unit_tangential(vectors, normals), "unit_tangential")
        for mu in (0.0, 0.3, 1.0, 5.0):
            same_mask(
                _core.outside_cone(vectors, normals, mu, held),
                py_friction.outside_cone(vectors, normals, mu, held),
                "outside_cone",
            )
        stick = rng.random(6) < 0.5
        slide = ~stick & (rng.random(6) < 0.7)
        directions = py_friction.unit_tangential(rng.normal(size=(6, 3)), normals)
        mu = float(rng.uniform(0.0, 1.0))
        got = core.mixed_system(stick, slide, normals, directions, mu)
        rows, sliders, C, W, M_inverse_BT, A = py_friction.mixed_system(system, stick, slide, normals, directions, mu)
        np.testing.assert_array_equal(got["rows"], rows)
        np.testing.assert_array_equal(got["sliders"], sliders)
        for name, ref in (("C", C), ("W", W), ("M_inverse_BT", M_inverse_BT), ("A", A)):
            close(got[name], ref, f"mixed_system {name}")
        if rows.size + sliders.size:
            for got, ref, name in zip(
                core.sliding_solve(a0, stick, slide, normals, directions, mu),
                py_friction.sliding_solve(system, a0, drift, stick, slide, normals, directions, mu),
                ("a", "xddot", "forces"),
                strict=True,
            ):
                close(got, ref, f"sliding_solve {name}")
            rhs = rng.normal(size=A.shape[0])
            close(_core.solve_mixed(A, rhs), py_friction.solve_mixed(A, rhs), "solve_mixed")


def _synthetic_solver(n, rng, coupling=1.0):
    """A solve(mask) whose forces and motions are random per mask, normals mostly up: an
    adversarial problem for the loops (cycles, ties), identical for both implementations."""
    table = {}

    def solve(active, slide=None, directions=None):
        key = (
            np.asarray(active, dtype=bool).tobytes(),
            None if slide is None else np.asarray(slide, dtype=bool).tobytes(),
        )
        if key not in table:
            force = rng.normal(size=(n, 3)) + np.array([0.0, 0.0, 0.3])
            motion = rng.normal(size=(n, 3)) * coupling
            force[~np.asarray(active, dtype=bool)] = 0.0
            table[key] = (force, motion)
        force, motion = table[key]
        if directions is not None:  # the slip direction turns the motion, as the real coupling does
            motion = motion + 0.5 * np.nan_to_num(np.asarray(directions))
        return force.copy(), motion.copy(), (key, force.copy())  # payload[-1]: the forces

    return solve


def test_active_set_loops_equal_the_reference(rng):
    """The unilateral and frictional loops (unilateral.active_set, friction.frictional_active_set)
    on synthetic solves, including revisited sets (the least-pulling fallback)."""
    n, revisits = 6, 0
    for trial in range(300):
        normals = np.tile([0.0, 0.0, 1.0], (n, 1)) if trial % 2 else bumpy_normals(n, rng)
        candidates = rng.random(n) < 0.8
        solve = _synthetic_solver(n, np.random.default_rng(trial))
        final_ref, payload_ref = py_unilateral.active_set(candidates, solve, normals, 0.05, 0.05)
        final, payload = _core.active_set(candidates, solve, normals, 0.05, 0.05)
        same_mask(final, final_ref, "active_set")
        assert payload[0] == payload_ref[0]
        # a returned set that still pulls or penetrates is the fallback after a revisit
        force, motion, _ = solve(final_ref)
        normal_force, normal_motion = np.einsum("ki,ki->k", force, normals), np.einsum("ki,ki->k", motion, normals)
        revisits += bool(
            ((final_ref & (normal_force < -0.05)) | (candidates & ~final_ref & (normal_motion < -0.05))).any()
        )
        mu = float(rng.uniform(0.0, 1.0))
        sliding = candidates & (rng.random(n) < 0.3)
        directions = py_friction.unit_tangential(rng.normal(size=(n, 3)), normals)
        may_slip = None if trial % 3 else rng.random(n) < 0.5
        for unilateral in (True, False):
            fsolve = _synthetic_solver(n, np.random.default_rng(1000 + trial))
            ref = py_friction.frictional_active_set(
                candidates, sliding, directions, normals, mu, fsolve, 0.05, 0.05, unilateral, may_slip
            )
            got = _core.frictional_active_set(
                candidates, sliding, directions, normals, mu, fsolve, 0.05, 0.05, unilateral, may_slip
            )
            same_mask(got[0], ref[0], "frictional final")
            assert got[1][0] == ref[1][0]
            same_mask(got[2], ref[2], "frictional slide")
            close(got[3], ref[3], "frictional directions")
    assert revisits > 0, "some synthetic problems should revisit a contact set"


# ---------------------------------------------------------------------------- against Pinocchio
def test_exact_equals_pinocchio_constraint_and_impulse_dynamics(stick_insect, core, rng):
    """Bilateral exact dynamics = pinocchio.constraintDynamics, the exact impact =
    pinocchio.impulseDynamics with zero restitution, for contact sets of 1..6 feet. Pinocchio
    solves the KKT system by its own (proximal, here exact) factorisation, a different route
    from the Delassus Cholesky: agreement to 1e-9 relative (the KKT system's conditioning)."""
    robot = stick_insect
    worst = 0.0
    for mask in all_masks(6)[1:]:
        q, v, terms, tau = random_state(robot, rng, mask, speed=0.3)
        core.set_state(q, v)
        data = robot.model.createData()
        models, datas = pinocchio_contacts(robot, mask)
        pin.initConstraintDynamics(robot.model, data, models, datas)
        a_pin = pin.constraintDynamics(robot.model, data, q, v, tau, models, datas, SETTINGS).copy()
        forces_pin = data.lambda_c.copy().reshape(-1, 3)
        got = core.contact_dynamics(tau, mask, unilateral=False)
        for value, reference in ((got["a"], a_pin), (got["forces"][mask], forces_pin)):
            error = np.abs(value - reference).max() / np.abs(reference).max()
            worst = max(worst, error)
            assert error < 1e-9
        v_pin = pin.impulseDynamics(robot.model, data, q, v, models, datas, 0.0, SETTINGS).copy()
        got = core.impact(mask, "exact", unilateral=False)
        for value, reference in ((got["v"], v_pin), (got["impulses"][mask], data.impulse_c.reshape(-1, 3))):
            error = np.abs(value - reference).max() / np.abs(reference).max()
            worst = max(worst, error)
            assert error < 1e-9
        # inelastic: the held feet stop
        assert np.abs((terms.foot_jacobians @ got["v"])[mask]).max() < 1e-12 * np.abs(v).max()
    WORST["vs pinocchio (a, f, v+, p)"] = worst


def test_no_contact_equals_aba(stick_insect, core, rng):
    robot = stick_insect
    data = robot.model.createData()
    for dynamics in ("exact", "thesis"):
        q, v, terms, tau = random_state(robot, rng, np.ones(6, dtype=bool), speed=0.3)
        core.set_state(q, v)
        got = core.contact_dynamics(tau, np.zeros(6, dtype=bool), dynamics)
        reference = pin.aba(robot.model, data, q, v, tau)
        np.testing.assert_allclose(got["a"], reference, rtol=0, atol=1e-10 * np.abs(reference).max())
        assert np.all(got["forces"] == 0.0)


def test_a_quadruped_with_its_own_leg_layout(solo12, rng):
    """The core is not tied to six legs or to the legs being v[6:] in leg order."""
    robot = solo12
    core = make_core(robot)
    n = robot.n_feet
    for _ in range(3):
        mask = rng.random(n) < 0.7
        q, v, terms, tau = random_state(robot, rng, mask, spread=0.03)
        core.set_state(q, v)
        for m in all_masks(n):
            for dynamics, mu in (("exact", None), ("exact", 0.3), ("thesis", None)):
                ref = contact_dynamics(robot, terms, tau, m, dynamics, friction=mu)
                compare_dynamics(
                    core.contact_dynamics(tau, m, dynamics, friction=mu), ref, f"solo12 {dynamics}", core.weight
                )
            for dynamics in ("exact", "thesis"):
                compare_impact(core.impact(m, dynamics), impact(robot, q, v, m, dynamics, terms=terms), "solo12 impact")


def test_dense_mass_factor_fallback(stick_insect, rng):
    """The dense Cholesky of M (used when a robot's legs couple) gives the same results as the
    legs-first elimination and the reference."""
    robot = stick_insect
    dense = make_core(robot, structured_mass=False)
    for trial in range(4):
        mask = rng.random(6) < 0.7
        q, v, terms, tau = random_state(robot, rng, mask, push=0.005)
        dense.set_state(q, v)
        normals = ground(NORMALS[trial], 6, rng)
        for dynamics, mu in (("exact", None), ("exact", 0.2), ("thesis", None)):
            ref = contact_dynamics(robot, terms, tau, mask, dynamics, normals=normals, friction=mu)
            compare_dynamics(
                dense.contact_dynamics(tau, mask, dynamics, normals=normals, friction=mu),
                ref,
                f"dense {dynamics}",
                dense.weight,
            )
        compare_impact(
            dense.impact(mask, "exact", normals=normals),
            impact(robot, q, v, mask, "exact", terms=terms, normals=normals),
            "dense impact",
        )
        dense.reset(True)
        close(dense.solve_mass(tau), np.linalg.solve(terms.M, tau), "dense solve_mass")


# ---------------------------------------------------------------------------- errors
def _message(function, *args, **kwargs):
    with pytest.raises(Exception) as error:
        function(*args, **kwargs)
    return type(error.value), str(error.value)


def test_errors_match_the_reference(stick_insect, core, rng):
    robot = stick_insect
    q, v, terms, tau = random_state(robot, rng, np.ones(6, dtype=bool))
    core.set_state(q, v)
    mask = np.ones(6, dtype=bool)
    cases = [
        (dict(tau=tau, in_contact=mask, dynamics="explicit"), InvalidInputError),
        (dict(tau=tau, in_contact=mask, dynamics="thesis", friction=0.5), InvalidInputError),
        (dict(tau=tau, in_contact=mask, friction=-1.0), InvalidInputError),
        (dict(tau=tau, in_contact=mask, friction=float("nan")), InvalidInputError),
        (dict(tau=tau, in_contact=mask, friction=float("inf")), InvalidInputError),
        (dict(tau=tau[:-1], in_contact=mask), InvalidInputError),
        (dict(tau=np.r_[tau[:6], np.nan, tau[7:-1], np.inf], in_contact=mask), NonFiniteError),
        (dict(tau=np.r_[0.0, 1e-3, tau[2:]], in_contact=mask), InvalidInputError),
        (dict(tau=tau, in_contact=mask[:5]), InvalidInputError),
        (dict(tau=tau, in_contact=mask, normals=np.ones((5, 3))), InvalidInputError),
    ]
    for kwargs, error_class in cases:
        ref_class, ref_message = _message(contact_dynamics, robot, terms, **kwargs)
        got_class, got_message = _message(core.contact_dynamics, **kwargs)
        assert ref_class is error_class and got_class is error_class, (kwargs, ref_class, got_class)
        assert got_message == ref_message
    for kwargs in (dict(dynamics="explicit"), dict(dynamics="thesis", friction=0.5), dict(friction=-2.5)):
        assert _message(core.impact, mask, **kwargs) == _message(impact, robot, q, v, mask, terms=terms, **kwargs)
    assert _message(core.impact, mask[:4]) == _message(impact, robot, q, v, mask[:4], terms=terms)
    assert _core.check_friction(None) is None and _core.check_friction(0.25) == 0.25


def test_singular_leg_raises_the_reference_error(stick_insect, core):
    """A straight or nearly straight leg: SingularJacobianError naming the leg, with the
    reference's message, in both modes and for impacts."""
    robot = stick_insect
    q0, v, tau = robot.initial_configuration(), np.zeros(robot.nv), np.zeros(robot.nv)
    for leg in range(robot.n_feet):
        for angle in (0.0, 2e-4):
            bent = q0.copy()
            bent[robot.leg_configuration_indices[leg, 2]] = angle
            terms = robot.compute_terms(bent, v)
            core.set_state(bent, v)
            for dynamics in ("exact", "thesis"):
                with pytest.raises(SingularJacobianError) as ref:
                    contact_dynamics(robot, terms, tau, np.zeros(6, dtype=bool), dynamics)
                with pytest.raises(SingularJacobianError) as got:
                    core.contact_dynamics(tau, np.zeros(6, dtype=bool), dynamics)
                assert got.value.leg == ref.value.leg == robot.leg_names[leg]
                assert got.value.limit == ref.value.limit
                if angle:  # a sigma_min well above round-off: the same message, digit for digit
                    assert ref.value.sigma_min > 1e-8
                    assert str(got.value) == str(ref.value)
                    np.testing.assert_allclose(got.value.sigma_min, ref.value.sigma_min, rtol=1e-9)
                else:  # exactly straight: sigma_min is round-off, ~1e-18 m, on both sides
                    assert abs(got.value.sigma_min - ref.value.sigma_min) < 1e-15
                with pytest.raises(SingularJacobianError) as got:
                    core.impact(np.ones(6, dtype=bool), dynamics)
                assert got.value.leg == robot.leg_names[leg]


def test_singular_mixed_system_is_a_solver_error():
    with pytest.raises(SolverError, match="contact system with sliding feet is singular: Singular matrix"):
        _core.solve_mixed(np.array([[1.0, 2.0], [2.0, 4.0]]), np.ones(2))
    with pytest.raises(SolverError) as ref:
        py_friction.solve_mixed(np.array([[1.0, 2.0], [2.0, 4.0]]), np.ones(2))
    assert str(ref.value) == "contact system with sliding feet is singular: Singular matrix"
