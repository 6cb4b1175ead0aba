"""The contact-model interface (contact_model.py): the registry, a model added from outside
the package and run by ``simulate``, and the contract every registered model keeps."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim import SimulationConfig, simulate
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import (
    CONTACT_MODELS,
    ContactModel,
    ContactState,
    FlatGround,
    StepResult,
    body_wrench_force,
    register_contact_model,
)
from stickinsect.sim.physics.inputs import applied_force

DT = 1e-4


class Floating(ContactModel):
    """No ground at all: free fall, ``vdot = aba(q, v, tau)``, by semi-implicit Euler."""

    def __init__(self, robot, ground=None):
        super().__init__(robot, ground)
        self.data = robot.model.createData()

    @classmethod
    def from_config(cls, robot, config, ground):
        return cls(robot, ground)

    def initial_state(self, q, tolerance=1e-6):
        return ContactState.airborne(self.robot.n_feet)

    def step(self, q, v, tau, state, dt, terms=None, external_force=None):
        robot = self.robot
        tau = applied_force(robot, tau, external_force)
        if terms is None:
            terms = robot.compute_terms(q, v)
        v_new = terms.v + dt * pin.aba(robot.model, self.data, terms.q, terms.v, tau)
        q_new = pin.integrate(robot.model, terms.q, dt * v_new)
        n = robot.n_feet
        none = np.zeros(n, dtype=bool)
        return StepResult(
            q=q_new,
            v=v_new,
            state=state.copy(),
            forces=np.zeros((n, 3)),
            impulses=np.zeros((n, 3)),
            touchdowns=none,
            liftoffs=none,
            slips=none,
            substeps=1,
            terms=robot.compute_terms(q_new, v_new),
        )


@pytest.fixture
def floating():
    """The "floating" model, registered for the test only."""
    register_contact_model("floating", Floating)
    try:
        yield "floating"
    finally:
        del CONTACT_MODELS["floating"]


def test_built_in_models_are_registered():
    assert tuple(CONTACT_MODELS)[:2] == ("rigid", "compliant")
    assert all(issubclass(model, ContactModel) for model in CONTACT_MODELS.values())


def test_registry_refuses_bad_entries(floating):
    with pytest.raises(InvalidInputError, match="'floating' is already registered"):
        register_contact_model("floating", Floating)
    with pytest.raises(InvalidInputError, match="ContactModel subclass"):
        register_contact_model("nothing", object)
    with pytest.raises(InvalidInputError, match="without spaces"):
        register_contact_model("two words", Floating)
    assert "nothing" not in CONTACT_MODELS


def test_config_choices_follow_the_registry(floating):
    assert SimulationConfig(contact_model="floating").contact_model == "floating"
    del CONTACT_MODELS["floating"]
    try:
        with pytest.raises(InvalidInputError, match="floating"):
            SimulationConfig(contact_model="floating")
    finally:
        register_contact_model("floating", Floating)


def test_each_model_checks_its_configuration():
    with pytest.raises(InvalidInputError, match="contact_model 'compliant'"):
        SimulationConfig(contact_model="compliant", dynamics="thesis")
    with pytest.raises(InvalidInputError, match="mu = 0.5"):
        SimulationConfig(friction=0.5, dynamics="thesis")
    SimulationConfig(contact_model="compliant", friction=0.5)  # compliant feet carry friction


def test_a_model_registered_from_outside_runs_a_simulation_in_free_fall(floating, stick_insect):
    """With no ground, the centre of mass falls as z0 - g t^2 / 2 whatever the legs do, to
    the first order of semi-implicit Euler: a particle's z_n = z0 - g dt^2 n (n + 1) / 2 is
    g dt t / 2 below (measured: 0.4993 g dt t); and it keeps its x, y (measured: 1e-7 m)."""
    result = simulate(SimulationConfig(duration=0.05).replace(contact_model="floating"))
    robot = stick_insect
    data = robot.model.createData()
    centres = np.array([pin.centerOfMass(robot.model, data, q) for q in result.q])
    assert result.time[-1] > 0.02 and len(result.time) > 4
    assert not result.in_contact.any() and np.all(result.contact_forces == 0.0)
    g = robot.gravity_magnitude
    fall = centres[:, 2] - centres[0, 2]
    exact = -0.5 * g * result.time**2
    assert np.all(np.abs(fall - exact) <= 0.5 * g * DT * result.time * 1.01 + 1e-12)
    assert np.abs(fall[-1]) > 100 * g * DT * result.time[-1]  # the fall is far above the error
    assert np.abs(centres[:, :2] - centres[0, :2]).max() < 1e-2 * g * DT * result.time[-1]


# ---------------------------------------------------------------------------- the contract
@pytest.fixture(params=[*CONTACT_MODELS, "floating"])
def model(request, stick_insect):
    """Every registered model, and one added from outside, built from a configuration."""
    if request.param == "floating":
        request.getfixturevalue("floating")
    config = SimulationConfig(contact_model=request.param)
    return CONTACT_MODELS[request.param].from_config(stick_insect, config, FlatGround())


def yawed_stance(robot, yaw=0.7):
    """The thesis's initial configuration turned by ``yaw`` about z: feet still on the ground."""
    q = robot.initial_configuration()
    q[3:7] = pin.Quaternion(pin.utils.rpyToMatrix(0.0, 0.0, yaw)).coeffs()
    return q


