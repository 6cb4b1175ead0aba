"""The rigid model's time stepping: convergence, energy, impacts, touchdown location (thesis 3.4, 5.2.1)."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pinocchio as pin
import pytest

from reference import solo_standing
from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.sim.experiments.standing import standing_drift
from stickinsect.sim.physics import ContactState, FlatGround, RigidIntegrator, body_wrench_force, mechanical_energy

DT = 1e-4


def fly(robot, integrator, q, v, duration, dt):
    """Free flight (no ground: it is far below), zero torque."""
    state = ContactState.airborne(robot.n_feet)
    tau = np.zeros(robot.nv)
    terms = None
    for _ in range(int(round(duration / dt))):
        result = integrator.step(q, v, tau, state, dt, terms=terms)
        q, v, terms = result.q, result.v, result.terms
    return q, v


def flight_start(robot, q0, seed=0):
    rng = np.random.default_rng(seed)
    v = rng.normal(scale=1.0, size=robot.nv)
    return q0.copy(), v


@pytest.mark.parametrize("scheme", ["euler", "semi_implicit"])
def test_first_order_convergence_and_energy(stick_insect, scheme):
    """As dt halves, the state error and the energy error of free flight halve (order 1)."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    integrator = RigidIntegrator(robot, scheme=scheme, ground=FlatGround(-1e3))
    q, v = flight_start(robot, q0)
    energy0 = mechanical_energy(robot, q, v)
    duration = 0.02
    states, energy_errors = [], []
    for dt in (4e-4, 2e-4, 1e-4, 5e-5):
        q1, v1 = fly(robot, integrator, q, v, duration, dt)
        states.append((q1, v1))
        energy_errors.append(abs(mechanical_energy(robot, q1, v1) - energy0))
    differences = [
        np.linalg.norm(np.r_[pin.difference(robot.model, a[0], b[0]), a[1] - b[1]]) for a, b in pairwise(states)
    ]
    state_orders = np.log2(np.array(differences[:-1]) / np.array(differences[1:]))
    energy_orders = np.log2(np.array(energy_errors[:-1]) / np.array(energy_errors[1:]))
    assert np.all(np.abs(state_orders - 1.0) < 0.15), state_orders
    assert np.all(np.abs(energy_orders - 1.0) < 0.25), energy_orders


def test_free_flight_matches_aba(stick_insect):
    """One Euler step is q (+) dt v, v + dt ABA(q, v, 0)."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    q, v = flight_start(robot, q0, seed=1)
    result = RigidIntegrator(robot, scheme="euler", ground=FlatGround(-1.0)).step(
        q, v, np.zeros(robot.nv), ContactState.airborne(6), DT
    )
    a = pin.aba(robot.model, robot.model.createData(), q, v, np.zeros(robot.nv))
    np.testing.assert_allclose(result.v, v + DT * a, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(result.q, pin.integrate(robot.model, q, DT * v), rtol=1e-12, atol=1e-15)


def drop(robot, q0, height, duration, scheme="semi_implicit", dynamics="exact", locate=True, tilt=(0.05, 0.08)):
    """The passive robot (zero torque), tilted, dropped from ``height`` above standing."""
    integrator = RigidIntegrator(robot, scheme=scheme, dynamics=dynamics, locate_touchdown=locate)
    rotation = np.zeros(robot.nv)
    rotation[3:5] = tilt
    q = pin.integrate(robot.model, q0, rotation)
    q[2] += height
    v = np.zeros(robot.nv)
    state = ContactState.airborne(robot.n_feet)
    tau = np.zeros(robot.nv)
    energies = [mechanical_energy(robot, q, v)]
    lowest, impacts, terms = np.inf, [], None
    for _ in range(int(round(duration / DT))):
        result = integrator.step(q, v, tau, state, DT, terms=terms)
        q, v, state, terms = result.q, result.v, result.state, result.terms
        energies.append(mechanical_energy(robot, q, v))
        lowest = min(lowest, float(terms.foot_positions[:, 2].min()))
        if result.touchdowns.any():
            impacts.append(energies[-2] - energies[-1])
    return np.array(energies), lowest, impacts, state


@pytest.mark.parametrize("dynamics", ["exact", "thesis"])
def test_passive_drop(stick_insect, dynamics):
    """Feet land on the ground (<= 0.1 um deep), energy never grows, impacts remove energy."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    energies, lowest, impacts, state = drop(robot, q0, 0.003, 0.035, dynamics=dynamics)
    assert state.in_contact.sum() >= 3
    assert lowest > -1e-7
    growth = np.diff(energies)
    assert growth.max() <= 1e-12 * energies[0]
    assert len(impacts) >= 3 and min(impacts) > 0.0


