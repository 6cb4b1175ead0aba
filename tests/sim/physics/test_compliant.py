"""Compliant (spring-damper) feet: sim.compliant."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim import SimulationConfig, simulate
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import CompliantContact, CompliantIntegrator, ContactState, mechanical_energy

DT = 1e-4


def hold(robot, q, integrator, duration, kp_scale=0.5):
    """Stand with the joint-PD-plus-feed-forward controller; returns the last step."""
    state = integrator.initial_state(q)
    v = np.zeros(robot.nv)
    terms = robot.compute_terms(q, v)
    joint_reference = q[robot.leg_configuration_indices.ravel()]
    kp = kp_scale * robot.total_mass * robot.gravity_magnitude * 0.02
    for _ in range(int(round(duration / DT))):
        tau = holding_torque(robot, terms, joint_reference, state.in_contact, kp, 0.02 * kp)
        result = integrator.step(q, v, tau, state, DT, terms=terms)
        q, v, state, terms = result.q, result.v, result.state, result.terms
    return result


def test_standing_feet_carry_the_weight_and_sink_by_weight_over_stiffness(stick_insect):
    """At rest the springs carry m g, and each foot sinks by its normal force over k."""
    robot, q = stick_insect, stick_insect.initial_configuration()
    contact = CompliantContact(stiffness=800.0, damping=0.6)
    result = hold(robot, q, CompliantIntegrator(robot, contact), duration=0.3)
    weight = robot.total_mass * robot.gravity_magnitude
    assert result.state.in_contact.all()
    np.testing.assert_allclose(result.forces[:, 2].sum(), weight, rtol=2e-3)
    depth = -robot.foot_positions(result.q)[:, 2]
    np.testing.assert_allclose(depth, result.forces[:, 2] / contact.stiffness, rtol=2e-2, atol=1e-8)
    assert np.abs(result.v).max() < 1e-3


def spring_energy(contact, feet, state):
    """Potential energy stored in the normal and tangential springs (J)."""
    energy = 0.0
    for k in np.flatnonzero(state.in_contact):
        depth = max(-feet[k, 2], 0.0)
        offset = feet[k, :2] - state.anchors[k, :2]
        energy += 0.5 * contact.stiffness * depth**2 + 0.5 * contact.k_t * offset @ offset
    return energy


def passive_drop_energy_rise(robot, contact, dt, duration=0.12):
    """Largest rise of kinetic + gravity + spring energy over a passive drop from 0.2 mm
    (zero torque: the insect lands and its legs fold)."""
    q = robot.initial_configuration()
    q[2] += 2e-4
    integrator = CompliantIntegrator(robot, contact)
    state = ContactState.airborne(robot.n_feet)
    v = np.zeros(robot.nv)
    tau = np.zeros(robot.nv)
    energies = []
    landed = False
    for _ in range(int(round(duration / dt))):
        result = integrator.step(q, v, tau, state, dt)
        q, v, state = result.q, result.v, result.state
        landed |= bool(state.in_contact.any())
        feet = robot.foot_positions(q)
        energies.append(mechanical_energy(robot, q, v) + spring_energy(contact, feet, state))
    energies = np.array(energies)
    assert landed
    return float((energies - np.minimum.accumulate(energies)).max()), energies


def test_undamped_springs_conserve_energy_as_dt_shrinks(stick_insect):
    """Without dampers the only energy error is the time step's: the largest rise of the
    total energy (springs included) falls at least linearly as dt halves, and the spring
    energy is there to balance (the total does not simply drop by the stored energy)."""
    robot, _ = stick_insect, stick_insect.initial_configuration()
    contact = CompliantContact(stiffness=500.0, damping=0.0)
    rises = [passive_drop_energy_rise(robot, contact, dt)[0] for dt in (1e-4, 5e-5, 2.5e-5)]
    assert rises[1] < 0.75 * rises[0] and rises[2] < 0.5 * rises[1], rises


def test_damper_dissipates(stick_insect):
    """With dampers the drop ends with less energy than it started with, and less than
    without them."""
    robot, _ = stick_insect, stick_insect.initial_configuration()
    _, damped = passive_drop_energy_rise(robot, CompliantContact(stiffness=500.0, damping=0.5), 1e-4)
    _, undamped = passive_drop_energy_rise(robot, CompliantContact(stiffness=500.0, damping=0.0), 1e-4)
    assert damped[-1] < damped[0]
    assert damped[-1] < undamped[-1]


def _walk(contact_model, stiffness=None, duration=0.4):
    # The feet start on their paths (start_pose="gait"): the thesis's start leaves them up to L/2
    # from where the gait wants them, and with issue 22's shifted strokes that first lurch (3.5 mm
    # back) takes the rigid and the compliant walks 1.75 mm apart within 30 ms at every stiffness.
    changes = {"r": 0.5, "duration": duration, "contact_model": contact_model, "start_pose": "gait"}
    if stiffness is not None:
        # The same damping ratio at every stiffness: c grows as sqrt(k).
        changes.update(contact_stiffness=stiffness, contact_damping=0.5 * np.sqrt(stiffness / 500.0))
    return simulate(SimulationConfig().replace(**changes))


@pytest.mark.long
def test_walk_converges_to_the_rigid_walk_as_stiffness_grows():
    """Rigid contact is the stiff limit: the body trajectory's distance from the rigid
    walk's falls with every tenfold increase in stiffness."""
    rigid = _walk("rigid")
    errors = []
    for stiffness in (1e2, 1e3, 1e4, 1e5):
        compliant = _walk("compliant", stiffness)
        assert not compliant.fell
        errors.append(np.abs(compliant.q[:, :3] - rigid.q[:, :3]).max())
    assert all(later < earlier for earlier, later in pairwise(errors)), errors
    assert errors[-1] < 0.1 * errors[0], errors


def test_bad_parameters_are_refused():
    with pytest.raises(InvalidInputError, match="stiffness"):
        CompliantContact(stiffness=0.0)
    with pytest.raises(InvalidInputError, match="damping"):
        CompliantContact(damping=-1.0)
    with pytest.raises(InvalidInputError, match="mu"):
        CompliantContact(friction=-0.5)
    with pytest.raises(InvalidInputError, match="compliant"):
        SimulationConfig(contact_model="compliant", dynamics="thesis")
    with pytest.raises(InvalidInputError, match="contact_model"):
        SimulationConfig(contact_model="soft")
