"""Time stepping of the non-smooth walking dynamics (thesis 3.4 and future work 5.2.1).

One :meth:`Integrator.step` advances (q, v) by ``dt`` with the torque held constant
(zero-order hold), and owns the contact bookkeeping (:class:`ContactState`: which feet
are down and where they were put down). Within a step:

1. Touchdown (3.2.1, step 1): a free foot at or below the ground and moving down, or
   one located to reach the ground at this instant, gets the impact (3.8).
2. Contact dynamics (3.7, or the exact form) at the current contact set; feet the
   dynamics release (exact: the normal force would pull; thesis: upward acceleration)
   lift off.
3. Touchdown location: each free foot's clearance over the step is predicted by the
   scheme's own quadratic in time; if one would reach the ground before the step ends,
   the step is split there (so feet land on the ground rather than in it), the impact
   applied at that instant, and the rest of the step taken with the new contact set.

Schemes:

``"euler"``
    Explicit Euler as in 3.4: ``q+ = q (+) dt v``, ``v+ = v + dt vdot``.
``"semi_implicit"``
    Symplectic (semi-implicit) Euler with projection of the grounded feet:
    ``v* = v + dt vdot``; then ``v+`` is ``v*`` projected so that each grounded foot's
    velocity is ``(anchor - p) / dt`` (exact mode: the inertia-weighted projection, an
    impact with that target velocity; thesis mode: the rows of ``xdot`` overwritten),
    and ``q+ = q (+) dt v+``. The foot returns to its anchor every step, so grounded
    feet cannot drift; the free-flight part is symplectic Euler (bounded energy error).

``(+)`` is ``pinocchio.integrate`` (the quaternion stays unit).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, SolverError
from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics.dynamics import (
    ContactDynamicsResult,
    _check_friction_mode,
    _check_mode,
    _contact_dynamics,
    check_friction,
    check_torque,
    tangential_parts,
    contact_mask,
    impact,
    project_velocity,
)
from stickinsect.sim.physics.ground import FlatGround, Terrain

SCHEMES = ("euler", "semi_implicit")


# ---------------------------------------------------------------------------- state
@dataclass
class ContactState:
    """Which feet are on the ground and where they were put down.

    Attributes
    ----------
    in_contact : ndarray of bool, shape (N,)
    anchors : ndarray, shape (N, 3)
        Ground point of each grounded foot, fixed at touchdown (NaN for free feet); a
        sliding foot's anchor follows it, on the ground below it.
    sliding : ndarray of bool, shape (N,)
        Grounded feet that slide (finite friction); empty rows of False otherwise.
    slip_directions : ndarray, shape (N, 3)
        Unit direction of the friction force on each sliding foot (zero otherwise).
    """

    in_contact: np.ndarray
    anchors: np.ndarray
    sliding: np.ndarray | None = None
    slip_directions: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = self.in_contact.size
        if self.sliding is None:
            self.sliding = np.zeros(n, dtype=bool)
        if self.slip_directions is None:
            self.slip_directions = np.zeros((n, 3))

    @classmethod
    def airborne(cls, n_feet: int) -> "ContactState":
        """No foot on the ground."""
        return cls(np.zeros(n_feet, dtype=bool), np.full((n_feet, 3), np.nan))

    @classmethod
    def from_feet(
        cls, foot_positions: np.ndarray, ground: Terrain | None = None, tolerance: float = 1e-6
    ) -> "ContactState":
        """Feet within ``tolerance`` (m) of the ground are grounded, anchored below themselves."""
        ground = FlatGround() if ground is None else ground
        foot_positions = np.asarray(foot_positions, dtype=float)
        down = np.abs(ground.clearances(foot_positions)) <= tolerance
        anchors = np.full(foot_positions.shape, np.nan)
        anchors[down] = ground.surface_points(foot_positions[down]) if down.any() else anchors[down]
        return cls(down, anchors)

    def copy(self) -> "ContactState":
        return ContactState(
            self.in_contact.copy(), self.anchors.copy(), self.sliding.copy(), self.slip_directions.copy()
        )

    def put_down(self, feet: np.ndarray, points: np.ndarray) -> None:
        """Ground ``feet`` (mask) at ``points`` (N, 3; rows of other feet ignored), sticking."""
        self.in_contact = self.in_contact | feet
        self.anchors[feet] = points[feet]
        self.stick(feet)

    def lift(self, feet: np.ndarray) -> None:
        """Free ``feet`` (mask)."""
        self.in_contact = self.in_contact & ~feet
        self.anchors[feet] = np.nan
        self.stick(feet)

    def stick(self, feet: np.ndarray) -> None:
        """``feet`` (mask) no longer slide."""
        self.sliding = self.sliding & ~feet
        self.slip_directions[feet] = 0.0

    def set_sliding(self, sliding: np.ndarray, directions: np.ndarray) -> None:
        """The sliding set and friction directions a contact solve returned."""
        self.sliding = sliding & self.in_contact
        self.slip_directions = np.where(self.sliding[:, None], directions, 0.0)


@dataclass
class StepResult:
    """The state after one step and what happened during it.

    Attributes
    ----------
    q, v : ndarray
        State at the end of the step.
    state : ContactState
        Contact bookkeeping at the end of the step.
    forces : ndarray, shape (N, 3)
        The ground's force on each foot, averaged over the step (impulses excluded).
    impulses : ndarray, shape (N, 3)
        Impact impulses applied during the step (N s).
    touchdowns, liftoffs : ndarray of bool, shape (N,)
        Feet that touched down / lifted off during the step.
    slips : ndarray of bool, shape (N,)
        Feet that started to slide during the step (finite friction).
    substeps : int
        Dynamics evaluations in the step (1 unless a touchdown split it).
    terms : ModelTerms
        ``robot.compute_terms(q, v)`` at the end of the step: pass it to the controller
        and to the next :meth:`Integrator.step` (one model evaluation per step).
    dynamics : ContactDynamicsResult
        The last dynamics evaluation of the step.
    """

    q: np.ndarray
    v: np.ndarray
    state: ContactState
    forces: np.ndarray
    impulses: np.ndarray
    touchdowns: np.ndarray
    liftoffs: np.ndarray
    substeps: int
    slips: np.ndarray | None = None
    terms: ModelTerms | None = field(default=None, repr=False)
    dynamics: ContactDynamicsResult | None = field(default=None, repr=False)


# ---------------------------------------------------------------------------- energy
def mechanical_energy(robot: LeggedRobot, q, v) -> float:
    """Kinetic plus gravitational potential energy (J), ``1/2 v^T M v + sum m g z_c``."""
    model, data = robot.model, robot.data
    kinetic = pin.computeKineticEnergy(model, data, q, v)
    potential = pin.computePotentialEnergy(model, data, q)
    return float(kinetic + potential)


def check_time_step(dt) -> float:
    """``dt`` as a float, after checking it is finite and positive.

    Raises
    ------
    InvalidInputError
        ``dt <= 0``.
    NonFiniteError
        ``dt`` is NaN or infinite.
    """
    try:
        dt = float(dt)
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"time step must be a number, got {dt!r}") from error
    if not math.isfinite(dt):
        raise NonFiniteError(f"time step must be finite, got {dt}")
    if dt <= 0.0:
        raise InvalidInputError(f"time step must be positive, got {dt}")
    return dt


def _first_root(c0: float, c1: float, c2: float, horizon: float) -> float:
    """Smallest s in (0, horizon] with ``c0 + c1 s + c2 s^2 = 0`` (c0 > 0), else inf."""
    if c0 + horizon * (c1 + horizon * c2) > 0.0:
        # No sign change at the end; a double crossing inside needs a minimum below zero.
        if c2 <= 0.0:
            return math.inf
        vertex = -c1 / (2.0 * c2)
        if not (0.0 < vertex < horizon) or c0 + vertex * (c1 + vertex * c2) > 0.0:
            return math.inf
        horizon = vertex
    if abs(c2) < 1e-300:
        return -c0 / c1 if c1 < 0.0 else math.inf
    discriminant = max(c1 * c1 - 4.0 * c2 * c0, 0.0)
    root_disc = math.sqrt(discriminant)
    # Numerically stable roots: q = -(c1 + sign(c1) sqrt(D)) / 2.
    qq = -0.5 * (c1 + math.copysign(root_disc, c1))
    roots = [r for r in ((qq / c2) if c2 != 0.0 else math.inf, (c0 / qq) if qq != 0.0 else math.inf) if r > 0.0]
    inside = [r for r in roots if r <= horizon * (1.0 + 1e-12)]
    return min(inside) if inside else horizon


def body_wrench_force(robot: LeggedRobot, q: np.ndarray, force, torque=None) -> np.ndarray:
    """The generalized force (nv) of a wrench on the body at its origin, inertial frame.

    Pinocchio's free-flyer velocity is the body twist in body axes, so the power
    ``F . v_origin + T . omega`` of a force ``F`` and torque ``T`` (both in I) is that of
    ``(R^T F, R^T T)`` on ``v[:6]``, with ``R = ^I R_B``.
    """
    rotation = pin.Quaternion(np.asarray(q[3:7], dtype=float)).toRotationMatrix()
    generalized = np.zeros(robot.nv)
    generalized[:3] = rotation.T @ np.asarray(force, dtype=float)
    if torque is not None:
        generalized[3:6] = rotation.T @ np.asarray(torque, dtype=float)
    return generalized


def applied_force(robot: LeggedRobot, tau, external_force=None) -> np.ndarray:
    """The generalized force a step holds: ``tau`` (checked: finite, zero on the body)
    plus an optional ``external_force`` (nv, may act on the body, e.g. a push).

    Raises
    ------
    InvalidInputError, NonFiniteError
        Bad ``tau``, or an ``external_force`` of the wrong shape or not finite.
    """
    tau = check_torque(robot, tau)
    if external_force is None:
        return tau
    external_force = np.asarray(external_force, dtype=float)
    if external_force.shape != (robot.nv,):
        raise InvalidInputError(f"external_force must have shape ({robot.nv},), got {external_force.shape}")
    if not np.all(np.isfinite(external_force)):
        raise NonFiniteError(f"external_force holds non-finite values: {external_force.tolist()}")
    return tau + external_force


# ---------------------------------------------------------------------------- integrator
class Integrator:
    """Deterministic stepper of the contact dynamics.

    Parameters
    ----------
    robot : LeggedRobot
    scheme : {"euler", "semi_implicit"}
        See the module docstring. ``"euler"`` is the thesis's (3.4).
    mode : {"exact", "thesis"}
        Contact dynamics and impact model (:mod:`stickinsect.sim.physics.dynamics`).
    ground : Terrain, optional
        Default :class:`FlatGround` at z = 0.
    locate_touchdown : bool
        Split steps at touchdown (default). False notices a touchdown only at the start
        of the next step, as the thesis's scheme does (3.2.1, step 1).
    contact_tolerance : float
        A free foot within this clearance (m) of the ground and moving down touches down.
    friction : float, optional
        Coulomb coefficient ``mu`` of the ground (exact mode). None (default): grounded
        feet never slip, the thesis's assumption. With a value, a grounded foot whose
        required tangential force leaves the cone slides (:func:`sim.dynamics.contact_dynamics`),
        and sticks again when its slip velocity reverses against the friction force.
    """

    def __init__(
        self,
        robot: LeggedRobot,
        scheme: str = "semi_implicit",
        mode: str = "exact",
        ground: Terrain | None = None,
        locate_touchdown: bool = True,
        contact_tolerance: float = 1e-9,
        friction: float | None = None,
    ) -> None:
        if scheme not in SCHEMES:
            raise InvalidInputError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
        _check_mode(mode)
        self.friction = _check_friction_mode(check_friction(friction), mode)
        if not (math.isfinite(contact_tolerance) and contact_tolerance >= 0.0):
            raise InvalidInputError(f"contact_tolerance must be finite and >= 0, got {contact_tolerance}")
        self.robot = robot
        self.scheme = scheme
        self.mode = mode
        self.ground = FlatGround() if ground is None else ground
        self.locate_touchdown = bool(locate_touchdown)
        self.contact_tolerance = float(contact_tolerance)
        self.max_substeps = 2 * robot.n_feet + 4

    # ------------------------------------------------------------------ helpers
    def initial_state(self, q, tolerance: float = 1e-6) -> ContactState:
        """Feet within ``tolerance`` of the ground at ``q`` start grounded."""
        return ContactState.from_feet(self.robot.foot_positions(q), self.ground, tolerance)

    def _normals(self, feet: np.ndarray) -> np.ndarray | None:
        return None if self.ground.is_flat else self.ground.normals(feet)

    def _along_normals(self, vectors: np.ndarray, normals: np.ndarray | None) -> np.ndarray:
        """Components (N,) of per-foot vectors (N, 3) along the ground normals (None: +z)."""
        return vectors[:, 2] if normals is None else np.einsum("ki,ki->k", vectors, normals)

    def _touchdown(self, terms: ModelTerms, state: ContactState, due: np.ndarray | None):
        """Step 1 of 3.2.1: impact for free feet at the ground moving down. Returns
        (terms, touched mask, impulses, released mask); impulses None if no foot touched."""
        feet = terms.foot_positions
        near = ~state.in_contact & (self.ground.clearances(feet) <= self.contact_tolerance)
        if due is not None:
            near |= due & ~state.in_contact
        if not np.count_nonzero(near):  # cheap exit: no free foot at the ground
            return terms, near, None, near
        normals = self._normals(feet)
        approach = self._along_normals(terms.foot_velocities, normals)
        touching = near & (approach < 0.0)
        if not np.count_nonzero(touching):
            return terms, touching, None, touching
        held = state.in_contact | touching
        # Feet already down stay held through the instant of the impact (bilateral, as
        # pinocchio.impulseDynamics): releasing one on a negative impulse would leave it
        # resting on the ground unloaded, to chatter in and out of contact. Whether it
        # lifts off is decided by the contact forces right after (unilateral active set).
        result = impact(
            self.robot, terms.q, terms.v, held, self.mode, terms=terms,
            unilateral=False, normals=normals, friction=self.friction,
            sliding=state.sliding, slip_directions=state.slip_directions, may_slip=touching,
        )
        state.put_down(touching & result.in_contact, self.ground.surface_points(feet))
        state.lift(result.released)
        if result.sliding is not None:
            state.set_sliding(result.sliding, result.slip_directions)
        terms = self.robot.compute_terms(terms.q, result.v)
        return terms, touching & result.in_contact, result.impulses, result.released & ~touching

    def _update_sliding(self, terms: ModelTerms, state: ContactState) -> None:
        """Sliding feet follow the ground; one whose slip has reversed against the
        friction force (or stopped) sticks again, anchored where it is."""
        if not np.count_nonzero(state.sliding):
            return
        feet = terms.foot_positions
        sliding = state.sliding
        state.anchors[sliding] = self.ground.surface_points(feet[sliding])
        normals = self.ground.normals(feet)
        slip = tangential_parts(terms.foot_velocities, normals)
        speed = np.linalg.norm(slip, axis=1)
        along_friction = np.einsum("ki,ki->k", slip, state.slip_directions)
        stops = sliding & ((along_friction >= 0.0) | (speed <= 1e-12))
        state.stick(stops)
        moving = state.sliding
        state.slip_directions[moving] = -slip[moving] / speed[moving, None]

    def _locate_touchdown(self, terms: ModelTerms, dynamics: ContactDynamicsResult, free: np.ndarray, horizon: float):
        """Earliest time in (0, horizon] at which a free foot reaches the ground, and which.

        The clearance follows the scheme's own discrete motion to second order:
        ``c(s) = c0 + s cdot + s^2 k`` with ``k = 1/2 (Jdot v)_n`` (Euler, positions move
        with the old velocity) or ``k = (J vdot)_n + 1/2 (Jdot v)_n`` (semi-implicit).
        Only feet that the bound ``c(s) >= c0 + h min(cdot, 0) + h^2 min(k, 0)`` on
        ``[0, h]`` does not keep above the ground get the quadratic (:func:`_first_root`).
        """
        free_feet = free.tolist()
        if True not in free_feet:
            return horizon, None
        feet = terms.foot_positions
        normals = self._normals(feet)
        clearance = self.ground.clearances(feet)
        accelerations = dynamics.cartesian_acceleration[6:].reshape(-1, 3)
        if normals is None:
            # Flat ground: normal components are the z components (no scaling).
            velocity = terms.foot_jacobians[:, 2, :] @ terms.v
            drift = terms.foot_drift[:, 2]
            total = accelerations[:, 2]
        else:
            scale = normals[:, 2]
            velocity = self._along_normals(terms.foot_velocities, normals) / scale
            drift = self._along_normals(terms.foot_drift, normals) / scale
            total = self._along_normals(accelerations, normals) / scale
        curvature = 0.5 * drift if self.scheme == "euler" else total - 0.5 * drift
        clearances, velocities, curvatures = clearance.tolist(), velocity.tolist(), curvature.tolist()
        tolerance = self.contact_tolerance
        best, which = horizon, None
        for k, is_free in enumerate(free_feet):
            c0, c1, c2 = clearances[k], velocities[k], curvatures[k]
            if not is_free or c0 <= tolerance or c0 + horizon * (min(c1, 0.0) + horizon * min(c2, 0.0)) > 0.0:
                continue
            s = _first_root(c0, c1, c2, horizon)
            if s < best or (s == best and which is not None):
                if s < best:
                    which = np.zeros(free.size, dtype=bool)
                best = s
                which[k] = True
        if which is None and best == horizon:
            return horizon, None
        return best, which

    def _advance(self, terms: ModelTerms, dynamics: ContactDynamicsResult, state: ContactState, h: float):
        """One scheme update over ``h`` with the dynamics evaluated at the start."""
        model = self.robot.model
        q, v = terms.q, terms.v
        if self.scheme == "euler":
            return pin.integrate(model, q, v * h), v + h * dynamics.a
        v_new = v + h * dynamics.a
        # Targets (anchor - p) / h; the rows of free feet (NaN anchors) are not used, and
        # of a sliding foot only the normal component.
        target = (state.anchors - terms.foot_positions) / h
        v_new = project_velocity(
            dynamics.system, v_new, state.in_contact, target, self.mode,
            sliding=state.sliding, normals=self._normals(terms.foot_positions),
        )
        return pin.integrate(model, q, v_new * h), v_new

    # ------------------------------------------------------------------ step
    def step(
        self,
        q,
        v,
        tau,
        state: ContactState,
        dt: float,
        terms: ModelTerms | None = None,
        external_force: np.ndarray | None = None,
    ) -> StepResult:
        """Advance (q, v) by ``dt`` with ``tau`` held constant.

        Parameters
        ----------
        q, v : array_like
            State at the start; checked (size, finiteness, unit quaternion).
        tau : array_like, shape (nv,)
            Generalized force, first six entries zero.
        state : ContactState
            Contact bookkeeping at the start (not modified; the new one is returned).
        dt : float
            Step (s), > 0.
        terms : ModelTerms, optional
            ``robot.compute_terms(q, v)`` if the caller already has it.
        external_force : array_like, shape (nv,), optional
            A generalized force from outside (e.g. a push, :func:`body_wrench_force`),
            held over the step; unlike ``tau`` it may act on the body coordinates.

        Raises
        ------
        InvalidInputError, NonFiniteError
            ``dt <= 0`` or not finite; bad q, v, tau or contact state.
        SingularJacobianError
            A leg Jacobian became singular.
        SolverError
            More than ``2 N + 4`` sub-steps in one step.
        """
        dt = check_time_step(dt)
        robot = self.robot
        tau = applied_force(robot, tau, external_force)  # checked here once, not per sub-step
        state = state.copy()
        state.in_contact = contact_mask(robot, state.in_contact)
        if terms is None:
            terms = robot.compute_terms(q, v)
        n = robot.n_feet
        forces = np.zeros((n, 3))
        impulses = np.zeros((n, 3))
        touchdowns = np.zeros(n, dtype=bool)
        liftoffs = np.zeros(n, dtype=bool)
        slips = np.zeros(n, dtype=bool)
        self._update_sliding(terms, state)
        due = None  # feet located to reach the ground at the start of the next sub-step
        remaining = dt
        dynamics = None
        for substep in range(self.max_substeps):
            if self.locate_touchdown or substep == 0:
                was_sliding = state.sliding
                terms, touched, step_impulses, released = self._touchdown(terms, state, due)
                if step_impulses is not None:
                    touchdowns |= touched
                    liftoffs |= released
                    impulses += step_impulses
                    slips |= state.sliding & ~was_sliding
            due = None
            if remaining <= 1e-12 * dt:
                break
            normals = self._normals(terms.foot_positions)
            dynamics = _contact_dynamics(
                robot, terms, tau, state.in_contact, self.mode, True, normals,
                self.friction, state.sliding, state.slip_directions,
            )
            if np.count_nonzero(dynamics.released):
                state.lift(dynamics.released)
                liftoffs |= dynamics.released
            if dynamics.sliding is not None:
                state.set_sliding(dynamics.sliding, dynamics.slip_directions)
                slips |= dynamics.slipped
            h = remaining
            if self.locate_touchdown:
                h, due = self._locate_touchdown(terms, dynamics, ~state.in_contact, remaining)
            q_new, v_new = self._advance(terms, dynamics, state, h)
            forces += h * dynamics.forces
            remaining -= h
            terms = robot.compute_terms(q_new, v_new)
            if remaining <= 1e-12 * dt and due is None:
                break
        else:
            raise SolverError(f"step of {dt} s needed more than {self.max_substeps} sub-steps")
        return StepResult(
            q=terms.q,
            v=terms.v,
            state=state,
            forces=forces / dt,
            impulses=impulses,
            touchdowns=touchdowns,
            liftoffs=liftoffs,
            substeps=substep + 1,
            slips=slips,
            terms=terms,
            dynamics=dynamics,
        )


# ---------------------------------------------------------------------------- standing
@dataclass
class StandingDrift:
    """Grounded-foot drift over a standing run.

    Attributes
    ----------
    max_drift : float
        Largest distance (m) of any grounded foot from its anchor over the run.
    final_drift : ndarray, shape (N,)
        Each foot's distance from its anchor at the end (NaN if it lifted off).
    body_height_change : float
        Final minus initial body height (m).
    steps : int
    liftoffs : int
        Lift-off events during the run (zero for a good stand).
    """

    max_drift: float
    final_drift: np.ndarray
    body_height_change: float
    steps: int
    liftoffs: int


def holding_torque(
    robot: LeggedRobot, terms: ModelTerms, joint_reference: np.ndarray, in_contact: np.ndarray, kp: float, kd: float
) -> np.ndarray:
    """A simple standing controller: joint PD to a reference plus static feed-forward.

    The feed-forward is ``G - J_c^T f`` on the legs, with ``f`` the minimum-norm force
    that carries the body (``J_c,body^T f = G_body``), so that at rest with the feet
    down the torque is a static equilibrium. Not the walking controller (``control``).
    """
    legs = robot.leg_velocity_indices.ravel()
    J_c = terms.foot_jacobians[in_contact].reshape(-1, robot.nv)
    f = np.linalg.lstsq(J_c[:, :6].T, terms.gravity[:6], rcond=None)[0]
    tau = np.zeros(robot.nv)
    tau[legs] = (terms.gravity - J_c.T @ f)[legs]
    joint_error = joint_reference - terms.q[robot.leg_configuration_indices.ravel()]
    tau[legs] += kp * joint_error - kd * terms.v[legs]
    return tau


def standing_drift(
    robot: LeggedRobot,
    q0,
    duration: float = 10.0,
    dt: float = 1e-4,
    scheme: str = "semi_implicit",
    mode: str = "exact",
    body_velocity=None,
    kp: float | None = None,
    kd: float | None = None,
) -> StandingDrift:
    """Stand with all feet down for ``duration`` s and measure how far the feet drift.

    The run starts at ``q0`` (feet on the ground) with the body pushed by
    ``body_velocity`` (body twist, default a small sway: 2 % of a leg length per
    second sideways and 0.2 rad/s of roll) and the legs moving so that the feet stay
    put (``v = J^-1 xdot`` with zero foot rows). The torque is :func:`holding_torque`
    (recomputed every step, held over it); gains default to ``kp = 0.5 m g L``
    per rad and ``kd = 0.02 kp`` s, with L the mean body-to-foot distance.
    """
    q0 = robot.check_configuration(q0)
    integrator = Integrator(robot, scheme=scheme, mode=mode)
    state = integrator.initial_state(q0)
    terms = robot.compute_terms(q0, np.zeros(robot.nv))
    reach = float(np.mean(np.linalg.norm(terms.foot_positions - terms.body_position, axis=1)))
    weight = robot.total_mass * robot.gravity_magnitude
    kp = 0.5 * weight * reach if kp is None else kp
    kd = 0.02 * kp if kd is None else kd
    if body_velocity is None:
        body_velocity = np.array([0.0, 0.02 * reach, 0.0, 0.2, 0.0, 0.0])
    xdot = np.zeros(robot.nv)
    xdot[:6] = body_velocity
    v = robot.jacobian_inverse(terms) @ xdot
    q = q0
    joint_reference = q0[robot.leg_configuration_indices.ravel()]
    steps = int(round(duration / dt))
    max_drift = 0.0
    liftoffs = 0
    anchors = state.anchors.copy()
    terms = robot.compute_terms(q, v)
    for _ in range(steps):
        tau = holding_torque(robot, terms, joint_reference, state.in_contact, kp, kd)
        result = integrator.step(q, v, tau, state, dt, terms=terms)
        q, v, state, terms = result.q, result.v, result.state, result.terms
        liftoffs += int(result.liftoffs.sum())
        grounded = state.in_contact
        if grounded.any():
            drift = np.linalg.norm(terms.foot_positions[grounded] - anchors[grounded], axis=1)
            max_drift = max(max_drift, float(drift.max()))
    final = np.linalg.norm(terms.foot_positions - anchors, axis=1)
    final[~state.in_contact] = np.nan
    return StandingDrift(
        max_drift=max_drift,
        final_drift=final,
        body_height_change=float(q[2] - q0[2]),
        steps=steps,
        liftoffs=liftoffs,
    )
