"""Compliant (spring-damper) foot contact with Coulomb friction (thesis 5.2.2, future work).

The thesis's feet are rigid: a grounded foot is a constant coordinate (3.4). Its chapter 5
names the alternative, a spring and damper between foot and ground. Here each foot that
has sunk into the ground is held by

    f = k_n d n - c_n (n . pdot) n - k_t P (p - a) - c_t P pdot,     P = I - n n^T,

with ``d = -gap >= 0`` its depth below the surface (along the normal ``n``), ``a`` the
tangential anchor where it touched down, and the force never pulling (``n . f >= 0``).
Coulomb friction bounds the tangential part, ``|P f| <= mu n . f``: a foot whose spring
would ask for more slides, its anchor dragged along so that the spring stays on the
cone's edge (the classical stick-slip spring model).

Stiff springs make explicit integration unstable (a foot weighs about a milligram), so
the step is linearly implicit in the contact force: with ``K = k_n n n^T + k_t P`` and
``D = c_n n n^T + c_t P``, ``f+ = f(p, a) - (h K + D) J v+`` and

    (M + h J^T (h K + D) J) v+ = M v + h (tau - V - G + J^T f(p, a)),    q+ = q (+) h v+,

stable for any stiffness. As ``k_n`` grows the feet sink less and the walk converges to
the rigid-contact one (``tests/sim/physics/test_compliant.py`` shows it). This is the
``"compliant"`` contact model (:class:`CompliantIntegrator`).

A foot the contact state holds (``ContactState.held``, a block) keeps its spring-damper
whatever its depth: the spring may pull it down (bilateral) and never slips (no cone), so
the foot stays within the spring's stretch of where it was held, ``|f| / k`` (a few um
at the default stiffness), and is let go by the same rules when the hold ends.

C++ twin: ``sim/core/src/sim/physics/compliant.hpp``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from stickinsect.errors import InvalidInputError, SolverError
from stickinsect.insect.robot import LeggedRobot, ModelTerms
from stickinsect.sim.physics.contact_model import ContactModel
from stickinsect.sim.physics.friction import check_friction, tangential_parts
from stickinsect.sim.physics.ground import Terrain
from stickinsect.sim.physics.inputs import applied_force, check_time_step, contact_mask
from stickinsect.sim.physics.state import ContactState, StepResult

#: Default normal stiffness (N/m): the insect's weight (9.4 mN) on three feet sinks them
#: by about 6 um, under 0.1 % of the body height.
DEFAULT_STIFFNESS = 500.0
#: Default normal damping (N s/m): about critical for the body bouncing on three feet.
DEFAULT_DAMPING = 0.5


@dataclass(frozen=True)
class CompliantContact:
    """Parameters of the spring-damper ground (SI units).

    Attributes
    ----------
    stiffness, damping : float
        ``k_n`` (N/m) and ``c_n`` (N s/m) along the ground normal, per foot.
    tangential_stiffness, tangential_damping : float or None
        ``k_t``, ``c_t`` in the tangent plane (None: equal to the normal ones).
    friction : float or None
        Coulomb coefficient ``mu``; None: the tangential spring never slips.
    """

    stiffness: float = DEFAULT_STIFFNESS
    damping: float = DEFAULT_DAMPING
    tangential_stiffness: float | None = None
    tangential_damping: float | None = None
    friction: float | None = None

    def __post_init__(self) -> None:
        for name in ("stiffness", "damping", "tangential_stiffness", "tangential_damping"):
            value = getattr(self, name)
            if value is None and name.startswith("tangential"):
                continue
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
                raise InvalidInputError(f"compliant contact {name} must be finite and >= 0, got {value!r}")
        if self.stiffness <= 0.0:
            raise InvalidInputError(f"compliant contact stiffness must be positive, got {self.stiffness}")
        check_friction(self.friction)

    @property
    def k_t(self) -> float:
        """Tangential stiffness (N/m): ``tangential_stiffness``, or the normal ``stiffness`` when None."""
        return self.stiffness if self.tangential_stiffness is None else self.tangential_stiffness

    @property
    def c_t(self) -> float:
        """Tangential damping (N s/m): ``tangential_damping``, or the normal ``damping`` when None."""
        return self.damping if self.tangential_damping is None else self.tangential_damping


class CompliantIntegrator(ContactModel):
    """Linearly implicit Euler on spring-damper feet: the ``"compliant"`` contact model.

    ``ContactState.in_contact`` holds the feet that press on the ground, ``anchors``
    their tangential anchors, ``sliding`` those on the edge of the friction cone.
    """

    def __init__(
        self, robot: LeggedRobot, contact: CompliantContact | None = None, ground: Terrain | None = None
    ) -> None:
        super().__init__(robot, ground)
        self.contact = CompliantContact() if contact is None else contact

    @classmethod
    def from_config(cls, robot: LeggedRobot, config: Any, ground: Terrain) -> CompliantIntegrator:
        """The config's ``contact_stiffness``, ``contact_damping`` and ``friction`` on ``ground``."""
        contact = CompliantContact(
            stiffness=config.contact_stiffness, damping=config.contact_damping, friction=config.friction
        )
        return cls(robot, contact, ground)

    @classmethod
    def check_config(cls, config: Any) -> None:
        """The spring-damper feet have their own dynamics: ``config.dynamics`` must be ``"exact"``.

        Raises
        ------
        InvalidInputError
            ``config.dynamics`` is not ``"exact"``.
        """
        if config.dynamics != "exact":
            raise InvalidInputError("contact_model 'compliant' has its own dynamics; it needs dynamics 'exact'")

    def _forces(
        self,
        feet: np.ndarray,
        normals: np.ndarray,
        depth: np.ndarray,
        anchors: np.ndarray,
        pressing: np.ndarray,
        sliding: np.ndarray,
        slide_force: np.ndarray,
        h: float,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per-foot ``f(p, a)`` (N, 3) and the matrices ``h K + D`` (N, 3, 3)."""
        contact = self.contact
        n_outer = np.einsum("ki,kj->kij", normals, normals)
        tangent = np.eye(3)[None] - n_outer
        k_t = np.where(sliding, 0.0, contact.k_t)[:, None, None]
        c_t = np.where(sliding, 0.0, contact.c_t)[:, None, None]
        gains = (h * contact.stiffness + contact.damping) * n_outer + (h * k_t + c_t) * tangent
        elastic = contact.stiffness * depth[:, None] * normals
        offsets = feet - anchors
        elastic -= np.where(sliding[:, None], 0.0, contact.k_t * np.einsum("kij,kj->ki", tangent, offsets))
        elastic += np.where(sliding[:, None], slide_force, 0.0)
        elastic[~pressing] = 0.0
        gains[~pressing] = 0.0
        return elastic, gains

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
        """Advance (q, v) by ``dt`` (see the module docstring); arguments as
        :meth:`ContactModel.step`.

        Raises
        ------
        InvalidInputError, NonFiniteError
            Bad inputs.
        SolverError
            The implicit system is singular, or the contact set does not settle.
        """
        h = check_time_step(dt)
        robot = self.robot
        tau = applied_force(robot, tau, external_force)
        if terms is None:
            terms = robot.compute_terms(q, v)
        before = state
        state = state.copy()
        state.in_contact = contact_mask(robot, state.in_contact)
        feet = terms.foot_positions
        normals = self.ground.normals(feet)
        depth = -self.ground.clearances(feet) * normals[:, 2]
        sunk = depth > 0.0
        # A foot that has just sunk in is anchored where it entered the ground.
        new = sunk & ~state.in_contact
        anchors = state.anchors.copy()
        anchors[new] = self.ground.surface_points(feet)[new]
        holding = state.holding
        pressing = sunk | holding
        # Every foot is first tried sticking: a foot that slid has its anchor on the cone's
        # edge, so it sticks again as soon as it asks for less than mu f_n.
        sliding = np.zeros(robot.n_feet, dtype=bool)
        slide_force = np.zeros((robot.n_feet, 3))
        jacobians = terms.foot_jacobians
        generalized = h * (tau - terms.nonlinear_effects)
        momentum = terms.M @ terms.v
        mu = self.contact.friction
        for _ in range(2 * robot.n_feet + 2):
            elastic, gains = self._forces(feet, normals, depth, anchors, pressing, sliding, slide_force, h)
            system = terms.M + h * np.einsum("kai,kab,kbj->ij", jacobians, gains, jacobians)
            rhs = momentum + generalized + h * np.einsum("kai,ka->i", jacobians, elastic)
            try:
                v_new = np.linalg.solve(system, rhs)
            except np.linalg.LinAlgError as error:
                raise SolverError(f"compliant contact step is singular: {error}") from error
            forces = elastic - np.einsum("kab,kbi,i->ka", gains, jacobians, v_new)
            normal = np.einsum("ki,ki->k", forces, normals)
            pulling = pressing & ~holding & (normal < 0.0)
            if pulling.any():  # the ground does not pull: that foot is released
                pressing &= ~pulling
                sliding &= pressing
                continue
            if mu is None:
                break
            tangential = tangential_parts(forces, normals)
            magnitude = np.linalg.norm(tangential, axis=1)
            leaving = pressing & ~sliding & ~holding & (magnitude > mu * normal * (1.0 + 1e-9) + 1e-15)
            if not leaving.any():
                break
            sliding |= leaving
            slide_force[leaving] = (mu * normal[leaving] / magnitude[leaving])[:, None] * tangential[leaving]
        else:
            raise SolverError(f"compliant contact set did not settle in {2 * robot.n_feet + 2} iterations")
        q_new = pin.integrate(robot.model, terms.q, v_new * h)
        new_terms = robot.compute_terms(q_new, v_new)
        # Sliding feet drag their anchors: the spring stays on the cone's edge.
        if mu is not None and sliding.any():
            k_t = self.contact.k_t
            offset = slide_force[sliding] / k_t if k_t > 0.0 else 0.0
            anchors[sliding] = new_terms.foot_positions[sliding] + offset
        anchors[~pressing] = np.nan
        state.in_contact = pressing
        state.anchors = anchors
        state.sliding = sliding
        state.slip_directions = np.zeros((robot.n_feet, 3))
        norms = np.linalg.norm(slide_force, axis=1)
        moving = sliding & (norms > 0.0)
        state.slip_directions[moving] = slide_force[moving] / norms[moving, None]
        forces[~pressing] = 0.0
        return StepResult(
            q=new_terms.q,
            v=new_terms.v,
            state=state,
            forces=forces,
            impulses=np.zeros((robot.n_feet, 3)),
            touchdowns=pressing & ~before.in_contact,
            liftoffs=before.in_contact & ~pressing,
            substeps=1,
            slips=sliding & ~before.sliding,
            terms=new_terms,
        )
