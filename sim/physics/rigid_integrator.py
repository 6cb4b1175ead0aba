"""Time stepping of the non-smooth walking dynamics (thesis 3.4 and future work 5.2.1).

The rigid contact model (``"rigid"``): one :meth:`RigidIntegrator.step` advances (q, v) by
``dt`` with the torque held constant (zero-order hold), and owns the contact bookkeeping
(:class:`ContactState`: which feet are down and where they were put down). Within a step:

1. Touchdown (3.2.1, step 1): a free foot at or below the ground and moving down, or
   one located to reach the ground at this instant, gets the impact (3.8).
2. Contact dynamics (3.7, or the exact form) at the current contact set; feet the
   dynamics release (exact: the normal force would pull; thesis: upward acceleration)
   lift off. A foot the contact state holds (``ContactState.held``: a block) is never
   released and never slides: a bilateral contact, whose force may pull.
3. Touchdown location: each free foot's clearance over the step is predicted by the
   scheme's own quadratic in time; if one would reach the ground before the step ends,
   the step is split there (so feet land on the ground rather than in it), the impact
   applied at that instant, and the rest of the step taken with the new contact set
   (:mod:`.touchdown`).

Schemes:

``"euler"``
    Explicit Euler as in 3.4: ``q+ = q (+) dt v``, ``v+ = v + dt vdot``.
``"semi_implicit"``
    Symplectic (semi-implicit) Euler with projection of the grounded feet:
    ``v* = v + dt vdot``; then ``v+`` is ``v*`` projected so that each grounded foot's
    velocity is ``(anchor - p) / dt`` (exact dynamics: the inertia-weighted projection,
    an impact with that target velocity; thesis: the rows of ``xdot`` overwritten),
    and ``q+ = q (+) dt v+``. The foot returns to its anchor every step, so grounded
    feet cannot drift; the free-flight part is symplectic Euler (bounded energy error).

``(+)`` is ``pinocchio.integrate`` (the quaternion stays unit).

C++ twin: ``sim/core/src/sim/physics/rigid_integrator.hpp``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pinocchio as pin

from stickinsect.errors import InvalidInputError, SolverError
from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics.contact_model import ContactModel
from stickinsect.sim.physics.friction import check_friction, tangential_parts
from stickinsect.sim.physics.ground import Terrain
from stickinsect.sim.physics.impacts import impact, project_velocity
from stickinsect.sim.physics.inputs import applied_force, check_time_step, contact_mask
from stickinsect.sim.physics.rigid import (
    ContactDynamicsResult,
    check_dynamics,
    check_friction_dynamics,
    solve_contact_dynamics,
)
from stickinsect.sim.physics.state import ContactState, StepResult
from stickinsect.sim.physics.touchdown import along_normals, ground_normals, locate_touchdown

#: The time-stepping schemes (the config's ``scheme``): see the module docstring.
SCHEMES = ("euler", "semi_implicit")


class RigidIntegrator(ContactModel):
    """Deterministic stepper of the rigid-foot contact dynamics: the ``"rigid"`` contact model.

    Parameters
    ----------
    robot : LeggedRobot
    scheme : {"euler", "semi_implicit"}
        See the module docstring. ``"euler"`` is the thesis's (3.4).
    dynamics : {"exact", "thesis"}
        Contact dynamics (:mod:`.rigid`) and impact model (:mod:`.impacts`).
    ground : Terrain, optional
        Default :class:`FlatGround` at z = 0.
    locate_touchdown : bool
        Split steps at touchdown (default). False notices a touchdown only at the start
        of the next step, as the thesis's scheme does (3.2.1, step 1).
    contact_tolerance : float
        A free foot within this clearance (m) of the ground and moving down touches down.
    friction : float, optional
        Coulomb coefficient ``mu`` of the ground (exact dynamics). None (default): grounded
        feet never slip, the thesis's assumption. With a value, a grounded foot whose
        required tangential force leaves the cone slides (:func:`.rigid.contact_dynamics`),
        and sticks again when its slip velocity reverses against the friction force.
    """

    def __init__(
        self,
        robot: LeggedRobot,
        scheme: str = "semi_implicit",
        dynamics: str = "exact",
        ground: Terrain | None = None,
        locate_touchdown: bool = True,
        contact_tolerance: float = 1e-9,
        friction: float | None = None,
    ) -> None:
        if scheme not in SCHEMES:
            raise InvalidInputError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
        check_dynamics(dynamics)
        self.friction = check_friction_dynamics(check_friction(friction), dynamics)
        if not (math.isfinite(contact_tolerance) and contact_tolerance >= 0.0):
            raise InvalidInputError(f"contact_tolerance must be finite and >= 0, got {contact_tolerance}")
        super().__init__(robot, ground)
        self.scheme = scheme
        self.dynamics = dynamics
        self.locate_touchdown = bool(locate_touchdown)
        self.contact_tolerance = float(contact_tolerance)
        self.max_substeps = 2 * robot.n_feet + 4

    @classmethod
    def from_config(cls, robot: LeggedRobot, config: Any, ground: Terrain) -> RigidIntegrator:
        """The config's ``scheme``, ``dynamics`` and ``friction`` on ``ground``."""
        return cls(robot, scheme=config.scheme, dynamics=config.dynamics, ground=ground, friction=config.friction)

    @classmethod
    def check_config(cls, config: Any) -> None:
        """Finite friction needs the exact dynamics: the thesis's scheme has no contact forces.

        Raises
        ------
        InvalidInputError
            ``config.friction`` is set and ``config.dynamics`` is not ``"exact"``.
        """
        if config.friction is not None and config.dynamics != "exact":
            raise InvalidInputError(
                f"friction (mu = {config.friction}) on rigid feet needs dynamics 'exact': "
                "the thesis's scheme has no contact forces"
            )

    # ------------------------------------------------------------------ helpers
    def _touchdown(
        self, terms: ModelTerms, state: ContactState, due: np.ndarray | None
    ) -> tuple[ModelTerms, np.ndarray, np.ndarray | None, np.ndarray]:
        """Step 1 of 3.2.1: impact for free feet at the ground moving down. Returns
        (terms, touched mask, impulses, released mask); impulses None if no foot touched."""
        feet = terms.foot_positions
        near = ~state.in_contact & (self.ground.clearances(feet) <= self.contact_tolerance)
        if due is not None:
            near |= due & ~state.in_contact
        if not np.count_nonzero(near):  # cheap exit: no free foot at the ground
            return terms, near, None, near
        normals = ground_normals(self.ground, feet)
        approach = along_normals(terms.foot_velocities, normals)
        touching = near & (approach < 0.0)
        if not np.count_nonzero(touching):
            return terms, touching, None, touching
        held = state.in_contact | touching
        # Feet already down stay held through the instant of the impact (bilateral, as
        # pinocchio.impulseDynamics): releasing one on a negative impulse would leave it
        # resting on the ground unloaded, to chatter in and out of contact. Whether it
        # lifts off is decided by the contact forces right after (unilateral active set).
        result = impact(
            self.robot,
            terms.q,
            terms.v,
            held,
            self.dynamics,
            terms=terms,
            unilateral=False,
            normals=normals,
            friction=self.friction,
            sliding=state.sliding,
            slip_directions=state.slip_directions,
            may_slip=touching & ~state.held,
        )
        state.put_down(touching & result.in_contact, self.ground.surface_points(feet))
        state.lift(result.released)
        if result.sliding is not None and result.slip_directions is not None:  # friction: set together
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

    def _advance(
        self, terms: ModelTerms, dynamics: ContactDynamicsResult, state: ContactState, h: float
    ) -> tuple[np.ndarray, np.ndarray]:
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
            dynamics.system,
            v_new,
            state.in_contact,
            target,
            self.dynamics,
            sliding=state.sliding,
            normals=ground_normals(self.ground, terms.foot_positions),
        )
        return pin.integrate(model, q, v_new * h), v_new

    # ------------------------------------------------------------------ step
    def step(
        self,
        q: np.ndarray,
        v: np.ndarray,
        tau: np.ndarray,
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
        state.stick(state.holding)  # a held foot does not slide (stuck where it was when the hold began)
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
            normals = ground_normals(self.ground, terms.foot_positions)
            dynamics = solve_contact_dynamics(
                robot,
                terms,
                tau,
                state.in_contact,
                self.dynamics,
                True,
                normals,
                self.friction,
                state.sliding,
                state.slip_directions,
                state.holding,
            )
            if np.count_nonzero(dynamics.released):
                state.lift(dynamics.released)
                liftoffs |= dynamics.released
            if dynamics.sliding is not None and dynamics.slip_directions is not None:  # friction: set together
                state.set_sliding(dynamics.sliding, dynamics.slip_directions)
                slips |= dynamics.slipped
            h = remaining
            if self.locate_touchdown:
                h, due = locate_touchdown(
                    terms,
                    dynamics.cartesian_acceleration,
                    ~state.in_contact,
                    remaining,
                    self.ground,
                    self.scheme,
                    self.contact_tolerance,
                )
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
