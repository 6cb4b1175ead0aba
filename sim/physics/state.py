"""What a contact model carries from one step to the next (:class:`ContactState`) and what
a step returns (:class:`StepResult`); positions and forces in the inertial frame I.

C++ twin: ``sim/core/src/sim/physics/state.hpp``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from stickinsect.insect.robot import ModelTerms
from stickinsect.sim.physics.ground import FlatGround, Terrain

if TYPE_CHECKING:
    from stickinsect.sim.physics.rigid import ContactDynamicsResult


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
    held : ndarray of bool, shape (N,)
        Feet a perturbation holds (``SimulationConfig.block_leg``): while also in contact,
        such a foot stays on the ground whatever its force (a bilateral contact: the
        ground may pull) and sticks. The run loop sets it before each step; a contact
        model carries it over unchanged. All False by default.
    """

    in_contact: np.ndarray
    anchors: np.ndarray
    # None in the constructor means "none sliding"; __post_init__ makes it an array, which
    # is what every reader gets, hence the declared type.
    sliding: np.ndarray = None  # type: ignore[assignment]  # None -> zeros in __post_init__
    slip_directions: np.ndarray = None  # type: ignore[assignment]  # None -> zeros in __post_init__
    held: np.ndarray = None  # type: ignore[assignment]  # None -> none held, in __post_init__

    def __post_init__(self) -> None:
        n = self.in_contact.size
        if self.sliding is None:
            self.sliding = np.zeros(n, dtype=bool)
        if self.slip_directions is None:
            self.slip_directions = np.zeros((n, 3))
        if self.held is None:
            self.held = np.zeros(n, dtype=bool)

    @property
    def holding(self) -> np.ndarray:
        """The feet held down now: ``held`` and in contact."""
        return self.held & self.in_contact

    @classmethod
    def airborne(cls, n_feet: int) -> ContactState:
        """No foot on the ground."""
        return cls(np.zeros(n_feet, dtype=bool), np.full((n_feet, 3), np.nan))

    @classmethod
    def from_feet(
        cls, foot_positions: np.ndarray, ground: Terrain | None = None, tolerance: float = 1e-6
    ) -> ContactState:
        """Feet within ``tolerance`` (m) of the ground are grounded, anchored below themselves."""
        ground = FlatGround() if ground is None else ground
        foot_positions = np.asarray(foot_positions, dtype=float)
        down = np.abs(ground.clearances(foot_positions)) <= tolerance
        anchors = np.full(foot_positions.shape, np.nan)
        anchors[down] = ground.surface_points(foot_positions[down]) if down.any() else anchors[down]
        return cls(down, anchors)

    def copy(self) -> ContactState:
        """An independent copy (every array copied)."""
        return ContactState(
            self.in_contact.copy(),
            self.anchors.copy(),
            self.sliding.copy(),
            self.slip_directions.copy(),
            self.held.copy(),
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
        and to the next :meth:`ContactModel.step` (one model evaluation per step).
    dynamics : ContactDynamicsResult or None
        The rigid model's last dynamics evaluation of the step (None for other models).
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
