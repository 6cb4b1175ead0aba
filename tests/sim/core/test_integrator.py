"""The core's terrains, contact state, touchdown location and rigid integrator against the
Python reference (sim/physics/ground.py, heightfield.py, blocks.py, state.py, touchdown.py,
rigid_integrator.py)."""

from __future__ import annotations

import numpy as np
import pytest

from core_parity import Worst, pd_torque, same_error, standing_start
from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.core import _core
from stickinsect.sim.core.walk import core_contact_state
from stickinsect.sim.physics import touchdown as reference_touchdown
from stickinsect.sim.physics.blocks import Blocks
from stickinsect.sim.physics.ground import FlatGround, Slope
from stickinsect.sim.physics.heightfield import HeightField
from stickinsect.sim.physics.inputs import body_wrench_force
from stickinsect.sim.physics.rigid_integrator import RigidIntegrator
from stickinsect.sim.physics.state import ContactState, StepResult
from stickinsect.sim.physics.terrain_spec import terrain_from_spec
from stickinsect.sim.simulation import Simulation

#: One of each terrain kind, as the run's specs build them (bumps and steps), plus raw ones.
TERRAINS = {
    "flat": FlatGround(),
    "flat_raised": FlatGround(0.0123),
    "slope": Slope(0.1),
    "slope_xy": Slope(-0.2, 0.15, height=0.003),
    "slope_zero": Slope(0.0),
    "steps": terrain_from_spec("steps:height=0.01,depth=0.05"),
    "blocks": Blocks(
        [[0.0, 0.05, -0.02, 0.03, 0.01], [0.03, 0.08, 0.0, 0.05, 0.02], [-0.05, -0.01, -0.05, 0.0, 0.005]],
        base_height=-0.002,
        bevel=0.004,
    ),
    "bumps": terrain_from_spec("bumps:amplitude=0.004"),
    "field": HeightField(np.random.default_rng(3).uniform(-0.01, 0.01, (5, 7)), (0.02, 0.03), origin=(-0.05, -0.04)),
}