def test_initial_state_and_step_shapes(model, stick_insect):
    robot = stick_insect
    q = yawed_stance(robot)
    n = robot.n_feet
    state = model.initial_state(q)
    assert isinstance(state, ContactState)
    assert state.in_contact.shape == (n,) and state.in_contact.dtype == bool
    assert state.anchors.shape == (n, 3)
    grounded = state.in_contact
    np.testing.assert_allclose(state.anchors[grounded], robot.foot_positions(q)[grounded], atol=1e-6)
    assert np.all(np.isnan(state.anchors[~grounded]))
    before = state.copy()
    terms = robot.compute_terms(q, np.zeros(robot.nv))
    tau = holding_torque(robot, terms, q[robot.leg_configuration_indices.ravel()], state.in_contact, 0.0, 0.0)
    result = model.step(q, np.zeros(robot.nv), tau, state, DT, terms=terms)
    assert isinstance(result, StepResult)
    assert result.q.shape == (robot.nq,) and result.v.shape == (robot.nv,)
    assert abs(np.linalg.norm(result.q[3:7]) - 1.0) < 1e-12
    assert result.forces.shape == (n, 3) and result.impulses.shape == (n, 3)
    for mask in (result.touchdowns, result.liftoffs, result.slips, result.state.in_contact):
        assert mask.shape == (n,) and mask.dtype == bool
    assert result.substeps >= 1
    np.testing.assert_array_equal(result.terms.q, result.q)
    np.testing.assert_array_equal(result.terms.foot_positions, robot.compute_terms(result.q, result.v).foot_positions)
    # The state passed in is not modified.
    np.testing.assert_array_equal(state.in_contact, before.in_contact)
    np.testing.assert_array_equal(state.anchors, before.anchors)


def test_step_is_deterministic(model, stick_insect):
    robot = stick_insect
    q = yawed_stance(robot)
    rng = np.random.default_rng(5)
    v = 0.01 * rng.normal(size=robot.nv)
    tau = np.zeros(robot.nv)
    tau[6:] = 1e-4 * rng.normal(size=robot.nv - 6)
    state = model.initial_state(q)
    first = model.step(q, v, tau, state, DT)
    second = model.step(q, v, tau, state, DT)
    for name in ("q", "v", "forces", "impulses"):
        np.testing.assert_array_equal(getattr(first, name), getattr(second, name))
    np.testing.assert_array_equal(first.state.in_contact, second.state.in_contact)


def test_forces_are_in_the_inertial_frame(model, stick_insect):
    """Newton for the whole insect, turned by a yaw and pushed sideways: the linear
    momentum changes by the sum over the steps of dt (ground forces + push - m g z) plus
    the impulses, with every vector in the inertial frame I (to first order in dt).

    Measured: 8e-6 of m g T for each built-in model; forces read in body axes miss by 1e-2."""
    robot = stick_insect
    q, v = yawed_stance(robot), np.zeros(robot.nv)
    state = model.initial_state(q)
    push = np.array([2e-3, -1e-3, 0.0])
    weight = robot.total_mass * robot.gravity_magnitude
    joint_reference = q[robot.leg_configuration_indices.ravel()]
    data = robot.model.createData()

    def momentum(q, v):
        pin.ccrba(robot.model, data, q, v)
        return data.hg.linear.copy()

    start = momentum(q, v)
    expected = np.zeros(3)
    terms = robot.compute_terms(q, v)
    steps = 100
    for _ in range(steps):
        tau = holding_torque(robot, terms, joint_reference, state.in_contact, 0.5 * weight * 0.02, 0.0)
        external = body_wrench_force(robot, q, push)
        result = model.step(q, v, tau, state, DT, terms=terms, external_force=external)
        expected += DT * (result.forces.sum(axis=0) + push - np.array([0.0, 0.0, weight])) + result.impulses.sum(axis=0)
        q, v, state, terms = result.q, result.v, result.state, result.terms
    error = np.linalg.norm(momentum(q, v) - start - expected)
    assert error < 1e-4 * weight * steps * DT, (error, weight * steps * DT)