def test_touchdown_location_stops_sinking(stick_insect):
    """Without event location (the thesis's step 1) feet sink about v dt; with it they do not."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    _, located, _, _ = drop(robot, q0, 0.003, 0.028, scheme="euler")
    _, late, _, _ = drop(robot, q0, 0.003, 0.028, scheme="euler", locate=False)
    assert late < -1e-6  # ~ 0.24 m/s * 1e-4 s
    assert located > 0.2 * late


def test_quadruped_runs_through_the_same_code(solo12):
    robot, q0 = solo12, solo_standing(solo12)
    report = standing_drift(robot, q0, duration=0.1, dt=DT)
    assert report.liftoffs == 0 and report.max_drift < 1e-8
    energies, lowest, impacts, state = drop(robot, q0, 0.02, 0.075, tilt=(0.02, 0.03))
    print(len(impacts), state.in_contact)
    assert lowest > -1e-6 and len(impacts) >= 1 and min(impacts) > 0.0
    assert np.diff(energies).max() <= 1e-12 * energies[0]


def test_bad_step_input(stick_insect):
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    integrator = RigidIntegrator(robot)
    state = integrator.initial_state(q0)
    assert state.in_contact.all()
    v, tau = np.zeros(robot.nv), np.zeros(robot.nv)
    for dt in (0.0, -1e-4):
        with pytest.raises(InvalidInputError):
            integrator.step(q0, v, tau, state, dt)
    for dt in (np.nan, np.inf):
        with pytest.raises(NonFiniteError):
            integrator.step(q0, v, tau, state, dt)
    bad = tau.copy()
    bad[8] = np.inf
    with pytest.raises(NonFiniteError):
        integrator.step(q0, v, bad, state, DT)
    with pytest.raises(InvalidInputError):
        RigidIntegrator(robot, scheme="rk45")
    with pytest.raises(InvalidInputError):
        integrator.step(q0, v, tau, ContactState(np.ones(7, dtype=bool), np.zeros((7, 3))), DT)


def test_push_in_flight_changes_momentum_by_its_impulse(stick_insect):
    """Newton's second law for the whole insect: far above the ground, the total linear
    momentum changes by (F + m g) T under a constant push F, to first order in dt (the
    error halves with dt) and to 0.1 % at the walk's dt."""
    robot, q0 = stick_insect, stick_insect.initial_configuration()
    integrator = RigidIntegrator(robot, ground=FlatGround(-1e3))
    force = np.array([3e-3, -2e-3, 1e-3])
    duration = 0.02
    gravity = robot.total_mass * np.array([0.0, 0.0, -robot.gravity_magnitude])
    expected = (force + gravity) * duration

    def momentum(q, v):
        pin.ccrba(robot.model, robot.data, q, v)
        return robot.data.hg.linear.copy()

    def momentum_error(dt):
        q, v = q0.copy(), np.zeros(robot.nv)
        state = ContactState.airborne(robot.n_feet)
        start = momentum(q, v)
        for _ in range(int(round(duration / dt))):
            external = body_wrench_force(robot, q, force)
            result = integrator.step(q, v, np.zeros(robot.nv), state, dt, external_force=external)
            q, v = result.q, result.v
        return np.linalg.norm(momentum(q, v) - start - expected)

    errors = [momentum_error(dt) for dt in (DT, DT / 2)]
    assert errors[0] < 1e-3 * np.linalg.norm(expected)
    assert 1.7 < errors[0] / errors[1] < 2.3, errors


def test_old_module_path_still_imports_the_rigid_integrator():
    """``sim.physics.integrators`` was renamed ``rigid_integrator`` (it holds only that one); the
    old path stays an alias for a release: the same objects, not copies."""
    from stickinsect.sim.physics import integrators, rigid_integrator

    assert integrators.RigidIntegrator is rigid_integrator.RigidIntegrator is RigidIntegrator
    assert integrators.SCHEMES is rigid_integrator.SCHEMES
    assert integrators.__all__ == ["SCHEMES", "RigidIntegrator"]