def _points(terrain, rng, n=400):
    """Random points over (and beyond) the terrain's interesting part, plus edges and nodes."""
    points = np.column_stack([rng.uniform(-0.1, 0.3, n), rng.uniform(-0.12, 0.12, n), rng.uniform(-0.02, 0.05, n)])
    extra = []
    if isinstance(terrain, Blocks):
        for x_min, x_max, y_min, y_max, _ in terrain.blocks:
            for x in (x_min, x_max, x_min - terrain.bevel, x_max + terrain.bevel, x_min - terrain.bevel / 2):
                for y in (y_min, y_max, 0.5 * (y_min + y_max), y_max + terrain.bevel / 3):
                    extra.append((x, y, 0.01))
    if isinstance(terrain, HeightField):
        ny, nx = terrain.grid.shape
        for i in (0, 1, nx - 1, nx // 2):
            for j in (0, 1, ny - 1, ny // 2):
                x, y = terrain.origin + (i, j) * terrain.spacing
                extra += [(x, y, 0.0), (x + 1e-3 * terrain.spacing[0], y, 0.0), (x - 10.0, y + 10.0, 0.0)]
    return np.vstack([points, np.array(extra).reshape(-1, 3)])


@pytest.mark.parametrize("name", sorted(TERRAINS))
def test_terrain_equals_the_reference(name, rng):
    reference = TERRAINS[name]
    core = _core.terrain_from_reference(reference)
    points = _points(reference, rng)
    assert core.is_flat == reference.is_flat
    # Bitwise where the arithmetic is the same; Slope's x g0 + y g1 is a numpy dot product
    # (BLAS may fuse or reorder), hence the last-place tolerance.
    np.testing.assert_allclose(core.heights(points), reference.heights(points), rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(core.clearances(points), reference.clearances(points), rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(core.surface_points(points), reference.surface_points(points), rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(core.normals(points), reference.normals(points), rtol=1e-15, atol=1e-16)
    for p in points[:20]:
        assert core.height(p[0], p[1]) == pytest.approx(reference.height(p[0], p[1]), rel=1e-15, abs=1e-17)
        np.testing.assert_allclose(core.normal(p[0], p[1]), reference.normal(p[0], p[1]), rtol=1e-15, atol=1e-16)
    normals = core.normals(points)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-15)
    assert (normals[:, 2] > 0).all()


def test_terrains_differ():
    """The comparison can fail: different terrains give different heights."""
    points = _points(TERRAINS["bumps"], np.random.default_rng(1))
    a = _core.terrain_from_reference(TERRAINS["bumps"]).heights(points)
    b = _core.terrain_from_reference(TERRAINS["field"]).heights(points)
    assert np.abs(a - b).max() > 1e-3


def test_blocks_are_continuous_and_ramp_over_the_bevel():
    reference = TERRAINS["blocks"]
    core = _core.terrain_from_reference(reference)
    # Along a line across the first block's x_min edge: base -> top over one bevel.
    y = 0.005
    x = np.linspace(-0.01, 0.002, 2001)
    points = np.column_stack([x, np.full_like(x, y), np.zeros_like(x)])
    heights = core.heights(points)
    assert np.abs(np.diff(heights)).max() < 0.02 / 0.004 * (x[1] - x[0]) * 1.0001
    assert heights[0] == reference.base_height and heights[-1] == 0.01


def test_height_field_nan_points_give_nan(rng):
    core = _core.terrain_from_reference(TERRAINS["bumps"])
    points = np.array([[np.nan, 0.0, 0.0], [0.0, np.nan, 0.0], [0.01, 0.01, 0.0]])
    heights = core.heights(points)
    assert np.isnan(heights[:2]).all() and np.isfinite(heights[2])
    assert np.isnan(core.normals(points)[:2]).all()
    reference = TERRAINS["bumps"].heights(points)
    np.testing.assert_array_equal(np.isnan(heights), np.isnan(reference))


def test_height_field_raise_outside():
    grid = np.arange(12.0).reshape(3, 4) * 1e-3
    reference = HeightField(grid, 0.01, origin=(0.1, -0.2), outside="raise")
    core = _core.terrain_from_reference(reference)
    inside = np.array([[0.11, -0.19, 0.0], [0.13, -0.18, 0.5]])
    np.testing.assert_array_equal(core.heights(inside), reference.heights(inside))
    outside = np.array([[0.11, -0.19, 0.0], [0.2, -0.19, 0.25]])
    with pytest.raises(InvalidInputError) as expected:
        reference.heights(outside)
    with pytest.raises(InvalidInputError) as got:
        core.heights(outside)
    assert str(got.value) == str(expected.value)


@pytest.mark.parametrize(
    "build",
    [
        lambda lib: lib.FlatGround(float("inf")),
        lambda lib: lib.Slope(2.0),
        lambda lib: lib.Slope(0.1, -1.6),
        lambda lib: lib.Slope(0.1, 0.0, float("nan")),
        lambda lib: lib.Blocks(np.array([[0.0, 0.1, 0.0, 0.1, 0.01]]), base_height=0.02),
        lambda lib: lib.Blocks(np.array([[0.1, 0.0, 0.0, 0.1, 0.01]])),
        lambda lib: lib.Blocks(np.array([[0.0, 0.1, 0.0, 0.1, 0.01]]), bevel=0.0),
        lambda lib: lib.Blocks(np.array([[0.0, 0.1, 0.0, 0.1, 0.01]]), bevel=-1e-5),
        lambda lib: lib.HeightField(np.zeros((3, 3)), np.array([0.01, 0.0]), np.zeros(2)),
        lambda lib: lib.HeightField(np.zeros((3, 3)), np.array([0.01, 0.01]), np.zeros(2), "wrap"),
    ],
)
def test_terrain_errors_equal_the_reference(build):
    import stickinsect.sim.physics.blocks as blocks
    import stickinsect.sim.physics.ground as ground
    import stickinsect.sim.physics.heightfield as heightfield

    class Reference:
        FlatGround, Slope, Blocks, HeightField = ground.FlatGround, ground.Slope, blocks.Blocks, heightfield.HeightField

    with pytest.raises(InvalidInputError) as expected:
        build(Reference)
    with pytest.raises(InvalidInputError) as got:
        build(_core)
    assert type(got.value) is type(expected.value)
    if "spacing" not in str(expected.value):  # numpy prints arrays, the core lists
        assert str(got.value) == str(expected.value)


def test_non_finite_terrain_data_is_refused():
    with pytest.raises(NonFiniteError):
        _core.HeightField(np.array([[0.0, np.nan], [0.0, 0.0]]), np.array([0.01, 0.01]), np.zeros(2))
    with pytest.raises(NonFiniteError):
        _core.Blocks(np.array([[0.0, np.inf, 0.0, 0.1, 0.01]]))


# --------------------------------------------------------------------------- contact state
def _states(n, rng):
    for _ in range(20):
        in_contact = rng.random(n) < 0.5
        anchors = np.where(in_contact[:, None], rng.normal(size=(n, 3)), np.nan)
        sliding = in_contact & (rng.random(n) < 0.5)
        directions = np.where(sliding[:, None], rng.normal(size=(n, 3)), 0.0)
        yield ContactState(in_contact, anchors, sliding, directions)


def _same_state(core, reference):
    np.testing.assert_array_equal(core.in_contact, reference.in_contact)
    np.testing.assert_allclose(core.anchors, reference.anchors, rtol=1e-15, atol=1e-17)  # Slope: a BLAS dot
    np.testing.assert_array_equal(core.sliding, reference.sliding)
    np.testing.assert_array_equal(core.slip_directions, reference.slip_directions)


def test_contact_state_updates_equal_the_reference(rng):
    n = 6
    for reference in _states(n, rng):
        core = core_contact_state(reference)
        _same_state(core, reference)
        for operation in ("put_down", "lift", "stick", "set_sliding"):
            feet = rng.random(n) < 0.5
            points = rng.normal(size=(n, 3))
            args = (feet, points) if operation in ("put_down", "set_sliding") else (feet,)
            getattr(reference, operation)(*args)
            getattr(core, operation)(*args)
            _same_state(core, reference)


def test_contact_state_constructors(rng):
    _same_state(_core.ContactState.airborne(6), ContactState.airborne(6))
    for name in ("flat", "slope_xy", "bumps", "steps"):
        terrain = TERRAINS[name]
        feet = rng.uniform(-0.05, 0.1, (6, 3))
        feet[::2, 2] = terrain.heights(feet[::2]) + rng.uniform(-1e-6, 1e-6, 3)
        reference = ContactState.from_feet(feet, terrain)
        assert reference.in_contact.any()
        _same_state(_core.ContactState.from_feet(feet, _core.terrain_from_reference(terrain)), reference)
        _same_state(_core.ContactState(reference.in_contact, reference.anchors), reference)


# --------------------------------------------------------------------------- touchdown location
@pytest.fixture(scope="module")
def core_robot(stick_insect):
    return _core.Robot(
        str(stick_insect.urdf_path), list(stick_insect.foot_frame_names), stick_insect.singular_tolerance
    )


def test_first_root_equals_the_reference(rng):
    cases = [
        (1e-4, -0.1, 0.0, 1e-3),
        (1e-4, -0.1, 5.0, 1e-3),
        (1e-4, 0.1, -500.0, 1e-3),
        (1e-4, -0.2, 100.0, 1e-3),
        (1e-4, -0.1, 1e-301, 1e-3),
        (1e-4, 0.0, 0.0, 1e-3),
        (1e-4, -0.1, 50.0, 2e-3),
        (1e-6, -1e-3, 1e-6, 1e-3),
    ]
    for _ in range(3000):
        c0 = 10 ** rng.uniform(-7, -3)
        c1 = rng.normal() * 10 ** rng.uniform(-3, 0)
        c2 = rng.normal() * 10 ** rng.uniform(-2, 3)
        cases.append((c0, c1, c2, 10 ** rng.uniform(-4, -2)))
    hits = 0
    for case in cases:
        expected = reference_touchdown.first_root(*case)
        got = _core.first_root(*case)
        assert got == expected, case
        hits += np.isfinite(expected)
    assert 100 < hits < len(cases) - 100  # both outcomes are exercised


#: Where the robot stands on each terrain (body x, y), so that feet meet its features.
_STANDS = {
    "flat": (0.0, 0.0),
    "flat_raised": (0.0, 0.0),
    "slope_xy": (0.0, 0.0),
    "steps": (0.02, 0.0),
    "blocks": (0.01, 0.0),
    "bumps": (0.05, 0.02),
    "field": (0.0, 0.0),
}


def _near_ground(robot, terrain, rng, x_y=(0.0, 0.0)):
    """A state with the lowest foot 10 um .. 1 mm above the terrain and the feet moving."""
    q = robot.initial_configuration()
    q[:2] = x_y
    q[7:] += rng.uniform(-0.15, 0.15, robot.nv - 6)
    rotation = rng.normal(size=3) * 0.05
    import pinocchio as pin

    q[3:7] = pin.Quaternion(pin.exp3(rotation)).coeffs()
    feet = robot.compute_terms(q, np.zeros(robot.nv)).foot_positions
    q[2] -= terrain.clearances(feet).min() - 10 ** rng.uniform(-5, -3)
    v = rng.normal(size=robot.nv) * 0.05
    v[2] -= 0.05
    return q, v


@pytest.mark.parametrize("name", sorted(_STANDS))
@pytest.mark.parametrize("scheme", ["euler", "semi_implicit"])
def test_locate_touchdown_equals_the_reference(name, scheme, stick_insect, core_robot, rng):
    terrain = TERRAINS[name]
    core_terrain = _core.terrain_from_reference(terrain)
    found = 0
    for trial in range(60):
        q, v = _near_ground(stick_insect, terrain, rng, _STANDS[name])
        terms = stick_insect.compute_terms(q, v)
        xddot = rng.normal(size=stick_insect.nv) * 10 ** rng.uniform(-1, 1.5)
        free = rng.random(stick_insect.n_feet) < 0.7
        horizon = 10 ** rng.uniform(-4, -2)
        tolerance = 1e-9 if trial % 4 else 2e-5
        expected = reference_touchdown.locate_touchdown(terms, xddot, free, horizon, terrain, scheme, tolerance)
        got = _core.locate_touchdown(core_robot, q, v, xddot, free, horizon, core_terrain, scheme, tolerance)
        # The clearance rates are J v (a BLAS row product in the reference): the root
        # agrees to rounding; the set of feet exactly.
        assert got[0] == pytest.approx(expected[0], rel=1e-12, abs=0.0)
        if expected[1] is None:
            assert got[1] is None
        else:
            found += 1
            np.testing.assert_array_equal(got[1], expected[1])
    assert found >= 10


def test_locate_touchdown_with_no_free_foot(stick_insect, core_robot):
    q = stick_insect.initial_configuration()
    v = np.zeros(stick_insect.nv)
    got = _core.locate_touchdown(core_robot, q, v, v, np.zeros(6, bool), 1e-3, _core.FlatGround(), "euler", 1e-9)
    assert got == (1e-3, None)
    with pytest.raises(InvalidInputError, match="scheme must be one of"):
        _core.locate_touchdown(core_robot, q, v, v, np.ones(6, bool), 1e-3, _core.FlatGround(), "rk4", 1e-9)


# --------------------------------------------------------------------------- the rigid integrator
DT = 1e-4


def _core_integrator(robot, core_robot, reference):
    friction = reference.friction
    return _core.RigidIntegrator(
        core_robot,
        reference.scheme,
        reference.dynamics,
        _core.terrain_from_reference(reference.ground),
        reference.locate_touchdown,
        reference.contact_tolerance,
        friction,
        list(robot.leg_names),
    )


def _compare(core, expected, worst, rtol, weight):
    worst.check("q", core["q"], expected.q, rtol, 1e-2)  # metres / radians: the insect is ~2 cm long
    worst.check("v", core["v"], expected.v, rtol, 1.0)
    worst.check("forces", core["forces"], expected.forces, rtol, weight)
    worst.check("impulses", core["impulses"], expected.impulses, rtol, weight * DT)
    worst.check("anchors", np.nan_to_num(core["state"].anchors), np.nan_to_num(expected.state.anchors), rtol, 1e-2)
    worst.check("slip_directions", core["state"].slip_directions, expected.state.slip_directions, rtol, 1.0)
    for name in ("touchdowns", "liftoffs", "slips"):
        np.testing.assert_array_equal(core[name], getattr(expected, name), err_msg=name)
    np.testing.assert_array_equal(core["state"].in_contact, expected.state.in_contact)
    np.testing.assert_array_equal(core["state"].sliding, expected.state.sliding)
    assert core["substeps"] == expected.substeps


def _run(robot, core_robot, reference, duration, x=0.0, push=None, free_running=False, rtol=1e-12, motion=(0.4, 0.2)):
    """Step the reference and the core side by side under the PD torques.

    Step by step (default): each step starts both from the reference's state, so every step is
    compared on its own to ``rtol`` (relative to the quantity's scale). Free running: each
    integrator follows its own trajectory (closed-loop torques), compared to ``rtol`` all along.
    Returns the worst deviations and the event counts.
    """
    core = _core_integrator(robot, core_robot, reference)
    q0 = robot.initial_configuration()
    q, v = standing_start(robot, reference.ground, x)
    state = ContactState.airborne(robot.n_feet)
    core_q, core_v, core_state = q, v, core_contact_state(state)
    weight = robot.total_mass * 9.81
    worst, events = Worst(), {"touchdowns": 0, "liftoffs": 0, "slips": 0, "split": 0}
    for k in range(int(round(duration / DT))):
        t = k * DT
        external = None
        if push is not None and push[0] <= t < push[1]:
            external = body_wrench_force(robot, q, push[2])
            np.testing.assert_allclose(
                _core.body_wrench_force(core_robot, q, push[2]), external, rtol=1e-15, atol=1e-15 * weight
            )
        expected = reference.step(q, v, pd_torque(robot, q0, q, v, t, *motion), state, DT, external_force=external)
        if free_running:
            core_external = None if external is None else _core.body_wrench_force(core_robot, core_q, push[2])
            got = core.step(
                core_q, core_v, pd_torque(robot, q0, core_q, core_v, t, *motion), core_state, DT, core_external
            )
        else:
            got = core.step(q, v, pd_torque(robot, q0, q, v, t, *motion), core_contact_state(state), DT, external)
        _compare(got, expected, worst, rtol, weight)
        q, v, state = expected.q, expected.v, expected.state
        core_q, core_v, core_state = got["q"], got["v"], got["state"]
        for name in ("touchdowns", "liftoffs", "slips"):
            events[name] += int(np.count_nonzero(getattr(expected, name)))
        events["split"] += expected.substeps > 1
    return worst.values, events


#: (terrain spec, body x): flat, slope, a staircase under the front feet, bumps.
SCENES = {
    "flat": ("flat", 0.0),
    "slope": ("slope:angle=0.1,angle_y=-0.05", 0.0),
    "steps": ("steps:height=0.002,depth=0.02,start=0.035", 0.03),
    "bumps": ("bumps:amplitude=0.001", 0.0),
}


@pytest.mark.parametrize("scene", sorted(SCENES))
@pytest.mark.parametrize("scheme", ["euler", "semi_implicit"])
@pytest.mark.parametrize("dynamics,friction", [("exact", None), ("exact", 0.5), ("thesis", None)])
def test_steps_equal_the_reference(scene, scheme, dynamics, friction, stick_insect, core_robot):
    spec, x = SCENES[scene]
    reference = RigidIntegrator(
        stick_insect, scheme=scheme, dynamics=dynamics, ground=terrain_from_spec(spec), friction=friction
    )
    # With friction the contact dynamics of a foot that starts to slide solve a nonsymmetric mixed
    # system by LU (numpy's LAPACK vs Eigen's PartialPivLU) after a fixed-point slip iteration:
    # at the hopping states of these runs (|vdot| ~ 3e4; measured at 87 ms of the steps run, past
    # the 50 ms run here) rigid.solve_contact_dynamics alone differs by up to 7e-12 relative from
    # the core's, so these steps get 2e-11; the others 1e-12.
    rtol = 2e-11 if friction else 1e-12
    worst, events = _run(stick_insect, core_robot, reference, 0.05 if friction else 0.1, x=x, rtol=rtol)
    print(scene, scheme, dynamics, friction, worst, events)
    assert events["touchdowns"] > 5 and events["liftoffs"] > 5 and events["split"] > 5
    if friction is not None:
        assert events["slips"] > 5


# --------------------------------------------------------------------------- whole walks
class CoreContactModel:
    """The core's RigidIntegrator behind the reference's ContactModel.step, for a Simulation."""

    def __init__(self, robot, core_robot, reference):
        self.robot, self.core, self.steps = robot, _core_integrator(robot, core_robot, reference), 0

    def step(self, q, v, tau, state, dt, terms=None, external_force=None):
        if external_force is not None:  # the push: the core's wrench at the core's state
            force = _rotation(q) @ external_force[:3]
            np.testing.assert_allclose(
                _core.body_wrench_force(self.core_robot, q, force), external_force, rtol=1e-15, atol=1e-20
            )
        got = self.core.step(q, v, tau, core_contact_state(state), dt, external_force)
        self.steps += 1
        end = got["state"]
        return StepResult(
            q=got["q"],
            v=got["v"],
            forces=got["forces"],
            impulses=got["impulses"],
            touchdowns=got["touchdowns"],
            liftoffs=got["liftoffs"],
            substeps=got["substeps"],
            slips=got["slips"],
            state=ContactState(end.in_contact, end.anchors, end.sliding, end.slip_directions),
            terms=self.robot.compute_terms(got["q"], got["v"]),
        )


def _rotation(q):
    import pinocchio as pin

    return pin.Quaternion(np.asarray(q[3:7])).toRotationMatrix()


def _walk(config, core_robot, duration):
    reference = Simulation(config)
    core = Simulation(config, robot=reference.robot)
    model = CoreContactModel(reference.robot, core_robot, reference.contact_model)
    model.core_robot = core_robot
    core.contact_model = model
    return reference.run(duration), core.run(duration), model.steps


WALKS = {
    "flat": SimulationConfig(),
    "flat_euler_thesis": SimulationConfig.thesis(scheme="euler", dynamics="thesis"),
    "slope_friction": SimulationConfig(terrain="slope:angle=0.05", friction=0.5),
    "steps_push": SimulationConfig(
        terrain="steps:height=0.001,depth=0.02,start=0.01", push_force=3e-3, push_time=0.1, push_duration=0.02
    ),
    "bumps_euler_friction": SimulationConfig(terrain="bumps:amplitude=0.0005", scheme="euler", friction=0.5),
}


def _compare_walks(reference, core, rtol, samples=None):
    """The recorded histories (all samples, or the first ``samples``) agree to ``rtol`` of each
    quantity's largest value; the contact sets and fall outcome exactly."""
    if samples is None:
        assert core.fell == reference.fell and core.steps == reference.steps
    worst = {}
    for name in ("q", "v", "contact_forces", "foot_positions", "euler_zyx", "in_contact", "sliding"):
        expected, got = getattr(reference, name)[:samples], getattr(core, name)[:samples]
        if expected.dtype == bool:
            np.testing.assert_array_equal(got, expected, err_msg=name)
        else:
            scale = max(np.abs(expected).max(), 1e-12)
            worst[name] = np.abs(got - expected).max() / scale
            np.testing.assert_allclose(got, expected, rtol=0, atol=rtol * scale, err_msg=name)
    return worst


class ShadowContactModel:
    """The reference integrator driving a walk, the core stepped from the same inputs at every
    step and compared: each step of a whole walk on its own. A step split by a touchdown gets
    1e-10: its last sub-step can be as short as 3e-10 s (bumps, thesis, push), and the
    semi-implicit target (anchor - p) / h divides the positions' last-bit differences by it."""

    def __init__(self, robot, core_robot, reference, rtol):
        self.reference, self.core = reference, _core_integrator(robot, core_robot, reference)
        self.worst, self.rtol, self.weight, self.events = Worst(), rtol, robot.total_mass * 9.81, 0

    def step(self, q, v, tau, state, dt, terms=None, external_force=None):
        expected = self.reference.step(q, v, tau, state, dt, terms=terms, external_force=external_force)
        got = self.core.step(q, v, tau, core_contact_state(state), dt, external_force)
        _compare(got, expected, self.worst, self.rtol if expected.substeps == 1 else max(self.rtol, 1e-10), self.weight)
        self.events += int(np.count_nonzero(expected.touchdowns | expected.liftoffs | expected.slips))
        return expected


WALKS = {
    "flat": SimulationConfig(),
    "flat_euler_thesis": SimulationConfig.thesis(scheme="euler", dynamics="thesis"),
    "slope_friction": SimulationConfig(terrain="slope:angle=0.05", friction=0.5),
    "steps_push": SimulationConfig(
        terrain="steps:height=0.001,depth=0.02,start=0.01", push_force=3e-3, push_time=0.1, push_duration=0.02
    ),
    "bumps_euler_friction": SimulationConfig(terrain="bumps:amplitude=0.0005", scheme="euler", friction=0.5),
    "bumps_thesis_push": SimulationConfig.thesis(  # the walk whose sensitivity the docstring below measured
        terrain="bumps:amplitude=0.0005", dynamics="thesis", push_force=3e-3, push_time=0.05, push_duration=0.02
    ),
}


@pytest.mark.parametrize("name", sorted(WALKS))
def test_walk_steps_equal_the_reference(name, core_robot):
    """Every step of 0.15 s walks under the thesis's controller, the core stepped from the
    reference's state: 1e-12 relative (2e-11 with friction, see test_steps_equal_the_reference)."""
    config = WALKS[name].replace(duration=0.15, record_interval=1e-3)
    simulation = Simulation(config)
    rtol = 2e-11 if config.friction is not None else 1e-12
    shadow = ShadowContactModel(simulation.robot, core_robot, simulation.contact_model, rtol)
    simulation.contact_model = shadow
    result = simulation.run(0.15)
    print(name, shadow.worst.values, shadow.events)
    assert not result.fell and shadow.events > 10


#: Samples (1 ms apart) of each walk held to 1e-9: the whole 0.3 s, or the start of the walks that
#: are themselves that sensitive (see test_walks_equal_the_reference).
HORIZONS = {"slope_friction": 10, "bumps_euler_friction": 10, "bumps_thesis_push": 5}


@pytest.mark.parametrize("name", sorted(WALKS))
def test_walks_equal_the_reference(name, core_robot):
    """Whole walks, the core integrating and the controller seeing the core's states, so any
    deviation compounds. Flat, Euler-thesis and steps-with-push agree to 1e-9 relative over 0.3 s.
    The others are that sensitive themselves: the reference run from q[7] + 1e-13 rad departs from
    the reference by 1e-9 after 11 ms (slope, friction: stick/slip decisions near the cone's edge
    flip), 20 ms (bumps, friction) and 8 ms (bumps, thesis, push: 2e-8 at most), the core after
    13, 23 and 8 ms. Those are held to 1e-9 over their first samples, and all along to within
    3 times the perturbed reference's own deviation."""
    config = WALKS[name].replace(duration=0.3, record_interval=1e-3)
    reference, core, steps = _walk(config, core_robot, 0.3)
    assert steps == 3000
    worst = _compare_walks(reference, core, 1e-9, samples=HORIZONS.get(name))
    print(name, worst)
    if name in HORIZONS:
        perturbed = Simulation(config)
        perturbed.q[7] += 1e-13
        own = perturbed.run(0.3)
        own_deviation = np.abs(own.q - reference.q).max()
        core_deviation = np.abs(core.q - reference.q).max()
        print(name, "core", core_deviation, "perturbed reference", own_deviation)
        assert own_deviation > 1e-9 * np.abs(reference.q).max()  # the walk is that sensitive
        assert core_deviation <= 3.0 * own_deviation


@pytest.mark.long
@pytest.mark.parametrize("name", ["flat", "steps_push", "flat_euler_thesis"])
def test_one_second_walks_equal_the_reference(name, core_robot):
    """1 s walks (the issue's goal) on the core integrator agree with the reference to 1e-9
    (measured: q 8e-15, v 7e-13 relative on flat ground and on steps with a push)."""
    config = WALKS[name].replace(duration=1.0, record_interval=1e-3)
    reference, core, _ = _walk(config, core_robot, 1.0)
    print(name, _compare_walks(reference, core, 1e-9))


# --------------------------------------------------------------------------- options, pushes, errors
@pytest.mark.parametrize("scheme", ["euler", "semi_implicit"])
def test_steps_without_touchdown_location_equal_the_reference(scheme, stick_insect, core_robot):
    """locate_touchdown=False: touchdowns noticed at the start of the next step (the thesis's)."""
    reference = RigidIntegrator(
        stick_insect,
        scheme=scheme,
        ground=terrain_from_spec(SCENES["bumps"][0]),
        locate_touchdown=False,
        contact_tolerance=1e-7,
    )
    worst, events = _run(stick_insect, core_robot, reference, 0.1)
    print(worst, events)
    assert events["touchdowns"] > 5 and events["split"] == 0


@pytest.mark.parametrize("dynamics,friction", [("exact", None), ("exact", 0.3), ("thesis", None)])
def test_pushed_steps_equal_the_reference(dynamics, friction, stick_insect, core_robot):
    """A push (body_wrench_force, with a torque) held over part of the run."""
    weight = stick_insect.total_mass * 9.81
    reference = RigidIntegrator(
        stick_insect, dynamics=dynamics, ground=terrain_from_spec(SCENES["slope"][0]), friction=friction
    )
    push = (0.02, 0.05, np.array([0.2 * weight, -0.5 * weight, 0.1 * weight]))
    worst, events = _run(
        stick_insect, core_robot, reference, 0.06, push=push, rtol=2e-11 if friction else 1e-12, motion=(0.0, 0.05)
    )
    print(worst, events)


def test_body_wrench_force_equals_the_reference(stick_insect, core_robot, rng):
    for _ in range(50):
        q, _ = _near_ground(stick_insect, FlatGround(), rng)
        force, torque = rng.normal(size=3), rng.normal(size=3)
        np.testing.assert_allclose(
            _core.body_wrench_force(core_robot, q, force),
            body_wrench_force(stick_insect, q, force),
            rtol=1e-15,
            atol=1e-15,
        )
        expected = body_wrench_force(stick_insect, q, force, torque)
        np.testing.assert_allclose(
            _core.body_wrench_force(core_robot, q, force, torque), expected, rtol=1e-15, atol=1e-15
        )
        assert np.count_nonzero(expected[6:]) == 0 and np.abs(expected[3:6]).max() > 0


def test_step_errors_equal_the_reference(stick_insect, core_robot):
    from stickinsect.errors import StickInsectError

    reference = RigidIntegrator(stick_insect)
    core = _core_integrator(stick_insect, core_robot, reference)
    q, v = standing_start(stick_insect, FlatGround(), drop=0.0)
    state = reference.initial_state(q)
    tau = np.zeros(stick_insect.nv)
    core_state = core_contact_state(state)
    cases = [
        (dict(dt=0.0), {}),
        (dict(dt=-1e-4), {}),
        (dict(dt=float("nan")), {}),
        (dict(dt=float("inf")), {}),
        (dict(tau=np.ones(stick_insect.nv)), {}),
        (dict(tau=np.full(stick_insect.nv - 6, np.nan).tolist() and np.r_[np.zeros(6), np.full(18, np.nan)]), {}),
        (dict(tau=np.zeros(5)), {}),
        (dict(external_force=np.zeros(5)), {}),
        (dict(external_force=np.r_[np.nan, np.zeros(23)]), {}),
    ]
    for changes, _ in cases:
        args = dict(tau=tau, dt=DT, external_force=None) | changes
        same_error(
            lambda args=args: reference.step(
                q, v, args["tau"], state, args["dt"], external_force=args["external_force"]
            ),
            lambda args=args: core.step(q, v, args["tau"], core_state, args["dt"], args["external_force"]),
            StickInsectError,
        )
    bad_state = _core.ContactState(np.ones(5, bool), np.zeros((5, 3)))
    with pytest.raises(InvalidInputError, match="in_contact must be a boolean array of shape"):
        core.step(q, v, tau, bad_state, DT)


def test_constructor_errors_equal_the_reference(stick_insect, core_robot):
    from stickinsect.errors import StickInsectError

    for kwargs in (
        dict(scheme="rk4"),
        dict(dynamics="soft"),
        dict(friction=-0.5),
        dict(friction=float("inf")),
        dict(dynamics="thesis", friction=0.5),
        dict(contact_tolerance=-1.0),
        dict(contact_tolerance=float("nan")),
    ):
        args = dict(scheme="semi_implicit", dynamics="exact", friction=None, contact_tolerance=1e-9) | kwargs
        same_error(
            lambda args=args: RigidIntegrator(stick_insect, **args),
            lambda args=args: _core.RigidIntegrator(
                core_robot,
                args["scheme"],
                args["dynamics"],
                _core.FlatGround(),
                True,
                args["contact_tolerance"],
                args["friction"],
            ),
            StickInsectError,
        )
    # NaN friction is "none" (the config's None as a double).
    assert _core.RigidIntegrator(core_robot, friction=float("nan")).friction is None
    assert _core.RigidIntegrator(core_robot).max_substeps == RigidIntegrator(stick_insect).max_substeps == 16


def test_singular_leg_raises_the_reference_error(stick_insect, core_robot):
    from stickinsect.errors import SingularJacobianError

    q = stick_insect.initial_configuration()
    q[8:10] = 0.0, 0.0  # leg L1 stretched straight: its Jacobian is singular
    v = np.zeros(stick_insect.nv)
    reference = RigidIntegrator(stick_insect)
    core = _core_integrator(stick_insect, core_robot, reference)
    state = ContactState.airborne(6)
    with pytest.raises(SingularJacobianError) as expected:
        reference.step(q, v, v, state, DT)
    with pytest.raises(SingularJacobianError) as got:
        core.step(q, v, v, core_contact_state(state), DT)
    # sigma_min is rounding noise (~1e-18 m) here: the message up to it, and the attributes.
    assert str(got.value).split("value")[0] == str(expected.value).split("value")[0]
    assert got.value.leg == expected.value.leg == "L1"
    assert got.value.sigma_min < 1e-12 and got.value.limit == expected.value.limit


def test_initial_state_equals_the_reference(stick_insect, core_robot):
    for spec, x in SCENES.values():
        reference = RigidIntegrator(stick_insect, ground=terrain_from_spec(spec))
        core = _core_integrator(stick_insect, core_robot, reference)
        q, _ = standing_start(stick_insect, reference.ground, x, drop=0.0)
        _same_state(core.initial_state(q), reference.initial_state(q))
        assert reference.initial_state(q).in_contact.any()
